#pragma once
// The report's timed frames (render/timing.h's interleaved loop): every variant on one view, the
// trivial-shader floor, and the general against the specialised shader per scene.
#include <string>
#include <vector>

#include "render/timing.h"
#include "report/evaluation.h"

namespace neumip {

struct TimingSettings {
    int frames = 11;   // timed frames per item (median)
    int warmup = 2;    // untimed frames per item after the first
    int size = 512;    // image size of the timed frames
};

// Times every variant on `view` at size², interleaved with the trivial-shader floor (the
// constant view through the first material's renderer); fills each variant's timing and returns
// the floor's. Scene constants are folded where the shader is specialised.
FrameSeries timeVariants(std::vector<Variant>& variants, const MaterialEntry& first, const Shot& view, const TimingSettings& settings);

struct SpecialisationScene {
    std::string name;
    Shot shot;
    FrameSeries general, specialised;
};

// What specialisation saves, per scene: the general and the specialised shader of `material`
// on variations of `view`, interleaved.
std::vector<SpecialisationScene> timeSpecialisation(const MaterialEntry& material, const Shot& view, const TimingSettings& settings);

}  // namespace neumip
