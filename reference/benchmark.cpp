#include "reference/benchmark.h"

#include <chrono>
#include <cstdio>
#include <mutex>

#include "reference/dataset.h"
#include "reference/footprint_image.h"
#include "reference/progress.h"

namespace neumip::reference {

void runBenchmark(const BenchmarkOptions& o) {
    const auto loadStart = std::chrono::steady_clock::now();
    const MaterialSource source = loadSource(o.source);
    const PeriodicScene scene(source, o.threads);
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart).count();
    // The same direction distribution as a dataset, so the cost per image is representative.
    const auto pairs = datasetDirections(o.seed, o.images, 0, 0.95);
    uint64_t rays = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < o.images; ++k) {
        FootprintSettings s;
        s.resolution = o.resolution;
        s.spp = o.spp;
        s.bounces = o.bounces;
        s.threads = o.threads;
        s.key = hashKey(o.seed, 3, uint64_t(k));
        renderFootprintImage(scene, source, pairs[k].wi, pairs[k].wo, s, [&](uint64_t r) {
            static std::mutex m;
            std::lock_guard lock(m);
            rays += r;
        });
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double perImage = seconds / o.images;
    std::printf("source %s: %zu triangles, setup %.2f s\n", source.name.c_str(), scene.triangleCount(), setup);
    std::printf("%d images %dx%d, spp %d, bounces %d, threads %d: %.2f s per image, %.2f rays per path, %.3f Mrays/s\n",
                o.images, o.resolution, o.resolution, o.spp, o.bounces, o.threads, perImage,
                double(rays) / (double(o.images) * o.resolution * o.resolution * o.spp), rays / seconds * 1e-6);
    std::printf("predicted dataset of %d pairs: %s (%.0f s)\n", o.datasetPairs,
                formatDuration(setup + perImage * o.datasetPairs).c_str(), setup + perImage * o.datasetPairs);
}

}  // namespace neumip::reference
