#pragma once
// Material sources for the reference renderer's tests: height images written to a temporary
// folder and read back through the real source loader.
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "reference/source.h"

namespace neumip::reference::testing {

inline std::filesystem::path temporaryFolder(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("neumip_reference_test_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// Writes an N x N height image whose texel (i, j) (j counts v upward, as in memory) has value
// height(u, v) at the texel centre, in the file's top-row-first order.
inline std::filesystem::path writeHeightImage(const std::filesystem::path& file, int n,
                                              const std::function<float(float, float)>& height) {
    Image image(n, n, 1);
    for (int r = 0; r < n; ++r)
        for (int i = 0; i < n; ++i) image.at(i, r, 0) = height((i + 0.5f) / n, 1.0f - (r + 0.5f) / n);
    writeImage(file, image);
    return file;
}

// A white Lambert heightfield source (ρ = 1, no specular lobe) over the given height image.
inline MaterialSource whiteLambertHeightfield(const std::filesystem::path& heightFile, float depth) {
    const nlohmann::json object = {{"kind", "heightfield"}, {"height", heightFile.filename().string()},
                                   {"height_scale", depth}, {"albedo", {1.0, 1.0, 1.0}}};
    return parseSource(object, heightFile.parent_path(), "test");
}

}  // namespace neumip::reference::testing
