#include "train/target_blur.h"

#include <stdexcept>

#include <torch/torch.h>

#include "train/model.h"

namespace neumip::train {

Image circulantPeriodicBlur(const Image& image, double sigma) {
    if (sigma <= 0.0) return image;
    if (image.width != image.height) throw std::invalid_argument("circulantPeriodicBlur: image is not square");
    torch::NoGradGuard guard;
    const int n = image.width, c = image.channels;
    // Image rows are texel rows and pixels channel-interleaved: exactly the [N * N, c] layout.
    auto t = torch::from_blob(const_cast<float*>(image.pixels.data()), {int64_t(n) * n, c});
    auto blurred = periodicBlur(t, n, sigma, BlurMethod::Banded);
    Image out(n, n, c);
    std::copy(blurred.data_ptr<float>(), blurred.data_ptr<float>() + blurred.numel(), out.pixels.begin());
    return out;
}

}  // namespace neumip::train
