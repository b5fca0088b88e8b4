// The command a material records (training.command) runs the same command when pasted into a
// shell: every argument comes back from /bin/sh as it went in.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "train/shell_quote.h"

namespace neumip::train {
namespace {

TEST(ShellQuoted, ArgumentsSurviveTheShell) {
    const std::vector<std::string> args{"--name",  "wool_twisted", "Twisted-yarn weave (the paper's baseline)", "", "a b\tc",
                                        "256² \"x\"", "$HOME `id` \\n", "it's", "''", "--lr", "3e-3"};
    std::string command = "printf '%s\\n'";
    for (const std::string& a : args) command += " " + shellQuoted(a);
    FILE* shell = popen(command.c_str(), "r");
    ASSERT_NE(shell, nullptr);
    std::string out;
    char buffer[256];
    while (size_t n = fread(buffer, 1, sizeof buffer, shell)) out.append(buffer, n);
    ASSERT_EQ(pclose(shell), 0) << command;
    std::string expected;
    for (const std::string& a : args) expected += a + "\n";
    EXPECT_EQ(out, expected) << command;
    EXPECT_EQ(shellQuoted("--max-minutes"), "--max-minutes") << "plain words stay readable";
}

}  // namespace
}  // namespace neumip::train
