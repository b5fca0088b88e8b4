#include "train/threads.h"

#include <dlfcn.h>
#include <malloc.h>

#include <ATen/Parallel.h>

namespace neumip::train {

void setThreads(int threads) {
    at::set_num_threads(threads);
    // OpenBLAS keeps its own pool; libblas.so.3 may be another BLAS, so look the symbol up.
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(threads);
}

void keepFreedMemory() {
    mallopt(M_MMAP_THRESHOLD, 1 << 30);  // large blocks from the heap, not fresh mmaps
    mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and the heap is not trimmed after each step
}

}  // namespace neumip::train
