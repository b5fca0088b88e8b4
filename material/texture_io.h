#pragma once
// MIP-mapped OpenEXR files of latent textures (NEUMIP.md §6). Files are top row first with v up;
// Texture rows are v-up; this is the one place that flips (docs/conventions.md).
#include <filesystem>
#include <vector>

#include "material/material.h"

namespace neumip {

// Reads every MIP level present in the file (OpenEXR keeps the chain down to 1x1).
std::vector<Texture> readMipmappedExr(const std::filesystem::path& file);
// Writes `levels` and then 2x2 box downsamples down to 1x1, as one tiled MIP-mapped file.
void writeMipmappedExr(const std::filesystem::path& file, const std::vector<Texture>& levels,
                       const char* channelPrefix, bool half);

Texture boxDownsample(const Texture& texture);

}  // namespace neumip
