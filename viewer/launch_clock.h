#pragma once
// Time since the process started (the "first frame within 3 s of launch" of docs/viewer.md):
// from the kernel's start time of this process, so loading the program and its libraries counts.
namespace neumip::viewer {

// Milliseconds since this process started (10 ms resolution: the kernel counts clock ticks).
// Falls back to the time since the first call where /proc is not available.
double millisecondsSinceLaunch();

}  // namespace neumip::viewer
