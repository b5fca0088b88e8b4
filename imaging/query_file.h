#pragma once
// The channels of a query dataset's files (docs/dataset-format.md, second kind), shared by the
// writer (reference/) and the reader (train/): these names in this order (OpenImageIO writes the
// order into the EXR header and reads it back).
#include <array>

namespace neumip {

inline constexpr int kQueryChannels = 11;
inline constexpr std::array<const char*, kQueryChannels> kQueryChannelNames{
    "u", "v", "wix", "wiy", "wiz", "wox", "woy", "woz", "M.R", "M.G", "M.B"};

}  // namespace neumip
