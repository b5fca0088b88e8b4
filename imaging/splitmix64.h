#pragma once
// SplitMix64: the project's one seeded mix of a 64-bit word. The reference renderer keys every
// sample's generator with it and the trainer seeds its batch streams with it, so changing it
// changes every dataset and every training run (they are defined bit for bit by their seed).
#include <cstdint>

namespace neumip {

// SplitMix64 finaliser: a good 64-bit mix of one word.
inline uint64_t splitmix64(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

}  // namespace neumip
