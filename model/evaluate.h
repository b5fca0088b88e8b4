#pragma once
// Plain C++ evaluation of the neural MBTF M(u, σ, ωi, ωo) of NEUMIP.md §1-5: the reference the
// GL renderer and the trainer are tested against. Each stage lives in its own file, mirroring
// glsl/: pyramid.h (trilinear lookup), offset.h (neural offset), decoder.h (MLP + head),
// guards.h (the numeric guards shared with the shaders).
#include <glm/glm.hpp>

#include "material/material.h"

namespace neumip {

struct Query {
    glm::vec2 uv{0.0f};   // texture periods, un-offset (on the top plane)
    float sigma = 0.5f;   // footprint, level-0 texels
    glm::vec3 wi{0, 0, 1};
    glm::vec3 wo{0, 0, 1};
};

struct EvalOptions {
    bool offset = true;  // use the neural offset module if the material has one
    bool shadow = true;  // the shadow factor of the yuv_exp_shadow head
};

// Returns linear RGB; 0 when wi.z <= 0 or wo.z <= 0; always finite.
glm::vec3 evaluate(const Material& material, const Query& query, const EvalOptions& options = {});

// Same, at an explicit pyramid level instead of a footprint (flat shots).
glm::vec3 evaluateAtLevel(const Material& material, glm::vec2 uv, float level, glm::vec3 wi, glm::vec3 wo,
                          const EvalOptions& options = {});

}  // namespace neumip
