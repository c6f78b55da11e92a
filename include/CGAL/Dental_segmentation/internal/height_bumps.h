// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_HEIGHT_BUMPS_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_HEIGHT_BUMPS_H

// The bumps of a height function over a set of mesh vertices, for the seed patches of
// compute_tooth_seeds().

#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// Leaves out of a seed patch the bumps of its height that have no marked vertex (a feature point
// or the tooth's tip) and that a saddle more than `saddle_depth` below their top parts from the
// rest: the top of a neighbouring crown, reached over the contact through a part of the patch
// above the depth cut. The bumps are those of the merge tree of the height over the patch
// (vertices added from the highest down, joined by a union-find; a join at vertex v ends the lower
// of the two bumps, whose persistence is its top's height minus v's). The highest bump always
// stays: it holds the tooth's tip.
inline void drop_featureless_bumps(std::vector<std::size_t>& patch, const std::vector<double>& height,
                                   const std::vector<std::vector<std::size_t> >& neighbours,
                                   const std::vector<std::size_t>& marked, double saddle_depth)
{
  const std::size_t n = patch.size();
  std::unordered_map<std::size_t, std::size_t> local;
  for(std::size_t i = 0; i < n; ++i)
    local[patch[i]] = i;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return height[patch[a]] > height[patch[b]]; });
  boost::disjoint_sets_with_storage<> bumps(n);
  // per bump (at its set's representative): its top's height, whether it holds a marked vertex,
  // and its vertices
  std::vector<double> top(n);
  std::vector<char> added(n, 0), holds_mark(n, 0), dropped(n, 0);
  std::vector<std::vector<std::size_t> > members(n);
  for(std::size_t v : marked)
  {
    const auto it = local.find(v);
    if(it != local.end())
      holds_mark[it->second] = 1;
  }
  for(std::size_t i : order)
  {
    bumps.make_set(i);
    top[i] = height[patch[i]];
    members[i].assign(1, i);
    added[i] = 1;
    for(std::size_t w : neighbours[patch[i]])
    {
      const auto it = local.find(w);
      if(it == local.end() || !added[it->second])
        continue;
      std::size_t a = bumps.find_set(i), b = bumps.find_set(it->second);
      if(a == b)
        continue;
      if(top[a] < top[b])
        std::swap(a, b); // b is the lower bump, which ends at vertex i
      if(!holds_mark[b] && top[b] - height[patch[i]] > saddle_depth)
        for(std::size_t x : members[b])
          dropped[x] = 1;
      bumps.link(a, b);
      const std::size_t r = bumps.find_set(a), gone = r == a ? b : a;
      top[r] = top[a];
      holds_mark[r] = holds_mark[a] || holds_mark[b];
      if(members[r].size() < members[gone].size()) // append the shorter list to the longer one
        members[r].swap(members[gone]);
      members[r].insert(members[r].end(), members[gone].begin(), members[gone].end());
      std::vector<std::size_t>().swap(members[gone]);
    }
  }
  std::vector<std::size_t> kept;
  for(std::size_t i = 0; i < n; ++i)
    if(!dropped[i])
      kept.push_back(patch[i]);
  patch.swap(kept);
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_HEIGHT_BUMPS_H
