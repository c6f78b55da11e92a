// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_SYNTHETIC_JAW_IMPL_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_SYNTHETIC_JAW_IMPL_H

// Implementation of Synthetic_jaw.h.
//
// Geometry. The arch curve C(sigma) (arc length sigma, sigma < 0 on the patient's right) lies in
// the plane z = 0, y = c2 x^2 + c4 x^4, front radius 16 mm, c4 solved so that the teeth fit. At
// each sigma, the vertical plane spanned by the buccal normal N(sigma) and Z is a cross-section;
// a point of it is (t, z) = r (sin phi, cos phi). The solid is the smooth union of a gum ridge
// and the crowns, F = smin(F_gum, min_k F_crown_k) < 0, each F roughly a distance in mm. The
// surface is r(sigma, phi) = the outermost root of F along the ray: a graph over (sigma, phi),
// so the sampled grid surface cannot self-intersect while |t| stays below the arch's radius of
// curvature (12 mm or more; |t| < 8 mm here). The grid is adaptive (denser where the surface
// moves fast), then remeshed isotropically with CGAL PMP. Labels: the part with the smallest F.

#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <thread>
#include <chrono>
#include <cstdlib>
#include <iostream>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// splitmix64: the same numbers on every platform
struct Jaw_rng
{
  std::uint64_t state;
  explicit Jaw_rng(std::uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t next()
  {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); } // [0,1)
  double symmetric() { return 2. * uniform() - 1.; }                                          // [-1,1)
};

