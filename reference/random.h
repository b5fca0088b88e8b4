#pragma once
// Deterministic random numbers. Every pixel sample owns a generator seeded from (seed, stream,
// index), so results do not depend on the number of threads or the order of work.
#include <cstdint>

#include "imaging/splitmix64.h"

namespace neumip::reference {

// The SplitMix64 finaliser of imaging/splitmix64.h (the trainer seeds its streams with the same).
inline uint64_t mix64(uint64_t x) { return splitmix64(x); }

inline uint64_t hashKey(uint64_t a, uint64_t b, uint64_t c = 0, uint64_t d = 0) {
    return mix64(mix64(mix64(mix64(a) ^ b) ^ c) ^ d);
}

// PCG32 (permuted congruential generator, XSH-RR output).
class Random {
public:
    explicit Random(uint64_t key) : state_(0), increment_((mix64(key ^ 0x5851f42d4c957f2dull) << 1u) | 1u) {
        next();
        state_ += mix64(key);
        next();
    }
    uint32_t next() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ull + increment_;
        const uint32_t xorShifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        const uint32_t rotation = uint32_t(old >> 59u);
        return (xorShifted >> rotation) | (xorShifted << ((32u - rotation) & 31u));
    }
    // Uniform in [0, 1): 24 random bits, so the float never rounds up to 1.
    float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }
    double uniformDouble() { return double(next()) * (1.0 / 4294967296.0); }

private:
    uint64_t state_;
    uint64_t increment_;
};

}  // namespace neumip::reference
