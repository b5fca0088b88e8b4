#pragma once
// The neural offset module (NEUMIP.md §4): ray depth r from the offset texture and the view,
// then the fixed function H turns it into the shifted lookup position u'.
#include <glm/glm.hpp>

#include "material/material.h"

namespace neumip {

float offsetDepth(const OffsetModule& offset, glm::vec2 uv, float level, glm::vec3 wo);
// u' after offset.steps fixed-point steps, or where offset.march finds the ray's hit; `depth`,
// when given, receives the last step's r, or the march's -t at the hit (the light read follows it).
glm::vec2 offsetUv(const OffsetModule& offset, glm::vec2 uv, float level, glm::vec3 wo, float* depth = nullptr);

}  // namespace neumip
