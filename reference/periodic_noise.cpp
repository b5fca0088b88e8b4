#include "reference/periodic_noise.h"

#include <cmath>

#include "reference/random.h"

namespace neumip::reference {
namespace {

float lattice(int i, int j, int frequency, uint64_t seed) {
    i = ((i % frequency) + frequency) % frequency;
    j = ((j % frequency) + frequency) % frequency;
    return float(hashKey(seed, uint64_t(frequency), uint64_t(i), uint64_t(j)) >> 40) / float(1 << 23) - 1.0f;
}

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

}  // namespace

float periodicValueNoise(float x, float y, int frequency, uint64_t seed) {
    const float fx = x * frequency, fy = y * frequency;
    const int i = int(std::floor(fx)), j = int(std::floor(fy));
    const float tx = fade(fx - i), ty = fade(fy - j);
    const float a = lattice(i, j, frequency, seed), b = lattice(i + 1, j, frequency, seed);
    const float c = lattice(i, j + 1, frequency, seed), d = lattice(i + 1, j + 1, frequency, seed);
    return (a + (b - a) * tx) * (1.0f - ty) + (c + (d - c) * tx) * ty;
}

float periodicFbm(float x, float y, int frequency, int octaves, float gain, uint64_t seed) {
    float sum = 0.0f, amplitude = 1.0f, total = 0.0f;
    for (int o = 0; o < octaves; ++o) {
        sum += amplitude * periodicValueNoise(x, y, frequency << o, seed + uint64_t(o) * 7919u);
        total += amplitude;
        amplitude *= gain;
    }
    return sum / total;
}

}  // namespace neumip::reference