inline double smin(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
inline double smax(double a, double b, double k) { return -smin(-a, -b, k); }
inline double sq(double x) { return x * x; }

struct Cusp_model
{
  double s, t;    // position in mm in the crown's frame
  double drop;    // how much lower than the crown top, mm
  double radius;  // Gaussian radius, mm
};

struct Tooth_model
{
  int fdi = 0, position = 0;
  bool right = false, present = true;
  Tooth_class cls = Tooth_class::MOLAR;
  double L = 0, W = 0, H = 0;     // mesiodistal, buccolingual, visible crown height
  double sigma = 0;               // centre along the arch
  double shift = 0, theta = 0;    // crowding
  double c = 1, s = 0;            // cos, sin of theta
  double z_neck = 0, z_top = 0;
  double exponent = 3;
  double fossa = 1.8, dome = 1.0;
  std::vector<Cusp_model> cusps;
  std::vector<std::array<double, 2> > features; // (s', t'') of feature points
  int label = 0;
};

class Jaw_geometry
{
public:
  static constexpr double crest_height = 10.;   // gum crest above the arch plane
  // an upper plaster model with a palate (the lingual wall of its ring cross-section gives way to
  // the palate and a base plate); its base lies deeper, under the palate's vault
  bool plaster_palate = false;
  double base_height = -8.;                     // plaster base below it
  static constexpr double ray_start = 32.;
  std::vector<Tooth_model> teeth;               // all slots, right distal to left distal
  double sigma_min = 0, sigma_max = 0;
  Scan_style style = Scan_style::INTRAORAL;
  bool brackets = false;
  double c2 = 1. / 32., c4 = 0;
  std::vector<double> table_x, table_s;         // arc length table for x >= 0
  std::array<double, 8> phase{};                // ragged boundary
  // arch points every 1 mm, (x, y, sigma): the coarse search of local(), made once
  std::vector<std::array<double, 3> > coarse_arch;

  explicit Jaw_geometry(const Synthetic_jaw_options& o)
  {
    style = o.style;
    brackets = o.brackets;
    plaster_palate = style == Scan_style::PLASTER && o.jaw == Jaw::UPPER && o.palate;
    if(plaster_palate)
      base_height = -11.;
    Jaw_rng rng(o.seed);
    static const double lower[8][3] = {{5.4, 5.8, 8.0}, {5.9, 6.2, 8.0}, {6.9, 7.6, 9.0}, {7.0, 7.7, 7.5},
                                       {7.1, 8.2, 7.0}, {11.0, 10.3, 6.5}, {10.5, 10.0, 6.0}, {10.0, 9.5, 5.5}};
    static const double upper[8][3] = {{8.5, 7.0, 9.0}, {6.6, 6.2, 8.0}, {7.6, 8.0, 9.0}, {7.0, 9.0, 7.5},
                                       {6.6, 9.0, 7.0}, {10.2, 11.0, 6.5}, {9.2, 11.0, 6.0}, {8.6, 10.5, 5.5}};
    const int last = o.third_molars ? 8 : 7;
    const double gap = 0.35;
    // slots: right side from distal to mesial, then left side from mesial to distal
    double half = 0;
    std::vector<double> centres(last + 1, 0.);
    for(int p = 1; p <= last; ++p)
    {
      const double Lp = (o.jaw == Jaw::UPPER ? upper : lower)[p - 1][0];
      centres[p] = half + 0.5 * (Lp + gap);
      half += Lp + gap;
    }
    for(int side = 0; side < 2; ++side)
      for(int q = 0; q < last; ++q)
      {
        const bool right = side == 0;
        const int p = right ? last - q : q + 1;
        const double* d = (o.jaw == Jaw::UPPER ? upper : lower)[p - 1];
        Tooth_model t;
        t.position = p;
        t.right = right;
        t.fdi = fdi_number(o.jaw, right, p);
        t.cls = tooth_class_of_fdi(t.fdi);
        t.L = d[0];
        t.W = d[1];
        t.H = d[2];
        t.sigma = right ? -centres[p] : centres[p];
        t.present = std::find(o.missing_teeth.begin(), o.missing_teeth.end(), t.fdi) == o.missing_teeth.end();
        t.theta = o.crowding * (20. * CGAL_PI / 180.) * rng.symmetric();
        t.shift = o.crowding * 1.0 * rng.symmetric();
        t.c = std::cos(t.theta);
        t.s = std::sin(t.theta);
        t.z_neck = crest_height - 1.8;
        t.z_top = crest_height + t.H;
        set_crown_shape(t, o.jaw);
        teeth.push_back(t);
      }
    int label = 0;
    for(Tooth_model& t : teeth)
      if(t.present)
        t.label = ++label;
    for(double& ph : phase)
      ph = 2. * CGAL_PI * rng.uniform();

    // arch curve: fit c4 so that the last tooth centre is at half-width X
    const double X = (o.jaw == Jaw::UPPER ? 24.0 : 22.5) + (o.third_molars ? 1.5 : 0.);
    const double target = centres[last];
    if(arc_length(X, 0.) >= target)
    {
      c4 = 0;
    }
    else
    {
      double lo = 0, hi = 1e-2;
      for(int it = 0; it < 100; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        (arc_length(X, mid) < target ? lo : hi) = mid;
      }
      c4 = 0.5 * (lo + hi);
    }
    const double extension = 4.0;
    sigma_max = half + extension;
    sigma_min = -sigma_max;
    // arc length table
    const double dx = 0.005;
    table_x.push_back(0.);
    table_s.push_back(0.);
    double x = 0, s = 0;
    while(s < sigma_max + 5.)
    {
      const double xm = x + 0.5 * dx;
      s += dx * std::sqrt(1. + sq(dydx(xm)));
      x += dx;
      table_x.push_back(x);
      table_s.push_back(s);
    }
    for(double sg = sigma_min; sg <= sigma_max; sg += 1.0)
    {
      const auto c = point(sg, 0, 0);
      coarse_arch.push_back({{c[0], c[1], sg}});
    }
  }

  double dydx(double x) const { return 2. * c2 * x + 4. * c4 * x * x * x; }

  double arc_length(double X, double c4_) const
  {
    const int n = 2000;
    double s = 0;
    for(int i = 0; i < n; ++i)
    {
      const double x = (i + 0.5) * X / n;
      s += X / n * std::sqrt(1. + sq(2. * c2 * x + 4. * c4_ * x * x * x));
    }
    return s;
  }

  static void set_crown_shape(Tooth_model& t, Jaw jaw)
  {
    const double a = 0.5 * t.L, b = 0.5 * t.W;
    switch(t.cls)
    {
    case Tooth_class::INCISOR:
      t.exponent = 2.4;
      t.features = {{{-0.7 * a, 0.}}, {{0.7 * a, 0.}}};
      break;
    case Tooth_class::CANINE:
      t.exponent = 2.6;
      t.fossa = 3.0;
      t.dome = 0.6;
      t.cusps = {{0., 0., 0., 0.55 * a}};
      break;
    case Tooth_class::PREMOLAR:
      t.fossa = 1.7;
      t.cusps = {{0., 0.5 * b, 0., 0.32 * a}, {0., -0.5 * b, 0.7, 0.32 * a}};
      break;
    case Tooth_class::MOLAR:
      t.fossa = 1.8;
      if(jaw == Jaw::LOWER && t.position == 6)
        t.cusps = {{-0.6 * a, 0.55 * b, 0., 0.24 * t.W}, {0., 0.6 * b, 0.2, 0.24 * t.W},
                   {0.6 * a, 0.55 * b, 0.4, 0.22 * t.W}, {-0.45 * a, -0.5 * b, 0.1, 0.25 * t.W},
                   {0.45 * a, -0.5 * b, 0.2, 0.25 * t.W}};
      else
        t.cusps = {{-0.5 * a, 0.5 * b, 0., 0.26 * t.W}, {0.5 * a, 0.5 * b, 0.2, 0.26 * t.W},
                   {-0.5 * a, -0.5 * b, 0.1, 0.26 * t.W}, {0.5 * a, -0.5 * b, 0.4, 0.24 * t.W}};
      break;
    }
    // the tooth's mesial side points to the midline: mirror the cusp pattern on the right side
    if(t.right)
      for(Cusp_model& c : t.cusps)
        c.s = -c.s;
    for(const Cusp_model& c : t.cusps)
      t.features.push_back({{c.s, c.t}});
  }

  // --- arch curve ---
  double x_of_sigma(double sigma) const
  {
    const double a = std::abs(sigma);
    const auto it = std::lower_bound(table_s.begin(), table_s.end(), a);
    std::size_t i = static_cast<std::size_t>(it - table_s.begin());
    if(i == 0)
      return 0.;
    if(i >= table_s.size())
      i = table_s.size() - 1;
    const double w = (a - table_s[i - 1]) / (table_s[i] - table_s[i - 1]);
    const double x = table_x[i - 1] + w * (table_x[i] - table_x[i - 1]);
    return sigma < 0 ? -x : x;
  }
  void frame(double sigma, double& cx, double& cy, double& tx, double& ty) const
  {
    const double x = x_of_sigma(sigma);
    cx = x;
    cy = c2 * x * x + c4 * x * x * x * x;
    const double d = dydx(x);
    const double n = std::sqrt(1. + d * d);
    tx = 1. / n;
    ty = d / n;
  }
  // world point (before mirror and pose) of local coordinates
  std::array<double, 3> point(double sigma, double t, double z) const
  {
    double cx, cy, tx, ty;
    frame(sigma, cx, cy, tx, ty);
    // N = (ty, -tx): buccal
    return {{cx + t * ty, cy - t * tx, z}};
  }

  // --- implicit parts ---
  double gum_half_width(double sigma) const
  {
    // piecewise linear between slot centres
    if(sigma <= teeth.front().sigma)
      return 0.5 * teeth.front().W + 2.3;
    if(sigma >= teeth.back().sigma)
      return 0.5 * teeth.back().W + 2.3;
    for(std::size_t k = 0; k + 1 < teeth.size(); ++k)
      if(sigma <= teeth[k + 1].sigma)
      {
        const double w = (sigma - teeth[k].sigma) / (teeth[k + 1].sigma - teeth[k].sigma);
        return 0.5 * ((1 - w) * teeth[k].W + w * teeth[k + 1].W) + 2.3;
      }
    return 0.5 * teeth.back().W + 2.3;
  }
  double gum_height(double sigma) const
  {
    double h = crest_height;
    for(std::size_t k = 0; k < teeth.size(); ++k)
    {
      const Tooth_model& t = teeth[k];
      if(!t.present)
        h -= 1.2 * std::exp(-sq(sigma - t.sigma) / (2. * sq(0.3 * t.L)));
      if(k + 1 < teeth.size() && t.present && teeth[k + 1].present)
      {
        const double g = 0.5 * (t.sigma + 0.5 * t.L + teeth[k + 1].sigma - 0.5 * teeth[k + 1].L);
        h += 1.4 * std::exp(-sq(sigma - g) / (2. * sq(0.9)));
      }
    }
    // the gum slopes down behind the last teeth
    const double end = std::abs(sigma) - (sigma_max - 4.0);
    if(end > 0)
      h -= 0.6 * end * end;
    return h;
  }
  double gum(double t, double z, double bg, double hg) const
  {
    double f;
    if(z >= 0)
    {
      const double rho = std::cbrt(sq(std::abs(t) / bg) * std::abs(t) / bg + sq(z / hg) * z / hg);
      f = (rho - 1.) * bg;
    }
    else
      f = std::abs(t) - bg;
    if(style == Scan_style::PLASTER)
      f = std::max(f, base_height - z);
    return f;
  }
  static double superellipse(double x, double y, double p)
  {
    if(p == 3.)
      return std::cbrt(x * x * x + y * y * y);
    return std::pow(std::pow(x, p) + std::pow(y, p), 1. / p);
  }
  double crown_top(const Tooth_model& k, double sp, double tp, double e0) const
  {
    if(k.cls == Tooth_class::INCISOR)
      return k.z_top - 3.2 * sq(tp / (0.5 * k.W)) - 0.8 * sq(sq(sp / (0.5 * k.L)));
    double best = -std::numeric_limits<double>::infinity();
    for(const Cusp_model& c : k.cusps)
    {
      const double d2 = (sq(sp - c.s) + sq(tp - c.t)) / (2. * sq(c.radius));
      const double g = d2 > 12. ? 0. : std::exp(-d2);
      best = std::max(best, k.z_top - c.drop - k.fossa * (1. - g));
    }
    return best - k.dome * e0 * e0;
  }
  double crown(const Tooth_model& k, double sigma, double t, double z) const
  {
    const double s = sigma - k.sigma, tt = t - k.shift;
    const double sp = k.c * s + k.s * tt, tp = -k.s * s + k.c * tt;
    const double hrel = (z - k.z_neck) / (k.z_top - k.z_neck);
    const double w = std::max(0.45, std::min(1., 0.8 + 0.2 * (1. - sq((hrel - 0.4) / 0.6))));
    const double a = 0.5 * k.L * w, b = 0.5 * k.W * w;
    const double e = superellipse(std::abs(sp) / a, std::abs(tp) / b, k.exponent);
    const double side = (e - 1.) * std::min(a, b);
    if(side > 1.5) // far outside the crown's side: the top does not matter
      return side;
    const double e0 = superellipse(std::abs(sp) / (0.5 * k.L), std::abs(tp) / (0.5 * k.W), k.exponent);
    const double top = z - crown_top(k, sp, tp, std::min(e0, 1.2));
    return std::max(smax(side, top, 0.7), (k.z_neck - 4.) - z);
  }
  // orthodontic brackets: a box 1.5 mm thick in profile, with sides 0.3 mm wide, on the buccal face
  // of each present crown at mid-height of its visible crown. The surface is displaced along t
  // rather than the bracket added to the solid: the rays of the cross-section, from far below the
  // crowns, would hang a skirt from the bracket's lower edge down to the gum. Returns the profile
  // at (t, z) of the cross-section at sigma, 0 to 1 (1 on the bracket's face), and its tooth's label.
  double bracket_profile(double sigma, double t, double z, int* label = nullptr) const
  {
    if(!brackets || t <= 0)
      return 0.;
    auto step = [](double x) { // 0 below -0.15 mm, 1 above 0.15 mm, smooth between
      const double u = std::max(0., std::min(1., x / 0.3 + 0.5));
      return u * u * (3. - 2. * u);
    };
    double best = 0;
    for(const Tooth_model& k : teeth)
    {
      if(!near(k, sigma))
        continue;
      const double s = sigma - k.sigma, tt = t - k.shift;
      const double sp = k.c * s + k.s * tt, tp = -k.s * s + k.c * tt;
      if(tp < 0.25 * k.W) // on the crown's buccal half only
        continue;
      const double hx = std::max(1.5, std::min(2.0, 0.18 * k.L)), hz = 1.3;
      const double b = step(hx - std::abs(sp)) * step(hz - std::abs(z - bracket_height(k)));
      if(b > best)
      {
        best = b;
        if(label)
          *label = k.label;
      }
    }
    return best;
  }
  static constexpr double bracket_thickness = 1.5;
  static double bracket_height(const Tooth_model& k) { return crest_height + 0.45 * k.H; }
  bool near(const Tooth_model& k, double sigma) const
  {
    return k.present && std::abs(sigma - k.sigma) < 0.5 * k.L + 0.5 * k.W * std::abs(k.s) + 1.5;
  }
  // F and the label of the part that wins
  double field(double sigma, double t, double z, double bg, double hg, int* label = nullptr) const
  {
    const double fg = gum(t, z, bg, hg);
    double fc = std::numeric_limits<double>::infinity();
    int best = 0;
    for(const Tooth_model& k : teeth)
      if(near(k, sigma))
      {
        const double f = crown(k, sigma, t, z);
        if(f < fc)
        {
          fc = f;
          best = k.label;
        }
      }
    if(label)
      *label = fc < fg ? best : 0;
    return fc == std::numeric_limits<double>::infinity() ? fg : smin(fg, fc, 0.3);
  }
  // outermost root of F along the ray of angle phi in the cross-section at sigma
  double ray(double sigma, double phi) const
  {
    const double bg = gum_half_width(sigma), hg = gum_height(sigma);
    const double sp = std::sin(phi), cp = std::cos(phi);
    double r = ray_start;
    double f = field(sigma, r * sp, r * cp, bg, hg);
    for(int it = 0; it < 400 && r > 0.05; ++it)
    {
      const double step = std::max(0.45 * f, 0.004);
      const double rn = r - step;
      const double fn = field(sigma, rn * sp, rn * cp, bg, hg);
      if(fn < 0)
      {
        double lo = rn, hi = r; // lo inside, hi outside
        for(int b = 0; b < 16; ++b)
        {
          const double mid = 0.5 * (lo + hi);
          (field(sigma, mid * sp, mid * cp, bg, hg) < 0 ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
      }
      r = rn;
      f = fn;
    }
    return std::max(r, 0.05);
  }
  // boundary angles of the intraoral scan (ragged)
  double phi_limit(double sigma, bool buccal) const
  {
    const int o = buccal ? 0 : 4;
    const double n = 0.5 * std::sin(0.21 * sigma + phase[o]) + 0.3 * std::sin(0.57 * sigma + phase[o + 1]) +
                     0.2 * std::sin(1.37 * sigma + phase[o + 2]);
    return (105. + 11. * n) * CGAL_PI / 180.;
  }
  double phi_of(double sigma, double v) const
  {
    if(style == Scan_style::PLASTER)
      return -CGAL_PI + 2. * CGAL_PI * v;
    const double lo = -phi_limit(sigma, false), hi = phi_limit(sigma, true);
    return lo + (hi - lo) * v;
  }
  std::array<double, 3> surface(double sigma, double v) const
  {
    const double phi = phi_of(sigma, v);
    const double r = ray(sigma, phi);
    const double t = r * std::sin(phi), z = r * std::cos(phi);
    return point(sigma, t + bracket_thickness * bracket_profile(sigma, t, z), z);
  }
  // local coordinates of a world point (before mirror and pose)
  void local(const std::array<double, 3>& p, double& sigma, double& t) const
  {
    // coarse then fine search of the closest arch point
    double best = std::numeric_limits<double>::infinity(), bs = 0;
    for(const auto& c : coarse_arch)
    {
      const double d = sq(c[0] - p[0]) + sq(c[1] - p[1]);
      if(d < best)
      {
        best = d;
        bs = c[2];
      }
    }
    double lo = std::max(sigma_min, bs - 1.0), hi = std::min(sigma_max, bs + 1.0);
    for(int it = 0; it < 60; ++it) // golden-section-like ternary search
    {
      const double m1 = lo + (hi - lo) / 3., m2 = hi - (hi - lo) / 3.;
      const auto c1 = point(m1, 0, 0), c2_ = point(m2, 0, 0);
      const double d1 = sq(c1[0] - p[0]) + sq(c1[1] - p[1]);
      const double d2 = sq(c2_[0] - p[0]) + sq(c2_[1] - p[1]);
      (d1 < d2 ? hi : lo) = (d1 < d2 ? m2 : m1);
    }
    sigma = 0.5 * (lo + hi);
    double cx, cy, tx, ty;
    frame(sigma, cx, cy, tx, ty);
    t = (p[0] - cx) * ty - (p[1] - cy) * tx;
  }
  int label_at(const std::array<double, 3>& p) const
  {
    // crowns end 4 mm under their necks (z_neck - 4 >= 4 mm): below, the lingual and buccal gum,
    // the plaster base and the palate are gingiva (far inside the arch, the crowns' distance-like
    // fields would otherwise undercut the gum's)
    if(p[2] < crest_height - 8.)
      return 0;
    double sigma, t;
    local(p, sigma, t);
    int label = 0;
    // a face on a bracket (or on its sides, more than half out) is its tooth's
    if(bracket_profile(sigma, t, p[2], &label) > 0.5)
      return label;
    field(sigma, t, p[2], gum_half_width(sigma), gum_height(sigma), &label);
    return label;
  }
};

// adaptive samples of [0,1] (or [a,b]) from a stretch profile: equal increments of its integral
inline std::vector<double> equidistribute(const std::vector<double>& x, const std::vector<double>& stretch,
                                          std::size_t n)
{
  std::vector<double> cum(x.size(), 0.);
  for(std::size_t i = 1; i < x.size(); ++i)
    cum[i] = cum[i - 1] + 0.5 * (stretch[i - 1] + stretch[i]) * (x[i] - x[i - 1]);
  std::vector<double> out(n);
  std::size_t j = 1;
  for(std::size_t k = 0; k < n; ++k)
  {
    const double target = cum.back() * static_cast<double>(k) / static_cast<double>(n - 1);
    while(j + 1 < cum.size() && cum[j] < target)
      ++j;
    const double w = cum[j] > cum[j - 1] ? (target - cum[j - 1]) / (cum[j] - cum[j - 1]) : 0.;
    out[k] = x[j - 1] + std::min(1., std::max(0., w)) * (x[j] - x[j - 1]);
  }
  out.front() = x.front();
  out.back() = x.back();
  return out;
}

inline double distance3(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(sq(a[0] - b[0]) + sq(a[1] - b[1]) + sq(a[2] - b[2]));
}

} // namespace internal

CGAL_DENTAL_SEGMENTATION_DECL Epick::Aff_transformation_3
random_rigid_transformation(std::uint64_t seed, double max_translation)
{
  internal::Jaw_rng rng(seed ^ 0xA5A5A5A5ull);
  // uniform unit quaternion (Shoemake)
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double qx = a * std::sin(2 * CGAL_PI * u2), qy = a * std::cos(2 * CGAL_PI * u2);
  const double qz = b * std::sin(2 * CGAL_PI * u3), qw = b * std::cos(2 * CGAL_PI * u3);
  const double tx = max_translation * rng.symmetric(), ty = max_translation * rng.symmetric(),
               tz = max_translation * rng.symmetric();
  return Epick::Aff_transformation_3(
      1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw), tx,
      2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw), ty,
      2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy), tz);
}

