#pragma once
// Median of the last N samples: the ms/frame the panel shows (one slow frame, e.g. a shader
// compile, does not move it).
#include <cstddef>
#include <vector>

namespace neumip::viewer {

class RollingMedian {
public:
    explicit RollingMedian(size_t capacity = 60) : capacity_(capacity) {}
    void add(double sample);
    double median() const;  // 0 when empty
    size_t size() const { return samples_.size(); }
    void clear() { samples_.clear(); next_ = 0; }

private:
    size_t capacity_;
    size_t next_ = 0;
    std::vector<double> samples_;
};

}  // namespace neumip::viewer
