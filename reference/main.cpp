// neumip-reference: ground truth for NeuMIP materials (docs/reference.md).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include <CLI/CLI.hpp>

#include "reference/benchmark.h"
#include "reference/dataset.h"
#include "reference/scene_render.h"
#include "reference/source.h"
#include "reference/surface_features.h"
#include "material/texture_io.h"

int main(int argc, char** argv) {
    using namespace neumip::reference;
    CLI::App app{"neumip-reference: Embree reference renderer for mesostructure materials"};
    app.require_subcommand(1);

    DatasetOptions dataset;
    auto* datasetCommand = app.add_subcommand("dataset", "render a training dataset (docs/dataset-format.md)");
    datasetCommand->add_option("source", dataset.source, "material source .json")->required();
    datasetCommand->add_option("--out", dataset.out, "output folder")->required();
    datasetCommand->add_option("--resolution", dataset.resolution, "texels per period")->check(CLI::Range(1, 8192));
    datasetCommand->add_option("--pairs", dataset.pairs, "training direction pairs")->check(CLI::Range(0, 100000));
    datasetCommand->add_option("--validation", dataset.validation, "held-out direction pairs")->check(CLI::Range(0, 100000));
    datasetCommand->add_option("--spp", dataset.spp, "paths per pixel")->check(CLI::Range(1, 1 << 20));
    datasetCommand->add_option("--bounces", dataset.bounces, "indirect bounces (0: direct light only)")->check(CLI::Range(0, 64));
    datasetCommand->add_option("--seed", dataset.seed, "seed of directions and samples");
    datasetCommand->add_option("--max-disk-radius", dataset.maxDiskRadius, "largest |xy| of a drawn direction (0.995: 5.7° above the horizon)")
        ->check(CLI::Range(0.0, 0.999));
    std::string datasetKind = "images", datasetSampler = "sobol";
    datasetCommand->add_option("--kind", datasetKind, "images (one σ0 image per direction pair) or queries (per-sample directions, every level)")
        ->check(CLI::IsMember({"images", "queries"}));
    datasetCommand->add_option("--buffers", dataset.buffers, "queries: buffers K per level")->check(CLI::Range(1, 1 << 16));
    datasetCommand->add_option("--held-out-buffers", dataset.heldOutBuffers,
                               "queries: uniform buffers per level held out of training (the trainer's train / held-out gap)")
        ->check(CLI::Range(0, 1 << 16));
    datasetCommand->add_flag("--add-held-out", dataset.heldOutOnly,
                             "queries: add the held-out buffers to the dataset at --out, made by this same command without them");
    datasetCommand->add_option("--mirror-fraction", dataset.queryDirections.mirrorFraction,
                               "queries: fraction whose ωo reflects ωi about a GGX-drawn half vector (glossy sources)")
        ->check(CLI::Range(0.0, 1.0));
    datasetCommand->add_option("--mirror-roughness", dataset.queryDirections.mirrorRoughness,
                               "queries: GGX roughness of those half vectors")
        ->check(CLI::Range(0.01, 2.0));
    datasetCommand->add_option("--grazing-fraction", dataset.queryDirections.grazingFraction,
                               "queries: fraction of buffers drawing ωi and ωo uniformly in solid angle (more low elevations)")
        ->check(CLI::Range(0.0, 1.0));
    datasetCommand->add_option("--levels", dataset.levels, "queries: levels L")->check(CLI::Range(1, 16));
    datasetCommand->add_option("--sampler", datasetSampler, "sobol (Owen-scrambled low discrepancy) or independent")
        ->check(CLI::IsMember({"independent", "sobol"}));
    datasetCommand->add_option("--threads", dataset.threads, "worker threads")->check(CLI::Range(1, 256));
    datasetCommand->add_flag("!--no-progress", dataset.progress, "no progress bar");

    BenchmarkOptions bench;
    auto* benchCommand = app.add_subcommand("bench", "measure rays/s and the time of a dataset");
    benchCommand->add_option("source", bench.source, "material source .json")->required();
    benchCommand->add_option("--resolution", bench.resolution, "texels per period")->check(CLI::Range(1, 8192));
    benchCommand->add_option("--images", bench.images, "images rendered for the measurement")->check(CLI::Range(1, 10000));
    benchCommand->add_option("--pairs", bench.datasetPairs, "pairs of the dataset being predicted (train + validation)");
    benchCommand->add_option("--spp", bench.spp, "paths per pixel")->check(CLI::Range(1, 1 << 20));
    benchCommand->add_option("--bounces", bench.bounces, "indirect bounces")->check(CLI::Range(0, 64));
    benchCommand->add_option("--threads", bench.threads, "worker threads")->check(CLI::Range(1, 256));
    benchCommand->add_option("--seed", bench.seed, "seed");
    std::string benchSampler = "sobol";
    benchCommand->add_option("--sampler", benchSampler, "sobol or independent")->check(CLI::IsMember({"independent", "sobol"}));

    VarianceOptions variance;
    auto* varianceCommand = app.add_subcommand("variance", "relative rms error of both samplers against a converged render");
    varianceCommand->add_option("sources", variance.sources, "material sources .json")->required();
    varianceCommand->add_option("--resolution", variance.resolution, "texels per period")->check(CLI::Range(1, 8192));
    varianceCommand->add_option("--pairs", variance.pairs, "direction pairs per source")->check(CLI::Range(1, 1000));
    varianceCommand->add_option("--spp", variance.spp, "paths per pixel compared")->check(CLI::Range(1, 1 << 20));
    varianceCommand->add_option("--reference-spp", variance.referenceSpp, "paths per pixel of the converged render")
        ->check(CLI::Range(1, 1 << 20));
    varianceCommand->add_option("--bounces", variance.bounces, "indirect bounces")->check(CLI::Range(0, 64));
    varianceCommand->add_option("--threads", variance.threads, "worker threads")->check(CLI::Range(1, 256));
    varianceCommand->add_option("--seed", variance.seed, "seed");

    RenderOptions render;
    auto* renderCommand = app.add_subcommand("render", "render a scene script with the real mesostructure (docs/scene-format.md)");
    renderCommand->add_option("scene", render.scene, "scene .json")->required();
    renderCommand->add_option("--out", render.out, "output .exr (single shot) or folder; default: the shots' `output` keys");
    renderCommand->add_option("--spp", render.spp, "paths per pixel")->check(CLI::Range(1, 1 << 20));
    renderCommand->add_option("--bounces", render.bounces, "indirect bounces")->check(CLI::Range(0, 64));
    renderCommand->add_option("--threads", render.threads, "worker threads")->check(CLI::Range(1, 256));
    renderCommand->add_option("--seed", render.seed, "seed");
    renderCommand->add_flag("!--no-progress", render.progress, "no progress bar");
    std::string renderSampler = "sobol";
    renderCommand->add_option("--sampler", renderSampler, "sobol or independent")->check(CLI::IsMember({"independent", "sobol"}));

    SurfaceFeatureOptions features;
    std::string featuresSource, featuresOut;
    auto* featuresCommand = app.add_subcommand(
        "features", "height, normal, albedo and visibility per texel seen from above: starting latents for neumip-train --init-features");
    featuresCommand->add_option("source", featuresSource, "material source .json")->required();
    featuresCommand->add_option("--out", featuresOut, "output MIP-mapped .exr")->required();
    featuresCommand->add_option("--resolution", features.resolution, "texels per period (the dataset's)")->check(CLI::Range(1, 8192));
    featuresCommand->add_option("--samples", features.samplesPerAxis, "sub-texel positions per axis")->check(CLI::Range(1, 64));
    featuresCommand->add_option("--visibility-rays", features.visibilityRays, "rays per position for the visibility")
        ->check(CLI::Range(0, 4096));
    featuresCommand->add_option("--threads", features.threads, "worker threads")->check(CLI::Range(1, 256));

    CLI11_PARSE(app, argc, argv);
    try {
        dataset.kind = datasetKind == "queries" ? DatasetKind::Queries : DatasetKind::Images;
        dataset.sampler = parseSamplerKind(datasetSampler);
        bench.sampler = parseSamplerKind(benchSampler);
        render.sampler = parseSamplerKind(renderSampler);
        if (*datasetCommand) {
            if (dataset.kind == DatasetKind::Images &&
                (dataset.queryDirections.mirrorFraction > 0.0 || dataset.queryDirections.grazingFraction > 0.0))
                throw std::runtime_error("--mirror-fraction, --grazing-fraction: only for --kind queries");
            const DatasetReport report = makeDataset(dataset);
            std::fprintf(stderr, "wrote %s: %.1f s, %.3g rays, %.2f Mrays/s\n", dataset.out.c_str(), report.seconds,
                         double(report.rays), report.rays / report.seconds * 1e-6);
        } else if (*benchCommand) {
            runBenchmark(bench);
        } else if (*varianceCommand) {
            runVariance(variance);
        } else if (*renderCommand) {
            renderScene(render);
        } else if (*featuresCommand) {
            const neumip::Texture texture = surfaceFeatures(loadSource(featuresSource), features);
            // Written beside and renamed, so a failed run leaves no half-written file.
            const std::string partial = featuresOut + ".partial.exr";
            try {
                neumip::writeMipmappedExr(partial, {texture}, "f", false);
                std::filesystem::rename(partial, featuresOut);
            } catch (...) {
                std::filesystem::remove(partial);
                throw;
            }
            std::fprintf(stderr, "wrote %s: %dx%d, %d features\n", featuresOut.c_str(), texture.size, texture.size,
                         texture.channels);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neumip-reference: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
