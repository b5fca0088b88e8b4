#pragma once
// Checks for tests that compare an image with another image made by the same code path: two
// black (or two flat) images are equal too, so such a test must also see that the image shows
// something: a lit pixel (not black) and two pixels that differ (not one constant colour).
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "imaging/image.h"

namespace neumip::testing {

// Success when some RGB channel of some pixel is above `minValue` and some RGB channel varies
// over the image by more than `minRange`; non-finite values count as neither.
inline ::testing::AssertionResult showsContent(const Image& image, float minValue = 1e-4f, float minRange = 1e-4f) {
    if (image.width <= 0 || image.height <= 0) return ::testing::AssertionFailure() << "the image is empty";
    const int channels = std::min(image.channels, 3);
    float brightest = 0.0f, widest = 0.0f;
    for (int c = 0; c < channels; ++c) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (size_t p = 0; p < size_t(image.width) * image.height; ++p) {
            const float v = image.pixels[p * image.channels + c];
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        if (hi < lo) continue;  // no finite value in this channel
        brightest = std::max(brightest, hi);
        widest = std::max(widest, hi - lo);
    }
    if (brightest <= minValue)
        return ::testing::AssertionFailure() << "the image is black (brightest channel " << brightest << ")";
    if (widest <= minRange)
        return ::testing::AssertionFailure() << "the image is one constant colour (widest channel range " << widest << ")";
    return ::testing::AssertionSuccess();
}

}  // namespace neumip::testing
