#pragma once
// Value noise that tiles with period 1: lattice values on an F x F grid (F integer) hashed with
// wrap-around, blended with a quintic fade, so every octave and every sum of octaves is periodic.
#include <cstdint>

namespace neumip::reference {

// In [-1, 1]; (x, y) in periods, `frequency` lattice cells per period.
float periodicValueNoise(float x, float y, int frequency, uint64_t seed);
// Sum of `octaves` octaves starting at `frequency`, each doubling the frequency and scaling the
// amplitude by `gain`; normalised to [-1, 1].
float periodicFbm(float x, float y, int frequency, int octaves, float gain, uint64_t seed);

}  // namespace neumip::reference
