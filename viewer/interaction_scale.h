#pragma once
// Reduced-size rendering while the user interacts (docs/viewer.md, "Interactive scale"): on a
// software rasterizer a full-size frame of the material costs more than a drag can wait for, so
// frames drawn while input moves the image are rendered smaller and upscaled by present(); once the
// input has been still for `settleSeconds` the image is drawn again at full size.
namespace neumip::viewer {

struct InteractionScale {
    float scale = 1.0f / 3.0f;   // factor on each side of the render while interacting; 1: off
    double settleSeconds = 0.2;  // input still this long: back to full size
};

// The factor on the render size for this frame: `o.scale` while input is active this frame or was
// less than o.settleSeconds ago (secondsSinceInput < 0: never any), else 1.
float interactionFactor(const InteractionScale& o, bool inputActive, double secondsSinceInput);

// Seconds until the image must be refined (0: now or not reduced); how long an idle loop may sleep.
double secondsUntilRefine(const InteractionScale& o, double secondsSinceInput);

}  // namespace neumip::viewer
