#pragma once
// `neumip-reference dataset`: the two kinds of docs/dataset-format.md. Images: direction pairs
// (ωi, ωo) drawn uniformly on the projected disk |xy| <= max_disk_radius, one σ0 image of one
// period per pair. Queries: per level s (N = R >> s texels), K buffers of N x N queries, each
// with its own directions and sub-texel position, footprint σ0 texels of level s, plus
// held-out pairs as images. Training and validation pairs come from separate seeded streams.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "reference/sampler.h"

namespace neumip::reference {

enum class DatasetKind { Images, Queries };

// How a query dataset's buffers draw their directions. By default every buffer draws ωi and ωo
// independently and uniformly on the projected disk, like the held-out pairs. A share of the
// buffers may be drawn otherwise, always the last ones, so the first buffers stay bit for bit
// those of a uniform dataset (the trainer measures its train / held-out gap on them):
// - mirror buffers (the last round(mirrorFraction · K)) reflect ωi about a half vector drawn
//   from GGX of roughness mirrorRoughness around the macro normal, so a glossy source's
//   highlight, which uniform pairs hit a few per cent of the time, gets many samples per texel
//   (a reflection outside the disk keeps the uniform ωo);
// - grazing buffers (round(grazingFraction · K), before the mirror ones) draw ωi and ωo
//   uniformly in solid angle over the same cap instead of by projected area, which puts 2.5x
//   as many directions below 20° of elevation.
enum class QueryKind { Uniform, Grazing, Mirror };
struct QueryDirections {
    double mirrorFraction = 0.0;
    double mirrorRoughness = 0.2;
    double grazingFraction = 0.0;
    int mirrorBuffers(int buffers) const { return int(std::lround(mirrorFraction * buffers)); }
    int grazingBuffers(int buffers) const { return int(std::lround(grazingFraction * buffers)); }
    QueryKind kindOf(int buffer, int buffers) const {
        const int mirrorStart = buffers - mirrorBuffers(buffers), grazingStart = mirrorStart - grazingBuffers(buffers);
        return buffer >= mirrorStart ? QueryKind::Mirror : buffer >= grazingStart ? QueryKind::Grazing : QueryKind::Uniform;
    }
};

inline constexpr double kDefaultMaxDiskRadius = 0.995;  // |xy|² <= 0.99, the authors' disk

struct DatasetOptions {
    std::filesystem::path source;   // as given (recorded verbatim in dataset.json)
    std::filesystem::path out;      // written as `out`.partial, renamed to `out` when complete
    DatasetKind kind = DatasetKind::Images;
    int resolution = 256;
    int pairs = 200;                // training pairs (images); the queries kind draws none, but
                                    // keys its held-out images as an image dataset of this many
    int validation = 40;            // held-out pairs
    int buffers = 128;              // queries: K buffers per level
    int heldOutBuffers = 40;        // queries: V uniform buffers per level that training never sees
    // queries: add the held-out buffers to the dataset already at `out` (made with these
    // options, checked against its dataset.json) instead of rendering a dataset.
    bool heldOutOnly = false;
    int levels = 8;                 // queries: L levels
    int spp = 16;
    int bounces = 1;
    uint64_t seed = 1;
    int threads = 1;
    double baseRadius = 0.5;        // σ0, texels
    double maxDiskRadius = kDefaultMaxDiskRadius;
    QueryDirections queryDirections;  // queries: which buffers draw their directions otherwise
    SamplerKind sampler = SamplerKind::Sobol;
    bool progress = true;
    // Called after each file is written (tests make a run fail part way with it).
    std::function<void(const std::filesystem::path&)> fileWritten;
};

struct DirectionPair {
    glm::vec3 wi, wo;
    bool validation = false;
};

// Uniform on the projected disk of radius `radius` (so |xy| <= radius, z = sqrt(1 - |xy|²)).
glm::vec3 sampleProjectedDisk(double xi0, double xi1, double radius);
// The pairs of a dataset: `pairs` training pairs then `validation` held-out ones.
std::vector<DirectionPair> datasetDirections(uint64_t seed, int pairs, int validation, double radius);

struct DatasetReport {
    double seconds = 0.0;
    uint64_t rays = 0;
};
// Renders into `out`.partial (removed first if present) and renames it to `out` (replacing an
// old one) when complete; on failure the partial folder is removed and `out` is left as it was.
DatasetReport makeDataset(const DatasetOptions& options);

// The query of pixel (i, r) of buffer k of level s (N texels per period): sub-texel position
// and directions from the stream keyed by (seed, level, buffer, pixel).
struct Query {
    glm::dvec2 u;
    glm::vec3 wi, wo;
};
// Held-out buffer v of a query dataset is drawn as buffer kHeldOutBufferBase + v (uniform), a
// stream no training buffer reaches (K <= 65536), so its queries are independent of training's.
inline constexpr int kHeldOutBufferBase = 1 << 24;

// A buffer of `kind` (QueryDirections) draws the uniform query first and then changes it.
Query datasetQuery(uint64_t seed, int level, int buffer, int i, int r, int n, double radius,
                   QueryKind kind = QueryKind::Uniform, double mirrorRoughness = QueryDirections{}.mirrorRoughness);
// Uniform in solid angle over the cap |xy| <= radius.
glm::vec3 sampleCap(double xi0, double xi1, double radius);
// ωi reflected about the half vector whose slope is drawn from GGX of roughness alpha by (xi0, xi1).
glm::vec3 reflectAboutGgxHalfVector(glm::vec3 wi, double alpha, double xi0, double xi1);

}  // namespace neumip::reference
