// The report's variant table (report/variants.h) and the CSV field rules (report/writers.h).
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "report/variants.h"
#include "report/writers.h"

namespace neumip {
namespace {

TEST(ReportVariants, EveryKindOnceWithTheNamesThePlotKnows) {
    std::set<std::string> names;
    for (const VariantInfo& v : kVariants) {
        EXPECT_TRUE(names.insert(v.name).second) << v.name << " twice";
        EXPECT_EQ(&variantInfo(v.kind), &v);
    }
    // report/plot.py keys its markers, and results.csv its "variant" column, by these names.
    EXPECT_EQ(names, (std::set<std::string>{"NeuMIP", "float latents", "general shader", "offset off", "classic POM"}));
    EXPECT_EQ(variantName(VariantKind::NeuMip), "NeuMIP");
    EXPECT_EQ(std::string(kVariants[0].name), "NeuMIP") << "the tables list NeuMIP first";
}

TEST(ReportVariants, TablesTheyAppearIn) {
    for (const VariantInfo& v : kVariants) {
        SCOPED_TRACE(v.name);
        // Only NeuMIP is made for the size variants; float latents and the general shader render
        // NeuMIP's images; the pictures and detailed tables show the model, offset off and classic.
        EXPECT_EQ(v.forSizeVariants, v.kind == VariantKind::NeuMip);
        EXPECT_EQ(v.sameImagesAsNeuMip, v.kind == VariantKind::FloatLatents || v.kind == VariantKind::GeneralShader);
        EXPECT_EQ(v.detailed, v.kind == VariantKind::NeuMip || v.kind == VariantKind::OffsetOff || v.kind == VariantKind::ClassicPom);
    }
}

TEST(ReportVariants, CommandLineKeysNameEachKindAndRefuseOthers) {
    for (const VariantInfo& v : kVariants) EXPECT_EQ(variantKindOfKey(v.key), v.kind) << v.key;
    try {
        variantKindOfKey("NeuMIP");  // the table name is not a key
        ADD_FAILURE() << "an unknown key was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("neumip, float-latents, general-shader, offset-off, classic"), std::string::npos) << e.what();
    }
}

TEST(ReportCsv, FieldsFollowRfc4180AndLeaveNonFiniteEmpty) {
    EXPECT_EQ(csvText("plain"), "plain");
    EXPECT_EQ(csvText("reference, 2nd seed"), "\"reference, 2nd seed\"");
    EXPECT_EQ(csvText("a \"b\""), "\"a \"\"b\"\"\"");
    EXPECT_EQ(csvField(1.23456), "1.2346");
    EXPECT_EQ(csvField(std::nan("")), "");
    EXPECT_EQ(csvField(INFINITY), "");
}

}  // namespace
}  // namespace neumip