namespace internal {

// A surface spanning a closed loop of existing boundary vertices (`rim_v` at `rim`): rings shrink
// from the loop towards its area centroid in plan view (homothetic, so they never cross where the
// loop is star-shaped around it), with fewer points on the smaller rings, zipped to their
// neighbours; they sink to `depth` mm below the loop's mean height at the centre, steeply at the
// loop and flat at the centre, like a vault. Its faces use the loop's edges in the loop's order
// (the other side's faces must run against it), or against it when `flip`.
inline void add_inner_surface(Synthetic_jaw::Mesh& mesh, const std::vector<Synthetic_jaw::Mesh::Vertex_index>& rim_v,
                              const std::vector<std::array<double, 3> >& rim, double h, double depth, bool flip)
{
  typedef Synthetic_jaw::Mesh::Vertex_index Vertex;
  typedef Epick::Point_3 Point;
  const std::size_t m = rim.size();
  // the rim's area centroid in plan view, its mean height and its arc-length parameter
  double area = 0, cx = 0, cy = 0, zmean = 0;
  std::vector<double> u(m + 1, 0.);
  for(std::size_t k = 0; k < m; ++k)
  {
    const auto& p = rim[k];
    const auto& q = rim[(k + 1) % m];
    const double cr = p[0] * q[1] - q[0] * p[1];
    area += 0.5 * cr;
    cx += (p[0] + q[0]) * cr / 6.;
    cy += (p[1] + q[1]) * cr / 6.;
    zmean += p[2] / double(m);
    u[k + 1] = u[k] + distance3(p, q);
  }
  if(!(std::abs(area) > 1.))
    throw Error("make_synthetic_jaw(): internal error, a palate's or base's rim encloses no area");
  cx /= area;
  cy /= area;
  for(double& x : u)
    x /= u[m];
  const double zc = zmean - depth;
  auto rim_at = [&](double t) {
    const std::size_t k = std::min<std::size_t>(m - 1, static_cast<std::size_t>(std::upper_bound(u.begin(), u.end(), t) - u.begin()) - 1);
    const double w = (t - u[k]) / std::max(1e-12, u[k + 1] - u[k]);
    const auto& p = rim[k];
    const auto& q = rim[(k + 1) % m];
    return std::array<double, 3>{{p[0] + w * (q[0] - p[0]), p[1] + w * (q[1] - p[1]), p[2] + w * (q[2] - p[2])}};
  };
  double reach = 0;
  for(const auto& p : rim)
    reach = std::max(reach, std::hypot(p[0] - cx, p[1] - cy));
  const int rings = std::max(2, static_cast<int>(std::ceil(reach / h)));
  auto face = [&](Vertex x, Vertex y, Vertex z) {
    if((flip ? mesh.add_face(x, z, y) : mesh.add_face(x, y, z)) == Synthetic_jaw::Mesh::null_face())
      throw Error("make_synthetic_jaw(): internal error, a palate or base does not join the surface around it");
  };
  // the strip between two rings, both starting at parameter 0 and running the same way; its
  // faces run along the outer ring as the grid's faces run against it
  auto zip = [&](const std::vector<Vertex>& outer, const std::vector<double>& uo, const std::vector<Vertex>& inner,
                 const std::vector<double>& ui) {
    const std::size_t no = outer.size(), ni = inner.size();
    std::size_t i = 0, j = 0;
    while(i < no || j < ni)
    {
      const double next_o = i + 1 < no ? uo[i + 1] : 1., next_i = j + 1 < ni ? ui[j + 1] : 1.;
      if(i < no && (j >= ni || next_o <= next_i))
      {
        face(outer[i], outer[(i + 1) % no], inner[j % ni]);
        ++i;
      }
      else
      {
        face(outer[i % no], inner[(j + 1) % ni], inner[j]);
        ++j;
      }
    }
  };
  std::vector<Vertex> outer = rim_v;
  std::vector<double> uo(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(m));
  for(int r = 1; r < rings; ++r)
  {
    const double lambda = double(r) / rings, w = 1. - sq(1. - lambda);
    const std::size_t mr = std::max<std::size_t>(6, static_cast<std::size_t>(std::lround(double(m) * (1. - lambda))));
    std::vector<Vertex> inner;
    std::vector<double> ui;
    for(std::size_t j = 0; j < mr; ++j)
    {
      const double t = double(j) / double(mr);
      const auto p = rim_at(t);
      // the rim's ragged height fades within a few rings, so that it does not run in ridges
      // towards the centre
      const double z = (1. - w) * zmean + w * zc + (p[2] - zmean) * std::pow(1. - lambda, 8);
      inner.push_back(mesh.add_vertex(Point(p[0] + lambda * (cx - p[0]), p[1] + lambda * (cy - p[1]), z)));
      ui.push_back(t);
    }
    zip(outer, uo, inner, ui);
    outer.swap(inner);
    uo.swap(ui);
  }
  const Vertex centre = mesh.add_vertex(Point(cx, cy, zc));
  for(std::size_t j = 0; j < outer.size(); ++j)
    face(outer[j], outer[(j + 1) % outer.size()], centre);
}


// `n` - 1 new vertices evenly spaced on the segment from a to b (not at its ends)
inline std::vector<Synthetic_jaw::Mesh::Vertex_index> segment_vertices(Synthetic_jaw::Mesh& mesh, const std::array<double, 3>& a,
                                                                       const std::array<double, 3>& b, int n,
                                                                       std::vector<std::array<double, 3> >* points = nullptr)
{
  std::vector<Synthetic_jaw::Mesh::Vertex_index> v;
  for(int k = 1; k < n; ++k)
  {
    const double w = double(k) / n;
    const std::array<double, 3> p{{a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2])}};
    v.push_back(mesh.add_vertex(Epick::Point_3(p[0], p[1], p[2])));
    if(points)
      points->push_back(p);
  }
  return v;
}

