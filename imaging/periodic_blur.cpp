#include "imaging/periodic_blur.h"

#include <cmath>

namespace neumip {
namespace {

// Folds a Gaussian kernel onto the n pixels of one period: weight[k] is the total weight of all
// pixels congruent to offset k modulo n.
std::vector<double> wrappedKernel(double sigma, int n) {
    std::vector<double> weight(n, 0.0);
    const int radius = int(std::ceil(4.0 * sigma));
    double total = 0.0;
    for (int d = -radius; d <= radius; ++d) {
        const double w = std::exp(-0.5 * d * d / (sigma * sigma));
        weight[((d % n) + n) % n] += w;
        total += w;
    }
    for (double& w : weight) w /= total;
    return weight;
}

struct Tap {
    int offset;
    double weight;
};

// The non-zero taps in increasing offset: a narrow kernel touches few of the n positions, so the
// blur loops over these instead of testing every position for every pixel.
std::vector<Tap> taps(const std::vector<double>& kernel) {
    std::vector<Tap> out;
    for (int k = 0; k < int(kernel.size()); ++k)
        if (kernel[k] != 0.0) out.push_back({k, kernel[k]});
    return out;
}

}  // namespace

Image periodicGaussianBlur(const Image& image, double sigma) {
    if (sigma <= 0.0) return image;
    const int w = image.width, h = image.height, c = image.channels;
    const std::vector<Tap> kx = taps(wrappedKernel(sigma, w)), ky = taps(wrappedKernel(sigma, h));
    Image rows(w, h, c), out(w, h, c);
    std::vector<double> acc(c);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::fill(acc.begin(), acc.end(), 0.0);
            for (const Tap& t : kx) {
                const int sx = (x + t.offset) % w;
                for (int ch = 0; ch < c; ++ch) acc[ch] += t.weight * image.at(sx, y, ch);
            }
            for (int ch = 0; ch < c; ++ch) rows.at(x, y, ch) = float(acc[ch]);
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::fill(acc.begin(), acc.end(), 0.0);
            for (const Tap& t : ky) {
                const int sy = (y + t.offset) % h;
                for (int ch = 0; ch < c; ++ch) acc[ch] += t.weight * rows.at(x, sy, ch);
            }
            for (int ch = 0; ch < c; ++ch) out.at(x, y, ch) = float(acc[ch]);
        }
    return out;
}

double extraBlurSigma(double sigma, double sigma0) {
    return sigma > sigma0 ? std::sqrt(sigma * sigma - sigma0 * sigma0) : 0.0;
}

}  // namespace neumip
