#include "reference/scene_render.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "json/field_reader.h"
#include "reference/footprint_image.h"
#include "reference/progress.h"
#include "scene/footprint.h"

namespace neumip::reference {
namespace {

// The pixel filter is truncated at this many standard deviations (docs/conventions.md).
constexpr float kFilterTruncation = 3.0f;

// The independent sampler's pixel filter: rejection of Box-Muller values.
float truncatedGaussian(Random& random) {
    for (;;) {
        const glm::vec2 g = gaussianPair(random);
        if (std::abs(g.x) <= kFilterTruncation) return g.x;
        if (std::abs(g.y) <= kFilterTruncation) return g.y;
    }
}

// Standard normal quantile: Acklam's rational approximation refined by one Halley step
// (about 1e-15 relative), for p in (0, 1).
double normalQuantile(double p) {
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                               1.383577518672690e+02, -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                               6.680131188771972e+01, -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                               -2.549732539343734e+00, 4.374664141464968e+00, 2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
    double x;
    if (p < 0.02425) {
        const double q = std::sqrt(-2.0 * std::log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    } else if (p > 1.0 - 0.02425) {
        const double q = std::sqrt(-2.0 * std::log(1.0 - p));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) / ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    } else {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
    }
    const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
    const double u = e * std::sqrt(2.0 * M_PI) * std::exp(0.5 * x * x);
    return x - u / (1.0 + 0.5 * x * u);
}

// The pixel filter's offset (pixels): per axis a Gaussian of σ = kPixelFilterSigma truncated
// at kFilterTruncation σ. The low-discrepancy sampler maps its 2D point through the inverse CDF
// (stratification survives); the independent one rejects.
glm::vec2 pixelFilterOffset(PixelSampler& sampler) {
    if (sampler.kind() == SamplerKind::Independent) {
        const float gx = truncatedGaussian(sampler.random());
        return kPixelFilterSigma * glm::vec2(gx, truncatedGaussian(sampler.random()));
    }
    static const double tail = 0.5 * std::erfc(double(kFilterTruncation) / std::sqrt(2.0));
    const glm::dvec2 xi = sampler.next2D();
    return kPixelFilterSigma * glm::vec2(float(normalQuantile(tail + xi.x * (1.0 - 2.0 * tail))),
                                         float(normalQuantile(tail + xi.y * (1.0 - 2.0 * tail))));
}

// The plane mesh: [-1, 1]² in XZ, normal +y, mesh uv u = (x + 1)/2, v = (1 - z)/2; with
// uv_scale s the patch's local frame (periods) is x_l = (x + 1) s/2, y_l = (1 - z) s/2,
// z_l = y s/2: a period is 2/s world units in every axis, the mesostructure lies below the mesh.
struct PlanePatch {
    float k;  // periods per world unit
    glm::vec3 toLocalPoint(const glm::vec3& p) const { return {(p.x + 1.0f) * k, (1.0f - p.z) * k, p.y * k}; }
    static glm::vec3 toLocalDirection(const glm::vec3& d) { return {d.x, -d.z, d.y}; }
};

PatchLight patchLight(const Light& light, const PlanePatch& patch) {
    PatchLight l;
    l.intensity = light.intensity;
    l.periodsPerUnit = patch.k;
    if (light.type == Light::Type::Directional) {
        l.direction = glm::normalize(PlanePatch::toLocalDirection(light.direction));
    } else {
        l.type = PatchLight::Type::Point;
        l.position = patch.toLocalPoint(light.position);
    }
    return l;
}

Image renderFlat(const Shot& shot, const PeriodicScene& scene, const MaterialSource& source, const RenderOptions& o,
                 uint64_t key) {
    auto direction = [](glm::vec2 xy) { return glm::vec3(xy, std::sqrt(std::max(0.0f, 1.0f - glm::dot(xy, xy)))); };
    FootprintSettings s;
    s.resolution = shot.width;
    s.sigma = 0.5 * std::exp2(double(shot.level));  // σ0 = 0.5 texels at level 0, doubling per level
    s.spp = o.spp;
    s.bounces = o.bounces;
    s.threads = o.threads;
    s.key = key;
    s.sampler = o.sampler;
    Progress progress("render " + shot.name, uint64_t(shot.width), o.progress);
    const Image m = renderFootprintImage(scene, source, direction(shot.wi), direction(shot.wo), s,
                                         [&](uint64_t rays) { progress.advance(1, rays); });
    progress.finish();
    Image out(m.width, m.height, 4, 1.0f);
    for (int r = 0; r < m.height; ++r)
        for (int i = 0; i < m.width; ++i)
            for (int c = 0; c < 3; ++c) out.at(i, r, c) = m.at(i, r, c) * shot.light.intensity;
    return out;
}

}  // namespace

std::filesystem::path resolveSourcePath(const std::filesystem::path& material) {
    namespace fs = std::filesystem;
    fs::path folder;
    if (fs::is_directory(material)) folder = material;
    else if (material.filename() == "material.json") folder = material.parent_path();
    else return material;  // a material source
    const fs::path file = folder / "material.json";
    // Only the training provenance is read here (the renderer's loader, material/, checks the rest).
    const nlohmann::json doc = readJsonFile(file, raiseError<std::runtime_error>);
    const JsonField root(file.string(), raiseError<std::runtime_error>, doc);
    const JsonField field = root.object().child("training").child("source");
    if (!field.value().is_string() || field.string().empty())
        field.fail("missing; the reference renderer needs the material source");
    const fs::path source = field.string();
    if (source.is_absolute()) return source;
    for (fs::path dir = fs::absolute(folder); ; dir = dir.parent_path()) {
        if (fs::is_regular_file(dir / source)) return dir / source;
        if (dir == dir.parent_path()) break;
    }
    field.fail(source.string() + " found neither in the folder nor in any folder above it");
}

Image renderShot(const Shot& shot, const PeriodicScene& scene, const MaterialSource& source, const RenderOptions& o,
                 uint64_t key) {
    if (shot.view != ShotView::Radiance) throw std::runtime_error("shot " + shot.name + ": \"view\": the reference renders radiance only");
    if (shot.mode == ShotMode::Flat) return renderFlat(shot, scene, source, o, key);
    const bool sphere = shot.mesh == "sphere";
    if (shot.mesh != "plane" && !sphere)
        throw std::runtime_error("shot " + shot.name + ": \"mesh\": the reference renders the plane and the sphere only");
    // The mesostructure must not be stretched: equal periods per world unit along u and v. On
    // the plane uv spans [0, 1]² over a 2 x 2 square: equal scales. On the sphere u spans the
    // equator (2π) and v a meridian (π): su = 2 sv, the period isotropic at the equator.
    if (!sphere && shot.uvScale.x != shot.uvScale.y)
        throw std::runtime_error("shot " + shot.name + ": \"uv_scale\": the reference needs equal scales on the plane (a stretched mesostructure has no single depth scale)");
    if (sphere && shot.uvScale.x != 2.0f * shot.uvScale.y)
        throw std::runtime_error("shot " + shot.name + ": \"uv_scale\": the reference needs su = 2 sv on the sphere (u spans the equator, 2π, v a meridian, π; other scales stretch the mesostructure, which has no single depth scale then)");
    // Only the fraction of uv_offset matters (M has period 1); reduced in double precision.
    const glm::vec2 uvOffset(float(shot.uvOffset.x - std::floor(shot.uvOffset.x)), float(shot.uvOffset.y - std::floor(shot.uvOffset.y)));
    const PlanePatch patch{shot.uvScale.x * 0.5f};
    PatchLight planeLight = patchLight(shot.light, patch);
    planeLight.position += glm::vec3(uvOffset, 0.0f);
    const int w = shot.width, h = shot.height;
    const glm::mat4 inverseViewProjection = glm::inverse(shot.camera.projection(float(w) / float(h)) * shot.camera.view());
    auto unproject = [&](float ndcX, float ndcY, float ndcZ) {
        const glm::vec4 p = inverseViewProjection * glm::vec4(ndcX, ndcY, ndcZ, 1.0f);
        return glm::vec3(p) / p.w;
    };
    // Where a camera ray meets the mesh: false if it misses; else the path's start in the
    // patch's local frame (periods), its direction there and the light seen from there.
    struct Entry {
        glm::vec3 origin, direction;
        PatchLight light;
    };
    auto enterPlane = [&](const glm::vec3& nearPoint, const glm::vec3& d, Entry& e) {
        if (std::abs(d.y) < 1e-12f) return false;
        const float t = -nearPoint.y / d.y;
        if (t <= 0.0f) return false;
        const glm::vec3 p = nearPoint + t * d;
        if (std::abs(p.x) > 1.0f || std::abs(p.z) > 1.0f) return false;
        e.direction = glm::normalize(PlanePatch::toLocalDirection(d));
        e.origin = patch.toLocalPoint(p) + glm::vec3(uvOffset, 0.0f);
        e.origin.z = 0.0f;  // on the top plane exactly
        e.light = planeLight;
        return true;
    };
    auto enterSphere = [&](const glm::vec3& nearPoint, const glm::vec3& d, Entry& e) {
        return enterUnitSphere(glm::dvec3(nearPoint), glm::dvec3(d), glm::dvec2(shot.uvScale), glm::dvec2(uvOffset), shot.light,
                               e.origin, e.direction, e.light);
    };
    Image image(w, h, 4);
    Progress progress("render " + shot.name, uint64_t(h), o.progress);
    forEachRow(
        h, o.threads,
        [&](int y, RayCounter& counter) {
            for (int x = 0; x < w; ++x) {
                PixelSampler sampler(o.sampler, hashKey(key, uint64_t(x), uint64_t(y)));
                glm::dvec3 sum(0.0);
                int onMesh = 0;
                for (int k = 0; k < o.spp; ++k) {
                    sampler.startSample(uint32_t(k));
                    // Pixel centre (x + 0.5, y + 0.5), y down, plus the Gaussian pixel filter.
                    const glm::vec2 offset = pixelFilterOffset(sampler);
                    const float px = x + 0.5f + offset.x;
                    const float py = y + 0.5f + offset.y;
                    const float ndcX = 2.0f * px / w - 1.0f, ndcY = 1.0f - 2.0f * py / h;
                    const glm::vec3 nearPoint = unproject(ndcX, ndcY, -1.0f);
                    const glm::vec3 d = glm::normalize(unproject(ndcX, ndcY, 1.0f) - nearPoint);
                    Entry e;
                    if (!(sphere ? enterSphere(nearPoint, d, e) : enterPlane(nearPoint, d, e))) continue;
                    ++onMesh;
                    if (e.direction.z >= 0.0f) continue;  // seen from below: ωo.z <= 0, black
                    sum += glm::dvec3(tracePath(scene, source, e.origin, e.direction, e.light, o.bounces, sampler, counter));
                }
                const glm::dvec3 background = glm::dvec3(shot.background) * double(o.spp - onMesh);
                for (int c = 0; c < 3; ++c) image.at(x, y, c) = float((sum[c] + background[c]) / o.spp);
                image.at(x, y, 3) = float(onMesh) / o.spp;
            }
        },
        [&](uint64_t rays) { progress.advance(1, rays); });
    progress.finish();
    return image;
}

bool enterUnitSphere(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec2& uvScale, const glm::dvec2& uvOffset,
                     const Light& light, glm::vec3& localOrigin, glm::vec3& localDirection, PatchLight& patchLight) {
    // |o + t d|² = 1, d unit: the nearer root in front of the camera.
    const double b = glm::dot(origin, direction), c = glm::dot(origin, origin) - 1.0;
    const double discriminant = b * b - c;
    if (discriminant < 0.0) return false;
    const double root = std::sqrt(discriminant);
    double t = -b - root;
    if (t <= 0.0) t = -b + root;  // camera inside the sphere: it sees the inside (from below)
    if (t <= 0.0) return false;
    const glm::dvec3 n = glm::normalize(origin + t * direction);
    // The mesh's uv and frame (docs/conventions.md, "Local frames"): u = φ/2π, φ from +z toward
    // +x around y; v = (latitude + π/2)/π; tangent (cos φ, 0, -sin φ), bitangent n × tangent
    // (north), both defined at the poles.
    const double phi = std::atan2(n.x, n.z);
    double u = phi / (2.0 * M_PI);
    if (u < 0.0) u += 1.0;
    const double v = (std::asin(std::clamp(n.y, -1.0, 1.0)) + 0.5 * M_PI) / M_PI;
    const glm::dvec3 x(std::cos(phi), 0.0, -std::sin(phi));
    const glm::dvec3 y = glm::cross(n, x);
    auto toLocal = [&](const glm::dvec3& w) { return glm::vec3(float(glm::dot(w, x)), float(glm::dot(w, y)), float(glm::dot(w, n))); };
    // The patch is laid flat in this frame (locally flat base): the path starts on its top
    // plane at the texture coordinate uv · uv_scale + uv_offset, reduced to one period.
    const glm::dvec2 texture = glm::dvec2(u, v) * uvScale + uvOffset;
    localOrigin = glm::vec3(float(texture.x - std::floor(texture.x)), float(texture.y - std::floor(texture.y)), 0.0f);
    localDirection = glm::normalize(toLocal(direction));
    // The light as seen from the surface point: a directional light keeps its irradiance, a
    // point light gives I / d² from its direction at that point, constant over the path (the
    // mesostructure's depth is negligible against the light's distance).
    patchLight = PatchLight();
    if (light.type == Light::Type::Directional) {
        patchLight.direction = glm::normalize(toLocal(glm::dvec3(light.direction)));
        patchLight.intensity = light.intensity;
    } else {
        const glm::dvec3 toLight = glm::dvec3(light.position) - n;
        const double distance = glm::length(toLight);
        if (!(distance > 0.0)) return true;  // zero intensity: black
        patchLight.direction = glm::normalize(toLocal(toLight / distance));
        patchLight.intensity = float(light.intensity / (distance * distance));
    }
    return true;
}

void renderScene(const RenderOptions& o) {
    namespace fs = std::filesystem;
    const std::vector<Shot> shots = loadScene(o.scene);
    // Sources and their Embree scenes are built once per file.
    std::map<fs::path, std::pair<std::unique_ptr<MaterialSource>, std::unique_ptr<PeriodicScene>>> cache;
    for (size_t k = 0; k < shots.size(); ++k) {
        const Shot& shot = shots[k];
        const fs::path sourcePath = fs::weakly_canonical(resolveSourcePath(shot.material));
        auto& entry = cache[sourcePath];
        if (!entry.first) {
            entry.first = std::make_unique<MaterialSource>(loadSource(sourcePath));
            entry.second = std::make_unique<PeriodicScene>(*entry.first, o.threads);
        }
        fs::path output;
        if (!o.out.empty()) output = (shots.size() == 1 && o.out.extension() == ".exr") ? o.out : o.out / (shot.name + ".exr");
        else if (!shot.output.empty()) output = fs::path(shot.output).replace_extension(".exr");
        else throw std::runtime_error(o.scene.string() + ": shot " + shot.name + ": \"output\": missing (or pass --out)");
        const Image image = renderShot(shot, *entry.second, *entry.first, o, hashKey(o.seed, k));
        writeImage(output, image);
        std::fprintf(stderr, "wrote %s (%s, %d spp, %d bounces)\n", output.c_str(), sourcePath.c_str(), o.spp, o.bounces);
    }
}

}  // namespace neumip::reference
