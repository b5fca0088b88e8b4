#pragma once
// One argument as a POSIX shell word, for the command line a material records
// (training.command): pasted into a shell, it runs the same command.
#include <string>

namespace neumip::train {

// Plain words stay as they are; anything else is single-quoted, each ' inside as '\''.
inline std::string shellQuoted(const std::string& arg) {
    if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") ==
                            std::string::npos)
        return arg;
    std::string quoted = "'";
    for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

}  // namespace neumip::train
