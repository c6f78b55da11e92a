// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_REVIEW_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_REVIEW_H

// The result checked against the arch model (issue 23, item 4): after the field, each tooth's
// region is measured along the arch and against its neighbours, and
//  - a region much wider than its position allows (more than `split_deviation` standard
//    deviations above the model's width) with a concave crease across it is split at the crease;
//  - two neighbouring regions with no concave crease between them (the curvature across their
//    common boundary is convex or flat on average; between two teeth it is 1-16 /mm), each much
//    narrower than its position (`merge_deviation` standard deviations) and together as wide as
//    one tooth of either position (`fit_deviation`), are merged;
//  - a region most of whose area lies below the margins of its neighbouring teeth (no crown: a
//    crown stands above the neck of the teeth beside it) goes back to the gingiva;
//  - a stretch of the arch between two regions that neither covers, whose gingiva stands a crown's
//    height above the margins of the teeth on both sides (a crown left in the gingiva: a tooth
//    without a feature point, which the arch model did not place) becomes a tooth, and takes a
//    number (number_new_tooth()).
// Plain inputs (the kept mesh, its labels, the arch), plain actions out; the segmentation applies
// them and solves again.

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/internal/arch_model.h>
#include <CGAL/Dental_segmentation/internal/edge_geometry.h>
#include <CGAL/Dental_segmentation/internal/tooth_detection_core.h>
#include <CGAL/Dental_segmentation/gingiva_cut.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

struct Tooth_review_options
{
  double split_deviation = 3.0;     // SD above the expected width: a region this wide is two teeth (or more)
  double merge_deviation = 2.0;     // SD below it: a region this narrow is part of a tooth
  double fit_deviation = 2.0;       // SD: the union of two merged parts fits one tooth within this
  double below_share = 0.5;         // share of a region's area below its neighbours' margins: no crown
  double width_measurement = Arch_model_options().width_measurement; // mm: SD of a width read along the arch (give the arch model's)
  double minimum_shared_length = 1.0; // mm of common boundary for two regions to be neighbours
  double minimum_crown_height = 1.5; // mm: a crown's highest point stands at least this much above its neighbours' margins
  double crown_share = 0.5;         // a crown left in the gingiva stands at least this share of its lower neighbour's height above their margins
  double crown_half_width = 4.0;    // mm: a crown's top lies within this distance of the arch curve (in the occlusal plane)
};

// the review's bound called `name` (the member's name), for experiments (segment_teeth --set
// review.NAME=VALUE, scripts/fold_out.py); null when there is none of that name
inline double* review_term(Tooth_review_options& o, const std::string& name)
{
  return name == "split_deviation" ? &o.split_deviation
         : name == "merge_deviation" ? &o.merge_deviation
         : name == "fit_deviation" ? &o.fit_deviation
         : name == "below_share" ? &o.below_share
         : name == "minimum_crown_height" ? &o.minimum_crown_height
         : name == "crown_share" ? &o.crown_share
         : name == "crown_half_width" ? &o.crown_half_width
         : nullptr;
}

// a bound out of range is a Parameter_error
inline void check_review_options(const Tooth_review_options& o)
{
  if(!(o.split_deviation > 0) || !(o.merge_deviation > 0) || !(o.fit_deviation > 0) || !(o.below_share > 0 && o.below_share <= 1) ||
     !(o.minimum_crown_height >= 0) || !(o.crown_share >= 0) || !(o.crown_half_width > 0) || !(o.width_measurement > 0))
    throw Parameter_error("segment_teeth(): a bound of the check against the arch model is out of range "
                          "(deviations, width measurement and crown half width > 0, below_share in (0, 1], crown height and share >= 0)");
}

// one tooth as the review sees it
struct Reviewed_tooth
{
  int fdi = 0;                                   // 0: not numbered (a tooth added by a correction)
  const std::vector<std::size_t>* seeds = nullptr; // kept vertices
};

