#include "viewer/launch_clock.h"

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

namespace neumip::viewer {
namespace {

// Field 22 of /proc/self/stat: start time in clock ticks after boot (proc(5)). The command name
// (field 2) may hold spaces, so fields are counted after its closing parenthesis.
bool startTicks(long long& ticks) {
    std::ifstream in("/proc/self/stat");
    std::string line;
    if (!std::getline(in, line)) return false;
    const size_t close = line.rfind(')');
    if (close == std::string::npos) return false;
    std::istringstream rest(line.substr(close + 2));
    std::string field;
    for (int k = 3; k < 22; ++k) rest >> field;
    return bool(rest >> ticks);
}

}  // namespace

double millisecondsSinceLaunch() {
    static const auto firstCall = std::chrono::steady_clock::now();
    long long ticks = 0;
    timespec now{};
    const long hz = sysconf(_SC_CLK_TCK);
    if (startTicks(ticks) && hz > 0 && clock_gettime(CLOCK_BOOTTIME, &now) == 0)
        return (double(now.tv_sec) + 1e-9 * double(now.tv_nsec)) * 1e3 - double(ticks) * 1e3 / double(hz);
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - firstCall).count();
}

}  // namespace neumip::viewer
