#include "reference/benchmark.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "reference/dataset.h"
#include "reference/footprint_image.h"
#include "reference/progress.h"

namespace neumip::reference {
namespace {

// The footprint images of a benchmark: its resolution, samples, bounces, threads and sampler.
FootprintSettings benchmarkSettings(const BenchmarkOptions& o, uint64_t key) {
    FootprintSettings s;
    s.resolution = o.resolution;
    s.spp = o.spp;
    s.bounces = o.bounces;
    s.threads = o.threads;
    s.sampler = o.sampler;
    s.key = key;
    return s;
}

}  // namespace

void runBenchmark(const BenchmarkOptions& o) {
    const auto loadStart = std::chrono::steady_clock::now();
    const MaterialSource source = loadSource(o.source);
    const PeriodicScene scene(source, o.threads);
    const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - loadStart).count();
    // The same direction distribution as a dataset, so the cost per image is representative.
    const auto pairs = datasetDirections(o.seed, o.images, 0, kDefaultMaxDiskRadius);
    uint64_t rays = 0;
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < o.images; ++k) {
        const FootprintSettings s = benchmarkSettings(o, hashKey(o.seed, 3, uint64_t(k)));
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
    FootprintSettings s = benchmarkSettings(o, hashKey(o.seed, 3, 0));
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

void runVariance(const VarianceOptions& o) {
    std::printf("| source | spp | independent | sobol | variance ratio |\n|---|---|---|---|---|\n");
    for (const auto& path : o.sources) {
        const MaterialSource source = loadSource(path);
        const PeriodicScene scene(source, o.threads);
        const auto pairs = datasetDirections(o.seed, o.pairs, 0, kDefaultMaxDiskRadius);
        FootprintSettings s;
        s.resolution = o.resolution;
        s.bounces = o.bounces;
        s.threads = o.threads;
        std::vector<Image> converged;
        double sum = 0.0;
        size_t count = 0;
        for (int p = 0; p < o.pairs; ++p) {
            s.spp = o.referenceSpp;
            s.sampler = SamplerKind::Sobol;
            s.key = hashKey(o.seed, 0x7e7e, uint64_t(p));
            converged.push_back(renderFootprintImage(scene, source, pairs[p].wi, pairs[p].wo, s));
            for (float v : converged.back().pixels) sum += v;
            count += converged.back().pixels.size();
        }
        const double mean = sum / double(count);
        for (int spp : o.spp) {
            double error[2] = {0.0, 0.0};
            for (int kind = 0; kind < 2; ++kind)
                for (int p = 0; p < o.pairs; ++p) {
                    s.spp = spp;
                    s.sampler = kind == 0 ? SamplerKind::Independent : SamplerKind::Sobol;
                    s.key = hashKey(o.seed, 3, uint64_t(p));
                    const Image image = renderFootprintImage(scene, source, pairs[p].wi, pairs[p].wo, s);
                    for (size_t k = 0; k < image.pixels.size(); ++k) {
                        const double d = double(image.pixels[k]) - converged[p].pixels[k];
                        error[kind] += d * d;
                    }
                }
            const double independent = std::sqrt(error[0] / double(count)) / mean;
            const double sobol = std::sqrt(error[1] / double(count)) / mean;
            std::printf("| %s | %d | %.2f %% | %.2f %% | %.1f |\n", source.name.c_str(), spp, 100.0 * independent, 100.0 * sobol,
                        (independent * independent) / (sobol * sobol));
            std::fflush(stdout);
        }
    }
}

}  // namespace neumip::reference