struct Review_action
{
  enum Kind
  {
    SPLIT,
    MERGE,
    TO_GINGIVA,
    NEW_TOOTH
  };
  Kind kind = SPLIT;
  std::size_t tooth = 0;      // the tooth split, kept by a merge, or sent back to the gingiva
  std::size_t other = 0;      // MERGE: the tooth merged into `tooth`; NEW_TOOTH: the tooth after the new one (`tooth` the one before)
  std::size_t crown_top = 0;  // NEW_TOOTH: the highest kept vertex of the crown
  double split_at = 0;        // SPLIT: arc length of the crease, mm
  int far_side = 1;           // SPLIT: +1 the part beyond split_at along the arch is new, -1 the part before
  std::vector<std::size_t> new_part; // SPLIT: the region's kept vertices on the new part's side, sorted
  int new_fdi = 0;            // SPLIT, NEW_TOOTH: the new tooth's FDI number (0 when none is free)
  double width = 0;           // mm along the arch: the region's (SPLIT, TO_GINGIVA), the union's (MERGE) or the gap's (NEW_TOOTH)
  double deviation = 0;       // SD: the region's width against its position (the union's for MERGE)
  double crease = 0;          // 1/mm: the mean curvature across the crease (SPLIT) or the common boundary (MERGE)
  double below = 0;           // TO_GINGIVA: the share of its area below the neighbours' margins
  double crown_height = 0;    // NEW_TOOTH: the crown's top above the neighbours' margins, mm
  std::string description;    // one line, for --verbose and the result
};

// what the review measured of each region (also for tests and --verbose)
struct Region_measure
{
  bool present = false;
  double begin = 0, end = 0;  // arc lengths of its extent along the arch, mm
  double margin = 0;          // mean height of its boundary above the occlusal plane, mm
  double area = 0;            // mm²
  double expected = 0, spread = 0; // the model's width for its position, and its SD
  double deviation() const { return spread > 0 ? (end - begin - expected) / spread : 0.; }
};

// the arc length along the arch of the projection of `p` onto the occlusal plane; `hint` (when
// not null) is the curve sample nearest to the last point asked, near this one (a loop's points
// one after the other): the search starts there and walks downhill, and gets the sample back
inline double arc_position(const Dental_arch& arch, const Occlusal_frame& frame, const Epick::Point_3& p,
                           std::size_t* hint = nullptr, double* lateral = nullptr)
{
  const std::vector<Epick::Point_3>& c = arch.curve;
  if(c.size() < 2)
    return 0.;
  const Epick::Point_3 q = p - frame.height(p) * frame.up;
  std::size_t best = 0;
  double d = std::numeric_limits<double>::infinity();
  bool found = hint && *hint < c.size();
  if(found)
  {
    // downhill from the hint, then a check that no sample within 4 mm is nearer
    best = *hint;
    d = CGAL::squared_distance(c[best], q);
    for(bool moved = true; moved;)
    {
      moved = false;
      for(std::size_t j : {best - 1, best + 1})
        if(j < c.size())
        {
          const double dj = CGAL::squared_distance(c[j], q);
          if(dj < d)
          {
            d = dj;
            best = j;
            moved = true;
          }
        }
    }
    const std::size_t window = 8;
    for(std::size_t i = best >= window ? best - window : 0; i < (std::min)(c.size(), best + window + 1); ++i)
      if(CGAL::squared_distance(c[i], q) < d)
      {
        found = false; // not a clear minimum: the whole search
        break;
      }
  }
  if(!found)
  {
    // every 8th sample, then the samples around the nearest of those (the curve is smooth)
    const std::size_t stride = 8;
    d = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < c.size(); i += stride)
    {
      const double di = CGAL::squared_distance(c[i], q);
      if(di < d)
      {
        d = di;
        best = i;
      }
    }
    const std::size_t from = best >= 2 * stride ? best - 2 * stride : 0, to = (std::min)(c.size(), best + 2 * stride + 1);
    for(std::size_t i = from; i < to; ++i)
    {
      const double di = CGAL::squared_distance(c[i], q);
      if(di < d)
      {
        d = di;
        best = i;
      }
    }
  }
  if(hint)
    *hint = best;
  // refine on the segment towards the nearer neighbour
  const std::size_t a = best == 0 ? 0 : (best + 1 == c.size() ? best - 1 : (CGAL::squared_distance(c[best - 1], q) <
                                                                           CGAL::squared_distance(c[best + 1], q)
                                                                       ? best - 1
                                                                       : best));
  const Epick::Vector_3 s = c[a + 1] - c[a];
  const double l2 = s.squared_length();
  const double u = l2 > 0 ? (std::max)(0., (std::min)(1., ((q - c[a]) * s) / l2)) : 0.;
  if(lateral)
    *lateral = std::sqrt(CGAL::squared_distance(q, c[a] + u * s));
  return arch.spacing * (double(a) + u);
}

