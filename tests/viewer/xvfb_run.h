#pragma once
// Running neumip-view under Xvfb from a test: whether Xvfb is there, a command with its output in
// a log file, the log's text.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace neumip::test {

inline bool haveXvfb() {
    return std::system("command -v xvfb-run >/dev/null 2>&1 && command -v Xvfb >/dev/null 2>&1") == 0;
}

// xvfb-run -a picks a free display number, so tests may run in parallel. 24-bit depth: GLX
// needs a true-colour visual (xvfb-run's default is the same, stated to be independent of it).
inline std::string underXvfb(const std::string& command) { return "xvfb-run -a -s '-screen 0 1280x1024x24' " + command; }

// Exit status of `command`, its stdout and stderr in `log`; -1 if it did not exit normally.
inline int run(const std::string& command, const std::filesystem::path& log) {
    const int status = std::system((command + " >" + log.string() + " 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace neumip::test