// add_inner_surface() over the loop of grid row `j` (columns 0 to nu - 1) closed by a chord from
// the last column back to the first (`chord` at `chord_points`, its inner vertices)
inline void add_row_surface(Synthetic_jaw::Mesh& mesh, const std::vector<Synthetic_jaw::Mesh::Vertex_index>& grid,
                            const std::vector<std::array<double, 3> >& pos, std::size_t nu, std::size_t n_v, std::size_t j,
                            const std::vector<Synthetic_jaw::Mesh::Vertex_index>& chord,
                            const std::vector<std::array<double, 3> >& chord_points, double h, double depth, bool flip)
{
  std::vector<std::array<double, 3> > rim;
  std::vector<Synthetic_jaw::Mesh::Vertex_index> rim_v;
  for(std::size_t i = 0; i < nu; ++i)
  {
    rim.push_back(pos[i * n_v + j]);
    rim_v.push_back(grid[i * n_v + j]);
  }
  rim.insert(rim.end(), chord_points.begin(), chord_points.end());
  rim_v.insert(rim_v.end(), chord.begin(), chord.end());
  add_inner_surface(mesh, rim_v, rim, h, depth, flip);
}

// The palate of an upper intraoral scan (before the mirror, so it lies below the lingual rim): the
// grid's lingual rim (v = 0), closed by a chord behind the last teeth, bounds it; it sinks 6 mm.
// (The rim is convex in plan, the gum's lingual wall being vertical.)
inline void add_palate(Synthetic_jaw::Mesh& mesh, const std::vector<Synthetic_jaw::Mesh::Vertex_index>& grid,
                       const std::vector<std::array<double, 3> >& pos, std::size_t nu, std::size_t n_v, double h)
{
  const std::array<double, 3> a = pos[(nu - 1) * n_v], b = pos[0];
  std::vector<std::array<double, 3> > chord_points;
  const auto chord = segment_vertices(mesh, a, b, std::max(2, static_cast<int>(std::ceil(distance3(a, b) / h))), &chord_points);
  add_row_surface(mesh, grid, pos, nu, n_v, 0, chord, chord_points, h, 6., false);
}

