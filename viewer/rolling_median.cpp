#include "viewer/rolling_median.h"

#include <algorithm>

namespace neumip::viewer {

void RollingMedian::add(double sample) {
    if (capacity_ == 0) return;
    if (samples_.size() < capacity_) {
        samples_.push_back(sample);
        return;
    }
    samples_[next_] = sample;
    next_ = (next_ + 1) % capacity_;
}

double RollingMedian::median() const {
    if (samples_.empty()) return 0.0;
    std::vector<double> v = samples_;
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + mid, v.end());
    if (v.size() % 2) return v[mid];
    const double upper = v[mid];
    return 0.5 * (*std::max_element(v.begin(), v.begin() + mid) + upper);
}

}  // namespace neumip::viewer