// the normal curvature across the kept mesh's edge e (1/mm), positive on a concave edge, as the
// refinement's costs read it (edge_geometry.h); 0 on the border
inline double crease_curvature(const Gingiva_cut::Mesh& m, Gingiva_cut::Mesh::Edge_index e)
{
  typedef Gingiva_cut::Mesh Mesh;
  const Mesh::Halfedge_index h = m.halfedge(e), o = m.opposite(h);
  if(m.is_border(h) || m.is_border(o))
    return 0.;
  auto centroid = [&](Mesh::Face_index x) {
    const Mesh::Halfedge_index k = m.halfedge(x);
    return CGAL::centroid(m.point(m.source(k)), m.point(m.target(k)), m.point(m.target(m.next(k))));
  };
  const Mesh::Face_index f = m.face(h), g = m.face(o);
  return crease_curvature(CGAL::Polygon_mesh_processing::compute_face_normal(f, m),
                          CGAL::Polygon_mesh_processing::compute_face_normal(g, m), m.point(m.source(h)),
                          m.point(m.target(m.next(o))), centroid(f), centroid(g));
}

// the FDI number of the tooth next to `fdi` (11-48) at `position` (its own +-1: a central
// incisor's neighbour towards the midline is the other side's), 0 when out of range
inline int neighbour_fdi(int fdi, int position)
{
  const int quadrant = fdi / 10, own = fdi % 10;
  if(fdi < 11 || position < 1 || position > 8)
    return 0;
  if(own == 1 && position == 1)
    return 10 * (quadrant % 2 == 1 ? quadrant + 1 : quadrant - 1) + 1;
  return 10 * quadrant + position;
}

// a tooth's place along the arch among the 16 of its jaw (0: the patient's right third molar, 7
// and 8 the central incisors, 15 the left third molar), and back
inline int slot_of_fdi(int fdi) { return fdi / 10 == 1 || fdi / 10 == 4 ? 8 - fdi % 10 : 7 + fdi % 10; }
inline int fdi_of_slot(int slot, Jaw jaw) { return fdi_number(jaw, slot < 8, position_of_slot(slot)); }

// the FDI number of the one place between two teeth's of the same jaw (17 and 15: 16; 11 and 22:
// 21), 0 when there is none or more than one
inline int gap_position(int a, int b)
{
  if(!is_fdi_number(a) || !is_fdi_number(b) || (a / 10 <= 2) != (b / 10 <= 2))
    return 0;
  const int sa = slot_of_fdi(a), sb = slot_of_fdi(b);
  return std::abs(sa - sb) == 2 ? fdi_of_slot((sa + sb) / 2, a / 10 <= 2 ? Jaw::UPPER : Jaw::LOWER) : 0;
}