// The palate and the base of an upper plaster model, whose grid (a closed ring per column, rows
// 0 = the base's bottom under the arch, increasing buccally and up, over the crowns and down the
// lingual side) has lost the faces of rows 0 to `j_rim` (the lingual wall) and its end caps: the
// palate spans the lingual rim (row `j_rim`) and a chord behind the last teeth and sinks 6 mm; the
// base plate spans row 0 and a chord at the base's height; a back wall joins the two chords, and
// each end cap is a fan over the remaining ring and its straight side down the back wall.
inline void add_plaster_palate(Synthetic_jaw::Mesh& mesh, const std::vector<Synthetic_jaw::Mesh::Vertex_index>& grid,
                               const std::vector<std::array<double, 3> >& pos, std::size_t nu, std::size_t n_v,
                               std::size_t j_rim, double h, const std::array<double, 3>& centre_first,
                               const std::array<double, 3>& centre_last)
{
  typedef Synthetic_jaw::Mesh::Vertex_index Vertex;
  auto at = [&](std::size_t i, std::size_t j) { return pos[i * n_v + j]; };
  auto vx = [&](std::size_t i, std::size_t j) { return grid[i * n_v + j]; };
  const std::size_t last = nu - 1;
  const int nc = std::max(2, static_cast<int>(std::ceil(std::max(distance3(at(last, j_rim), at(0, j_rim)),
                                                                 distance3(at(last, 0), at(0, 0))) / h)));
  const int ns = std::max(2, static_cast<int>(std::ceil(std::max(distance3(at(0, j_rim), at(0, 0)),
                                                                 distance3(at(last, j_rim), at(last, 0))) / h)));
  // the back wall's grid W[k][l]: k along the chords from the last column (0) to the first (nc),
  // l down from the palate's chord (0) to the base's (ns)
  std::vector<std::vector<Vertex> > W(static_cast<std::size_t>(nc) + 1, std::vector<Vertex>(static_cast<std::size_t>(ns) + 1));
  std::vector<std::array<double, 3> > top_points, bottom_points;
  const auto top = segment_vertices(mesh, at(last, j_rim), at(0, j_rim), nc, &top_points);
  const auto bottom = segment_vertices(mesh, at(last, 0), at(0, 0), nc, &bottom_points);
  const auto side_last = segment_vertices(mesh, at(last, j_rim), at(last, 0), ns);
  const auto side_first = segment_vertices(mesh, at(0, j_rim), at(0, 0), ns);
  for(int k = 0; k <= nc; ++k)
  {
    W[k][0] = k == 0 ? vx(last, j_rim) : k == nc ? vx(0, j_rim) : top[k - 1];
    W[k][ns] = k == 0 ? vx(last, 0) : k == nc ? vx(0, 0) : bottom[k - 1];
  }
  for(int l = 1; l < ns; ++l)
  {
    W[0][l] = side_last[l - 1];
    W[nc][l] = side_first[l - 1];
  }
  for(int k = 1; k < nc; ++k)
    for(int l = 1; l < ns; ++l)
    {
      const double wl = double(l) / ns;
      std::array<double, 3> p;
      for(int c = 0; c < 3; ++c)
        p[c] = (1 - wl) * top_points[k - 1][c] + wl * bottom_points[k - 1][c];
      W[k][l] = mesh.add_vertex(Epick::Point_3(p[0], p[1], p[2]));
    }
  auto face = [&](Vertex x, Vertex y, Vertex z) {
    if(mesh.add_face(x, y, z) == Synthetic_jaw::Mesh::null_face())
      throw Error("make_synthetic_jaw(): internal error, the plaster model's palate does not close");
  };
  // the palate and the base plate (the grid's faces lie on the other side of row 0)
  add_row_surface(mesh, grid, pos, nu, n_v, j_rim, top, top_points, h, 6., false);
  add_row_surface(mesh, grid, pos, nu, n_v, 0, bottom, bottom_points, h, 0., true);
  // the back wall
  for(int k = 0; k < nc; ++k)
    for(int l = 0; l < ns; ++l)
    {
      face(W[k + 1][l], W[k][l], W[k][l + 1]);
      face(W[k + 1][l], W[k][l + 1], W[k + 1][l + 1]);
    }
  // the end caps: the ring from the lingual rim over the crowns to the base's bottom, then up the
  // back wall's side
  for(int end = 0; end < 2; ++end)
  {
    const std::size_t i = end == 0 ? 0 : last;
    std::vector<Vertex> ring;
    for(std::size_t j = j_rim; j < n_v; ++j)
      ring.push_back(vx(i, j));
    ring.push_back(vx(i, 0));
    for(int l = ns - 1; l >= 1; --l)
      ring.push_back(W[end == 0 ? nc : 0][l]);
    const auto& c = end == 0 ? centre_first : centre_last;
    const Vertex centre = mesh.add_vertex(Epick::Point_3(c[0], c[1], c[2]));
    for(std::size_t m = 0; m < ring.size(); ++m)
    {
      const Vertex x = ring[m], y = ring[(m + 1) % ring.size()];
      if(end == 0)
        face(centre, y, x);
      else
        face(centre, x, y);
    }
  }
}

} // namespace internal

