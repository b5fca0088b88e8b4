#include "report/ssim.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <stdexcept>
#include <vector>

namespace neumip {
namespace {

constexpr double kC1 = 0.01 * 0.01;
constexpr double kC2 = 0.03 * 0.03;

std::vector<double> gaussianWindow() {
    std::vector<double> w(2 * kSsimRadius + 1);
    double sum = 0.0;
    for (int k = -kSsimRadius; k <= kSsimRadius; ++k) sum += w[k + kSsimRadius] = std::exp(-0.5 * k * k / (kSsimWindowSigma * kSsimWindowSigma));
    for (double& v : w) v /= sum;
    return w;
}

// Separable weighted sum over the valid windows: out is (w - 2r) x (h - 2r).
std::vector<double> filterValid(const std::vector<double>& plane, int w, int h, const std::vector<double>& window) {
    const int r = kSsimRadius, ow = w - 2 * r, oh = h - 2 * r;
    std::vector<double> rows(size_t(ow) * h), out(size_t(ow) * oh);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < ow; ++x) {
            double s = 0.0;
            for (int k = 0; k <= 2 * r; ++k) s += window[k] * plane[size_t(y) * w + x + k];
            rows[size_t(y) * ow + x] = s;
        }
    for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
            double s = 0.0;
            for (int k = 0; k <= 2 * r; ++k) s += window[k] * rows[size_t(y + k) * ow + x];
            out[size_t(y) * ow + x] = s;
        }
    return out;
}

}  // namespace

namespace {

// Sum over the channels of the per-window SSIM, for the windows `take` accepts (by the index of
// the window's top-left pixel in the (w - 2r) x (h - 2r) grid of valid windows).
template <class Take>
std::pair<double, size_t> ssimSum(const Image& a, const Image& b, int channels, Take take) {
    if (a.width != b.width || a.height != b.height || a.channels < channels || b.channels < channels)
        throw std::invalid_argument("ssim: images differ in size or have too few channels");
    const int w = a.width, h = a.height;
    if (w <= 2 * kSsimRadius || h <= 2 * kSsimRadius) throw std::invalid_argument("ssim: image smaller than the 11 x 11 window");
    const std::vector<double> window = gaussianWindow();
    const size_t n = size_t(w) * h;
    double total = 0.0;
    size_t windows = 0;
    for (int c = 0; c < channels; ++c) {
        std::vector<double> pa(n), pb(n), paa(n), pbb(n), pab(n);
        for (size_t p = 0; p < n; ++p) {
            pa[p] = a.pixels[p * a.channels + c];
            pb[p] = b.pixels[p * b.channels + c];
            paa[p] = pa[p] * pa[p];
            pbb[p] = pb[p] * pb[p];
            pab[p] = pa[p] * pb[p];
        }
        const auto ma = filterValid(pa, w, h, window), mb = filterValid(pb, w, h, window);
        const auto saa = filterValid(paa, w, h, window), sbb = filterValid(pbb, w, h, window), sab = filterValid(pab, w, h, window);
        double sum = 0.0;
        windows = 0;
        for (size_t p = 0; p < ma.size(); ++p) {
            if (!take(p)) continue;
            const double va = saa[p] - ma[p] * ma[p], vb = sbb[p] - mb[p] * mb[p], cov = sab[p] - ma[p] * mb[p];
            sum += (2.0 * ma[p] * mb[p] + kC1) * (2.0 * cov + kC2) / ((ma[p] * ma[p] + mb[p] * mb[p] + kC1) * (va + vb + kC2));
            ++windows;
        }
        total += sum;
    }
    return {total, windows};
}

}  // namespace

double ssim(const Image& a, const Image& b, int channels) {
    const auto [sum, windows] = ssimSum(a, b, channels, [](size_t) { return true; });
    return sum / double(windows) / channels;
}

MaskedSsim ssimMasked(const Image& a, const Image& b, const std::vector<uint8_t>& mask, int channels) {
    const int w = a.width, h = a.height, r = kSsimRadius;
    if (mask.size() != size_t(w) * h) throw std::invalid_argument("ssimMasked: the mask's size is not the image's");
    // Pixels outside the mask in each window: a box sum of the complement, exact in integers.
    const int ow = std::max(0, w - 2 * r), oh = std::max(0, h - 2 * r);
    std::vector<int> rows(size_t(ow) * h), outside(size_t(ow) * oh);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < ow; ++x) {
            int s = 0;
            for (int k = 0; k <= 2 * r; ++k) s += mask[size_t(y) * w + x + k] ? 0 : 1;
            rows[size_t(y) * ow + x] = s;
        }
    for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
            int s = 0;
            for (int k = 0; k <= 2 * r; ++k) s += rows[size_t(y + k) * ow + x];
            outside[size_t(y) * ow + x] = s;
        }
    const auto [sum, windows] = ssimSum(a, b, channels, [&](size_t p) { return outside[p] == 0; });
    return {windows ? sum / double(windows) / channels : std::nan(""), windows};
}

}  // namespace neumip
