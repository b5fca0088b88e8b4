// Level sampling (--level-decay): decay 0 must draw exactly what the uniform draw did before the
// option existed (the shipped materials' runs reproduce), and a decay must give each level the
// probability 2^(-decay s) / sum over all 65536 values of the 16 bits it reads.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "train/batch.h"

namespace neumip::train {
namespace {

TEST(LevelSampler, DecayZeroIsTheUniformDrawOfBefore) {
    const LevelSampler sampler(8, 0.0);
    for (uint64_t bits : {0ull, 1ull, 7ull, 8ull, 65535ull, 65536ull + 3, 0xdeadbeefcafef00dull})
        EXPECT_EQ(sampler(bits), int((bits & 0xffff) % 8u));
}

TEST(LevelSampler, DecayGivesEachLevelItsShare) {
    for (double decay : {0.5, 1.0, 2.0}) {
        SCOPED_TRACE(decay);
        const int L = 8;
        const LevelSampler sampler(L, decay);
        std::vector<int> count(L, 0);
        for (uint64_t u = 0; u < 65536; ++u) ++count[size_t(sampler(u + (u << 20)))];  // high bits ignored
        double total = 0.0;
        for (int s = 0; s < L; ++s) total += std::exp2(-decay * s);
        double sum = 0.0;
        for (int s = 0; s < L; ++s) {
            const double expected = std::exp2(-decay * s) / total;
            EXPECT_NEAR(count[size_t(s)] / 65536.0, expected, 1.0 / 65536.0) << "level " << s;
            EXPECT_DOUBLE_EQ(sampler.probability(s), count[size_t(s)] / 65536.0) << "level " << s;
            if (s > 0) {
                EXPECT_LT(count[size_t(s)], count[size_t(s - 1)]) << "level " << s;
            }
            sum += sampler.probability(s);
        }
        EXPECT_DOUBLE_EQ(sum, 1.0);
        EXPECT_GT(count[L - 1], 0);  // the coarsest level is still trained
    }
}

}  // namespace
}  // namespace neumip::train
