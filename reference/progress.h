#pragma once
// A progress bar with rate and ETA on stderr, safe to advance from several threads. Redraws at
// most twice a second; on a non-terminal stderr it prints a line every 10 s instead.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace neumip::reference {

class Progress {
public:
    Progress(std::string label, uint64_t total, bool enabled = true);
    ~Progress();
    void advance(uint64_t work, uint64_t rays);
    void finish();
    double seconds() const;
    uint64_t rays() const { return rays_.load(); }

private:
    void draw(bool final);

    std::string label_;
    uint64_t total_;
    bool enabled_, terminal_, finished_ = false;
    std::atomic<uint64_t> done_{0}, rays_{0};
    std::chrono::steady_clock::time_point start_, lastDraw_;
    std::mutex mutex_;
};

// "1:02:03" or "2:03".
std::string formatDuration(double seconds);

}  // namespace neumip::reference
