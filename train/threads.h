#pragma once
// Process-wide settings of the trainer's runtime.
namespace neumip::train {

// Thread count of the linear algebra: torch's intra-op pool and OpenBLAS's own pool.
void setThreads(int threads);

// Keeps freed memory in the heap instead of returning it to the kernel: every training step
// allocates the same ~100 MB of activations, and fresh pages cost more than the arithmetic
// on this machine (docs/training.md).
void keepFreedMemory();

}  // namespace neumip::train
