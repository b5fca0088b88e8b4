#pragma once
// How many rows a full-size refine draws per frame (docs/viewer.md, "Interactive scale"): the
// draw's cost estimated from the same program's last draw, so a switch back to a program that
// costs twice the one drawn last is still cut into bands.
#include <algorithm>
#include <cmath>
#include <map>

namespace neumip::viewer {

template <class ProgramId>
class RefineCost {
public:
    static constexpr int kMaxBands = 8;

    // A draw of `program` that compiled nothing: `rows` rows of `width` pixels in `drawMs`.
    void record(const ProgramId& program, double drawMs, int width, int rows) {
        msPerPixel_[program] = drawMs / (double(std::max(1, width)) * std::max(1, rows));
    }
    // Rows per band of a width x height refine of `program`, each band within `bandMs`, at
    // most kMaxBands bands; a program never drawn takes `fallbackMsPerPixel` (the last draw's).
    int bandRows(const ProgramId& program, int width, int height, double bandMs, double fallbackMsPerPixel) const {
        const auto known = msPerPixel_.find(program);
        const double msPerPixel = known != msPerPixel_.end() ? known->second : fallbackMsPerPixel;
        const double estimateMs = msPerPixel * double(width) * height;
        const int bands = std::clamp(int(std::ceil(estimateMs / bandMs)), 1, kMaxBands);
        return (height + bands - 1) / bands;
    }

private:
    std::map<ProgramId, double> msPerPixel_;
};

}  // namespace neumip::viewer
