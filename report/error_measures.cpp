#include "report/error_measures.h"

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

}  // namespace neumip
