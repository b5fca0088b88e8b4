#include "material/layout.h"

namespace neumip::layout {

int headOutputs(Head head) {
    switch (head) {
        case Head::YuvExpShadow: return 6;
        case Head::Rgb: return 3;
        case Head::YuvExpShadowGgx: return 12;
    }
    return 0;
}

const char* headName(Head head) {
    switch (head) {
        case Head::YuvExpShadow: return "yuv_exp_shadow";
        case Head::Rgb: return "rgb";
        case Head::YuvExpShadowGgx: return "yuv_exp_shadow_ggx";
    }
    return "?";
}

bool parseHead(const std::string& name, Head& head) {
    for (Head h : {Head::YuvExpShadow, Head::Rgb, Head::YuvExpShadowGgx})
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
