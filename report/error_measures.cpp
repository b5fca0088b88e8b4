#include "report/error_measures.h"

#include <cmath>
#include <stdexcept>

#include "imaging/metrics.h"
#include "imaging/tonemap.h"
#include "report/ssim.h"

namespace neumip {

ErrorMeasures measureError(const Image& rendered, const Image& reference, float exposureStops) {
    ErrorMeasures e;
    e.psnrLinear = psnr(rendered, reference, 1.0);
    const Image a = toneMap(rendered, exposureStops), b = toneMap(reference, exposureStops);
    e.psnrSrgb = psnr(a, b, 1.0);
    e.ssim = ssim(a, b);
    return e;
}

std::vector<uint8_t> fullCoverageMask(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels < 4 || b.channels < 4)
        throw std::invalid_argument("fullCoverageMask: images differ in size or have no alpha");
    std::vector<uint8_t> mask(size_t(a.width) * a.height);
    for (size_t p = 0; p < mask.size(); ++p)
        mask[p] = a.pixels[p * a.channels + 3] >= kFullCoverage && b.pixels[p * b.channels + 3] >= kFullCoverage;
    return mask;
}

namespace {

// PSNR (peak 1) over R, G, B of the masked pixels.
double maskedPsnr(const Image& a, const Image& b, const std::vector<uint8_t>& mask, size_t pixels) {
    if (pixels == 0) return std::nan("");
    double sum = 0.0;
    for (size_t p = 0; p < mask.size(); ++p)
        if (mask[p])
            for (int c = 0; c < 3; ++c) {
                const double d = double(a.pixels[p * a.channels + c]) - b.pixels[p * b.channels + c];
                sum += d * d;
            }
    return 10.0 * std::log10(1.0 / (sum / double(3 * pixels)));
}

}  // namespace

MaskedErrorMeasures measureMaskedError(const Image& rendered, const Image& reference, float exposureStops) {
    const std::vector<uint8_t> mask = fullCoverageMask(rendered, reference);
    MaskedErrorMeasures m;
    for (uint8_t v : mask) m.pixels += v;
    m.error.psnrLinear = maskedPsnr(rendered, reference, mask, m.pixels);
    const Image a = toneMap(rendered, exposureStops), b = toneMap(reference, exposureStops);
    m.error.psnrSrgb = maskedPsnr(a, b, mask, m.pixels);
    const MaskedSsim s = ssimMasked(a, b, mask);
    m.error.ssim = s.value;
    m.ssimWindows = s.windows;
    return m;
}

}  // namespace neumip
