#pragma once
// Display transform: exposure in stops, then the sRGB transfer curve. Linear HDR stays linear
// everywhere else (framebuffers, EXR files, the reference, the trainer).
#include "imaging/image.h"

namespace neumip {

float linearToSrgb(float linear);  // clamps to [0, 1] first
float srgbToLinear(float encoded);
// RGB(A) linear image -> display-referred values in [0, 1]; alpha is copied.
Image toneMap(const Image& linear, float exposureStops);

}  // namespace neumip
