#include "viewer/interaction_scale.h"

#include <algorithm>

namespace neumip::viewer {

float interactionFactor(const InteractionScale& o, bool inputActive, double secondsSinceInput) {
    if (o.scale >= 1.0f) return 1.0f;
    const bool recent = secondsSinceInput >= 0.0 && secondsSinceInput < o.settleSeconds;
    return inputActive || recent ? o.scale : 1.0f;
}

double secondsUntilRefine(const InteractionScale& o, double secondsSinceInput) {
    if (o.scale >= 1.0f || secondsSinceInput < 0.0) return 0.0;
    return std::max(0.0, o.settleSeconds - secondsSinceInput);
}

}  // namespace neumip::viewer
