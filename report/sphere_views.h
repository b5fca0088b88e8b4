#pragma once
// The sphere views (scenes/evaluation/sphere_views.json, docs/report.md "Sphere views"): NeuMIP
// on a curved surface against the reference renderer, both rendering the unit sphere, measured
// only where both alphas say "on the sphere" (report/error_measures.h, measureMaskedError).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "report/error_measures.h"
#include "report/evaluation.h"
#include "report/reference_cache.h"
#include "scene/scene.h"

namespace neumip {

// Reference images of the sphere views by panel (seed 1, and seed 2 for the noise floor).
struct SphereReferences {
    std::map<std::string, std::vector<Image>> views, views2;
    std::map<std::string, std::vector<MaskedErrorMeasures>> noise;  // seed 2 against seed 1, per view
};

// Refuses a view that is not a mesh shot of the sphere.
void checkSphereViews(const std::vector<Shot>& views, const std::string& file);

SphereReferences renderSphereReferences(const std::vector<std::unique_ptr<MaterialEntry>>& materials, const std::vector<Shot>& views,
                                        ReferenceCache& cache, bool noiseFloor);

// Renders the variant's sphere views (Variant::sphereImages) and measures them
// (Variant::spheres) against the references.
void evaluateSphereViews(Variant& variant, const std::vector<Shot>& views, const SphereReferences& references);

// The mean of the per-view measures (pixels and windows summed).
MaskedErrorMeasures mean(const std::vector<MaskedErrorMeasures>& values);

// Per source and sphere view: reference | the detailed variants | the compared pixels (white),
// tone-mapped, as images/PANEL_VIEW.png under `folder`; returns the files, relative to `folder`.
std::vector<std::string> writeSpherePictures(const std::filesystem::path& folder,
                                             const std::vector<std::unique_ptr<MaterialEntry>>& materials,
                                             const std::vector<Variant>& variants, const std::vector<Shot>& views,
                                             const SphereReferences& references);

}  // namespace neumip
