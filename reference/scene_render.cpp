#include "reference/scene_render.h"

#include <stdexcept>

namespace neumip::reference {

void renderScene(const RenderOptions&) { throw std::runtime_error("render: not implemented yet"); }

}  // namespace neumip::reference
