#include "imaging/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace neumip {
namespace {
void requireSameShape(const Image& a, const Image& b, int channels) {
    if (a.width != b.width || a.height != b.height || a.channels < channels || b.channels < channels)
        throw ImageError("images differ in size or channel count");
}
}  // namespace

double meanSquaredError(const Image& a, const Image& b, int channels) {
    requireSameShape(a, b, channels);
    double sum = 0.0;
    const size_t n = size_t(a.width) * a.height;
    for (size_t p = 0; p < n; ++p)
        for (int c = 0; c < channels; ++c) {
            const double d = double(a.pixels[p * a.channels + c]) - b.pixels[p * b.channels + c];
            sum += d * d;
        }
    return sum / double(n * channels);
}

double psnr(const Image& a, const Image& b, double peak, int channels) {
    const double mse = meanSquaredError(a, b, channels);
    if (mse == 0.0) return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(peak * peak / mse);
}

double maxAbsDifference(const Image& a, const Image& b, int channels) {
    requireSameShape(a, b, channels);
    double worst = 0.0;
    const size_t n = size_t(a.width) * a.height;
    for (size_t p = 0; p < n; ++p)
        for (int c = 0; c < channels; ++c)
            worst = std::max(worst, std::abs(double(a.pixels[p * a.channels + c]) - b.pixels[p * b.channels + c]));
    return worst;
}

}  // namespace neumip
