#pragma once
// A vector of 16 floats (GCC's vector extensions), the unit of the trainer's hand-written loops
// (train/fused_mlp.cpp, train/latent_blur.cpp). It is one AVX-512 register, two AVX2 registers or
// four SSE registers, whichever target_clones picked for the function that uses it.
#include <cstring>

// Vec is 64 bytes: GCC notes that passing it by value would change the ABI without AVX-512.
// It is only ever a local of inlined code, never an argument of an emitted function.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace neumip::train::vec {

constexpr int kLanes = 16;
typedef float Vec __attribute__((vector_size(kLanes * sizeof(float))));

#define NEUMIP_INLINE inline __attribute__((always_inline))

// Unaligned: rows of the trainer's tensors start anywhere.
NEUMIP_INLINE Vec load(const float* p) {
    Vec v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
NEUMIP_INLINE void store(float* p, const Vec& v) { std::memcpy(p, &v, sizeof v); }

}  // namespace neumip::train::vec
