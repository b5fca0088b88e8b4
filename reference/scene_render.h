#pragma once
// `neumip-reference render`: scene scripts (docs/scene-format.md) rendered by tracing the real
// mesostructure under the plane mesh (docs/reference.md, "Reference renders").
#include <cstdint>
#include <filesystem>

namespace neumip::reference {

struct RenderOptions {
    std::filesystem::path scene;
    std::filesystem::path out;
    int spp = 64;
    int bounces = 1;
    int threads = 1;
    uint64_t seed = 1;
    bool progress = true;
};

void renderScene(const RenderOptions& options);

}  // namespace neumip::reference
