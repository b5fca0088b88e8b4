#pragma once
// A small deterministic material for tests and goldens until trained ones exist, and for
// tests that need a material with known structure.
#include <cstdint>

#include "material/material.h"

namespace neumip {

struct TestMaterialOptions {
    int resolution = 64;
    int levels = 6;
    int channels = 7;
    bool offset = true;
    int hidden = 25;      // width of the decoder's hidden layers
    int offsetHidden = 0; // width of the offset network's hidden layers; 0: `hidden`
    int hiddenLayers = 3; // 4 linear layers in all, as in the paper
    int offsetHiddenLayers = 0; // hidden layers of the offset network; 0: `hiddenLayers`
    int offsetSteps = 1;  // fixed-point steps of the offset (OffsetModule::steps)
    int marchSamples = 0; // > 0: an offset march (OffsetModule::march) of this many samples
    float marchDepth = 0.1f;
    uint32_t seed = 1;
    DecoderLayout decoderLayout{};  // the decoder's direction inputs and cosine factor
};

// Latents are smooth periodic patterns (sums of sines with integer frequencies, so they tile)
// with per-level differences; weights are seeded N(0, 1/fan_in). The output is a plausible
// bounded-radiance material, not a trained one.
Material makeTestMaterial(const TestMaterialOptions& options = {});

}  // namespace neumip
