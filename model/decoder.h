#pragma once
// The decoder F and its output head (NEUMIP.md §5).
#include <vector>

#include <glm/glm.hpp>

#include "material/material.h"

namespace neumip {

// The head of material/layout.h; with `shadow` false the factor (kShadowFloor + sigmoid) is 1.
glm::vec3 applyHead(Head head, const float* y, bool shadow);
// The decoder's direction inputs in the layout's order (2 values each) appended to `out`.
void appendDirectionInputs(const DecoderLayout& layout, glm::vec3 wi, glm::vec3 wo, std::vector<float>& out);
// M: the head's output, times cos θi when the layout factors the cosine out. `latent` holds the
// layout's latentReads() lookups of the pyramid's channels, one after the other.
glm::vec3 decode(const Material& material, const float* latent, glm::vec3 wi, glm::vec3 wo, bool shadow);

}  // namespace neumip
