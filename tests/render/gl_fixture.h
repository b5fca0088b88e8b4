#pragma once
// One OSMesa context per test binary (the software rasterizer the goldens are defined on), and
// the deterministic test material as it comes back from disk (half-float latents).
#include <unistd.h>

#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "gl/context.h"
#include "material/material.h"
#include "material/test_material.h"

namespace neumip::testing {

inline gl::Context& osmesaContext() {
    static std::unique_ptr<gl::Context> context = gl::createContext(gl::Backend::OsMesa);
    return *context;
}

// Per process: ctest runs the tests of one binary as parallel processes that would otherwise
// write the same files at the same time.
inline std::filesystem::path scratchDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("neumip-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

// Saved and reloaded, so the latents are exactly the half floats GL samples.
inline Material loadedTestMaterial(const TestMaterialOptions& options = {}, const std::string& name = "material") {
    const auto folder = scratchDir("materials") / (name + ".neumip");
    saveMaterial(makeTestMaterial(options), folder);
    return loadMaterial(folder);
}

}  // namespace neumip::testing
