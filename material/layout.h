#pragma once
// The layout of the NeuMIP model (NEUMIP.md §3-5): what each network takes, in which order, what
// the output head does with the decoder's outputs, the head's constants and the numeric guards.
// This is the one description of the model: the file reader (material/), the C++ evaluation
// (model/), the trainer (train/) and the shader generator (render/, which emits these constants
// into the GLSL) all read it, so no number or input order of the model is written twice.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace neumip {

// The decoder's output head. "yuv_exp_shadow": 6 outputs y, rgb = max(0, (exp(A y[0..2]) - 1)
// (kShadowFloor + sigmoid(y[3..5]))), A = kYuvToRgb. "rgb": 3 outputs taken as they are.
enum class Head { YuvExpShadow, Rgb };

// A direction input of the decoder: two values, the x and y of a unit vector of the local
// frame. Wi, Wo: ωi, ωo. Half: the half vector normalize(ωi + ωo).
enum class DirectionInput { Wi, Wo, Half };

// The light read (docs/conventions.md "The light read"): the decoder also reads the pyramid on
// the shadow ray of the visible point, at u_L = u' - s r (ωi.x, ωi.y) / max(ωi.z, minCos) for each
// scale s, where u' is the offset lookup and r the offset network's depth of its last step (r < 0
// below the top of the layer, so s = 1 is where the ray leaves the layer and 0.5 its midpoint). One
// lookup cannot see a shadow cast from far along ωi; these give the decoder the latents there.
// Version 4 files hold one scale; version 5 files a list.
struct LightRead {
    std::vector<float> scales{0.5f};
    float minCos = 0.2f;
    bool operator==(const LightRead&) const = default;
};

// What the decoder reads and what its output means. Version 1 files mean the defaults.
struct DecoderLayout {
    // Before the latents, in this order.
    std::vector<DirectionInput> directions{DirectionInput::Wi, DirectionInput::Wo};
    // true: the head gives M / cos θi and every evaluator multiplies cos θi back, so M vanishes
    // continuously at the horizon (NEUMIP.md §1).
    bool cosineFactored = false;
    // Its latents follow the first lookup's, one read after the other (needs the offset module).
    std::optional<LightRead> lightRead;

    int directionValues() const { return 2 * int(directions.size()); }
    int lightReads() const { return lightRead ? int(lightRead->scales.size()) : 0; }
    int latentReads() const { return 1 + lightReads(); }
    int inputs(int latentChannels) const { return directionValues() + latentReads() * latentChannels; }
    bool operator==(const DecoderLayout&) const = default;
};

namespace layout {

// YUV -> RGB (rows R, G, B; columns Y, U, V).
inline constexpr std::array<std::array<float, 3>, 3> kYuvToRgb{{
    {1.0f, 0.0f, 1.13983f},
    {1.0f, -0.39465f, -0.58060f},
    {1.0f, 2.03211f, 0.0f},
}};
// The shadow factor never goes below this: light is never removed completely.
inline constexpr float kShadowFloor = 0.1f;
// exp(min(x, kMaxLogRadiance)): e^20 ≈ 4.9e8 stays finite after any light intensity the tools
// accept (docs/conventions.md, "Numeric guards").
inline constexpr float kMaxLogRadiance = 20.0f;
// Latent channels a texture may have (evaluators keep them in fixed arrays of this size).
inline constexpr int kMaxLatentChannels = 16;
// Light reads a decoder may make (evaluators keep their latents in fixed arrays).
inline constexpr int kMaxLightReads = 4;
// The offset network reads [T_off(u), ωo.x, ωo.y] and gives the ray depth r.
inline constexpr int kOffsetDirectionValues = 2;
inline constexpr int kOffsetOutputs = 1;
// Channels travel to GL four to an RGBA texture.
inline constexpr int kChannelsPerTexture = 4;
constexpr int rgbaTextures(int channels) { return (channels + kChannelsPerTexture - 1) / kChannelsPerTexture; }

int headOutputs(Head head);
const char* headName(Head head);
// "yuv_exp_shadow" / "rgb"; false for an unknown name.
bool parseHead(const std::string& name, Head& head);

// "wi", "wo", "half": the names material.json uses.
const char* directionInputName(DirectionInput input);
bool parseDirectionInput(const std::string& name, DirectionInput& input);

}  // namespace layout
}  // namespace neumip
