#pragma once
// What neumip-report writes from its results: results.csv, report.md and the side-by-side
// pictures (report/plot.py draws error_vs_time.png from the CSV).
#include <filesystem>
#include <string>
#include <vector>

#include "report/evaluation.h"
#include "report/sphere_views.h"
#include "report/timing_runs.h"

namespace neumip {

// Everything the writers read: the run's inputs, its results and how it went.
struct ReportResults {
    const std::vector<std::unique_ptr<MaterialEntry>>* materials = nullptr;
    const std::vector<Variant>* variants = nullptr;
    const std::vector<Shot>* views = nullptr;
    const std::vector<Shot>* flats = nullptr;
    const References* references = nullptr;
    FrameSeries floor;                                  // the trivial shader
    std::vector<SpecialisationScene> specialisation;    // empty without a material with an offset
    const MaterialEntry* specialisationMaterial = nullptr;
    PrecisionGap precision;
    std::vector<std::string> pictures;                  // relative to the output folder
    // The sphere views (report/sphere_views.h); empty without them.
    const std::vector<Shot>* sphereViews = nullptr;
    const SphereReferences* sphereReferences = nullptr;
    std::vector<std::string> spherePictures;            // relative to the output folder
    std::string sphereViewsFile;
    bool spheresOnly = false;                           // --only-sphere: no plane views, levels or timing
    // How it was made.
    std::string glName, viewsFile, flatFile, timingView;
    TimingSettings timing;
    ReferenceSettings reference;
    int referencesRendered = 0, referencesReused = 0;
    double referenceSeconds = 0.0, runSeconds = 0.0;
};

// Per source and chosen view: reference | the detailed variants, tone-mapped, as
// images/PANEL_VIEW.png under `folder`; returns the files written, relative to `folder`.
std::vector<std::string> writePictures(const std::filesystem::path& folder, const std::vector<std::unique_ptr<MaterialEntry>>& materials,
                                       const std::vector<Variant>& variants, const std::vector<Shot>& views,
                                       const References& references, const std::vector<std::string>& pictureViews);

// RFC 4180: a field with a comma or a quote is quoted, its quotes doubled.
std::string csvText(const std::string& text);
// Four decimals; empty for NaN and infinities.
std::string csvField(double value);

// One row per (variant, view), per (variant, level), the per-variant means, the reference noise,
// the floor and the specialisation scenes; then the sphere views: row `sphere` per (variant,
// sphere view) and `sphere mean` per variant (view names start with `sphere_`), the reference
// noise among them. With spheresOnly, the sphere rows alone.
void writeCsv(const std::filesystem::path& file, const ReportResults& results);
void writeMarkdown(const std::filesystem::path& file, const ReportResults& results);

}  // namespace neumip