// a number for the new tooth n (fdi[n] == 0) between two consecutively numbered teeth (the teeth
// in arch order; an entry with a negative number is a region that is no tooth, such as one given
// back to the gingiva, and is skipped): one of the two sides' numbers is off by one, and the
// teeth of that side, from the neighbour up to the first free place (a missing tooth's, or a
// third molar's), move one place outwards, the new tooth taking the neighbour's place. The side is
// the one whose moved teeth's widths fit their new positions better (the sum of their squared
// deviations, in SD of the expected widths), and whose free place taken is not the stretch of a
// missing tooth: the arch between the last moved tooth and the next one that no region covers
// (g mm), explained before as the missing tooth (g against its expected width) and after as the
// space between two neighbours (g against 0, give or take the measurement). `begin`, `end`: each
// entry's extent along the arch, mm (NaN: unknown, as for the new ones). False when neither side
// can move (fdi unchanged).
inline bool number_new_tooth(std::vector<int>& fdi, std::size_t n, const std::vector<double>& begin,
                             const std::vector<double>& end, Jaw jaw, double scale, double crowding, double measurement)
{
  const std::size_t K = fdi.size();
  const std::size_t none = K;
  // the next tooth from i in direction dir (none at the end)
  const auto next_tooth = [&](std::size_t i, int dir) {
    for(std::size_t j = i; dir < 0 ? j-- > 0 : ++j < K;)
      if(fdi[j] >= 0)
        return j;
    return none;
  };
  if(n >= K || fdi[n] != 0)
    return false;
  const std::size_t p = next_tooth(n, -1), q = next_tooth(n, 1);
  if(p == none || q == none || !is_fdi_number(fdi[p]) || !is_fdi_number(fdi[q]))
    return false;
  const int before = slot_of_fdi(fdi[p]), after = slot_of_fdi(fdi[q]);
  if(std::abs(before - after) != 1)
    return false;
  const auto expected = [&](int slot) {
    return expected_crown_width(jaw, position_of_slot(slot), scale, crowding, measurement);
  };
  const auto z2 = [&](double w, int slot) {
    if(slot < 0 || slot > 15 || !std::isfinite(w))
      return 0.;
    const Expected_width e = expected(slot);
    return (w - e.mean) * (w - e.mean) / (e.sd * e.sd);
  };
  // the arch between teeth i and j that no entry between them covers, mm
  const auto uncovered = [&](std::size_t i, std::size_t j) {
    const double lo = (std::min)(end[i], end[j]), hi = (std::max)(begin[i], begin[j]);
    if(!(hi > lo))
      return 0.;
    std::vector<std::pair<double, double> > cover;
    for(std::size_t k = (std::min)(i, j) + 1; k < (std::max)(i, j); ++k)
      if(std::isfinite(begin[k]))
        cover.push_back({(std::max)(lo, begin[k]), (std::min)(hi, end[k])});
    std::sort(cover.begin(), cover.end());
    double free = hi - lo, reach = lo;
    for(const auto& c : cover)
      if(c.second > reach)
      {
        free -= c.second - (std::max)(reach, c.first);
        reach = c.second;
      }
    return (std::max)(0., free);
  };
  struct Move
  {
    bool possible = false;
    double cost = 0;
    std::vector<std::size_t> teeth;
  };
  // the side towards p (dir -1) or q (+1), whose slots run in sd
  const auto move = [&](int dir) {
    Move m;
    const int sd = dir < 0 ? before - after : after - before;
    std::size_t i = dir < 0 ? p : q;
    int slot = slot_of_fdi(fdi[i]);
    for(;;)
    {
      m.teeth.push_back(i);
      m.cost += z2(end[i] - begin[i], slot + sd) - z2(end[i] - begin[i], slot);
      const int next_slot = slot + sd;
      if(next_slot < 0 || next_slot > 15)
        return m; // past the arch's end: not possible
      const std::size_t j = next_tooth(i, dir);
      if(j == none || !is_fdi_number(fdi[j]) || slot_of_fdi(fdi[j]) != next_slot)
      {
        // the next slot is free: when a tooth lies beyond it, the stretch between the two was the
        // missing tooth's, and becomes the space between two neighbours
        if(j != none && is_fdi_number(fdi[j]) && std::isfinite(begin[i]) && std::isfinite(begin[j]))
        {
          const double g = uncovered(i, j);
          const Expected_width e = expected(next_slot);
          m.cost += g * g / (measurement * measurement) - (g - e.mean) * (g - e.mean) / (e.sd * e.sd);
        }
        break;
      }
      i = j;
      slot = next_slot;
    }
    m.possible = true;
    return m;
  };
  const Move low = move(-1), high = move(1);
  if(!low.possible && !high.possible)
    return false;
  const bool use_low = low.possible && (!high.possible || low.cost <= high.cost);
  const int sd = use_low ? before - after : after - before;
  fdi[n] = use_low ? fdi[p] : fdi[q];
  for(std::size_t t : (use_low ? low : high).teeth)
    fdi[t] = fdi_of_slot(slot_of_fdi(fdi[t]) + sd, jaw);
  return true;
}

