// ParameterAverage: the first update copies, later ones blend with weight 1 - β, and the export
// writes the average into the parameters.
#include <gtest/gtest.h>

#include "train/parameter_average.h"

namespace neumip::train {
namespace {

TEST(ParameterAverage, FirstUpdateCopiesThenBlends) {
    torch::Tensor p = torch::tensor({1.0f, -2.0f});
    ParameterAverage average(0.75);
    EXPECT_FALSE(average.started());
    average.update({p}, 7);
    ASSERT_TRUE(average.started());
    EXPECT_EQ(average.fromStep(), 7);
    EXPECT_TRUE(torch::equal(average.tensors()[0], p));
    p.copy_(torch::tensor({5.0f, 2.0f}));
    average.update({p}, 8);  // 0.75 * old + 0.25 * new
    EXPECT_EQ(average.fromStep(), 7);
    EXPECT_TRUE(torch::allclose(average.tensors()[0], torch::tensor({2.0f, -1.0f})));
    average.copyInto({p});
    EXPECT_TRUE(torch::allclose(p, torch::tensor({2.0f, -1.0f})));
}

TEST(ParameterAverage, DisabledDoesNothing) {
    torch::Tensor p = torch::tensor({3.0f});
    ParameterAverage off(0.0);
    off.update({p}, 0);
    EXPECT_FALSE(off.started());
    p.fill_(4.0f);
    off.copyInto({p});
    EXPECT_EQ(p.item<float>(), 4.0f);
}

}  // namespace
}  // namespace neumip::train
