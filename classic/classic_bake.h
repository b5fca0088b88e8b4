#pragma once
// Bakes the classic baseline's maps (material/classic_material.h) from a material source: per
// texel, stratified vertical rays from above the slab find the visible surface; its height,
// normal and BRDF parameters are averaged over the texel. Levels below are 2x2 box means, what
// glGenerateMipmap would make.
#include "material/classic_material.h"
#include "reference/source.h"

namespace neumip {

// `resolution` texels per period (a power of two), `raysPerAxis`² rays per texel.
ClassicMaterial bakeClassic(const reference::MaterialSource& source, int resolution, int raysPerAxis = 4);

}  // namespace neumip