CGAL_DENTAL_SEGMENTATION_DECL Synthetic_jaw make_synthetic_jaw(const Synthetic_jaw_options& o)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef Synthetic_jaw::Mesh Mesh;
  typedef Epick::Point_3 Point;
  typedef Mesh::Vertex_index Vertex;

  if(o.number_of_faces < 1000 || o.number_of_faces > 20000000)
    throw Parameter_error("make_synthetic_jaw(): number_of_faces must be between 1,000 and 20,000,000 (got " +
                          std::to_string(o.number_of_faces) + ")");
  if(!(o.crowding >= 0 && o.crowding <= 2))
    throw Parameter_error("make_synthetic_jaw(): crowding must be in [0, 2]");
  if(!(o.noise_amplitude >= 0 && o.noise_amplitude <= 0.5))
    throw Parameter_error("make_synthetic_jaw(): noise_amplitude must be in [0, 0.5] mm");
  for(int fdi : o.missing_teeth)
  {
    const int q = fdi / 10, p = fdi % 10;
    const bool jaw_ok = o.jaw == Jaw::UPPER ? (q == 1 || q == 2) : (q == 3 || q == 4);
    if(!jaw_ok || p < 1 || p > 8)
      throw Parameter_error("make_synthetic_jaw(): " + std::to_string(fdi) + " is not an FDI number of the " +
                            to_string(o.jaw) + " jaw");
  }

  const bool verbose = std::getenv("DENTAL_SEGMENTATION_VERBOSE") != nullptr;
  auto clock = std::chrono::steady_clock::now();
  auto timer = [&](const char* what) {
    const auto now = std::chrono::steady_clock::now();
    if(verbose)
      std::cerr << "[make_synthetic_jaw] " << what << ": " << std::chrono::duration<double>(now - clock).count() << " s\n";
    clock = now;
  };
  internal::Jaw_geometry g(o);
  std::size_t present = 0;
  for(const auto& t : g.teeth)
    present += t.present ? 1 : 0;
  if(present == 0)
    throw Parameter_error("make_synthetic_jaw(): all teeth are missing");

  // target edge length from a rough area, refined after the grid is built
  const double rough_area = (g.sigma_max - g.sigma_min) * 48.;
  double edge = std::sqrt(4. * rough_area / (std::sqrt(3.) * static_cast<double>(o.number_of_faces)));
  const double h = std::min(0.6, std::max(0.12, edge)); // grid spacing across the arch
  const double hu = std::min(0.3, h);                     // along the arch (walls interpolated)

  // --- grid in (sigma, v): uniform in sigma, adaptive in v (denser where the surface moves fast) ---
  std::vector<double> v_fine;
  for(int j = 0; j <= 400; ++j)
    v_fine.push_back(j / 400.);
  std::vector<double> stretch_v(v_fine.size(), 0.);
  {
    std::vector<std::array<double, 3> > col(v_fine.size());
    for(double s = g.sigma_min; s <= g.sigma_max; s += 2.0)
    {
      for(std::size_t j = 0; j < v_fine.size(); ++j)
        col[j] = g.surface(s, v_fine[j]);
      for(std::size_t j = 1; j < v_fine.size(); ++j)
      {
        const double st = internal::distance3(col[j], col[j - 1]) / (v_fine[j] - v_fine[j - 1]);
        stretch_v[j] = std::max(stretch_v[j], st);
        stretch_v[j - 1] = std::max(stretch_v[j - 1], st);
      }
    }
  }
  double integral_v = 0;
  for(std::size_t i = 1; i < v_fine.size(); ++i)
    integral_v += 0.5 * (stretch_v[i - 1] + stretch_v[i]) * (v_fine[i] - v_fine[i - 1]);
  // along the arch: fine (0.12 mm) within 1.5 mm of each interproximal contact, where narrow
  // slots between crowns must be resolved for the remeshed surface to stay free of
  // self-intersections, and hu elsewhere
  std::vector<double> contacts;
  for(std::size_t k = 0; k + 1 < g.teeth.size(); ++k)
    contacts.push_back(0.5 * (g.teeth[k].sigma + 0.5 * g.teeth[k].L + g.teeth[k + 1].sigma - 0.5 * g.teeth[k + 1].L));
  std::vector<double> us;
  for(double s = g.sigma_min; s < g.sigma_max;)
  {
    us.push_back(s);
    double step = hu;
    for(double c : contacts)
      if(std::abs(s - c) < 1.5)
        step = std::min(step, 0.12);
    s += step;
  }
  us.push_back(g.sigma_max);
  const std::size_t nu = us.size();
  const std::size_t nv = std::max<std::size_t>(20, static_cast<std::size_t>(integral_v / h) + 1);
  std::vector<double> vs = internal::equidistribute(v_fine, stretch_v, nv);
  const bool closed = o.style == Scan_style::PLASTER;
  if(verbose)
    std::cerr << "[make_synthetic_jaw] grid " << nu << " x " << nv << ", spacing " << h << " mm\n";
  if(closed)
    vs.pop_back(); // v = 1 is v = 0

  Synthetic_jaw jaw;
  jaw.jaw = o.jaw;
  jaw.style = o.style;
  jaw.seed = o.seed;
  Mesh& mesh = jaw.mesh;
  const std::size_t n_v = vs.size();
  // an upper plaster model with a palate: its lingual wall (rows 1 to j_rim - 1, from the base's
  // bottom under the arch to 100 degrees from the top, about where an intraoral scan's rim is)
  // gives way to the palate and the base plate, so these rows are not made
  std::size_t j_rim = 0;
  if(g.plaster_palate)
  {
    const double v_rim = (180. - 100.) / 360.;
    for(std::size_t j = 0; j < n_v; ++j)
      if(std::abs(vs[j] - v_rim) < std::abs(vs[j_rim] - v_rim))
        j_rim = j;
  }
  auto made = [&](std::size_t j) { return !(j >= 1 && j < j_rim); };
  std::vector<Vertex> grid(nu * n_v);
  std::vector<std::array<double, 3> > pos(nu * n_v);
  {
    // rays are independent: cast them on all cores, each thread on its own rows
    const unsigned nt = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
    std::vector<std::thread> threads;
    for(unsigned t = 0; t < nt; ++t)
      threads.emplace_back([&, t]() {
        for(std::size_t i = t; i < nu; i += nt)
          for(std::size_t j = 0; j < n_v; ++j)
            if(made(j))
              pos[i * n_v + j] = g.surface(us[i], vs[j]);
      });
    for(std::thread& th : threads)
      th.join();
  }
  for(std::size_t k = 0; k < nu * n_v; ++k)
    if(made(k % n_v))
      grid[k] = mesh.add_vertex(Point(pos[k][0], pos[k][1], pos[k][2]));
  timer("grid rays");
  const std::size_t jmax = closed ? n_v : n_v - 1;
  for(std::size_t i = 0; i + 1 < nu; ++i)
    for(std::size_t j = g.plaster_palate ? j_rim : 0; j < jmax; ++j)
    {
      const std::size_t j1 = (j + 1) % n_v;
      const std::size_t a = i * n_v + j, b = i * n_v + j1, c = (i + 1) * n_v + j, d = (i + 1) * n_v + j1;
      // quad a (i,j), b (i,j+1), d (i+1,j+1), c (i+1,j); outward order (i,j) -> (i,j+1) -> (i+1,j)
      if(internal::distance3(pos[a], pos[d]) < internal::distance3(pos[b], pos[c]))
      {
        mesh.add_face(grid[a], grid[b], grid[d]);
        mesh.add_face(grid[a], grid[d], grid[c]);
      }
      else
      {
        mesh.add_face(grid[a], grid[b], grid[c]);
        mesh.add_face(grid[b], grid[d], grid[c]);
      }
    }
  if(g.plaster_palate)
    internal::add_plaster_palate(mesh, grid, pos, nu, n_v, j_rim, h, g.point(us[0], 0., 0.), g.point(us[nu - 1], 0., 0.));
  else if(closed)
  {
    // caps: a fan from the arch point at the base's mid-height, which sees the whole end section
    for(int end = 0; end < 2; ++end)
    {
      const std::size_t i = end == 0 ? 0 : nu - 1;
      const auto c = g.point(us[i], 0., 0.);
      const Vertex centre = mesh.add_vertex(Point(c[0], c[1], c[2]));
      for(std::size_t j = 0; j < n_v; ++j)
      {
        const std::size_t j1 = (j + 1) % n_v;
        if(end == 0)
          mesh.add_face(centre, grid[i * n_v + j1], grid[i * n_v + j]);
        else
          mesh.add_face(centre, grid[i * n_v + j], grid[i * n_v + j1]);
      }
    }
  }
  if(!closed && o.jaw == Jaw::UPPER && o.palate)
    internal::add_palate(mesh, grid, pos, nu, n_v, h);
  pos.clear();
  pos.shrink_to_fit();
  if(!CGAL::is_valid_polygon_mesh(mesh))
    throw Error("make_synthetic_jaw(): internal error, the grid surface is not a valid mesh");

  timer("build");
  // --- isotropic remeshing to the target face count ---
  const double area = PMP::area(mesh);
  // the remesher's edges average a little shorter than the target: 1.09 calibrates the count
  edge = 1.09 * std::sqrt(4. * area / (std::sqrt(3.) * static_cast<double>(o.number_of_faces)));
  // an upper plaster model's palate and base plate add more than a quarter to its area, so the
  // face count buys edges 13 % longer on the crowns than without them: on every seed tried (5 of
  // 5) the contacts between crowns then came out self-intersecting at the first two attempts
  // below and not at the third, 6 % shorter; start there (about 11 % more faces than asked)
  if(g.plaster_palate)
    edge *= 0.94;
  // remeshing (and noise) may, rarely, make two faces cross where the grid is very uneven
  // (crowded, overlapping crowns): check, and retry with a slightly shorter edge
  const Mesh grid_mesh = mesh;
  internal::Jaw_rng noise_rng(o.seed ^ 0x5EEDull);
  for(int attempt = 0;; ++attempt)
  {
    const double e = edge * (1. - 0.03 * attempt);
    if(attempt > 0)
      mesh = grid_mesh;
    PMP::isotropic_remeshing(faces(mesh), e, mesh, CGAL::parameters::number_of_iterations(3));
    mesh.collect_garbage();
    jaw.target_edge_length = e;
    if(o.noise_amplitude > 0)
    {
      auto normals = mesh.add_property_map<Vertex, Epick::Vector_3>("v:synthetic_normal").first;
      PMP::compute_vertex_normals(mesh, normals);
      for(Vertex v : vertices(mesh))
        mesh.point(v) = mesh.point(v) + (o.noise_amplitude * noise_rng.symmetric()) * normals[v];
      mesh.remove_property_map(normals);
    }
    if(!PMP::does_self_intersect(mesh))
      break;
    if(attempt == 4)
      throw Error("make_synthetic_jaw(): could not make a surface free of self-intersections with these options "
                  "(seed " + std::to_string(o.seed) + "); try another seed or less crowding");
    if(verbose)
    {
      std::vector<std::pair<Mesh::Face_index, Mesh::Face_index> > pairs;
      PMP::self_intersections(mesh, std::back_inserter(pairs));
      std::cerr << "[make_synthetic_jaw] " << pairs.size() << " self-intersecting face pairs after remeshing, e.g. at "
                << mesh.point(target(halfedge(pairs.front().first, mesh), mesh)) << "; retrying\n";
    }
  }
  timer("remeshing");

  // --- labels of the faces, from the implicit parts (at the face centroids) ---
  jaw.face_labels.resize(mesh.number_of_faces());
  for(auto f : faces(mesh))
  {
    std::array<double, 3> c{{0, 0, 0}};
    for(Vertex v : vertices_around_face(halfedge(f, mesh), mesh))
      for(int k = 0; k < 3; ++k)
        c[k] += mesh.point(v)[k] / 3.;
    jaw.face_labels[static_cast<std::size_t>(f)] = g.label_at(c);
  }

  timer("labels");
  // --- ground truth of the teeth (before mirror and pose) ---
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Epick, Primitive> > Tree;
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  auto on_surface = [&](double sigma, double t, double z) {
    const auto p = g.point(sigma, t, z);
    return tree.closest_point(Point(p[0], p[1], p[2]));
  };
  for(const internal::Tooth_model& k : g.teeth)
  {
    if(!k.present)
      continue;
    Synthetic_tooth st;
    st.label = k.label;
    st.fdi = k.fdi;
    st.tooth_class = k.cls;
    st.mesiodistal_width = k.L;
    st.buccolingual_width = k.W;
    double best_z = -std::numeric_limits<double>::infinity();
    for(const auto& f : k.features)
    {
      const double sp = f[0], tp = f[1];
      const double e0 = internal::Jaw_geometry::superellipse(std::abs(sp) / (0.5 * k.L), std::abs(tp) / (0.5 * k.W), k.exponent);
      const double z = g.crown_top(k, sp, tp, std::min(e0, 1.2));
      const double s = k.c * sp - k.s * tp, t = k.s * sp + k.c * tp + k.shift;
      st.feature_points.push_back(on_surface(k.sigma + s, t, z));
    }
    if(g.brackets)
    {
      // the middle of the bracket's face: the surface nearest a point 1.5 mm out of the crown's
      // buccal face at the bracket's height (in the crown's frame, sp = 0)
      const double tp = 0.5 * k.W + internal::Jaw_geometry::bracket_thickness;
      st.bracket = on_surface(k.sigma - k.s * tp, k.c * tp + k.shift, internal::Jaw_geometry::bracket_height(k));
      st.has_bracket = true;
    }
    for(const auto& p : st.feature_points)
      if(p.z() > best_z)
      {
        best_z = p.z();
        st.crown_tip = p;
      }
    jaw.teeth.push_back(st);
  }

  timer("gt");
  // --- upper jaw: mirror z; then the pose ---
  Epick::Vector_3 up(0, 0, 1);
  if(o.jaw == Jaw::UPPER)
  {
    const Epick::Aff_transformation_3 mirror(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0);
    for(Vertex v : vertices(mesh))
      mesh.point(v) = mirror(mesh.point(v));
    PMP::reverse_face_orientations(mesh);
    for(Synthetic_tooth& t : jaw.teeth)
    {
      for(Point& p : t.feature_points)
        p = mirror(p);
      t.crown_tip = mirror(t.crown_tip);
      t.bracket = mirror(t.bracket);
    }
    up = Epick::Vector_3(0, 0, -1);
  }
  if(o.has_pose)
  {
    for(Vertex v : vertices(mesh))
      mesh.point(v) = o.pose(mesh.point(v));
    for(Synthetic_tooth& t : jaw.teeth)
    {
      for(Point& p : t.feature_points)
        p = o.pose(p);
      t.crown_tip = o.pose(t.crown_tip);
      t.bracket = o.pose(t.bracket);
    }
    up = o.pose(up);
    up = up / std::sqrt(up.squared_length());
    jaw.pose = o.pose;
  }
  jaw.occlusal_up = up;
  return jaw;
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_SYNTHETIC_JAW_IMPL_H
