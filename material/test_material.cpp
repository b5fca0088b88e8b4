#include "material/test_material.h"

#include <cmath>
#include <random>

namespace neumip {
namespace {

// Portable uniform in [-1, 1): mt19937 is exactly specified, the std distributions are not.
struct Uniform {
    std::mt19937 engine;
    explicit Uniform(uint32_t seed) : engine(seed) {}
    float operator()() { return float(double(engine()) / 4294967296.0 * 2.0 - 1.0); }
};

// Smooth periodic pattern: integer frequencies keep every level tiling with period 1.
Texture periodicPattern(int size, int channels, int level, Uniform& random) {
    Texture t;
    t.size = size;
    t.channels = channels;
    t.texels.resize(size_t(size) * size * channels);
    constexpr float twoPi = 6.28318530718f;
    for (int c = 0; c < channels; ++c) {
        // Three waves per channel; finer levels get higher frequencies.
        float fx[3], fy[3], phase[3], amp[3];
        const int maxFreq = std::max(1, (size / 8));
        for (int k = 0; k < 3; ++k) {
            fx[k] = float(1 + int((random() * 0.5f + 0.5f) * maxFreq));
            fy[k] = float(int(random() * maxFreq));
            phase[k] = random() * 3.14159f;
            amp[k] = 0.5f + 0.25f * random();
        }
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const float u = (i + 0.5f) / size, v = (j + 0.5f) / size;
                float value = 0.1f * float(level);
                for (int k = 0; k < 3; ++k) value += amp[k] * std::sin(twoPi * (fx[k] * u + fy[k] * v) + phase[k]);
                t.at(i, j, c) = value / 2.0f;
            }
    }
    return t;
}

Mlp randomMlp(const std::vector<int>& widths, float lastScale, Uniform& random) {
    Mlp mlp;
    for (size_t k = 0; k + 1 < widths.size(); ++k) {
        DenseLayer l;
        l.inputs = widths[k];
        l.outputs = widths[k + 1];
        const bool last = k + 2 == widths.size();
        const float scale = std::sqrt(3.0f / float(l.inputs)) * (last ? lastScale : 1.4f);
        for (int n = 0; n < l.inputs * l.outputs; ++n) l.weight.push_back(random() * scale);
        for (int n = 0; n < l.outputs; ++n) l.bias.push_back(last ? 0.0f : 0.1f * random());
        mlp.layers.push_back(std::move(l));
    }
    return mlp;
}

std::vector<int> widths(int in, int hidden, int hiddenLayers, int out) {
    std::vector<int> w{in};
    for (int k = 0; k < hiddenLayers; ++k) w.push_back(hidden);
    w.push_back(out);
    return w;
}

}  // namespace

Material makeTestMaterial(const TestMaterialOptions& o) {
    Uniform random(o.seed);
    Material m;
    m.name = "test";
    m.description = "Deterministic synthetic material (material/test_material.cpp), seed " + std::to_string(o.seed);
    m.baseRadius = 0.5f;
    m.pyramid.resolution = o.resolution;
    m.pyramid.channels = o.channels;
    for (int s = 0; s < o.levels; ++s) m.pyramid.levels.push_back(periodicPattern(o.resolution >> s, o.channels, s, random));
    if (o.offset) {
        OffsetModule off;
        off.texture = buildMipChain(periodicPattern(o.resolution, o.channels, 0, random), o.levels);
        // Small depths (a few hundredths of a period), like trained materials.
        off.network = randomMlp(widths(o.channels + layout::kOffsetDirectionValues, o.offsetHidden > 0 ? o.offsetHidden : o.hidden,
                                       o.offsetHiddenLayers > 0 ? o.offsetHiddenLayers : o.hiddenLayers,
                                       layout::kOffsetOutputs), 0.03f, random);
        off.network.layers.back().bias[0] = -0.02f;
        off.steps = o.offsetSteps;
        if (o.marchSamples > 0) {
            // A surface depth D sigmoid(F_off) that varies over most of (0, D), so the march's
            // hits fall at different samples.
            off.march = OffsetModule::March{o.marchSamples, o.marchDepth};
            DenseLayer& last = off.network.layers.back();
            for (float& w : last.weight) w *= 60.0f;
            last.bias[0] = 0.0f;
        }
        m.offset = std::move(off);
    }
    m.decoderLayout = o.decoderLayout;
    m.decoder = randomMlp(widths(o.decoderLayout.inputs(o.channels), o.hidden, o.hiddenLayers,
                                 layout::headOutputs(Head::YuvExpShadow)), 0.3f, random);
    m.decoder.layers.back().bias[0] = 0.4f;  // Y: exp(0.4) - 1 ≈ 0.5, a mid-grey material
    m.head = Head::YuvExpShadow;
    return m;
}

}  // namespace neumip
