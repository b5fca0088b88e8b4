#pragma once
// Running neumip-view under Xvfb from a test: whether Xvfb is there, a command with its output in
// a log file, the log's text.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace neumip::test {

inline bool haveXvfb() {
    return std::system("command -v xvfb-run >/dev/null 2>&1 && command -v Xvfb >/dev/null 2>&1") == 0;
}

// xvfb-run -a picks a free display number. 24-bit depth: GLX needs a true-colour visual
// (xvfb-run's default is the same, stated to be independent of it). Without -f, xvfb-run keeps its
// X authority file in a temporary folder of its own and exits 5 whenever removing that folder
// fails, in place of the command's status (one CI run lost a viewer test's exit status that way);
// with our own file there is no such folder, and the status is the command's.
inline std::string underXvfb(const std::string& command) {
    static std::atomic<int> calls{0};
    const std::string auth = (std::filesystem::temp_directory_path() /
                              ("neumip_xauth_" + std::to_string(::getpid()) + "_" + std::to_string(calls++)))
                                 .string();
    return "( xvfb-run -a -f '" + auth + "' -s '-screen 0 1280x1024x24' " + command + "; status=$?; rm -f '" + auth +
           "'; exit $status )";
}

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
