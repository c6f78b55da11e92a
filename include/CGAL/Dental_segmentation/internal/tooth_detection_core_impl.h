// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_CORE_IMPL_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_CORE_IMPL_H

#include <CGAL/Dental_segmentation/internal/tooth_detection_core.h>
#include <CGAL/Dental_segmentation/internal/height_bumps.h>
#include <CGAL/Dental_segmentation/internal/parallel.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <numeric>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

namespace detection {

typedef Eigen::Vector3d V3;
typedef Eigen::Vector2d V2;

inline V3 v3(const std::array<double, 3>& a) { return V3(a[0], a[1], a[2]); }
inline V3 v3(const Epick::Vector_3& v) { return V3(v.x(), v.y(), v.z()); }
inline V3 v3(const Epick::Point_3& p) { return V3(p.x(), p.y(), p.z()); }
inline Epick::Point_3 to_point(const V3& v) { return Epick::Point_3(v[0], v[1], v[2]); }
inline Epick::Vector_3 to_vector(const V3& v) { return Epick::Vector_3(v[0], v[1], v[2]); }
inline double nan() { return std::numeric_limits<double>::quiet_NaN(); }
inline double clamp01(double x) { return std::max(0., std::min(1., x)); }
inline double degrees(double radians) { return radians * 180. / CGAL_PI; }
inline double angle_between(const V3& a, const V3& b)
{
  return degrees(std::acos(std::max(-1., std::min(1., a.normalized().dot(b.normalized())))));
}

// a hash grid over points, cell size `h`
class Point_grid
{
public:
  Point_grid(const std::vector<std::array<double, 3> >& p, double h) : h_(h)
  {
    for(std::size_t i = 0; i < p.size(); ++i)
      cells_[key(cell(p[i][0]), cell(p[i][1]), cell(p[i][2]))].push_back(i);
  }
  // calls f(j) for every point j in the 27 cells around q, until f returns false
  template <typename F>
  bool for_each_near(const std::array<double, 3>& q, const F& f) const
  {
    return for_each_in_cells(q, 1, f);
  }

  // the same for points and a query all in the plane z = 0 (the 9 cells around q there)
  template <typename F>
  bool for_each_near_in_plane(const std::array<double, 3>& q, const F& f) const
  {
    return for_each_in_cells({{q[0], q[1], 0.}}, 0, f);
  }

private:
  // the cells within one of q's in x and y, and within `z_reach` in z
  template <typename F>
  bool for_each_in_cells(const std::array<double, 3>& q, std::int64_t z_reach, const F& f) const
  {
    const std::int64_t cx = cell(q[0]), cy = cell(q[1]), cz = cell(q[2]);
    for(std::int64_t dx = -1; dx <= 1; ++dx)
      for(std::int64_t dy = -1; dy <= 1; ++dy)
        for(std::int64_t dz = -z_reach; dz <= z_reach; ++dz)
        {
          const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if(it == cells_.end())
            continue;
          for(std::size_t j : it->second)
            if(!f(j))
              return false;
        }
    return true;
  }

