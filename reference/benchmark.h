#pragma once
// `neumip-reference bench`: renders a few dataset images of a source and reports rays/s and the
// time a full dataset of that size would take with the same settings on this machine.
#include <cstdint>
#include <filesystem>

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
};

void runBenchmark(const BenchmarkOptions& options);

}  // namespace neumip::reference
