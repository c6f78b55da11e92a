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
// threshold (freed memory is kept for the next array), `segment_teeth` on that scan takes 0.36 s
// instead of 0.53 s and a generated 1M-face jaw 5.1-5.7 s instead of 7.8-8.0 s, with the same
// peak memory (medians of 9 and 2 runs; the labels are the same).
//
// The tunables are read when the process starts, so `use_fast_allocation()` starts the program
// again with them (once: the new process has GLIBC_TUNABLES set) when the variable is unset and
// the kernel offers huge pages on request; when either is not so, or that fails, it goes on with
// the two thresholds set by mallopt(). A GLIBC_TUNABLES of the user's own is left alone, and so is
// everything when DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR is set. A program that links the library
// can do the same: `GLIBC_TUNABLES=glibc.malloc.hugetlb=1 ./my_program`.

#include <cstdlib>
#include <fstream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

namespace Dental_segmentation_examples {

inline const char* fast_allocation_tunables()
{
  return "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=1073741824";
}

// call first in main(), before any thread is started
inline void use_fast_allocation(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__)
  if(std::getenv("DENTAL_SEGMENTATION_DEFAULT_ALLOCATOR") != nullptr || std::getenv("GLIBC_TUNABLES") != nullptr)
    return;
  std::string modes;
  {
    std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
    std::getline(thp, modes);
  }
  if(modes.find("[madvise]") != std::string::npos && setenv("GLIBC_TUNABLES", fast_allocation_tunables(), 1) == 0)
  {
    execv("/proc/self/exe", argv);
    unsetenv("GLIBC_TUNABLES"); // not started again: go on as we are
  }
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
#else
  (void)argv;
#endif
}

} // namespace Dental_segmentation_examples

#endif // CGAL_DENTAL_SEGMENTATION_EXAMPLES_PROCESS_MEMORY_H
