#pragma once
// GPU time of the material pass from GL timer queries (GL_TIME_ELAPSED). A few queries rotate so
// that reading a result never waits for the GPU; results arrive a frame or two late.
#include <optional>
#include <vector>

#include "gl/objects.h"

namespace neumip::viewer {

class GpuTimer {
public:
    GpuTimer() = default;  // no queries: begin, end and poll do nothing
    explicit GpuTimer(const gl::Api& api, int queries = 4);
    void begin();
    void end();
    // The oldest finished measurement not yet returned, in milliseconds.
    std::optional<double> poll();

private:
    std::vector<gl::TimerQuery> queries_;
    std::vector<bool> pending_;
    int next_ = 0;    // the query begin() uses
    int oldest_ = 0;  // the query poll() reads
};

}  // namespace neumip::viewer
