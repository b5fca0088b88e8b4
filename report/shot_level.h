#pragma once
// The pyramid level a GL rendering reads in an orthographic shot of the plane mesh. With an
// orthographic camera the texel footprint of a pixel is the same everywhere on the plane: a
// pixel is extent/height world units tall, stretched by 1/cos θ along the tilt, and a world
// unit holds resolution · uv_scale / 2 level-0 texels (the plane spans 2 units). ρ is that
// longer axis, σ = kPixelFilterSigma · ρ and l = clamp(log2(σ / σ0), 0, L - 1)
// (docs/conventions.md, "Footprint σ").
#include "material/material.h"
#include "scene/scene.h"

namespace neumip {

// Level-0 texels per pixel along the longer axis; NaN unless the shot is an orthographic plane shot.
double planeTexelsPerPixel(const Shot& shot, int resolution);
float planeShotLevel(const Shot& shot, const Material& material);
// The camera's tilt from the plane normal, degrees.
double planeTiltDegrees(const Shot& shot);

}  // namespace neumip
