#include "imaging/periodic_blur.h"

#include <cmath>

namespace neumip {

std::vector<double> periodicGaussianKernel(double sigma, int n) {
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

namespace {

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

// One pass along x (alongX) or y: out(x, y) = sum of the taps' weights times in at the offsets.
void blurPass(const Image& in, Image& out, const std::vector<Tap>& kernel, bool alongX) {
    const int w = in.width, h = in.height, c = in.channels;
    std::vector<double> acc(c);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::fill(acc.begin(), acc.end(), 0.0);
            for (const Tap& t : kernel) {
                const int sx = alongX ? (x + t.offset) % w : x, sy = alongX ? y : (y + t.offset) % h;
                for (int ch = 0; ch < c; ++ch) acc[ch] += t.weight * in.at(sx, sy, ch);
            }
            for (int ch = 0; ch < c; ++ch) out.at(x, y, ch) = float(acc[ch]);
        }
}

}  // namespace

Image periodicGaussianBlur(const Image& image, double sigma) {
    if (sigma <= 0.0) return image;
    const int w = image.width, h = image.height, c = image.channels;
    Image rows(w, h, c), out(w, h, c);
    blurPass(image, rows, taps(periodicGaussianKernel(sigma, w)), true);
    blurPass(rows, out, taps(periodicGaussianKernel(sigma, h)), false);
    return out;
}

double extraBlurSigma(double sigma, double sigma0) {
    return sigma > sigma0 ? std::sqrt(sigma * sigma - sigma0 * sigma0) : 0.0;
}

}  // namespace neumip
