#pragma once
/// Heap settings for a program: the CLI, the benchmarks, and the Python module's explicit,
/// opt-in `shipman.tune_heap()`. Not part of the engine library and not installed with
/// its headers (target `shipman_heap_tuning`, CMakeLists.txt; docs/library.md section 1):
/// they change glibc's malloc for the whole process, which a library must not do behind
/// its caller's back.

namespace shipman {

/// For a program to call first thing in main(): serves blocks up to 32 MiB from glibc's
/// main heap (M_MMAP_THRESHOLD) and keeps freed memory there for reuse rather than giving
/// it back (M_TRIM_THRESHOLD), grows that heap by 64 MiB at once (M_TOP_PAD) and marks
/// that for transparent huge pages (madvise(MADV_HUGEPAGE)). On this machine a 4 KiB page
/// fault costs about 12 us, and a fresh process would otherwise fault in every page of its
/// trajectories, JSON tree and strings one by one: a classic prediction takes about 6 800
/// minor faults and 140 ms of CPU without these settings, about 600 and 60 ms with them.
/// The four work together: leaving out any one of them costs nearly all of the gain
/// (bench/README.md). A program that runs long fixed-step predictions in one process
/// gains as much: without these settings glibc serves each large trajectory from fresh
/// mmap'ed memory and faults it in anew, and the classic standard set takes about 75 ms
/// in process instead of about 8. Does nothing without glibc or under AddressSanitizer;
/// without THP the heap is an ordinary one.
void back_heap_with_huge_pages();

}  // namespace shipman
