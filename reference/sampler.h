#pragma once
// The samples of one pixel (docs/reference.md, "Randomness"). Two samplers behind one interface:
//
// - Independent: one PCG32 stream per pixel, the samples drawn in order (the original sampler,
//   bit for bit: footprint from two doubles, each bounce from three floats, the pixel filter by
//   rejection of Box-Muller pairs).
// - Sobol (default): Owen-scrambled Sobol points with hash-based scrambling (Burley 2020,
//   "Practical Hash-based Owen Scrambling", with Vegdahl's hash). The first five dimensions of
//   a path (footprint or pixel filter 2D, first bounce: BRDF direction 2D, lobe 1D) are Sobol
//   dimensions 0..4 (Joe-Kuo direction numbers) of one Owen-scrambled (shuffled) sample index,
//   each dimension Owen-scrambled with its own seed; later dimensions (further bounces) are
//   padded 2D groups: Sobol dimensions 0, 1 at their own shuffled index with their own
//   scrambles. Every pixel has its own seeds. For power-of-two spp the footprint points of one
//   pixel form a (0, m, 2)-net (one point in every elementary interval of area 1/spp) and each
//   dimension alone is stratified into spp equal intervals. Each point is uniform on [0, 1)^d,
//   so estimates stay unbiased.
//
// Both depend only on (pixel key, sample index), never on threads or order of work.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "reference/random.h"

namespace neumip::reference {

enum class SamplerKind { Independent, Sobol };

// "independent" / "sobol"; throws std::invalid_argument for anything else.
SamplerKind parseSamplerKind(const std::string& name);
const char* samplerName(SamplerKind kind);

namespace sobol {

inline uint32_t reverseBits(uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// Laine-Karras style permutation (the constants of Vegdahl's improvement of Burley's hash):
// bit k of the result depends only on bits <= k of x, i.e. an Owen scramble of the reversed bits.
inline uint32_t laineKarras(uint32_t x, uint32_t seed) {
    x ^= x * 0x3d20adeau;
    x += seed;
    x *= (seed >> 16) | 1u;
    x ^= x * 0x05526c56u;
    x ^= x * 0x53a22864u;
    return x;
}

// Nested uniform (Owen) scrambling of a 32-bit fixed-point value in [0, 1).
inline uint32_t owenScramble(uint32_t x, uint32_t seed) { return reverseBits(laineKarras(reverseBits(x), seed)); }

// Sobol dimension 0 (van der Corput) and dimension 1 of index i, 32-bit fixed point.
inline uint32_t dimension0(uint32_t i) { return reverseBits(i); }
inline uint32_t dimension1(uint32_t i) {
    uint32_t r = 0;
    for (uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
        if (i & 1u) r ^= v;
    return r;
}

// Sobol dimension d < kDimensions of index i (Joe-Kuo direction numbers, new-joe-kuo-6.21201;
// dimensions 0 and 1 equal dimension0 / dimension1).
inline constexpr int kDimensions = 5;
uint32_t dimension(int d, uint32_t i);

// The point of sample `index` of the 2D group whose seed is `seed` (three independent 32-bit
// scrambles derived from it: index shuffle, x, y).
inline glm::uvec2 shuffledScrambled2D(uint32_t index, uint64_t seed) {
    const uint64_t h = mix64(seed);
    const uint32_t shuffled = owenScramble(index, uint32_t(h));
    const uint64_t h2 = mix64(h);
    return {owenScramble(dimension0(shuffled), uint32_t(h >> 32)), owenScramble(dimension1(shuffled), uint32_t(h2))};
}

// 32-bit fixed point to [0, 1): the top 24 bits, so the float never rounds up to 1.
inline float toFloat(uint32_t x) { return float(x >> 8) * (1.0f / 16777216.0f); }
inline double toDouble(uint32_t x) { return double(x) * (1.0 / 4294967296.0); }

}  // namespace sobol

// The samples of one pixel. Call startSample(k) before the k-th path (k = 0, 1, ...), then
// draw its dimensions in path order: the footprint or pixel filter (2D), then per bounce the
// BRDF sample (direction 2D, lobe 1D).
class PixelSampler {
public:
    PixelSampler(SamplerKind kind, uint64_t pixelKey) : kind_(kind), key_(pixelKey), random_(pixelKey) {}

    void startSample(uint32_t index) {
        index_ = index;
        dimension_ = 0;
        if (kind_ == SamplerKind::Sobol) shuffled_ = sobol::owenScramble(index, uint32_t(hashKey(key_, 0x5b0b1ull)));
    }
    // Two uniforms in [0, 1) (double): the footprint or pixel filter point.
    glm::dvec2 next2D() {
        if (kind_ == SamplerKind::Independent) {
            const double a = random_.uniformDouble();
            return {a, random_.uniformDouble()};
        }
        const glm::uvec2 p = nextPair();
        return {sobol::toDouble(p.x), sobol::toDouble(p.y)};
    }
    // The three uniforms of one BRDF sample: ξ0 chooses the lobe, (ξ1, ξ2) the direction in it.
    void nextBrdf(float& xi0, float& xi1, float& xi2) {
        if (kind_ == SamplerKind::Independent) {
            xi0 = random_.uniform();
            xi1 = random_.uniform();
            xi2 = random_.uniform();
            return;
        }
        const glm::uvec2 direction = nextPair();
        xi1 = sobol::toFloat(direction.x);
        xi2 = sobol::toFloat(direction.y);
        xi0 = sobol::toFloat(nextSingle());
    }
    SamplerKind kind() const { return kind_; }
    // The independent sampler's stream (the original pixel filter draws from it by rejection).
    Random& random() { return random_; }

private:
    // The first kDimensions dimensions of a sample are one Owen-scrambled Sobol point (the
    // footprint and the first bounce are stratified jointly); later ones are padded 2D groups.
    uint32_t scrambled(int d) const {
        return sobol::owenScramble(sobol::dimension(d, shuffled_), uint32_t(hashKey(key_, 0x5d1ull, uint64_t(d))));
    }
    glm::uvec2 padded() { return sobol::shuffledScrambled2D(index_, hashKey(key_, 0x50b01ull, uint64_t(dimension_))); }
    glm::uvec2 nextPair() {
        glm::uvec2 p;
        if (dimension_ + 1 < sobol::kDimensions) p = {scrambled(dimension_), scrambled(dimension_ + 1)};
        else p = padded();
        dimension_ += 2;
        return p;
    }
    uint32_t nextSingle() {
        if (dimension_ < sobol::kDimensions) return scrambled(dimension_++);
        const uint32_t x = padded().x;
        dimension_ += 2;
        return x;
    }

    SamplerKind kind_;
    uint64_t key_;
    Random random_;
    uint32_t index_ = 0, shuffled_ = 0;
    int dimension_ = 0;
};

}  // namespace neumip::reference
