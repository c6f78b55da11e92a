// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_HUNGARIAN_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_HUNGARIAN_H

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// Minimum-cost assignment (Kuhn-Munkres with potentials, O(n^2 m)) for an n x m cost matrix,
// n <= m after transposition is handled by padding to a square matrix. Returns, for each row,
// its column, or -1 for padding.
inline std::vector<int> hungarian_assignment(const std::vector<std::vector<double> >& cost)
{
  const std::size_t rows = cost.size();
  const std::size_t cols = rows == 0 ? 0 : cost[0].size();
  const std::size_t n = std::max(rows, cols);
  if(n == 0)
    return {};
  auto c = [&](std::size_t i, std::size_t j) { return (i < rows && j < cols) ? cost[i][j] : 0.; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.), v(n + 1, 0.);
  std::vector<std::size_t> p(n + 1, 0), way(n + 1, 0);
  for(std::size_t i = 1; i <= n; ++i)
  {
    p[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do
    {
      used[j0] = true;
      const std::size_t i0 = p[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for(std::size_t j = 1; j <= n; ++j)
        if(!used[j])
        {
          const double cur = c(i0 - 1, j - 1) - u[i0] - v[j];
          if(cur < minv[j])
          {
            minv[j] = cur;
            way[j] = j0;
          }
          if(minv[j] < delta)
          {
            delta = minv[j];
            j1 = j;
          }
        }
      for(std::size_t j = 0; j <= n; ++j)
        if(used[j])
        {
          u[p[j]] += delta;
          v[j] -= delta;
        }
        else
          minv[j] -= delta;
      j0 = j1;
    } while(p[j0] != 0);
    do
    {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while(j0 != 0);
  }
  std::vector<int> result(rows, -1);
  for(std::size_t j = 1; j <= n; ++j)
    if(p[j] >= 1 && p[j] - 1 < rows && j - 1 < cols)
      result[p[j] - 1] = static_cast<int>(j - 1);
  return result;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_HUNGARIAN_H
