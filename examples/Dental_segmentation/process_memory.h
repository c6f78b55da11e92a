// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_EXAMPLES_PROCESS_MEMORY_H
#define CGAL_DENTAL_SEGMENTATION_EXAMPLES_PROCESS_MEMORY_H

// How a command-line program of the package asks glibc for memory (a process's choice, so the
// programs make it, not the library).
//
// A segmentation allocates and frees some hundred large arrays. By default glibc's malloc maps
// each block over 128 KiB on its own and unmaps it when freed, and hands the system memory in 4 KiB
// pages: every array is faulted in again, page by page. On a virtual machine a page fault is
// dear: on the 100k-face real scan a fifth of the command's time was in the kernel's page-fault
// handler. With glibc's tunables `glibc.malloc.hugetlb=1` (transparent huge pages, 2 MiB, where
// the kernel offers them on request, Debian's default), a 32 MiB mmap threshold and a 1 GiB trim
// threshold (freed memory is kept for the next array), `segment_teeth` on that scan takes 0.37 s
// instead of 0.53 s and a generated 1M-face jaw 5.1-5.7 s instead of 7.8-8.0 s, with the same
// peak memory (medians of 9 and 2 runs; the labels are the same).
//
// The tunables are read when the process starts, so `use_fast_allocation()` starts the program
// again with them, once, when the kernel offers huge pages on request: the new process finds a
// marker variable, takes it and the tunables out of its environment (the programs it starts
// choose for themselves) and goes on. The program is not started again when GLIBC_TUNABLES is
// already set (the user's own choice, kept), when DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR is set
// (to any value: glibc's defaults, e.g. for debugging tools), under valgrind (its tool, not the
// program, is /proc/self/exe), when the program was started through another program such as the
// dynamic loader (/proc/self/exe is not named as argv[0] says), in secure-execution mode, or when
// the exec fails; then, but for the first two cases, the two thresholds are set by mallopt()
// (without the huge pages: 0.46 s on that scan). A program that links the library can do the
// same by starting with GLIBC_TUNABLES set to `fast_allocation_tunables()`.

#include <cstdlib>
#include <fstream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <limits.h>
#include <malloc.h>
#include <sys/auxv.h>
#include <unistd.h>
#endif

namespace Dental_segmentation_examples {

inline const char* fast_allocation_tunables()
{
  return "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=1073741824";
}

// the user chose how the process allocates: glibc's defaults (DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR,
// to any value) or tunables of their own (GLIBC_TUNABLES; ours are taken out of the environment
// once the program has started again with them)
inline bool allocation_left_to_the_user()
{
  return std::getenv("DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR") != nullptr || std::getenv("GLIBC_TUNABLES") != nullptr;
}

// call first in main(), before any thread is started
inline void use_fast_allocation(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__)
  const char* marker = "DENTAL_SEGMENTATION_ALLOCATOR_STARTED";
  if(std::getenv(marker) != nullptr) // started again by this function: the tunables hold
  {
    const char* t = std::getenv("GLIBC_TUNABLES");
    if(t != nullptr && std::string(t) == fast_allocation_tunables())
      unsetenv("GLIBC_TUNABLES");
    unsetenv(marker);
    return;
  }
  if(allocation_left_to_the_user())
    return;
  std::string modes;
  {
    std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
    std::getline(thp, modes);
  }
  const char* preload = std::getenv("LD_PRELOAD");
  const bool valgrind = preload != nullptr && std::string(preload).find("vgpreload") != std::string::npos;
  // /proc/self/exe must be the program argv[0] names (not the dynamic loader or an emulator)
  bool same_program = false;
  if(argv != nullptr && argv[0] != nullptr)
  {
    char path[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
    if(n > 0)
    {
      path[n] = 0;
      auto base = [](const std::string& p) { return p.substr(p.find_last_of('/') + 1); };
      std::string exe = base(path);
      const std::string deleted = " (deleted)"; // the binary was replaced since it started
      if(exe.size() > deleted.size() && exe.compare(exe.size() - deleted.size(), deleted.size(), deleted) == 0)
        exe.erase(exe.size() - deleted.size());
      same_program = exe == base(argv[0]);
    }
  }
  if(modes.find("[madvise]") != std::string::npos && !valgrind && same_program && getauxval(AT_SECURE) == 0 &&
     setenv(marker, "1", 1) == 0 && setenv("GLIBC_TUNABLES", fast_allocation_tunables(), 1) == 0)
  {
    execv("/proc/self/exe", argv);
    unsetenv("GLIBC_TUNABLES"); // not started again: go on as we are
    unsetenv(marker);
  }
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#else
  (void)argv;
#endif
}

// for the rest of a run on a large scan: gives the memory that was freed but kept for the next
// arrays back to the system (glibc's malloc_trim()), and from then on maps blocks over 4 MiB on
// their own and trims the heap above 64 MiB, so that a freed array leaves the process (nothing
// elsewhere than glibc). With the thresholds above, a freed block under 32 MiB stays resident: on
// a 1.6M-face scan the detection's and the Laplacian's arrays, some 130 MB beside the field's
// factor, which is made next. `segment_teeth` calls it after the gingiva cut on scans of 500k
// faces or more, where the factorisation's seconds dwarf the page faults these thresholds cost.
inline void use_lean_allocation()
{
#if defined(__linux__) && defined(__GLIBC__)
  if(allocation_left_to_the_user())
    return;
  malloc_trim(0);
  mallopt(M_MMAP_THRESHOLD, 4 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 64 * 1024 * 1024);
#endif
}

} // namespace Dental_segmentation_examples

#endif // CGAL_DENTAL_SEGMENTATION_EXAMPLES_PROCESS_MEMORY_H
