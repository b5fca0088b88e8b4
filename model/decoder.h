#pragma once
// The decoder F and its output head (NEUMIP.md §5).
#include <glm/glm.hpp>

#include "material/material.h"

namespace neumip {

// rgb = max(0, (exp(A y[0..2]) - 1) (0.1 + sigmoid(y[3..5]))), A the YUV -> RGB matrix; with
// `shadow` false the factor (0.1 + sigmoid) is 1. "rgb": the three outputs as they are.
glm::vec3 applyHead(Head head, const float* y, bool shadow);
glm::vec3 decode(const Material& material, const float* latent, glm::vec3 wi, glm::vec3 wo, bool shadow);

}  // namespace neumip