// the checks; `labels` by kept face (0 gingiva, t + 1 tooth t), `loops` per tooth its boundary
// loops on the kept mesh. `measures` (optional) gets what was measured per tooth. At most one
// action per tooth; the actions are independent of each other (no tooth is in two).
inline std::vector<Review_action>
review_teeth(const Gingiva_cut::Mesh& m, const std::vector<int>& labels, const Occlusal_frame& frame,
             const Dental_arch& arch, const std::vector<Reviewed_tooth>& teeth,
             const std::vector<const std::vector<std::vector<Epick::Point_3> >*>& loops,
             const Tooth_review_options& o, std::vector<Region_measure>* measures = nullptr)
{
  typedef Gingiva_cut::Mesh Mesh;
  const std::size_t K = teeth.size();
  std::vector<Region_measure> r(K);
  std::vector<Review_action> actions;
  if(K == 0 || arch.curve.size() < 2)
    return actions;
  // extents along the arch and margins, from the boundary loops
  for(std::size_t t = 0; t < K; ++t)
  {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, h = 0;
    std::size_t n = 0;
    for(const auto& loop : *loops[t])
    {
      std::size_t hint = std::size_t(-1); // the first point of each loop searched in full
      for(const Epick::Point_3& p : loop)
      {
        const double s = arc_position(arch, frame, p, &hint);
        lo = (std::min)(lo, s);
        hi = (std::max)(hi, s);
        h += frame.height(p);
        ++n;
      }
    }
    if(n == 0)
      continue;
    r[t].present = true;
    r[t].begin = lo;
    r[t].end = hi;
    r[t].margin = h / double(n);
    const int position = teeth[t].fdi % 10;
    if(position >= 1 && position <= 8)
    {
      const Expected_width w =
          expected_crown_width(arch.jaw, position, arch.tooth_scale, arch.anterior_crowding, o.width_measurement);
      r[t].expected = w.mean;
      r[t].spread = w.sd;
    }
  }
  // the teeth in arch order (by the centroid of their seeds)
  std::vector<double> seed_arc(K, 0.);
  for(std::size_t t = 0; t < K; ++t)
  {
    Epick::Vector_3 c(0, 0, 0);
    for(std::size_t s : *teeth[t].seeds)
      c = c + (m.point(Mesh::Vertex_index(Mesh::size_type(s))) - CGAL::ORIGIN);
    if(!teeth[t].seeds->empty())
      seed_arc[t] = arc_position(arch, frame, CGAL::ORIGIN + c / double(teeth[t].seeds->size()));
  }
  std::vector<std::size_t> order;
  for(std::size_t t = 0; t < K; ++t)
    if(r[t].present)
      order.push_back(t);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return seed_arc[a] < seed_arc[b]; });
  // per face: area and height of its centroid
  std::vector<double> face_area(m.number_of_faces(), 0.), face_height(m.number_of_faces(), 0.);
  // (the teeth's faces only: the gingiva's are not read)
  std::vector<Mesh::Face_index> tooth_faces;
  for(Mesh::Face_index f : m.faces())
  {
    if(labels[f] <= 0 || std::size_t(labels[f]) > K)
      continue;
    tooth_faces.push_back(f);
    const Mesh::Halfedge_index h = m.halfedge(f);
    const Epick::Point_3 &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
    face_area[f] = std::sqrt(CGAL::squared_area(a, b, c));
    face_height[f] = frame.height(CGAL::centroid(a, b, c));
    r[std::size_t(labels[f] - 1)].area += face_area[f];
  }
  // an action on tooth t's region, with its width and deviation
  const auto region_action = [&](Review_action::Kind kind, std::size_t t) {
    Review_action a;
    a.kind = kind;
    a.tooth = t;
    a.width = r[t].end - r[t].begin;
    a.deviation = r[t].deviation();
    return a;
  };
  std::vector<char> busy(K, 0);
  // a new tooth's FDI number, 0 when another tooth has it
  const auto unless_taken = [&](int fdi) {
    for(const Reviewed_tooth& other : teeth)
      if(other.fdi == fdi)
        return 0;
    return fdi;
  };
  // per tooth: its highest face centroid, and its area below its neighbours' mean margin (below)
  std::vector<double> top_height(K, -std::numeric_limits<double>::infinity()), below_area(K, 0.);
  // per tooth: the mean margin of its neighbours along the arch (its own when it has none)
  std::vector<double> reference(K, 0.);
  for(std::size_t i = 0; i < order.size(); ++i)
  {
    const std::size_t t = order[i];
    double ref = 0;
    int n = 0;
    if(i > 0)
    {
      ref += r[order[i - 1]].margin;
      ++n;
    }
    if(i + 1 < order.size())
    {
      ref += r[order[i + 1]].margin;
      ++n;
    }
    reference[t] = n > 0 ? ref / n : r[t].margin;
  }
  for(Mesh::Face_index f : tooth_faces)
  {
    const std::size_t t = std::size_t(labels[f] - 1);
    top_height[t] = (std::max)(top_height[t], face_height[f]);
    if(face_height[f] < reference[t])
      below_area[t] += face_area[f];
  }
  // no crown: most of the area below the neighbours' margins, and the highest point hardly above
  // them (a tooth with no neighbour has nothing to be compared with)
  for(std::size_t t : order)
  {
    if(order.size() < 2 || !(r[t].area > 0))
      continue;
    const double ref = reference[t], top = top_height[t];
    const double share = below_area[t] / r[t].area;
    if(share > o.below_share && top < ref + o.minimum_crown_height)
    {
      Review_action a = region_action(Review_action::TO_GINGIVA, t);
      a.below = share;
      char text[200];
      std::snprintf(text, sizeof(text), "tooth %d (label %zu): %.0f %% of its %.1f mm^2 below its neighbours' margins "
                    "(%.1f mm): no crown, back to the gingiva", teeth[t].fdi, t + 1, 100. * share, r[t].area, ref);
      a.description = text;
      actions.push_back(a);
      busy[t] = 1;
    }
  }
  // the edges between regions and inside regions, with their curvature across
  std::vector<double> shared_length(K, 0.), shared_curvature(K, 0.); // by the first of a pair in `order`
  std::vector<std::size_t> rank(K, K);
  for(std::size_t i = 0; i < order.size(); ++i)
    rank[order[i]] = i;
  std::vector<std::size_t> wide;
  for(std::size_t t : order)
    if(!busy[t] && r[t].spread > 0 && r[t].deviation() > o.split_deviation)
      wide.push_back(t);
  std::vector<std::vector<std::size_t> > wide_edges(K);
  std::vector<char> is_wide(K, 0);
  for(std::size_t t : wide)
    is_wide[t] = 1;
  // each edge of the teeth's faces once: from the face with the lower index, or the only one
  for(Mesh::Face_index f : tooth_faces)
    for(Mesh::Halfedge_index h : CGAL::halfedges_around_face(m.halfedge(f), m))
    {
      const Mesh::Halfedge_index g = m.opposite(h);
      if(m.is_border(g))
        continue;
      const int a = labels[f], b = labels[m.face(g)];
      if(b > 0 && std::size_t(b) <= K && m.face(g) < f)
        continue; // seen from g's face
      const Mesh::Edge_index e = m.edge(h);
      if(a == b)
      {
        if(is_wide[std::size_t(a - 1)])
          wide_edges[std::size_t(a - 1)].push_back(std::size_t(e));
        continue;
      }
      if(b <= 0 || std::size_t(b) > K)
        continue;
      const std::size_t ta = std::size_t(a - 1), tb = std::size_t(b - 1);
      if(rank[ta] == K || rank[tb] == K || (rank[ta] + 1 != rank[tb] && rank[tb] + 1 != rank[ta]))
        continue;
      const std::size_t first = rank[ta] < rank[tb] ? ta : tb;
      const double l = std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
      shared_length[first] += l;
      shared_curvature[first] += l * crease_curvature(m, e);
    }
  // merges: neighbours with no concave crease between them, each too narrow, together one tooth
  for(std::size_t i = 0; i + 1 < order.size(); ++i)
  {
    const std::size_t t = order[i], u = order[i + 1];
    if(busy[t] || busy[u] || r[t].spread <= 0 || r[u].spread <= 0 || shared_length[t] < o.minimum_shared_length)
      continue;
    const double crease = shared_curvature[t] / shared_length[t];
    if(crease > 0. || r[t].deviation() > -o.merge_deviation || r[u].deviation() > -o.merge_deviation)
      continue;
    const double width = (std::max)(r[t].end, r[u].end) - (std::min)(r[t].begin, r[u].begin);
    // as wide as one tooth of either position
    const double zt = (width - r[t].expected) / r[t].spread, zu = (width - r[u].expected) / r[u].spread;
    const double z = std::abs(zt) <= std::abs(zu) ? zt : zu;
    if(std::abs(z) > o.fit_deviation)
      continue;
    Review_action a;
    a.kind = Review_action::MERGE;
    a.tooth = r[t].area >= r[u].area ? t : u;
    a.other = a.tooth == t ? u : t;
    a.width = width;
    a.deviation = z;
    a.crease = crease;
    char text[240];
    std::snprintf(text, sizeof(text), "teeth %d and %d (labels %zu, %zu): %.1f and %.1f mm wide (%.1f and %.1f SD), no "
                  "concave crease between them (%.2f /mm), together %.1f mm (%.1f SD): merged",
                  teeth[t].fdi, teeth[u].fdi, t + 1, u + 1, r[t].end - r[t].begin, r[u].end - r[u].begin,
                  r[t].deviation(), r[u].deviation(), crease, width, z);
    a.description = text;
    actions.push_back(a);
    busy[t] = busy[u] = 1;
  }
  // splits: a region too wide, at the most concave cross-section that leaves two parts each the
  // width of a tooth (the kept one of its position, the other of the next position on its side),
  // when the other part has a crown (as above)
  for(std::size_t t : wide)
  {
    if(busy[t] || wide_edges[t].empty())
      continue;
    const int position = teeth[t].fdi % 10;
    const double step = 0.5;
    const std::size_t bins = std::size_t(std::ceil((r[t].end - r[t].begin) / step)) + 1;
    // cutting at x: the new part's side (the one without the seeds) and position (the next one
    // away from the midline when it lies farther from it), and both parts' deviations
    struct Parts
    {
      int side = 1, position = 0;
      double keep_z = 0, new_z = 0;
      bool fit = false; // both parts of a tooth's width
    };
    const auto parts_at = [&](double x) {
      Parts c;
      c.side = seed_arc[t] < x ? 1 : -1;
      const double keep = c.side > 0 ? x - r[t].begin : r[t].end - x, far = c.side > 0 ? r[t].end - x : x - r[t].begin;
      const double far_mid = x + c.side * far / 2, keep_mid = x - c.side * keep / 2;
      const bool outwards = std::abs(far_mid - arch.midline_position) > std::abs(keep_mid - arch.midline_position);
      c.position = outwards ? position + 1 : (std::max)(1, position - 1);
      if(c.position > 8)
        return c;
      const Expected_width w =
          expected_crown_width(arch.jaw, c.position, arch.tooth_scale, arch.anterior_crowding, o.width_measurement);
      c.keep_z = (keep - r[t].expected) / r[t].spread;
      c.new_z = (far - w.mean) / w.sd;
      c.fit = std::abs(c.keep_z) <= o.fit_deviation && std::abs(c.new_z) <= o.fit_deviation;
      return c;
    };
    // no cross-section leaves two parts of a tooth's width (the widths alone): nothing else is measured
    bool any = false;
    for(std::size_t b = 0; b < bins && !any; ++b)
      any = parts_at(r[t].begin + double(b) * step).fit;
    if(!any)
      continue;
    // the arc length of the region's vertices (each searched from the last one's sample)
    std::unordered_map<std::size_t, double> vertex_arc;
    std::size_t hint = std::size_t(-1);
    for(Mesh::Face_index f : tooth_faces)
      if(labels[f] == int(t) + 1)
        for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
          if(vertex_arc.find(std::size_t(v)) == vertex_arc.end())
            vertex_arc[std::size_t(v)] = arc_position(arch, frame, m.point(v), &hint);
    std::vector<double> length(bins, 0.), curvature(bins, 0.);
    for(std::size_t ei : wide_edges[t])
    {
      const Mesh::Edge_index e(static_cast<Mesh::size_type>(ei));
      const Mesh::Halfedge_index h = m.halfedge(e);
      double s0 = vertex_arc[std::size_t(m.source(h))], s1 = vertex_arc[std::size_t(m.target(h))];
      if(s0 > s1)
        std::swap(s0, s1);
      const double l = std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
      const double k = crease_curvature(m, e);
      // the cross-sections it crosses: begin + b * step in (s0, s1]
      const double first = std::floor((s0 - r[t].begin) / step) + 1, last = std::floor((s1 - r[t].begin) / step);
      for(double b = (std::max)(0., first); b <= last && b < double(bins); b += 1.)
      {
        length[std::size_t(b)] += l;
        curvature[std::size_t(b)] += l * k;
      }
    }
    // the region's faces: arc length (of their corners' mean), height, area
    std::vector<std::array<double, 3> > faces_of;
    for(Mesh::Face_index f : tooth_faces)
      if(labels[f] == int(t) + 1)
      {
        double a = 0;
        for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
          a += vertex_arc[std::size_t(v)];
        faces_of.push_back({a / 3., face_height[f], face_area[f]});
      }
    double best = 0;
    std::size_t at = bins;
    Parts chosen;
    for(std::size_t b = 0; b < bins; ++b)
    {
      if(length[b] <= 0)
        continue;
      const double x = r[t].begin + double(b) * step, k = curvature[b] / length[b];
      if(!(k > best))
        continue;
      const Parts c = parts_at(x);
      if(!c.fit)
        continue;
      // the new part's crown
      double area = 0, below = 0, top = -std::numeric_limits<double>::infinity();
      for(const auto& fa : faces_of)
        if(c.side > 0 ? fa[0] > x : fa[0] < x)
        {
          area += fa[2];
          top = (std::max)(top, fa[1]);
          if(fa[1] < reference[t])
            below += fa[2];
        }
      if(!(area > 0) || below > o.below_share * area || top < reference[t] + o.minimum_crown_height)
        continue;
      best = k;
      at = b;
      chosen = c;
    }
    if(at == bins)
      continue;
    Review_action a = region_action(Review_action::SPLIT, t);
    a.split_at = r[t].begin + double(at) * step;
    a.far_side = chosen.side;
    a.crease = best;
    for(const auto& va : vertex_arc)
      if(a.far_side > 0 ? va.second > a.split_at : va.second < a.split_at)
        a.new_part.push_back(va.first);
    std::sort(a.new_part.begin(), a.new_part.end());
    a.new_fdi = unless_taken(neighbour_fdi(teeth[t].fdi, chosen.position));
    char text[300];
    std::snprintf(text, sizeof(text), "tooth %d (label %zu): %.1f mm wide along the arch (%.1f SD over %.1f mm), a "
                  "concave crease across it (%.2f /mm) at %.1f mm leaves parts of %.1f and %.1f SD of their positions' widths: split",
                  teeth[t].fdi, t + 1, a.width, r[t].deviation(), r[t].expected, best, a.split_at, chosen.keep_z, chosen.new_z);
    a.description = text;
    actions.push_back(a);
    busy[t] = 1;
  }
  // a crown left in the gingiva: between two neighbouring regions, a stretch of the arch that
  // neither covers, whose gingiva near the arch (within a crown's half width of the curve) stands a
  // crown's height above both neighbours' margins, and at least `crown_share` of the lower
  // neighbour's height above them. No width is asked of the stretch: the neighbours' regions
  // spread over a missed crown's flanks (on the 62 real scans the stretches over missed crowns are
  // 1.6 to 5.2 mm long), and an empty stretch's gum stands lower (a healed ridge where a tooth is
  // missing, 0.01-0.44 of its neighbours' height; a missed crown 0.67-0.94)
  struct Gap
  {
    double begin, end; // arc lengths, mm
    std::size_t t, u;  // the teeth before and after it
  };
  std::vector<Gap> gaps;
  for(std::size_t i = 0; i + 1 < order.size(); ++i)
  {
    const std::size_t t = order[i], u = order[i + 1];
    if(r[u].begin > r[t].end)
      gaps.push_back({r[t].end, r[u].begin, t, u});
  }
  if(!gaps.empty())
  {
    // the highest gingiva vertex of each gap
    std::vector<double> best(gaps.size(), -std::numeric_limits<double>::infinity());
    std::vector<std::size_t> best_vertex(gaps.size(), 0);
    std::size_t hint = std::size_t(-1);
    std::vector<char> seen(m.number_of_vertices(), 0);
    for(Mesh::Face_index f : m.faces())
    {
      if(labels[f] != 0)
        continue;
      for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
      {
        if(seen[std::size_t(v)])
          continue;
        seen[std::size_t(v)] = 1;
        const double h = frame.height(m.point(v));
        double lateral = 0;
        const double s = arc_position(arch, frame, m.point(v), &hint, &lateral);
        if(lateral > o.crown_half_width)
          continue;
        for(std::size_t g = 0; g < gaps.size(); ++g)
          if(s > gaps[g].begin && s < gaps[g].end && h > best[g])
          {
            best[g] = h;
            best_vertex[g] = std::size_t(v);
          }
      }
    }
    for(std::size_t g = 0; g < gaps.size(); ++g)
    {
      const std::size_t t = gaps[g].t, u = gaps[g].u;
      const double ref = (std::max)(r[t].margin, r[u].margin);
      const double neighbours = (std::min)(top_height[t], top_height[u]) - ref;
      if(!(best[g] >= ref + o.minimum_crown_height) || !(best[g] - ref >= o.crown_share * neighbours))
        continue;
      Review_action a;
      a.kind = Review_action::NEW_TOOTH;
      a.tooth = t;
      a.other = u;
      a.crown_top = best_vertex[g];
      a.width = gaps[g].end - gaps[g].begin;
      a.crown_height = best[g] - ref;
      a.new_fdi = unless_taken(gap_position(teeth[t].fdi, teeth[u].fdi));
      char text[300];
      std::snprintf(text, sizeof(text), "between teeth %d and %d (labels %zu, %zu): %.1f mm of the arch without a tooth, "
                    "whose gingiva stands %.1f mm above their margins: a crown, a new tooth (%d)",
                    teeth[t].fdi, teeth[u].fdi, t + 1, u + 1, a.width, a.crown_height, a.new_fdi);
      a.description = text;
      actions.push_back(a);
    }
  }
  if(measures)
    *measures = r;
  return actions;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_REVIEW_H
