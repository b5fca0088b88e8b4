#include "reference/benchmark.h"

#include <chrono>
#include <cmath>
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
    // Monte Carlo noise of one image: two renders of the first pair with independent samples
    // differ by sqrt(2) times the per-pixel noise.
    FootprintSettings s;
    s.resolution = o.resolution;
    s.spp = o.spp;
    s.bounces = o.bounces;
    s.threads = o.threads;
    s.key = hashKey(o.seed, 3, 0);
    const Image a = renderFootprintImage(scene, source, pairs[0].wi, pairs[0].wo, s);
    s.key = hashKey(o.seed, 4, 0);
    const Image b = renderFootprintImage(scene, source, pairs[0].wi, pairs[0].wo, s);
    double squares = 0.0, sum = 0.0;
    for (size_t k = 0; k < a.pixels.size(); ++k) {
        squares += double(a.pixels[k] - b.pixels[k]) * (a.pixels[k] - b.pixels[k]);
        sum += a.pixels[k];
    }
    const double noise = std::sqrt(squares / a.pixels.size() / 2.0), mean = sum / a.pixels.size();
    std::printf("noise of one image (first pair): rms %.4f, mean %.4f, relative %.1f %%\n", noise, mean, 100.0 * noise / mean);
}

}  // namespace neumip::reference