  std::int64_t cell(double x) const { return std::int64_t(std::floor(x / h_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z)
  {
    const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return ((std::uint64_t(x) & m) << 42) | ((std::uint64_t(y) & m) << 21) | (std::uint64_t(z) & m);
  }
  double h_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t> > cells_;
};

// vertices that are the highest (along `up`) of the surface within distance `r` of them, at least
// `border_margin` from the border: no higher vertex within `r` is reached over the surface
// (through vertices within `r`). A higher point across the air does not count: a crowded lower
// incisor's edge stands below its neighbour's flank 1.5 mm away, and a straight-line test within
// `r` took that flank for higher ground (on the 62 real scans: one more tooth found, 15_down's)
inline std::vector<std::size_t> local_maxima(const Prepared_surface& s, const V3& up, double r,
                                             double border_margin)
{
  CGAL_precondition(border_margin <= s.border_distance_cap);
  const std::size_t n = s.p.size();
  std::vector<double> h(n);
  for(std::size_t i = 0; i < n; ++i)
    h[i] = v3(s.p[i]).dot(up);
  auto higher = [&](std::size_t w, std::size_t v) { return h[w] > h[v] || (h[w] == h[v] && w > v); };
  std::vector<std::size_t> candidates;
  for(std::size_t v = 0; v < n; ++v)
  {
    if(s.neighbours[v].empty() || s.border_distance[v] < border_margin)
      continue;
    bool top = true;
    for(std::size_t w : s.neighbours[v])
      if(higher(w, v))
      {
        top = false;
        break;
      }
    if(top)
      candidates.push_back(v);
  }
  std::vector<std::size_t> result;
  const double r2 = r * r;
  // the surface within `r` of each candidate, walked from it until a higher vertex turns up
  std::vector<std::size_t> seen(n, n), stack;
  for(std::size_t v : candidates)
  {
    const V3 pv = v3(s.p[v]);
    bool top = true;
    stack.assign(1, v);
    seen[v] = v;
    while(top && !stack.empty())
    {
      const std::size_t x = stack.back();
      stack.pop_back();
      for(std::size_t w : s.neighbours[x])
      {
        if(seen[w] == v || (v3(s.p[w]) - pv).squaredNorm() >= r2)
          continue;
        if(higher(w, v))
        {
          top = false;
          break;
        }
        seen[w] = v;
        stack.push_back(w);
      }
    }
    if(top)
      result.push_back(v);
  }
  return result;
}

struct Plane_fit
{
  bool well_posed = false;
  V3 origin = V3::Zero(), normal = V3::UnitZ(), axis = V3::UnitX();
  std::vector<std::size_t> inliers;
};

// the occlusal plane through the highest local maxima. The first plane is the "top envelope"
// found by sampling: among planes through three maxima, within 35 degrees of `up`, moved up to
// the 98th percentile of the maxima's heights above them, the one with the most maxima within
// `depth` below it. Then a least-squares plane and its inliers within `depth` below it (or a
// little above) alternate.
inline Plane_fit fit_occlusal_plane(const Prepared_surface& s, const std::vector<std::size_t>& maxima,
                                    const V3& up, double depth)
{
  Plane_fit fit;
  fit.normal = up;
  if(maxima.empty())
    return fit;
  const std::size_t m = maxima.size();
  auto envelope = [&](const V3& n, double& offset) {
    std::vector<double> h(m);
    for(std::size_t i = 0; i < m; ++i)
      h[i] = v3(s.p[maxima[i]]).dot(n);
    std::vector<double> sorted = h;
    const std::size_t k = std::size_t(0.98 * double(m - 1));
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    offset = sorted[k];
    std::size_t count = 0;
    for(double x : h)
      count += x >= offset - depth ? 1 : 0;
    return count;
  };
  double top = 0;
  V3 best_n = up;
  std::size_t best = envelope(up, top);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&]() {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  if(m >= 3)
    for(int it = 0; it < 600; ++it)
    {
      const V3 a = v3(s.p[maxima[next() % m]]), b = v3(s.p[maxima[next() % m]]), c = v3(s.p[maxima[next() % m]]);
      V3 n = (b - a).cross(c - a);
      if(n.norm() < 1e-9 || (b - a).norm() < 10. || (c - a).norm() < 10. || (c - b).norm() < 10.)
        continue;
      n.normalize();
      if(n.dot(up) < 0)
        n = -n;
      if(angle_between(n, up) > 35.)
        continue;
      double offset = 0;
      const std::size_t count = envelope(n, offset);
      if(count > best)
      {
        best = count;
        best_n = n;
        top = offset;
      }
    }
  V3 n = best_n;
  V3 o = best_n * top;
  std::vector<std::size_t> inliers;
  for(int it = 0; it < 8; ++it)
  {
    std::vector<std::size_t> next;
    for(std::size_t v : maxima)
    {
      const double r = (v3(s.p[v]) - o).dot(n);
      if(r >= -depth && r <= depth + 4.)
        next.push_back(v);
    }
    if(next == inliers || next.size() < 3)
      break;
    inliers.swap(next);
    V3 c = V3::Zero();
    for(std::size_t v : inliers)
      c += v3(s.p[v]);
    c /= double(inliers.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for(std::size_t v : inliers)
    {
      const V3 d = v3(s.p[v]) - c;
      C += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    const Eigen::Vector3d l = es.eigenvalues().cwiseMax(0.) / double(inliers.size());
    V3 m = es.eigenvectors().col(0);
    if(m.dot(up) < 0)
      m = -m;
    fit.axis = es.eigenvectors().col(2);
    // a plane only when the tips spread in two directions, and not far from the first guess
    fit.well_posed = inliers.size() >= 6 && l[1] > 4. * l[0] && std::sqrt(l[1]) > 4. && angle_between(m, up) < 35.;
    o = c;
    n = fit.well_posed ? m : up;
  }
  fit.origin = o;
  fit.normal = n;
  fit.inliers = inliers;
  return fit;
}

// per vertex: arc length along the arch, signed distance across it (along the sample's normal),
// height above the occlusal plane; `valid` when the vertex is within reach of the curve
struct Arch_coordinates
{
  std::vector<double> s, t, h;
  std::vector<char> valid;
};

struct Plane_curve
{
  std::vector<V2> c, T, N; // samples, unit tangents, unit normals (T rotated by +90 degrees)
  double spacing = 0.5;
};

inline V2 plane_xy(const V3& p, const V3& o, const V3& e1, const V3& e2)
{
  const V3 d = p - o;
  return V2(d.dot(e1), d.dot(e2));
}

inline Arch_coordinates arch_coordinates(const Prepared_surface& s, const Occlusal_frame& frame,
                                         const Plane_curve& curve, double reach)
{
  const V3 o = v3(frame.origin), up = v3(frame.up), e1 = v3(frame.first_axis), e2 = v3(frame.second_axis);
  const std::size_t n = s.p.size();
  Arch_coordinates a;
  a.s.assign(n, nan());
  a.t.assign(n, nan());
  a.h.assign(n, nan());
  a.valid.assign(n, 0);
  if(curve.c.empty())
    return a;
  std::vector<std::array<double, 3> > samples;
  for(const V2& c : curve.c)
    samples.push_back({{c[0], c[1], 0.}});
  const Point_grid grid(samples, reach);
  // (each vertex on its own: in parallel when the surface was prepared so)
  parallel_for_index(n, s.parallel, [&](std::size_t i) {
    const V3 p = v3(s.p[i]);
    a.h[i] = (p - o).dot(up);
    const V2 q = plane_xy(p, o, e1, e2);
    std::size_t best = samples.size();
    double best_d = reach * reach;
    grid.for_each_near_in_plane({{q[0], q[1], 0.}}, [&](std::size_t k) {
      const double d = (curve.c[k] - q).squaredNorm();
      if(d < best_d)
      {
        best_d = d;
        best = k;
      }
      return true;
    });
    if(best == samples.size())
      return;
    const V2 d = q - curve.c[best];
    a.s[i] = curve.spacing * double(best) + d.dot(curve.T[best]);
    a.t[i] = d.dot(curve.N[best]);
    a.valid[i] = 1;
  }, 1024);
  return a;
}

inline Plane_curve plane_curve(const Dental_arch& arch, const Occlusal_frame& frame)
{
  Plane_curve pc;
  pc.spacing = arch.spacing;
  const V3 o = v3(frame.origin), e1 = v3(frame.first_axis), e2 = v3(frame.second_axis);
  for(const auto& p : arch.curve)
    pc.c.push_back(plane_xy(v3(p), o, e1, e2));
  const std::size_t m = pc.c.size();
  for(std::size_t k = 0; k < m; ++k)
  {
    const V2 d = pc.c[std::min(k + 1, m - 1)] - pc.c[k == 0 ? 0 : k - 1];
    const V2 T = d.norm() > 0 ? V2(d.normalized()) : V2(1, 0);
    pc.T.push_back(T);
    pc.N.push_back(V2(-T[1], T[0]));
  }
  return pc;
}

// a polynomial curve (x(u), y(u)) of degree `d` fitted to weighted points with parameters u in [-1, 1]
inline std::array<Eigen::VectorXd, 2> fit_polynomial_curve(const std::vector<V2>& q, const std::vector<double>& u,
                                                          const std::vector<double>& w, int d)
{
  Eigen::MatrixXd A(q.size(), d + 1);
  Eigen::VectorXd bx(q.size()), by(q.size());
  for(std::size_t i = 0; i < q.size(); ++i)
  {
    const double sw = std::sqrt(w[i]);
    double x = 1;
    for(int j = 0; j <= d; ++j, x *= u[i])
      A(i, j) = sw * x;
    bx[i] = sw * q[i][0];
    by[i] = sw * q[i][1];
  }
  const auto qr = A.colPivHouseholderQr();
  return {{qr.solve(bx), qr.solve(by)}};
}

inline V2 eval_polynomial_curve(const std::array<Eigen::VectorXd, 2>& c, double u)
{
  V2 r(0, 0);
  double x = 1;
  for(int j = 0; j < c[0].size(); ++j, x *= u)
    r += x * V2(c[0][j], c[1][j]);
  return r;
}

// order points along their minimum spanning tree's longest path; returns a parameter per point
inline std::vector<double> mst_diameter_parameter(const std::vector<V2>& q)
{
  const std::size_t n = q.size();
  std::vector<double> key(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, n);
  std::vector<char> in(n, 0);
  std::vector<std::vector<std::pair<std::size_t, double> > > adj(n);
  key[0] = 0;
  for(std::size_t it = 0; it < n; ++it)
  {
    std::size_t u = n;
    for(std::size_t i = 0; i < n; ++i)
      if(!in[i] && (u == n || key[i] < key[u]))
        u = i;
    in[u] = 1;
    if(parent[u] != n)
    {
      adj[u].push_back({parent[u], key[u]});
      adj[parent[u]].push_back({u, key[u]});
    }
    for(std::size_t v = 0; v < n; ++v)
      if(!in[v])
      {
        const double d = (q[u] - q[v]).norm();
        if(d < key[v])
        {
          key[v] = d;
          parent[v] = u;
        }
      }
  }
  auto farthest = [&](std::size_t src, std::vector<double>& dist, std::vector<std::size_t>& from) {
    dist.assign(n, -1.);
    from.assign(n, n);
    std::vector<std::size_t> stack{src};
    dist[src] = 0;
    while(!stack.empty())
    {
      const std::size_t u = stack.back();
      stack.pop_back();
      for(const auto& e : adj[u])
        if(dist[e.first] < 0)
        {
          dist[e.first] = dist[u] + e.second;
          from[e.first] = u;
          stack.push_back(e.first);
        }
    }
    return std::size_t(std::max_element(dist.begin(), dist.end()) - dist.begin());
  };
  std::vector<double> dist;
  std::vector<std::size_t> from;
  const std::size_t a = farthest(0, dist, from);
  const std::size_t b = farthest(a, dist, from);
  std::vector<V2> path;
  for(std::size_t v = b; v != n; v = from[v])
    path.push_back(q[v]);
  std::reverse(path.begin(), path.end()); // from a to b
  std::vector<double> cum(path.size(), 0.);
  for(std::size_t k = 1; k < path.size(); ++k)
    cum[k] = cum[k - 1] + (path[k] - path[k - 1]).norm();
  std::vector<double> u(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
  {
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k + 1 < path.size(); ++k)
    {
      const V2 d = path[k + 1] - path[k];
      const double l2 = d.squaredNorm();
      const double x = l2 > 0 ? std::max(0., std::min(1., (q[i] - path[k]).dot(d) / l2)) : 0.;
      const double e = (q[i] - (path[k] + x * d)).squaredNorm();
      if(e < best)
      {
        best = e;
        u[i] = cum[k] + x * std::sqrt(l2);
      }
    }
  }
  return u;
}

struct Tooth_interval
{
  double begin = 0, end = 0;           // arc lengths
  double begin_angle = 0, end_angle = 0; // spoke angles at the two ends, degrees
  double begin_prominence = 0, end_prominence = 0;
  double top = 0;                      // highest profile value, mm above the plane
  double crown_begin = 0, crown_end = 0; // where the profile stays within 2.5 mm of the top (a gap next to a tooth is not its width)
  double width() const { return crown_end - crown_begin; }
};

// the arch model's teeth as intervals along the arch; a tooth's crown is where the depth graph
// stays within 2.5 mm of its top (a gap next to a tooth is not its width)
inline std::vector<Tooth_interval> tooth_intervals(const Dental_arch& arch)
{
  std::vector<Tooth_interval> result;
  const std::vector<double>& D = arch.depth_profile;
  for(const Arch_tooth& a : arch.teeth)
  {
    Tooth_interval t;
    t.begin = a.begin;
    t.end = a.end;
    t.begin_angle = a.begin_angle;
    t.end_angle = a.end_angle;
    t.begin_prominence = a.begin_prominence;
    t.end_prominence = a.end_prominence;
    t.top = a.top;
    const long b0 = std::max(0L, long(std::ceil(t.begin / arch.spacing))),
               b1 = std::min(long(D.size()) - 1, long(std::floor(t.end / arch.spacing)));
    long top_bin = b0;
    for(long b = b0; b <= b1; ++b)
      if(!std::isnan(D[b]) && (std::isnan(D[top_bin]) || D[b] >= D[top_bin]))
        top_bin = b;
    long lo = top_bin, hi = top_bin;
    while(lo > b0 && D[lo - 1] >= a.top - 2.5)
      --lo;
    while(hi < b1 && D[hi + 1] >= a.top - 2.5)
      ++hi;
    t.crown_begin = lo == b0 ? t.begin : arch.spacing * double(lo);
    t.crown_end = hi == b1 ? t.end : arch.spacing * double(hi);
    result.push_back(t);
  }
  return result;
}

} // namespace detection

CGAL_DENTAL_SEGMENTATION_DECL Prepared_surface prepare_surface(Surface_arrays in, bool parallel,
                                                               double border_distance_cap)
{
  using namespace detection;
  Prepared_surface s;
  s.parallel = parallel;
  s.p = std::move(in.points);
  s.tri = std::move(in.triangles);
  const std::size_t n = s.p.size();
  if(!(border_distance_cap >= 0))
    throw Parameter_error("tooth detection: the rim distance's cap must be >= 0");
  if(s.tri.empty())
    throw Input_error("tooth detection: the mesh has no faces");
  for(const auto& p : s.p)
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Input_error("tooth detection: the mesh has a non-finite coordinate");
  // the units: a dental arch is some 40 to 120 mm across; a scan far smaller or larger is in
  // other units (metres, micrometres) and would give no or nonsensical teeth
  {
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-lo[0], -lo[0], -lo[0]};
    for(const auto& t : s.tri)
      for(std::size_t v : t)
        if(v < n)
          for(int k = 0; k < 3; ++k)
          {
            lo[k] = std::min(lo[k], s.p[v][std::size_t(k)]);
            hi[k] = std::max(hi[k], s.p[v][std::size_t(k)]);
          }
    const double size = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                  (hi[2] - lo[2]) * (hi[2] - lo[2]));
    // under 20 mm (a quadrant is 30 or more): the unit among metres, inches and centimetres
    // that makes it closest, in ratio, to a typical arch of 70 mm
    if(size < 20.)
    {
      const std::pair<double, const char*> units[] = {{1000., "metres"}, {25.4, "inches"}, {10., "centimetres"}};
      std::size_t best = 2;
      for(std::size_t u = 0; u < 3; ++u)
        if(std::abs(std::log(size * units[u].first / 70.)) < std::abs(std::log(size * units[best].first / 70.)))
          best = u;
      std::ostringstream factor;
      factor << units[best].first;
      throw Input_error("tooth detection: the scan is " + std::to_string(size) +
                        " mm across, too small for a dental arch (40-120 mm): if it is in " + units[best].second +
                        ", scale it by " + factor.str());
    }
    if(size > 1000.)
      throw Input_error("tooth detection: the scan is " + std::to_string(size) +
                        " mm across, too large for a dental arch (40-120 mm): if it is in micrometres, scale it by 0.001");
  }
  for(const auto& t : s.tri)
    for(int k = 0; k < 3; ++k)
      if(t[k] >= n)
        throw Input_error("tooth detection: a face refers to a vertex that does not exist");
  // (each face's area and normal on its own, in parallel when asked; the total summed in order)
  s.face_area.resize(s.tri.size());
  s.face_normal.resize(s.tri.size());
  parallel_for_index(s.tri.size(), parallel, [&](std::size_t f) {
    const auto& t = s.tri[f];
    const V3 c = (v3(s.p[t[1]]) - v3(s.p[t[0]])).cross(v3(s.p[t[2]]) - v3(s.p[t[0]]));
    s.face_area[f] = 0.5 * c.norm();
    const V3 u = c.norm() > 0 ? V3(c.normalized()) : V3::Zero();
    s.face_normal[f] = {{u[0], u[1], u[2]}};
  }, 1024);
  for(std::size_t f = 0; f < s.tri.size(); ++f)
    s.total_area += s.face_area[f];
  // each point's neighbours (in increasing order) and how many triangles each edge is in, from
  // the other two corners of the point's triangles
  std::vector<std::size_t> first(n + 1, 0);
  for(const auto& t : s.tri)
    for(std::size_t v : t)
      first[v + 1] += 2;
  for(std::size_t i = 0; i < n; ++i)
    first[i + 1] += first[i];
  std::vector<std::size_t> others(first[n]);
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for(const auto& t : s.tri)
      for(int k = 0; k < 3; ++k)
      {
        others[fill[t[k]]++] = t[(k + 1) % 3];
        others[fill[t[k]]++] = t[(k + 2) % 3];
      }
  }
  s.neighbours.assign(n, {});
  s.on_border.assign(n, 0);
  // each point's other corners sorted and its neighbours, on its own (in parallel when asked),
  // and whether it has a border edge (in one triangle) to a higher-numbered point
  std::vector<char> starts_border_edge(n, 0);
  parallel_for_index(n, parallel, [&](std::size_t a) {
    std::sort(others.begin() + std::ptrdiff_t(first[a]), others.begin() + std::ptrdiff_t(first[a + 1]));
    for(std::size_t i = first[a]; i < first[a + 1]; ++i)
      if(i == first[a] || others[i] != others[i - 1])
      {
        s.neighbours[a].push_back(others[i]);
        if(others[i] > a && (i + 1 == first[a + 1] || others[i + 1] != others[i]))
          starts_border_edge[a] = 1;
      }
  }, 256);
  // the border edges as a graph: its connected parts are the border's loops (in point order, so
  // that the border's length sums in the same order with any number of threads)
  std::vector<std::vector<std::size_t> > border_adjacency(n);
  for(std::size_t a = 0; a < n; ++a)
  {
    if(!starts_border_edge[a])
      continue;
    for(std::size_t i = first[a]; i < first[a + 1];)
    {
      std::size_t j = i;
      while(j < first[a + 1] && others[j] == others[i])
        ++j;
      const std::size_t b = others[i];
      if(b > a && j - i == 1)
      {
        s.on_border[a] = s.on_border[b] = 1;
        s.border_length += (v3(s.p[a]) - v3(s.p[b])).norm();
        border_adjacency[a].push_back(b);
        border_adjacency[b].push_back(a);
      }
      i = j;
    }
  }
  // the border's loops and their lengths: the distance below is to the long ones only (the
  // scan's rim), not to the small holes a scan has on its teeth
  std::vector<char> rim(n, 0);
  {
    std::vector<int> loop(n, -1);
    std::vector<double> loop_length;
    for(std::size_t v = 0; v < n; ++v)
    {
      if(!s.on_border[v] || loop[v] >= 0)
        continue;
      const int id = int(loop_length.size());
      double length = 0;
      std::vector<std::size_t> stack{v};
      loop[v] = id;
      while(!stack.empty())
      {
        const std::size_t x = stack.back();
        stack.pop_back();
        for(std::size_t y : border_adjacency[x])
        {
          if(x < y)
            length += (v3(s.p[x]) - v3(s.p[y])).norm();
          if(loop[y] < 0)
          {
            loop[y] = id;
            stack.push_back(y);
          }
        }
      }
      loop_length.push_back(length);
    }
    const double longest = loop_length.empty() ? 0. : *std::max_element(loop_length.begin(), loop_length.end());
    for(std::size_t v = 0; v < n; ++v)
      rim[v] = loop[v] >= 0 && (loop_length[loop[v]] >= 30. || loop_length[loop[v]] >= 0.3 * longest);
  }
  // graph distance to the rim, up to the cap (exact below it: a vertex farther gets a larger
  // value or +inf)
  const double cap = border_distance_cap;
  s.border_distance_cap = cap;
  s.border_distance.assign(n, std::numeric_limits<double>::infinity());
  typedef std::pair<double, std::size_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  for(std::size_t v = 0; v < n; ++v)
    if(rim[v])
    {
      s.border_distance[v] = 0;
      queue.push({0., v});
    }
  while(!queue.empty())
  {
    const Item it = queue.top();
    queue.pop();
    if(it.first > s.border_distance[it.second] || it.first > cap)
      continue;
    for(std::size_t w : s.neighbours[it.second])
    {
      const double d = it.first + (v3(s.p[w]) - v3(s.p[it.second])).norm();
      if(d < s.border_distance[w])
      {
        s.border_distance[w] = d;
        queue.push({d, w});
      }
    }
  }
  return s;
}

CGAL_DENTAL_SEGMENTATION_DECL Occlusal_frame compute_occlusal_frame(const Prepared_surface& s,
                                                                    const Detection_options& o)
{
  using namespace detection;
  Occlusal_frame frame;
  if(s.total_area <= 0)
    throw Input_error("occlusal frame: the mesh has no area");
  // the vector area and the area-weighted covariance of the face centroids
  V3 vector_area = V3::Zero(), centroid = V3::Zero();
  for(std::size_t f = 0; f < s.tri.size(); ++f)
  {
    const auto& t = s.tri[f];
    const V3 g = (v3(s.p[t[0]]) + v3(s.p[t[1]]) + v3(s.p[t[2]])) / 3.;
    vector_area += s.face_area[f] * v3(s.face_normal[f]);
    centroid += s.face_area[f] * g;
  }
  centroid /= s.total_area;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(std::size_t f = 0; f < s.tri.size(); ++f)
  {
    const auto& t = s.tri[f];
    const V3 d = (v3(s.p[t[0]]) + v3(s.p[t[1]]) + v3(s.p[t[2]])) / 3. - centroid;
    C += s.face_area[f] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  V3 axis;
  if(s.border_length > 0 && vector_area.norm() > 0.1 * s.total_area)
  {
    // an open scan: its boundary loop is roughly a plane across the gum, the vector area its normal
    axis = vector_area.normalized();
    frame.up_source = "vector area";
  }
  else
  {
    axis = es.eigenvectors().col(0);
    frame.up_source = "principal axis";
  }
  if(o.has_up_hint)
  {
    const V3 hint = v3(o.up_hint);
    if(hint.norm() == 0 || !std::isfinite(hint.norm()))
      throw Parameter_error("occlusal frame: the up_direction hint is zero or not finite");
    if(angle_between(axis, hint) > 45. && angle_between(-axis, hint) > 45.)
    {
      axis = hint.normalized();
      frame.up_source = "hint";
    }
    else if(axis.dot(hint) < 0)
      axis = -axis;
    frame.sign_source = "hint";
    frame.sign_confidence = 1;
  }
  else
  {
    std::vector<double> h(s.p.size());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0, sum2 = 0;
    for(std::size_t v = 0; v < s.p.size(); ++v)
    {
      h[v] = (v3(s.p[v]) - centroid).dot(axis);
      lo = std::min(lo, h[v]);
      hi = std::max(hi, h[v]);
      sum += h[v];
      sum2 += h[v] * h[v];
    }
    const double sd = std::sqrt(std::max(1e-12, sum2 / double(s.p.size()) - std::pow(sum / double(s.p.size()), 2)));
    bool flip = false;
    if(s.border_length > 0)
    {
      // the boundary of a scan (or the bottom rim of a cast's base) lies on the gum side
      double hb = 0;
      std::size_t nb = 0;
      for(std::size_t v = 0; v < s.p.size(); ++v)
        if(s.on_border[v])
        {
          hb += h[v];
          ++nb;
        }
      hb /= double(std::max<std::size_t>(nb, 1));
      flip = hb > 0;
      frame.sign_source = "boundary below";
      frame.sign_confidence = clamp01(std::abs(hb) / sd);
    }
    else
    {
      // a closed model: the large flat faces at one extreme are the base
      double flat_lo = 0, flat_hi = 0;
      for(std::size_t f = 0; f < s.tri.size(); ++f)
      {
        if(std::abs(v3(s.face_normal[f]).dot(axis)) < 0.9)
          continue;
        const auto& t = s.tri[f];
        const double g = (h[t[0]] + h[t[1]] + h[t[2]]) / 3.;
        if(g < lo + 1.5)
          flat_lo += s.face_area[f];
        if(g > hi - 1.5)
          flat_hi += s.face_area[f];
      }
      flip = flat_hi > flat_lo;
      frame.sign_source = "flat base below";
      frame.sign_confidence = flat_lo + flat_hi > 0 ? std::abs(flat_lo - flat_hi) / (flat_lo + flat_hi) : 0.;
    }
    if(flip)
      axis = -axis;
  }
  // refine from the cusp tips: twice, as the tips depend on the direction
  V3 up = axis;
  Plane_fit fit;
  for(int pass = 0; pass < 2; ++pass)
  {
    const std::vector<std::size_t> maxima = local_maxima(s, up, o.feature_radius, frame_rim_margin);
    fit = fit_occlusal_plane(s, maxima, up, o.feature_depth);
    if(!fit.well_posed)
      break;
    up = fit.normal;
  }
  frame.refined_from_features = fit.well_posed;
  frame.refinement_angle = angle_between(axis, up);
  frame.number_of_features = fit.inliers.size();
  up.normalize();
  V3 origin = fit.inliers.empty() ? centroid : fit.origin;
  V3 e1 = fit.axis - fit.axis.dot(up) * up;
  if(e1.norm() < 1e-6)
    e1 = es.eigenvectors().col(2) - es.eigenvectors().col(2).dot(up) * up;
  if(e1.norm() < 1e-6)
    e1 = std::abs(up[0]) < 0.9 ? V3::UnitX().cross(up) : V3::UnitY().cross(up);
  e1.normalize();
  const V3 e2 = up.cross(e1).normalized();
  frame.origin = to_point(origin);
  frame.up = to_vector(up);
  frame.first_axis = to_vector(e1);
  frame.second_axis = to_vector(e2);
  if(o.verbose)
    std::cerr << "occlusal frame: up " << up.transpose() << " (" << frame.up_source << ", sign " << frame.sign_source
              << " " << frame.sign_confidence << "), refined " << frame.refined_from_features << " by "
              << frame.refinement_angle << " deg from " << frame.number_of_features << " tips\n";
  return frame;
}

CGAL_DENTAL_SEGMENTATION_DECL std::vector<Tooth_feature<std::size_t> >
detect_tooth_features(const Prepared_surface& s, const Occlusal_frame& frame, const Detection_options& o)
{
  using namespace detection;
  if(!(o.feature_radius > 0) || !(o.feature_depth > 0))
    throw Parameter_error("tooth features: feature_radius and feature_depth must be positive");
  const V3 up = v3(frame.up), origin = v3(frame.origin);
  std::vector<Tooth_feature<std::size_t> > features;
  const Point_grid grid(s.p, o.feature_radius);
  const double r2 = o.feature_radius * o.feature_radius;
  for(std::size_t v : local_maxima(s, up, o.feature_radius, o.feature_rim_margin))
  {
    const double h = (v3(s.p[v]) - origin).dot(up);
    if(h < -o.feature_depth)
      continue;
    // sharpness: the tip's height above the mean of its surroundings
    const V3 pv = v3(s.p[v]);
    double sum = 0;
    std::size_t count = 0;
    grid.for_each_near(s.p[v], [&](std::size_t w) {
      const V3 d = v3(s.p[w]) - pv;
      if(d.squaredNorm() < r2)
      {
        sum += d.dot(up);
        ++count;
      }
      return true;
    });
    Tooth_feature<std::size_t> f;
    f.vertex = v;
    f.point = to_point(pv);
    f.height = h;
    f.sharpness = count > 0 ? -sum / double(count) : 0.;
    if(f.sharpness < o.feature_sharpness)
      continue;
    features.push_back(f);
  }
  if(o.verbose)
    std::cerr << "tooth features: " << features.size() << " tips\n";
  return features;
}

namespace detection {

// the palate: over the plan area inside the arch (between samples b_lo and b_hi, 8 mm or more from
// the curve, in 2 mm cells), the share that the surface covers (-1 when that area is too small to
// tell), and how much deeper the surface lies 16 mm or more from the curve than 8-12 mm from it
// (the top surface of each covered cell, mm; 0 when either band is empty): a palate's vault
// deepens towards its middle, the flat base filling a plaster cast's tongue space does not
struct Palate
{
  double coverage = -1;
  double vault = 0;
};

inline Palate palate_of(const Prepared_surface& s, const Occlusal_frame& frame, const Plane_curve& pc,
                        std::size_t b_lo, std::size_t b_hi)
{
  const V3 o3 = v3(frame.origin), up = v3(frame.up), e1 = v3(frame.first_axis), e2 = v3(frame.second_axis);
  std::vector<V2> poly(pc.c.begin() + b_lo, pc.c.begin() + b_hi + 1);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for(const V2& c : poly)
  {
    xmin = std::min(xmin, c[0]);
    xmax = std::max(xmax, c[0]);
    ymin = std::min(ymin, c[1]);
    ymax = std::max(ymax, c[1]);
  }
  const double cell = 2.;
  const int nx = std::max(1, int(std::ceil((xmax - xmin) / cell))), ny = std::max(1, int(std::ceil((ymax - ymin) / cell)));
  std::vector<double> distance(std::size_t(nx) * ny, -1.); // to the curve, for the inner cells
  std::vector<double> top(std::size_t(nx) * ny, -std::numeric_limits<double>::infinity());
  std::size_t inner_count = 0;
  if(poly.size() >= 3 && nx * ny < 200000)
  {
    for(int ix = 0; ix < nx; ++ix)
      for(int iy = 0; iy < ny; ++iy)
      {
        const V2 c(xmin + (ix + 0.5) * cell, ymin + (iy + 0.5) * cell);
        bool in = false;
        double dmin = std::numeric_limits<double>::infinity();
        for(std::size_t k = 0, j = poly.size() - 1; k < poly.size(); j = k++)
        {
          if(((poly[k][1] > c[1]) != (poly[j][1] > c[1])) &&
             (c[0] < (poly[j][0] - poly[k][0]) * (c[1] - poly[k][1]) / (poly[j][1] - poly[k][1]) + poly[k][0]))
            in = !in;
          dmin = std::min(dmin, (poly[k] - c).squaredNorm());
        }
        if(in && dmin > 64.)
        {
          distance[std::size_t(ix) * ny + iy] = std::sqrt(dmin);
          ++inner_count;
        }
      }
    for(std::size_t v = 0; v < s.p.size(); ++v)
    {
      const V2 c = plane_xy(v3(s.p[v]), o3, e1, e2);
      const int ix = int(std::floor((c[0] - xmin) / cell)), iy = int(std::floor((c[1] - ymin) / cell));
      if(ix >= 0 && ix < nx && iy >= 0 && iy < ny)
      {
        double& t = top[std::size_t(ix) * ny + iy];
        t = std::max(t, (v3(s.p[v]) - o3).dot(up));
      }
    }
  }
  Palate palate;
  if(inner_count < 10)
    return palate; // too small an inner area to tell
  std::size_t covered = 0, near = 0, far = 0;
  double near_sum = 0, far_sum = 0;
  for(std::size_t k = 0; k < distance.size(); ++k)
  {
    if(distance[k] < 0 || !std::isfinite(top[k]))
      continue;
    ++covered;
    if(distance[k] <= 12.)
    {
      near_sum += top[k];
      ++near;
    }
    else if(distance[k] >= 16.)
    {
      far_sum += top[k];
      ++far;
    }
  }
  palate.coverage = double(covered) / double(inner_count);
  palate.vault = near > 0 && far > 0 ? near_sum / double(near) - far_sum / double(far) : 0.;
  return palate;
}

inline Dental_arch fit_arch(const Prepared_surface& s, const Occlusal_frame& frame,
                const std::vector<Tooth_feature<std::size_t> >& features, const Detection_options& o)
{
  using namespace detection;
  if(!(o.spoke_spacing > 0) || o.spoke_rotations < 1 || !(o.spoke_half_length > 0))
    throw Parameter_error("dental arch: spoke_spacing, spoke_rotations and spoke_half_length must be positive");
  check_arch_model_options(o.arch_model);
  if(features.size() < 2)
    throw Input_error("dental arch: only " + std::to_string(features.size()) +
                      " tooth feature point(s) found; this does not look like a dental arch");
  const V3 o3 = v3(frame.origin), up = v3(frame.up), e1 = v3(frame.first_axis), e2 = v3(frame.second_axis);
  Dental_arch arch;
  arch.spacing = o.spoke_spacing;

  // --- 1. the curve through the feature points: ordered along their spanning tree, then a
  // robust local-linear kernel smoother along that order (a line or a parabola for short partial
  // arches), reparametrised by projection a few times ---
  std::vector<V2> q;
  for(const auto& f : features)
    q.push_back(plane_xy(v3(f.point), o3, e1, e2));
  std::vector<double> u = mst_diameter_parameter(q);
  const double umax = *std::max_element(u.begin(), u.end());
  const bool smoother = umax >= 30.;
  const int degree = umax >= 15. ? 2 : 1;
  std::vector<double> w(q.size(), 1.);
  std::vector<V2> dense;
  std::vector<double> cum; // arc length along `dense`
  const int m = 2000;
  const int coarse_passes = 2;
  for(int it = 0; it < 5; ++it)
  {
    const double lo = *std::min_element(u.begin(), u.end()), hi = *std::max_element(u.begin(), u.end());
    dense.clear();
    if(smoother)
    {
      // Gaussian kernel, sigma arch_smoothing mm: it follows a U-shaped arch's apex and its
      // straight sides alike. The first `coarse_passes` use a kernel twice as wide: the feature
      // points are buccal and lingual cusps in turn, and the spanning tree's path may end on a
      // last molar's lingual cusps after its buccal ones; a narrow kernel follows that order
      // into a hook back across the molar, which the spokes then miss. The wide kernel averages
      // the two rows of cusps, and the projection onto it orders them along the arch.
      const double sigma = o.arch_smoothing * (it < coarse_passes ? 2. : 1.);
      for(int k = 0; k <= m; k += 4)
      {
        const double u0 = lo + (hi - lo) * double(k) / m;
        double S0 = 0, S1 = 0, S2 = 0;
        V2 T0(0, 0), T1(0, 0);
        for(std::size_t i = 0; i < q.size(); ++i)
        {
          const double d = u[i] - u0;
          if(std::abs(d) > 4. * sigma)
            continue;
          const double kw = w[i] * std::exp(-0.5 * d * d / (sigma * sigma));
          S0 += kw;
          S1 += kw * d;
          S2 += kw * d * d;
          T0 += kw * q[i];
          T1 += kw * d * q[i];
        }
        const double det = S0 * S2 - S1 * S1;
        if(S0 <= 0)
          continue;
        dense.push_back(std::abs(det) > 1e-12 * S0 * S0 ? V2((S2 * T0 - S1 * T1) / det) : V2(T0 / S0));
      }
    }
    if(dense.size() < 2)
    {
      // a polynomial in the parameter mapped to [-1, 1] (also when the smoother had no support)
      const double mid = 0.5 * (lo + hi), half = std::max(1e-9, 0.5 * (hi - lo));
      std::vector<double> x(u.size());
      for(std::size_t i = 0; i < u.size(); ++i)
        x[i] = (u[i] - mid) / half;
      const auto coef = fit_polynomial_curve(q, x, w, smoother ? 2 : degree);
      dense.clear();
      for(int k = 0; k <= m; ++k)
        dense.push_back(eval_polynomial_curve(coef, -1. + 2. * double(k) / m));
    }
    cum.assign(dense.size(), 0.);
    for(std::size_t k = 1; k < dense.size(); ++k)
      cum[k] = cum[k - 1] + (dense[k] - dense[k - 1]).norm();
    for(std::size_t i = 0; i < q.size(); ++i)
    {
      std::size_t best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for(std::size_t k = 0; k < dense.size(); ++k)
      {
        const double d = (dense[k] - q[i]).squaredNorm();
        if(d < bd)
        {
          bd = d;
          best = k;
        }
      }
      u[i] = cum[best];
      const double r = std::sqrt(bd);
      // the wide kernel cuts the apex: its distances would weigh the incisors down, so the
      // fine passes start from equal weights
      w[i] = it + 1 == coarse_passes ? 1. : 1. / (1. + (r / 2.5) * (r / 2.5));
    }
  }
  // resample by arc length, extended along the end tangents
  {
    const double L = cum.back();
    const double extension = 6.;
    const V2 t0 = (dense[std::min<std::size_t>(20, dense.size() - 1)] - dense[0]).normalized();
    const V2 t1 = (dense.back() - dense[dense.size() - 1 - std::min<std::size_t>(20, dense.size() - 1)]).normalized();
    std::size_t k = 0;
    for(double a = -extension; a <= L + extension + 1e-9; a += arch.spacing)
    {
      V2 c;
      if(a < 0)
        c = dense.front() + a * t0;
      else if(a > L)
        c = dense.back() + (a - L) * t1;
      else
      {
        while(k + 1 < cum.size() && cum[k + 1] < a)
          ++k;
        const double seg = k + 1 < cum.size() ? cum[k + 1] - cum[k] : 0.;
        const double x = seg > 0 ? (a - cum[k]) / seg : 0.;
        c = k + 1 < dense.size() ? V2(dense[k] + x * (dense[k + 1] - dense[k])) : dense.back();
      }
      arch.curve.push_back(to_point(o3 + c[0] * e1 + c[1] * e2));
    }
  }
  const Plane_curve pc = plane_curve(arch, frame);
  const std::size_t nb = pc.c.size();

  // --- 2. Kondo's depth graph: per spoke position, the highest surface point on the spoke, at
  // the rotation where it is lowest ---
  const Arch_coordinates ac = arch_coordinates(s, frame, pc, std::max(8., o.spoke_half_length + 2.));
  const double T = o.spoke_half_length;
  std::vector<std::array<double, 3> > samples; // (s, t, h) on the surface near the arch
  // each triangle's subdivision (0: none near the arch), and the samples reserved at once (grown
  // by doubling, they held 40 MB to spare at 1.6M faces)
  std::vector<unsigned char> subdivision(s.tri.size(), 0);
  std::size_t most_samples = 0;
  for(std::size_t f = 0; f < s.tri.size(); ++f)
  {
    const auto& t = s.tri[f];
    if(!ac.valid[t[0]] || !ac.valid[t[1]] || !ac.valid[t[2]])
      continue;
    if(std::min({std::abs(ac.t[t[0]]), std::abs(ac.t[t[1]]), std::abs(ac.t[t[2]])}) > T)
      continue;
    double longest = 0;
    for(int k = 0; k < 3; ++k)
      longest = std::max(longest, (v3(s.p[t[k]]) - v3(s.p[t[(k + 1) % 3]])).norm());
    const int m = std::max(1, std::min(12, int(std::ceil(longest / 0.3))));
    subdivision[f] = static_cast<unsigned char>(m);
    most_samples += std::size_t((m + 1) * (m + 2) / 2);
  }
  samples.reserve(most_samples);
  for(std::size_t f = 0; f < s.tri.size(); ++f)
  {
    const auto& t = s.tri[f];
    const int m = subdivision[f];
    if(m == 0)
      continue;
    for(int i = 0; i <= m; ++i)
      for(int j = 0; i + j <= m; ++j)
      {
        const double a = double(i) / m, b = double(j) / m, c = 1. - a - b;
        const double ts = a * ac.t[t[0]] + b * ac.t[t[1]] + c * ac.t[t[2]];
        if(std::abs(ts) > T)
          continue;
        samples.push_back({{a * ac.s[t[0]] + b * ac.s[t[1]] + c * ac.s[t[2]], ts,
                            a * ac.h[t[0]] + b * ac.h[t[1]] + c * ac.h[t[2]]}});
      }
  }
  // per rotation, two indicators: the spoke's highest point (height), and the crown's width
  // along the spoke within 3 mm of that point (the plan-view outline narrows at every contact,
  // which is what shows the tight contacts of incisors whose edges are level)
  std::vector<double> D(nb, nan()), H(nb, nan()), angle(nb, 0.);
  const double width_weight = o.spoke_width_weight;
  // each rotation's heights P and widths on its own (in parallel when asked), then the lowest
  // indicator per spoke position taken over the rotations in order
  const std::size_t rotations = std::size_t(o.spoke_rotations);
  const auto degrees = [&](std::size_t r) { return (double(r) - 0.5 * double(o.spoke_rotations - 1)) * o.spoke_angle_step; };
  std::vector<std::vector<double> > P_of(rotations), width_of(rotations);
  parallel_for_index(rotations, s.parallel, [&](std::size_t r) {
    const double tn = std::tan(degrees(r) * CGAL_PI / 180.);
    std::vector<double>& P = P_of[r];
    P.assign(nb, -std::numeric_limits<double>::infinity());
    std::vector<long> bin(samples.size());
    for(std::size_t k = 0; k < samples.size(); ++k)
    {
      const auto& x = samples[k];
      const long b = std::lround((x[0] - x[1] * tn) / arch.spacing);
      bin[k] = b;
      if(b >= 0 && b < long(nb))
        P[b] = std::max(P[b], x[2]);
    }
    std::vector<double> tmin(nb, std::numeric_limits<double>::infinity()), tmax(nb, -std::numeric_limits<double>::infinity());
    if(width_weight > 0)
      for(std::size_t k = 0; k < samples.size(); ++k)
      {
        const long b = bin[k];
        if(b < 0 || b >= long(nb) || samples[k][2] < P[b] - 3.)
          continue;
        tmin[b] = std::min(tmin[b], samples[k][1]);
        tmax[b] = std::max(tmax[b], samples[k][1]);
      }
    width_of[r].resize(nb);
    for(std::size_t b = 0; b < nb; ++b)
      width_of[r][b] = tmax[b] - tmin[b];
  });
  for(std::size_t r = 0; r < rotations; ++r)
  {
    const double deg = degrees(r);
    const double cs = std::cos(deg * CGAL_PI / 180.);
    const std::vector<double>& P = P_of[r];
    for(std::size_t b = 0; b < nb; ++b)
    {
      if(!std::isfinite(P[b]))
        continue;
      const double c = P[b] + (width_weight > 0 ? width_weight * width_of[r][b] / cs : 0.);
      if(std::isnan(D[b]) || c < D[b])
      {
        D[b] = c;
        H[b] = P[b];
        angle[b] = deg;
      }
    }
  }
  // light smoothing (Gaussian, sigma one spoke spacing)
  auto smooth = [nb](std::vector<double>& X) {
    std::vector<double> S(nb, nan());
    for(std::size_t b = 0; b < nb; ++b)
    {
      if(std::isnan(X[b]))
        continue;
      double sum = 0, wsum = 0;
      for(int d = -3; d <= 3; ++d)
      {
        const long k = long(b) + d;
        if(k < 0 || k >= long(nb) || std::isnan(X[k]))
          continue;
        const double wk = std::exp(-0.5 * d * d);
        sum += wk * X[k];
        wsum += wk;
      }
      S[b] = sum / wsum;
    }
    X.swap(S);
  };
  smooth(D);
  smooth(H);
  arch.depth_profile = H;
  arch.contact_profile = D;
  arch.spoke_angle = angle;

  // --- 3. the arch model: the interstices, the FDI positions and the jaw, chosen together by one
  // dynamic programme along the depth graph (internal/arch_model.h) ---
  // the crowns' extent: where the spokes reach within feature_depth of the occlusal plane
  std::size_t b_lo = 0, b_hi = nb - 1;
  while(b_lo < nb && !(H[b_lo] >= -o.feature_depth))
    ++b_lo;
  while(b_hi > b_lo && !(H[b_hi] >= -o.feature_depth))
    --b_hi;
  if(b_lo >= nb)
  {
    b_lo = 0;
    b_hi = nb - 1;
  }
  const Palate palate = palate_of(s, frame, pc, b_lo, b_hi);
  arch.palate_coverage = palate.coverage;
  arch.palate_vault = palate.vault;
  Arch_profile profile;
  profile.spacing = arch.spacing;
  profile.contact = D;
  profile.height = H;
  for(const auto& f : features)
    if(ac.valid[f.vertex])
    {
      profile.feature_s.push_back(ac.s[f.vertex]);
      profile.feature_height.push_back(f.height);
    }
  profile.midline_prior = 0.5 * arch.spacing * double(b_lo + b_hi);
  profile.palate_coverage = arch.palate_coverage;
  profile.palate_vault = arch.palate_vault;
  Arch_model_options mo = o.arch_model;
  mo.crown_depth = o.feature_depth;
  mo.has_jaw_hint = o.has_jaw_hint;
  mo.jaw_hint = o.jaw_hint;
  // its dynamic programmes (2 jaws x 9 tooth sizes per pass, then up to 18 with crowding) on both
  // cores when asked: when steps 1-2 run beside the gingiva cut, the cut is done by then
  const Arch_model_fit fit = fit_arch_model(profile, mo, [&](std::size_t n, const auto& f) {
    parallel_for_index(n, s.parallel, f);
  });
  arch.jaw = fit.jaw;
  arch.jaw_confidence = fit.jaw_confidence;
  arch.jaw_source = fit.jaw_source;
  arch.tooth_scale = fit.scale;
  arch.anterior_crowding = fit.crowding;
  arch.model_cost = fit.cost;
  arch.other_jaw_cost = fit.other_jaw_cost;
  arch.midline_position = fit.midline;
  arch.midline_point = arch.point_at(fit.midline);

  // --- 4. orientation: anterior (from the middle of the chord between the crowns' ends towards
  // the midline), the patient's left (from the jaw), and the FDI numbers of the model's teeth ---
  const std::size_t mb = std::min(nb - 1, std::size_t(std::lround(arch.midline_position / arch.spacing)));
  V2 anterior2 = pc.c[mb] - 0.5 * (pc.c[b_lo] + pc.c[b_hi]);
  if(anterior2.norm() < 1e-9)
    anterior2 = pc.N[mb];
  anterior2.normalize();
  const V3 anterior = anterior2[0] * e1 + anterior2[1] * e2;
  arch.anterior = to_vector(anterior);
  // the patient's superior direction is `up` for a lower jaw, `-up` for an upper one
  const V3 superior = arch.jaw == Jaw::LOWER ? up : V3(-up);
  const V3 left = superior.cross(anterior).normalized();
  arch.patient_left = to_vector(left);
  const bool increasing_is_left =
      (v3(arch.point_at(arch.midline_position + 2.)) - v3(arch.point_at(arch.midline_position - 2.))).dot(left) > 0;
  auto spoke_direction = [&](long bin) {
    const double a = angle[bin] * CGAL_PI / 180.;
    // the spoke: the normal rotated by the angle towards the tangent (s = s0 + t tan a)
    const V2 dir = std::cos(a) * pc.N[bin] + std::sin(a) * pc.T[bin];
    return to_vector(dir[0] * e1 + dir[1] * e2);
  };
  std::size_t first_side = 0, second_side = 0;
  std::vector<double> central_widths;
  for(const Arch_segment& g : fit.segments)
  {
    if(g.kind != Arch_segment_kind::TOOTH)
      continue;
    const Arch_candidate& cb = fit.candidates[g.first];
    const Arch_candidate& ce = fit.candidates[g.last];
    Arch_tooth t;
    t.begin = g.begin;
    t.end = g.end;
    t.position = g.position;
    t.fdi = fdi_number(arch.jaw, g.second_side != increasing_is_left, g.position);
    t.width_deviation = g.width_z;
    t.features = g.features;
    t.begin_angle = angle[cb.bin];
    t.end_angle = angle[ce.bin];
    t.begin_prominence = std::max(cb.prominence, cb.concavity);
    t.end_prominence = std::max(ce.prominence, ce.concavity);
    t.top = -std::numeric_limits<double>::infinity();
    for(long x = cb.bin; x <= ce.bin; ++x)
      if(!std::isnan(H[x]))
        t.top = std::max(t.top, H[x]);
    arch.teeth.push_back(t);
    (g.second_side ? second_side : first_side) += 1;
    if(g.position == 1)
      central_widths.push_back(g.end - g.begin);
  }
  // the interstices: the ends of the teeth at a minimum or a step of the depth graph
  for(const Arch_candidate& c : fit.candidates)
  {
    if(!c.chosen || (c.kind != Arch_candidate_kind::MINIMUM && c.kind != Arch_candidate_kind::STEP))
      continue;
    Interstice i;
    i.arch_position = arch.spacing * double(c.bin);
    i.point = arch.curve[c.bin];
    i.direction = spoke_direction(c.bin);
    i.spoke_angle = angle[c.bin];
    i.depth = H[c.bin];
    i.prominence = std::max(c.prominence, c.concavity);
    arch.interstices.push_back(i);
  }
  arch.symmetric = first_side >= 2 && second_side >= 2;
  std::sort(central_widths.begin(), central_widths.end());
  arch.central_incisor_width = central_widths.empty() ? 0. : central_widths[central_widths.size() / 2];
  if(o.verbose)
  {
    std::cerr << "dental arch: " << arch.length() << " mm, " << arch.teeth.size() << " teeth (";
    for(const Arch_tooth& t : arch.teeth)
      std::cerr << " " << t.fdi;
    std::cerr << " ), midline at " << arch.midline_position << " mm, tooth size x" << arch.tooth_scale;
    if(arch.anterior_crowding < 1)
      std::cerr << ", anterior crowding x" << arch.anterior_crowding;
    std::cerr << ", palate " << arch.palate_coverage << " (vault " << arch.palate_vault << " mm) -> " << to_string(arch.jaw) << " (" << arch.jaw_source << ", "
              << arch.jaw_confidence << "; cost " << arch.model_cost << " nats, the other jaw " << arch.other_jaw_cost << ")\n";
  }
  return arch;
}

} // namespace detection

CGAL_DENTAL_SEGMENTATION_DECL Dental_arch
fit_dental_arch(const Prepared_surface& s, const Occlusal_frame& frame,
                const std::vector<Tooth_feature<std::size_t> >& features, const Detection_options& o)
{
  return detection::fit_arch(s, frame, features, o);
}

CGAL_DENTAL_SEGMENTATION_DECL std::vector<Tooth_seed<std::size_t> >
compute_tooth_seeds(const Prepared_surface& s, const Occlusal_frame& frame,
                    const std::vector<Tooth_feature<std::size_t> >& features, const Dental_arch& arch,
                    const Detection_options& o)
{
  using namespace detection;
  if(!(o.seed_depth > 0))
    throw Parameter_error("tooth seeds: seed_depth must be positive");
  if(!(o.seed_saddle_depth >= 0))
    throw Parameter_error("tooth seeds: seed_saddle_depth must be zero or more");
  std::vector<Tooth_seed<std::size_t> > seeds;
  if(arch.curve.size() < 2)
    return seeds;
  const Plane_curve pc = plane_curve(arch, frame);
  const Arch_coordinates ac = arch_coordinates(s, frame, pc, std::max(8., o.spoke_half_length + 2.));
  const std::vector<Tooth_interval> teeth = tooth_intervals(arch);
  const double T = o.spoke_half_length;
  // which interval a vertex is in, through the rotated spokes at both ends
  std::vector<int> owner(s.p.size(), -1);
  std::vector<double> margin(teeth.size());
  // (the spokes' slopes once per interval, not per vertex)
  std::vector<double> begin_slope(teeth.size()), end_slope(teeth.size());
  for(std::size_t k = 0; k < teeth.size(); ++k)
  {
    margin[k] = std::max(0.6, 0.12 * (teeth[k].end - teeth[k].begin));
    begin_slope[k] = std::tan(teeth[k].begin_angle * CGAL_PI / 180.);
    end_slope[k] = std::tan(teeth[k].end_angle * CGAL_PI / 180.);
  }
  parallel_for_index(s.p.size(), s.parallel, [&](std::size_t v) {
    if(!ac.valid[v] || std::abs(ac.t[v]) > T)
      return;
    for(std::size_t k = 0; k < teeth.size(); ++k)
    {
      const double ub = ac.s[v] - ac.t[v] * begin_slope[k];
      const double ue = ac.s[v] - ac.t[v] * end_slope[k];
      if(ub >= teeth[k].begin + margin[k] && ue <= teeth[k].end - margin[k])
      {
        owner[v] = int(k);
        break;
      }
    }
  }, 1024);
  std::vector<Tooth_interval> seed_interval; // each seed's tooth along the arch
  std::vector<std::size_t> seed_tooth;       // and its index in arch.teeth
  // a seed's confidence: the weaker of its two interstices' prominences (an end counts 1 mm), over 1 mm
  auto interstice_confidence = [](const Tooth_interval& t) {
    const double pb = t.begin_prominence > 0 ? t.begin_prominence : 1.;
    const double pe = t.end_prominence > 0 ? t.end_prominence : 1.;
    return clamp01(std::min(pb, pe) / 1.0);
  };
  // the vertices of each interval, in increasing order
  std::vector<std::vector<std::size_t> > vertices_of(teeth.size());
  for(std::size_t v = 0; v < s.p.size(); ++v)
    if(owner[v] >= 0)
      vertices_of[std::size_t(owner[v])].push_back(v);
  // the feature points of each interval
  std::vector<std::vector<std::size_t> > features_of(teeth.size());
  for(std::size_t i = 0; i < features.size(); ++i)
    if(owner[features[i].vertex] >= 0)
      features_of[owner[features[i].vertex]].push_back(i);
  // an incisor or a canine has one crown top, its incisal edge or its cusp: of its feature points,
  // only those within seed_depth of the highest (a lower one is on the gum behind it, such as the
  // incisive papilla, or on a neighbour: 6 and 2 of the 9 such points on the 62 real scans); a
  // premolar's or a molar's cusps stand at different heights and all count
  for(std::size_t k = 0; k < teeth.size(); ++k)
  {
    const int position = arch.teeth[k].position;
    if(position < 1 || position > 3 || features_of[k].size() < 2)
      continue;
    double highest = -std::numeric_limits<double>::infinity();
    for(std::size_t i : features_of[k])
      highest = std::max(highest, ac.h[features[i].vertex]);
    auto& f = features_of[k];
    f.erase(std::remove_if(f.begin(), f.end(),
                           [&](std::size_t i) { return ac.h[features[i].vertex] < highest - o.seed_depth; }),
            f.end());
  }
  std::size_t first_with_features = teeth.size(), last_with_features = 0;
  for(std::size_t k = 0; k < teeth.size(); ++k)
    if(!features_of[k].empty())
    {
      first_with_features = std::min(first_with_features, k);
      last_with_features = k;
    }
  for(std::size_t k = 0; k < teeth.size(); ++k)
  {
    // the patch stays within 1.5 mm (along the arch) of the interval's feature points, and on
    // the outer side of the outermost teeth not past them: there, behind the last molar, the
    // retromolar gum rises as high as the crown's distal edge (on 5 of the 62 real scans, 49
    // seed vertices on the gingiva that 1.5 mm let in)
    double f_lo = -std::numeric_limits<double>::infinity(), f_hi = -f_lo;
    const bool several = first_with_features < last_with_features;
    const double reach_lo = several && k == first_with_features ? 0. : 1.5;
    const double reach_hi = several && k == last_with_features ? 0. : 1.5;
    double top = -std::numeric_limits<double>::infinity();
    std::size_t tip = 0;
    if(!features_of[k].empty())
    {
      f_lo = -f_lo;
      f_hi = -f_hi;
      for(std::size_t i : features_of[k])
      {
        const std::size_t v = features[i].vertex;
        f_lo = std::min(f_lo, ac.s[v] - reach_lo);
        f_hi = std::max(f_hi, ac.s[v] + reach_hi);
        if(ac.h[v] > top)
        {
          top = ac.h[v];
          tip = v;
        }
      }
    }
    std::vector<std::size_t> members;
    for(std::size_t v : vertices_of[k])
      if(ac.s[v] >= f_lo && ac.s[v] <= f_hi)
      {
        members.push_back(v);
        if(features_of[k].empty() && ac.h[v] > top)
        {
          top = ac.h[v];
          tip = v;
        }
      }
    if(members.empty())
      continue;
    // without a feature point, a stretch whose highest point lies farther below the occlusal
    // plane than any crown's top (`feature_depth`) holds no crown: its patch would be gum
    if(features_of[k].empty() && top < -o.feature_depth)
      continue;
    std::vector<char> member(s.p.size(), 0);
    for(std::size_t v : members)
      member[v] = 1;
    // and within `seed_radius` (geodesic, over the interval) of its feature points
    if(!features_of[k].empty())
    {
      typedef std::pair<double, std::size_t> Item;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
      std::unordered_map<std::size_t, double> dist;
      for(std::size_t i : features_of[k])
      {
        dist[features[i].vertex] = 0;
        queue.push({0., features[i].vertex});
      }
      while(!queue.empty())
      {
        const Item it = queue.top();
        queue.pop();
        if(it.first > dist[it.second])
          continue;
        for(std::size_t w : s.neighbours[it.second])
        {
          if(!member[w])
            continue;
          const double d = it.first + (v3(s.p[w]) - v3(s.p[it.second])).norm();
          if(d <= o.seed_radius && (!dist.count(w) || d < dist[w]))
          {
            dist[w] = d;
            queue.push({d, w});
          }
        }
      }
      std::vector<std::size_t> kept;
      for(std::size_t v : members)
        if(dist.count(v))
          kept.push_back(v);
        else
          member[v] = 0;
      members.swap(kept);
      if(members.empty())
        continue;
    }
    // the crown top: each feature point's cap, the vertices connected to it within `seed_radius`
    // (geodesic) and down to `seed_depth` below it (a molar's buccal and lingual cusps stand at
    // different heights, and each is a top of the crown); without feature points, the interval's
    // part down to `seed_depth` below its highest point
    std::vector<char> in_cap(s.p.size(), 0);
    if(features_of[k].empty())
    {
      for(std::size_t v : members)
        in_cap[v] = ac.h[v] >= top - o.seed_depth;
    }
    else
      for(std::size_t i : features_of[k])
      {
        const std::size_t f = features[i].vertex;
        const double floor = ac.h[f] - o.seed_depth;
        typedef std::pair<double, std::size_t> Item;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
        std::unordered_map<std::size_t, double> dist{{f, 0.}};
        queue.push({0., f});
        while(!queue.empty())
        {
          const Item it = queue.top();
          queue.pop();
          if(it.first > dist[it.second])
            continue;
          in_cap[it.second] = 1;
          for(std::size_t w : s.neighbours[it.second])
          {
            if(!member[w] || ac.h[w] < floor)
              continue;
            const double d = it.first + (v3(s.p[w]) - v3(s.p[it.second])).norm();
            if(d <= o.seed_radius && (!dist.count(w) || d < dist[w]))
            {
              dist[w] = d;
              queue.push({d, w});
            }
          }
        }
      }
    // its connected parts; all parts at least a fifth the size of the largest
    std::vector<int> comp(s.p.size(), -1);
    std::vector<std::size_t> sizes;
    for(std::size_t v : members)
    {
      if(comp[v] >= 0 || !in_cap[v])
        continue;
      const int id = int(sizes.size());
      std::vector<std::size_t> stack{v};
      comp[v] = id;
      std::size_t count = 0;
      while(!stack.empty())
      {
        const std::size_t x = stack.back();
        stack.pop_back();
        ++count;
        for(std::size_t y : s.neighbours[x])
          if(comp[y] < 0 && member[y] && in_cap[y])
          {
            comp[y] = id;
            stack.push_back(y);
          }
      }
      sizes.push_back(count);
    }
    if(sizes.empty())
      continue;
    const std::size_t largest = *std::max_element(sizes.begin(), sizes.end());
    // parts with a feature point (all parts when the interval has none)
    std::vector<char> with_feature(sizes.size(), features_of[k].empty() ? 1 : 0);
    for(std::size_t i : features_of[k])
      if(comp[features[i].vertex] >= 0)
        with_feature[comp[features[i].vertex]] = 1;
    // in an outermost group, a part wholly past the tip's part (outwards along the arch) is on the
    // gum behind the last molar, which rises as high as its cusps (on the 62 real scans: the one
    // such part on the gingiva, 14 seed vertices, and 6 small parts on distal cusps, whose loss
    // found one more tooth in the whole method)
    if((reach_lo == 0. || reach_hi == 0.) && comp[tip] >= 0)
    {
      std::vector<double> s_min(sizes.size(), std::numeric_limits<double>::infinity());
      std::vector<double> s_max(sizes.size(), -std::numeric_limits<double>::infinity());
      for(std::size_t v : members)
        if(comp[v] >= 0)
        {
          s_min[comp[v]] = std::min(s_min[comp[v]], ac.s[v]);
          s_max[comp[v]] = std::max(s_max[comp[v]], ac.s[v]);
        }
      const int t = comp[tip];
      for(std::size_t c = 0; c < sizes.size(); ++c)
        if(int(c) != t && ((reach_hi == 0. && s_min[c] > s_max[t]) || (reach_lo == 0. && s_max[c] < s_min[t])))
          with_feature[c] = 0;
    }
    Tooth_seed<std::size_t> seed;
    for(std::size_t v : members)
      if(comp[v] >= 0 && (comp[v] == comp[tip] || (5 * sizes[comp[v]] >= largest && with_feature[comp[v]])))
        seed.vertices.push_back(v);
    // one crown top: a bump without a feature point, parted from the rest by a saddle deeper than
    // `seed_saddle_depth`, is taken for the top of a neighbouring crown reached over the contact
    // (on the 62 real scans: two lower incisor groups that reached onto the next incisor)
    {
      std::vector<std::size_t> marked{tip};
      for(std::size_t i : features_of[k])
        marked.push_back(features[i].vertex);
      drop_featureless_bumps(seed.vertices, ac.h, s.neighbours, marked, o.seed_saddle_depth);
    }
    // one ring of erosion: a patch's rim is where it meets the tooth's sides or a neighbour
    if(o.seed_erosion && seed.vertices.size() > 20)
    {
      std::vector<char> in(s.p.size(), 0);
      for(std::size_t v : seed.vertices)
        in[v] = 1;
      std::vector<std::size_t> inner;
      for(std::size_t v : seed.vertices)
      {
        bool rim = s.on_border[v] != 0;
        for(std::size_t w : s.neighbours[v])
          rim = rim || !in[w];
        if(!rim)
          inner.push_back(v);
      }
      if(inner.size() * 4 >= seed.vertices.size())
        seed.vertices.swap(inner);
    }
    if(seed.vertices.empty())
      continue;
    for(std::size_t i : features_of[k]) // the ones that made caps (an anterior tooth's top ones)
      seed.features.push_back(features[i]);
    seed.arch_begin = teeth[k].begin;
    seed.arch_end = teeth[k].end;
    double sc = 0;
    for(std::size_t v : seed.vertices)
      sc += ac.s[v];
    seed.arch_position = sc / double(seed.vertices.size());
    seed.tip = to_point(v3(s.p[tip]));
    seed.confidence = interstice_confidence(teeth[k]);
    seeds.push_back(seed);
    seed_interval.push_back(teeth[k]);
    seed_tooth.push_back(k);
  }
  // the outermost groups are the last molars, with several cusps and as high as their
  // neighbours; a group there with a single feature point that is narrow or lower than its
  // neighbour, or with several that is lower and hardly parted from it or whose patch faces
  // sideways, is a fold of gum or cheek past the arch's end
  const V3 up3 = v3(frame.up);
  // the mean angle between the occlusal direction and the vertex normals of a seed patch
  std::vector<V3> vertex_normal;
  auto patch_tilt = [&](const Tooth_seed<std::size_t>& seed) {
    if(vertex_normal.empty())
    {
      vertex_normal.assign(s.p.size(), V3::Zero());
      for(std::size_t f = 0; f < s.tri.size(); ++f)
        for(int j = 0; j < 3; ++j)
          vertex_normal[s.tri[f][j]] += v3(s.face_normal[f]) * s.face_area[f];
    }
    double sum = 0;
    for(std::size_t v : seed.vertices)
      sum += angle_between(vertex_normal[v], up3);
    return sum / double(seed.vertices.size());
  };
  auto gum_fold = [&](std::size_t k, std::size_t neighbour) {
    const double above = (v3(seeds[k].tip) - v3(seeds[neighbour].tip)).dot(up3);
    // a group of several feature points is a fold only when its patch faces sideways more than a
    // molar's occlusal surface does (a mean tilt over 45 degrees). (A rule that also dropped an
    // end group more than 1 mm lower than its neighbour and parted from it by an interstice under
    // 0.3 mm deep lost more real last molars than folds with the arch model: the model's weaker
    // interstices are chosen where the old thresholds chose none.)
    const bool fold = seeds[k].features.size() < 2 ? (seed_interval[k].width() < 6. || above < -1.)
                                                   : patch_tilt(seeds[k]) > 45.;
    if(fold && o.verbose)
      std::cerr << "tooth seeds: the end group at " << seeds[k].arch_position << " mm (width " << seed_interval[k].width()
                << ", " << seeds[k].features.size() << " feature point(s), " << above
                << " mm above its neighbour, interstice confidence " << seeds[k].confidence << ", patch tilt "
                << patch_tilt(seeds[k]) << " degrees) is dropped as a gum fold\n";
    return fold;
  };
  while(seeds.size() > 2 && gum_fold(0, 1))
  {
    seeds.erase(seeds.begin());
    seed_interval.erase(seed_interval.begin());
    seed_tooth.erase(seed_tooth.begin());
  }
  while(seeds.size() > 2 && gum_fold(seeds.size() - 1, seeds.size() - 2))
  {
    seeds.pop_back();
    seed_interval.pop_back();
    seed_tooth.pop_back();
  }
  // alternate values along the arch
  for(std::size_t k = 0; k < seeds.size(); ++k)
  {
    seeds[k].order = k;
    seeds[k].value = k % 2 == 0 ? 1. : 0.;
  }
  // FDI numbers: the arch model's
  for(std::size_t k = 0; k < seeds.size(); ++k)
  {
    const Arch_tooth& t = arch.teeth[seed_tooth[k]];
    seeds[k].fdi = t.fdi;
    seeds[k].numbering_confidence = clamp01(std::exp(-0.5 * t.width_deviation * t.width_deviation) * arch.jaw_confidence);
  }
  for(auto& seed : seeds)
    seed.tooth_class = seed.fdi > 0 ? tooth_class_of_fdi(seed.fdi) : Tooth_class::MOLAR;
  if(o.verbose)
  {
    std::cerr << "tooth seeds:";
    for(const auto& seed : seeds)
      std::cerr << " " << seed.fdi << "(" << seed.vertices.size() << ")";
    std::cerr << "\n";
  }
  return seeds;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_DETECTION_CORE_IMPL_H
