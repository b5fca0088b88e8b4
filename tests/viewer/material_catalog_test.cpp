// Which materials the viewer offers and opens, and that a failed load keeps the last good one.
#include <unistd.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "material/test_material.h"
#include "viewer/material_catalog.h"
#include "viewer/material_slot.h"

namespace fs = std::filesystem;
using namespace neumip;
using namespace neumip::viewer;

namespace {

fs::path freshFolder(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("neumip_viewer_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

}  // namespace

TEST(MaterialCatalog, FindsNeumipFoldersSorted) {
    const fs::path root = freshFolder("catalog");
    for (const char* d : {"zeta.neumip", "alpha.neumip", "wool_twisted.neumip", "not_a_material"}) fs::create_directory(root / d);
    std::ofstream(root / "file.neumip") << "a file, not a folder";
    const fs::path extra = freshFolder("catalog_extra") / "beta.neumip";
    fs::create_directory(extra);

    const std::vector<fs::path> found = findMaterials({root, root / "missing", extra, root});
    ASSERT_EQ(found.size(), 4u);  // the repeated folder adds nothing, the missing one is skipped
    EXPECT_EQ(found[0].filename(), "alpha.neumip");
    EXPECT_EQ(found[1].filename(), "wool_twisted.neumip");
    EXPECT_EQ(found[2].filename(), "zeta.neumip");
    EXPECT_EQ(found[3].filename(), "beta.neumip");  // a .neumip folder given directly is taken as is
    EXPECT_EQ(defaultMaterial(found, {root}).filename(), "wool_twisted.neumip");

    fs::remove_all(root / "wool_twisted.neumip");
    EXPECT_EQ(defaultMaterial(findMaterials({root}), {root}).filename(), "alpha.neumip");
    fs::remove_all(root);
    fs::remove_all(extra.parent_path());
}

TEST(MaterialCatalog, NoMaterialIsAClearError) {
    const fs::path empty = freshFolder("empty");
    try {
        defaultMaterial(findMaterials({empty}), {empty});
        FAIL() << "expected MaterialError";
    } catch (const MaterialError& e) {
        EXPECT_NE(std::string(e.what()).find(empty.string()), std::string::npos) << e.what();
    }
    fs::remove_all(empty);
}

TEST(MaterialSlot, FailedLoadKeepsTheLastGoodMaterial) {
    const fs::path root = freshFolder("slot");
    TestMaterialOptions small;
    small.resolution = 8;
    small.levels = 2;
    saveMaterial(makeTestMaterial(small), root / "good.neumip");
    fs::create_directory(root / "broken.neumip");
    std::ofstream(root / "broken.neumip" / "material.json") << R"({"format": "neumip-material", "version": 1})";

    MaterialSlot slot;
    EXPECT_FALSE(slot.load(root / "broken.neumip"));
    EXPECT_EQ(slot.current(), nullptr);
    ASSERT_TRUE(slot.load(root / "good.neumip"));
    const Material* good = slot.current();
    ASSERT_NE(good, nullptr);
    EXPECT_EQ(good->pyramid.resolution, 8);
    EXPECT_TRUE(slot.error().empty());

    EXPECT_FALSE(slot.load(root / "broken.neumip"));
    EXPECT_EQ(slot.current(), good);
    EXPECT_EQ(slot.path(), root / "good.neumip");
    EXPECT_NE(slot.error().find("broken.neumip"), std::string::npos) << slot.error();
    EXPECT_FALSE(slot.load(root / "missing.neumip"));
    EXPECT_EQ(slot.current(), good);
    fs::remove_all(root);
}
