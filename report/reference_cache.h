#pragma once
// Reference renders of the evaluation shots, made by `neumip-reference render` and kept in a
// folder under a key that hashes everything the image depends on: the shot (its scene JSON,
// with the material replaced by its source), the bytes of the material source, the renderer's
// settings and seed, and the reference renderer's code. Changing any of them renders anew.
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "imaging/image.h"
#include "scene/scene.h"

namespace neumip {

struct ReferenceSettings {
    std::filesystem::path binary;         // neumip-reference
    std::filesystem::path folder;         // the cache
    std::filesystem::path rendererCode;   // folder of the reference renderer's sources (hashed)
    int spp = 16;
    int bounces = 1;
    int threads = 2;
};

// 64-bit FNV-1a, as 16 hex digits, of the parts joined with a separator.
std::string contentKey(const std::vector<std::string>& parts);

class ReferenceCache {
public:
    explicit ReferenceCache(ReferenceSettings settings);

    // The reference image of `shot` (whose material is a trained folder or a source) rendered
    // with `seed`; from the cache when present.
    Image render(const Shot& shot, uint64_t seed);

    int rendered() const { return rendered_; }
    int reused() const { return reused_; }
    double renderSeconds() const { return seconds_; }
    const ReferenceSettings& settings() const { return settings_; }

    // The key `render` would use (exposed for the tests).
    std::string key(const Shot& shot, uint64_t seed) const;

private:
    ReferenceSettings settings_;
    std::string codeHash_;
    int rendered_ = 0, reused_ = 0;
    double seconds_ = 0.0;
};

}  // namespace neumip
