#include "render/shader_source.h"

#include <cmath>

#include <fmt/format.h>

#include "glsl_sources.h"
#include "scene/footprint.h"

namespace neumip {

bool shadesForward(const Shot& shot, const ShaderOptions& options) {
    return options.forwardPlane && shot.mode != ShotMode::Flat && shot.mesh == "plane";
}

std::string glslFloat(float value) {
    std::string s = fmt::format("{:.9g}", value);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}

std::string generateNetwork(const Mlp& mlp, const std::string& signature, const std::vector<std::string>& inputs,
                            const std::vector<std::string>& outputs, const std::string& epilogue) {
    std::string code = signature + " {\n";
    std::vector<std::string> x = inputs;
    for (size_t k = 0; k < mlp.layers.size(); ++k) {
        const DenseLayer& l = mlp.layers[k];
        const bool last = k + 1 == mlp.layers.size();
        std::vector<std::string> y;
        for (int o = 0; o < l.outputs; ++o) {
            std::string sum = glslFloat(l.bias[o]);
            for (int i = 0; i < l.inputs; ++i) {
                const float w = l.w(o, i);
                if (w == 0.0f) continue;  // an exact zero contributes nothing
                sum += w < 0.0f ? " - " : " + ";
                sum += glslFloat(std::abs(w)) + " * " + x[i];
            }
            if (last) {
                code += fmt::format("    {} {};\n", outputs.at(o), sum);
            } else {
                const std::string name = fmt::format("h{}_{}", k, o);
                code += fmt::format("    float {} = max({}, 0.0);\n", name, sum);
                y.push_back(name);
            }
        }
        x = std::move(y);
    }
    return code + epilogue + "}\n";
}

namespace {

// The model's constants (material/layout.h) as GLSL, before guards.glsl, which uses them; the
// YUV -> RGB product is spelled out term by term, leaving out zero coefficients.
std::string modelConstantsGlsl() {
    std::string code = fmt::format("const float kMaxLogRadiance = {};\nconst float kShadowFloor = {};\n",
                                   glslFloat(layout::kMaxLogRadiance), glslFloat(layout::kShadowFloor));
    const char* yuv[3] = {"Y", "U", "V"};
    std::string rows;
    for (int k = 0; k < 3; ++k) {
        std::string sum;
        for (int c = 0; c < 3; ++c) {
            const float a = layout::kYuvToRgb[k][c];
            if (a == 0.0f) continue;
            const std::string term = a == 1.0f || a == -1.0f ? yuv[c] : glslFloat(std::abs(a)) + " * " + yuv[c];
            sum += sum.empty() ? (a < 0.0f ? "-" : "") + term : (a < 0.0f ? " - " : " + ") + term;
        }
        rows += (k ? ", " : "") + sum;
    }
    return code + fmt::format("vec3 yuvToRgb(float Y, float U, float V) {{ return vec3({}); }}\n", rows);
}

}  // namespace

std::vector<std::string> latentInputs(const std::string& array, int channels, int firstTexture) {
    std::vector<std::string> names;
    for (int c = 0; c < channels; ++c)
        names.push_back(fmt::format("{}[{}].{}", array, firstTexture + c / layout::kChannelsPerTexture,
                                    "xyzw"[c % layout::kChannelsPerTexture]));
    return names;
}

std::string guardsGlsl() { return modelConstantsGlsl() + glsl::guards; }

// GLSL expressions of the decoder's direction inputs, in the layout's order.
std::vector<std::string> directionInputs(const DecoderLayout& layout) {
    std::vector<std::string> in;
    for (DirectionInput d : layout.directions) {
        const std::string w = d == DirectionInput::Wi ? "wi" : d == DirectionInput::Wo ? "wo" : "halfVector(wi, wo)";
        in.push_back(w + ".x");
        in.push_back(w + ".y");
    }
    return in;
}

// Samplers prefix0 .. prefix{n-1} and `function`(uv, level, out vec4 v[arraySize]) reading each
// RGBA texture once with textureLod: only the fetches the channel count needs.
std::string textureSetGlsl(const std::string& prefix, int textures, const std::string& function, const std::string& arraySize) {
    std::string code;
    for (int k = 0; k < textures; ++k) code += fmt::format("uniform sampler2D {}{};\n", prefix, k);
    code += fmt::format("void {}(vec2 uv, float level, out vec4 v[{}]) {{\n", function, arraySize);
    for (int k = 0; k < textures; ++k) code += fmt::format("    v[{}] = textureLod({}{}, uv, level);\n", k, prefix, k);
    return code + "}\n";
}

namespace {

std::string vec3Literal(glm::vec3 v) {
    return fmt::format("vec3({}, {}, {})", glslFloat(v.x), glslFloat(v.y), glslFloat(v.z));
}

glm::vec3 directionFromXy(glm::vec2 xy) {
    return {xy.x, xy.y, std::sqrt(std::max(0.0f, 1.0f - glm::dot(xy, xy)))};
}

}  // namespace

namespace {

// The defines every material pass and surface pass share: shot mode, camera, light, the level
// formula of a `resolution`-texel chain of `levels` levels, and what the scene lets fold.
std::string sceneHeader(int resolution, int levels, float baseRadius, const Shot& shot, const ShaderOptions& options) {
    const bool flat = shot.mode == ShotMode::Flat;
    std::string h = "#version 330 core\n";
    auto define = [&h](const char* name, const std::string& value) { h += fmt::format("#define {} {}\n", name, value); };
    define("FLAT", flat ? "1" : "0");
    define("ORTHOGRAPHIC", shot.camera.type == Camera::Type::Orthographic ? "1" : "0");
    define("POINT_LIGHT", shot.light.type == Light::Type::Point ? "1" : "0");
    define("VIEW_LEVEL", shot.view == ShotView::Level ? "1" : "0");
    define("VIEW_OFFSET", shot.view == ShotView::Offset ? "1" : "0");
    define("VIEW_LATENT", shot.view == ShotView::Latent ? "1" : "0");
    define("VIEW_CONSTANT", shot.view == ShotView::Constant ? "1" : "0");
    define("PYRAMID_RESOLUTION", std::to_string(resolution));
    define("PYRAMID_LEVELS", std::to_string(levels));
    define("BASE_RADIUS", glslFloat(baseRadius));
    define("PIXEL_FILTER_SIGMA", glslFloat(kPixelFilterSigma));
    define("SHADOW_ENABLED", !options.specialise ? "uShadowEnabled" : (shot.shadow ? "true" : "false"));
    // The plane's frame is the same everywhere (docs/conventions.md): x = +X, y = -Z, z = +Y.
    const bool fold = options.specialise && options.foldSceneConstants && !flat && shot.mesh == "plane";
    define("PLANE_FRAME", fold ? "1" : "0");
    define("FORWARD", shadesForward(shot, options) ? "1" : "0");
    if (fold && shot.light.type == Light::Type::Directional) {
        const glm::vec3 d = glm::normalize(shot.light.direction);
        define("CONST_WI", vec3Literal({d.x, -d.z, d.y}));
    }
    if (fold && shot.camera.type == Camera::Type::Orthographic) {
        const glm::vec3 d = -glm::normalize(shot.camera.target - shot.camera.position);
        define("CONST_WO", vec3Literal({d.x, -d.z, d.y}));
    }
    if (flat) {
        define("FLAT_LEVEL", glslFloat(std::clamp(shot.level, 0.0f, float(levels - 1))));
        define("FLAT_WI", vec3Literal(directionFromXy(shot.wi)));
        define("FLAT_WO", vec3Literal(directionFromXy(shot.wo)));
    }
    return h;
}

// What a mesh shot's material pass reads the surface from: nothing for flat shots; a forward
// pass computes the surface point itself (surface_point.glsl), a two-pass one reads the targets.
std::string surfaceGlsl(const Shot& shot, const ShaderOptions& options) {
    return shadesForward(shot, options) ? glsl::surface_point : "";
}

// The vertex stage of the material pass (the mesh for a forward pass, else a full-screen
// triangle) and, for mesh shots drawn in two passes, the surface pass.
void addPassStages(ShaderSources& s, const std::string& header, const Shot& shot, const ShaderOptions& options) {
    const std::string version = "#version 330 core\n";
    if (shadesForward(shot, options)) {
        s.vertex = version + glsl::mesh_vert;
        return;
    }
    s.vertex = version + glsl::fullscreen_vert;
    if (shot.mode == ShotMode::Flat) return;
    s.surfaceVertex = version + glsl::mesh_vert;
    s.surfaceFragment = header + guardsGlsl() + glsl::frame + glsl::pyramid + glsl::surface_point + glsl::surface_frag;
}

}  // namespace

ShaderSources generateShaders(const Material& m, const Shot& shot, const ShaderOptions& options) {
    const bool hasOffset = m.offset.has_value() && (shot.offset || !options.specialise);
    const bool general = !options.specialise;

    std::string h = sceneHeader(m.pyramid.resolution, m.pyramid.levelCount(), m.baseRadius, shot, options);
    auto define = [&h](const char* name, const std::string& value) { h += fmt::format("#define {} {}\n", name, value); };
    define("LATENT_CHANNEL", std::to_string(std::min(shot.latentChannel, m.pyramid.channels - 1)));
    define("LATENT_TEXTURES", std::to_string(layout::rgbaTextures(m.pyramid.channels)));
    define("HEAD_OUTPUTS", std::to_string(layout::headOutputs(m.head)));
    define("COSINE_FACTORED", m.decoderLayout.cosineFactored ? "1" : "0");
    define("HEAD_YUV_EXP_SHADOW", m.head == Head::YuvExpShadow ? "1" : "0");
    define("HAS_OFFSET", hasOffset ? "1" : "0");
    // Without the offset (the scene turns it off) every light read lands on u' itself: no more
    // fetches, and the decoder takes the first lookup's latents for its light-read inputs.
    const auto& lightRead = m.decoderLayout.lightRead;
    const int lightReads = m.decoderLayout.lightReads();
    const bool lightReadFetch = lightRead && hasOffset;
    define("LIGHT_READ", lightReadFetch ? "1" : "0");
    define("LIGHT_READS", std::to_string(std::max(lightReads, 1)));  // an array size: at least 1
    if (lightReadFetch) define("LIGHT_READ_MIN_COS", glslFloat(lightRead->minCos));
    define("OFFSET_ENABLED", general ? "uOffsetEnabled" : "true");

    std::string f = h;
    f += guardsGlsl();
    f += glsl::frame;
    f += glsl::pyramid;
    f += textureSetGlsl("uPyramid", layout::rgbaTextures(m.pyramid.channels), "samplePyramid", "LATENT_TEXTURES");
    if (hasOffset) {
        const OffsetModule& off = *m.offset;
        f += fmt::format("#define OFFSET_TEXTURES {}\n#define OFFSET_LEVELS {}\n#define OFFSET_MIN_COS {}\n#define OFFSET_STEPS {}\n",
                         layout::rgbaTextures(off.texture.channels), off.texture.levelCount(), glslFloat(off.minCos),
                         off.steps);
        f += fmt::format("#define OFFSET_MARCH_SAMPLES {}\n", off.march ? off.march->samples : 0);
        if (off.march) f += fmt::format("#define OFFSET_MARCH_DEPTH {}\n", glslFloat(off.march->depth));
        std::vector<std::string> in = latentInputs("t", off.texture.channels);
        in.insert(in.end(), {"wo.x", "wo.y"});
        f += generateNetwork(off.network, "float offsetNetwork(vec4 t[OFFSET_TEXTURES], vec2 wo)", in, {"float r ="},
                             "    return r;\n");
        f += textureSetGlsl("uOffset", layout::rgbaTextures(off.texture.channels), "sampleOffsetTexture", "OFFSET_TEXTURES");
        f += glsl::offset;
        if (lightReadFetch) {
            std::string scales;
            for (float scale : lightRead->scales) scales += (scales.empty() ? "" : ", ") + glslFloat(scale);
            f += fmt::format("const float kLightReadScales[LIGHT_READS] = float[]({});\n", scales);
            f += glsl::light_read;
        }
    }
    std::vector<std::string> in = directionInputs(m.decoderLayout);
    const std::vector<std::string> latents = latentInputs("v", m.pyramid.channels);
    in.insert(in.end(), latents.begin(), latents.end());
    for (int k = 0; k < lightReads; ++k) {
        const std::vector<std::string> lightLatents = latentInputs("vL", m.pyramid.channels, k * layout::rgbaTextures(m.pyramid.channels));
        in.insert(in.end(), lightLatents.begin(), lightLatents.end());
    }
    std::vector<std::string> outputs;
    for (int k = 0; k < m.decoder.outputs(); ++k) outputs.push_back(fmt::format("y[{}] =", k));
    f += generateNetwork(m.decoder, "void decoderNetwork(vec3 wi, vec3 wo, vec4 v[LATENT_TEXTURES], vec4 vL[LIGHT_READS * LATENT_TEXTURES], out float y[HEAD_OUTPUTS])",
                         in, outputs);
    f += glsl::decoder;
    f += surfaceGlsl(shot, options);
    f += glsl::pass_inputs;
    f += glsl::neumip_frag;

    ShaderSources s;
    s.fragment = std::move(f);
    addPassStages(s, h, shot, options);
    return s;
}

ShaderSources generateClassicShaders(const ClassicMaterial& m, const Shot& shot, const ShaderOptions& options) {
    std::string h = sceneHeader(m.maps.resolution, m.maps.levelCount(), m.baseRadius, shot, options);
    h += fmt::format("#define LATENT_TEXTURES {}\n", layout::rgbaTextures(m.maps.channels));
    h += fmt::format("#define POM_DEPTH {}\n#define POM_MIN_STEPS {}\n#define POM_MAX_STEPS {}\n", glslFloat(m.depth),
                     kClassicMinSteps, kClassicMaxSteps);
    ShaderSources s;
    s.fragment = h + guardsGlsl() + glsl::frame + glsl::pyramid +
                 textureSetGlsl("uPyramid", layout::rgbaTextures(m.maps.channels), "samplePyramid", "LATENT_TEXTURES") + glsl::brdf +
                 surfaceGlsl(shot, options) + glsl::pass_inputs + glsl::classic_frag;
    addPassStages(s, h, shot, options);
    return s;
}

}  // namespace neumip
