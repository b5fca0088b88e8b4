#include "material/layout.h"

namespace neumip::layout {

int headOutputs(Head head) { return head == Head::YuvExpShadow ? 6 : 3; }

const char* headName(Head head) { return head == Head::YuvExpShadow ? "yuv_exp_shadow" : "rgb"; }

bool parseHead(const std::string& name, Head& head) {
    for (Head h : {Head::YuvExpShadow, Head::Rgb})
        if (name == headName(h)) {
            head = h;
            return true;
        }
    return false;
}

const char* directionInputName(DirectionInput input) {
    switch (input) {
        case DirectionInput::Wi: return "wi";
        case DirectionInput::Wo: return "wo";
        case DirectionInput::Half: return "half";
    }
    return "?";
}

bool parseDirectionInput(const std::string& name, DirectionInput& input) {
    for (DirectionInput d : {DirectionInput::Wi, DirectionInput::Wo, DirectionInput::Half})
        if (name == directionInputName(d)) {
            input = d;
            return true;
        }
    return false;
}

}  // namespace neumip::layout
