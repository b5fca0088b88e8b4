#pragma once
// The report's materials, their variants and the error of every variant against the reference
// renderer: per evaluation view, and per pyramid level on the flat direction pairs.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/context.h"
#include "material/classic_material.h"
#include "material/material.h"
#include "render/renderer.h"
#include "render/timing.h"
#include "report/error_measures.h"
#include "report/reference_cache.h"
#include "report/variants.h"
#include "scene/scene.h"

namespace neumip {

struct MaterialEntry {
    std::string name;
    std::filesystem::path folder;
    Material material;
    std::string panel;         // the material source's stem: materials from one source share a panel
    bool sizeVariant = false;  // from materials/variants/: in the variant table and plot only
    std::unique_ptr<Renderer> half, full;
    // The classic baseline baked from the source, held by the panel's first material.
    std::unique_ptr<ClassicMaterial> classic;
    std::unique_ptr<Renderer> classicRenderer;
};

// Loads the materials, bakes each source's classic maps (for the first material of its panel)
// and uploads them; progress goes to stderr.
std::vector<std::unique_ptr<MaterialEntry>> loadMaterials(const std::vector<std::string>& folders, gl::Context& context,
                                                          int classicRays);

struct Variant {
    MaterialEntry* material = nullptr;
    VariantKind kind = VariantKind::NeuMip;
    Renderer* renderer = nullptr;
    ShaderOptions options;
    bool offset = true;
    std::vector<ErrorMeasures> views;   // per evaluation view
    std::vector<ErrorMeasures> levels;  // per pyramid level, mean over the flat direction pairs
    std::vector<Image> images;          // the view renders (kept for half vs float)
    std::vector<std::vector<Image>> levelImages;  // [pair][level]
    std::vector<MaskedErrorMeasures> spheres;     // per sphere view (report/sphere_views.h)
    std::vector<Image> sphereImages;              // the sphere renders
    FrameSeries timing;                 // the timed frames (report/timing_runs.h)
    std::string name() const { return variantName(kind); }
};

// Per material, the kinds of kVariants among `kinds` that apply, in that order. Error images use the
// specialised shader without folded scene constants, so one program serves every view (folding
// changes only where constants are computed); the timed frames fold them, as captures do.
std::vector<Variant> makeVariants(const std::vector<std::unique_ptr<MaterialEntry>>& materials, const std::vector<VariantKind>& kinds);

// Reference images by panel: per view (seed 1, and seed 2 for the noise floor) and per flat pair.
struct References {
    std::map<std::string, std::vector<Image>> views, views2;
    std::map<std::string, std::vector<std::vector<Image>>> levels;  // [pair][level]
    std::map<std::string, std::vector<ErrorMeasures>> noise;        // seed 2 against seed 1, per view
};
References renderReferences(const std::vector<std::unique_ptr<MaterialEntry>>& materials, const std::vector<Shot>& views,
                            const std::vector<Shot>& flats, ReferenceCache& cache, bool noiseFloor);

// Renders the variant's views and levels and measures them against the references.
void evaluateErrors(Variant& variant, const std::vector<Shot>& views, const std::vector<Shot>& flats, const References& references);

ErrorMeasures mean(const std::vector<ErrorMeasures>& values);

// Half against float latents: the worst pixel and the worst image over every view and level.
struct PrecisionGap {
    bool measured = false;  // some material had both precisions among the variants
    double worstAbs = 0.0, worstPsnr = INFINITY;
    std::string worstAbsWhere = "every image identical", worstPsnrWhere = "every image identical";
};
PrecisionGap comparePrecisions(const std::vector<Variant>& variants, const std::vector<Shot>& views, const std::vector<Shot>& flats);

// The variant of `kind` of `material`, or null.
const Variant* findVariant(const std::vector<Variant>& variants, const MaterialEntry* material, VariantKind kind);

// max_disk_radius of the dataset a material was trained on (its training.dataset), if readable.
std::optional<double> trainingDiskRadius(const Material& material);

double secondsSince(std::chrono::steady_clock::time_point t);

}  // namespace neumip
