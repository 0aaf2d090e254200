#pragma once
// Process-wide memory settings, made once by a program's main.

#include <cstddef>

namespace murk::base {

// Keeps memory that frames free in the process's heap for the next frame.
// A frame allocates tens of MiB of buffers and frees them again; glibc hands
// blocks that large to mmap and back to the kernel at free, so every frame
// paid for page faults on fresh zeroed pages: more than half of a 640 x 480
// frame's time (measured, render_bench). The process then holds its peak frame
// memory, which a renderer needs again anyway. The programs that render
// (murk, murk-server, the benchmarks) call it first thing.
void keep_freed_memory();

// Bytes a new allocation can take without the kernel killing the process: the
// kernel's MemAvailable, within the cgroup's limit less its use (containers),
// and the physical memory where neither is readable.
std::size_t available_memory_bytes();

}  // namespace murk::base
