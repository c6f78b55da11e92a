// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_PARALLEL_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_PARALLEL_H

// Parallel loops and tasks with TBB when the build links with it (CGAL_LINKED_WITH_TBB, from
// CGAL::TBB_support), the same work in order otherwise. Every use runs work whose results do not
// depend on the order it runs in (each index writes its own outputs), so that the results are the
// same with and without TBB and with any number of threads.

#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <exception>
#include <memory>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#endif

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

#ifdef CGAL_LINKED_WITH_TBB
constexpr bool tbb_available = true;
#else
constexpr bool tbb_available = false;
#endif

// whether a concurrency tag asks for parallel work: CGAL::Sequential_tag no, CGAL::Parallel_tag
// yes (a compile-time error without TBB, as in CGAL), CGAL::Parallel_if_available_tag when TBB is
// linked
template <typename ConcurrencyTag>
constexpr bool parallel_of_tag()
{
  static_assert(!std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value || tbb_available,
                "Dental_segmentation: CGAL::Parallel_tag needs TBB (CGAL::TBB_support); use "
                "CGAL::Parallel_if_available_tag or CGAL::Sequential_tag");
  return tbb_available && !std::is_same<ConcurrencyTag, CGAL::Sequential_tag>::value;
}

// whether the named parameter `concurrency_tag` (default CGAL::Parallel_if_available_tag) asks
// for parallel work
template <typename NamedParameters>
constexpr bool use_parallelism(const NamedParameters&)
{
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::concurrency_tag_t, NamedParameters,
                                                             CGAL::Parallel_if_available_tag>::type Tag;
  return parallel_of_tag<Tag>();
}

// f(i) for i in [0, n), in parallel when `parallel` (chunks of at least `grain` indices)
template <typename F>
void parallel_for_index(std::size_t n, bool parallel, const F& f, std::size_t grain = 1)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel && n > grain)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t i = r.begin(); i != r.end(); ++i)
                          f(i);
                      });
    return;
  }
#else
  (void)parallel;
  (void)grain;
#endif
  for(std::size_t i = 0; i < n; ++i)
    f(i);
}

// at most `n` threads for the parallel stages while it lives (0: no limit); nothing without TBB
class Thread_limit
{
public:
  explicit Thread_limit(std::size_t n)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(n > 0)
      m_control.reset(new tbb::global_control(tbb::global_control::max_allowed_parallelism, n));
#else
    (void)n;
#endif
  }
  // the threads the parallel stages may use now (1 without TBB)
  static std::size_t threads()
  {
#ifdef CGAL_LINKED_WITH_TBB
    return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
#else
    return 1;
#endif
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> m_control;
#endif
};

// One Workspace per thread, kept from one parallel loop to the next: for loops run again and
// again on the same large workspaces (parallel_for_index_with() makes new ones for each loop)
template <typename Workspace>
class Workspaces
{
public:
  // f(i, workspace) for i in [0, n), in parallel when `parallel`, on at most `max_threads`
  // threads (0: no limit; so that large workspaces are not made for every thread of a large
  // machine); f's results must not depend on what a workspace held before
  template <typename F>
  void for_index(std::size_t n, bool parallel, const F& f, std::size_t max_threads = 0)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if(parallel && n > 1 && max_threads != 1)
    {
      const auto loop = [&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
          Workspace& w = m_workspaces.local();
          for(std::size_t i = r.begin(); i != r.end(); ++i)
            f(i, w);
        });
      };
      if(max_threads > 0 && max_threads < Thread_limit::threads())
      {
        tbb::task_arena arena(static_cast<int>(max_threads));
        arena.execute(loop);
      }
      else
        loop();
      return;
    }
#else
    (void)max_threads;
#endif
#ifdef CGAL_LINKED_WITH_TBB
    Workspace& w = m_workspaces.local();
#else
    (void)parallel;
    Workspace& w = m_workspace;
#endif
    for(std::size_t i = 0; i < n; ++i)
      f(i, w);
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  tbb::enumerable_thread_specific<Workspace> m_workspaces;
#else
  Workspace m_workspace;
#endif
};

// f(i, workspace) for i in [0, n), in parallel when `parallel`, with one default-constructed
// Workspace per thread (reused from one index to the next); f's results must not depend on what a
// workspace held before
template <typename Workspace, typename F>
void parallel_for_index_with(std::size_t n, bool parallel, const F& f)
{
  Workspaces<Workspace> workspaces;
  workspaces.for_index(n, parallel, f);
}

// first() and second() at the same time when `parallel`, else in that order. When both throw,
// or when first() throws, first()'s exception is the one rethrown (as in the sequential order,
// where second() would not have run); both have finished when this returns or throws.
template <typename F, typename G>
void parallel_invoke(bool parallel, const F& first, const G& second)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel)
  {
    std::exception_ptr second_error;
    tbb::task_group group;
    group.run([&] {
      try
      {
        second();
      }
      catch(...)
      {
        second_error = std::current_exception();
      }
    });
    std::exception_ptr first_error;
    try
    {
      first();
    }
    catch(...)
    {
      first_error = std::current_exception();
    }
    group.wait();
    if(first_error)
      std::rethrow_exception(first_error);
    if(second_error)
      std::rethrow_exception(second_error);
    return;
  }
#else
  (void)parallel;
#endif
  first();
  second();
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_PARALLEL_H
