#pragma once
// `neumip-reference bench`: renders a few dataset images of a source and reports rays/s and the
// time a full dataset of that size would take with the same settings on this machine.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "reference/sampler.h"

namespace neumip::reference {

struct BenchmarkOptions {
    std::filesystem::path source;
    int resolution = 256;
    int images = 4;
    int datasetPairs = 240;   // 200 training + 40 validation
    int spp = 16;
    int bounces = 1;
    int threads = 1;
    uint64_t seed = 1;
    SamplerKind sampler = SamplerKind::Sobol;
};

void runBenchmark(const BenchmarkOptions& options);


// `neumip-reference variance`: for each source and a few direction pairs of the dataset
// distribution, the relative rms error (rms over pixels and channels of the difference to a
// converged render, divided by the converged render's mean) of the independent and the Sobol
// sampler at each of `spp`, and the variance ratio, printed as a Markdown table. The converged
// render uses the Sobol sampler with its own seed (independent of both compared renders).
struct VarianceOptions {
    std::vector<std::filesystem::path> sources;
    int resolution = 64;
    int pairs = 2;
    std::vector<int> spp{4, 16};
    int referenceSpp = 1024;
    int bounces = 1;
    int threads = 1;
    uint64_t seed = 1;
};

void runVariance(const VarianceOptions& options);

}  // namespace neumip::reference
