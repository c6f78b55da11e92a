// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_EVALUATION_H
#define CGAL_DENTAL_SEGMENTATION_EVALUATION_H

/// \file evaluation.h
/// Scores of a per-face tooth labelling against a ground truth on the same mesh.

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/internal/hungarian.h>
#include <CGAL/Dental_segmentation/internal/tooth_detection_core.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationEvaluation
  \brief The scores of one ground-truth tooth.
*/
struct Tooth_score
{
  int ground_truth_label = 0;    ///< its label in the ground truth
  int predicted_label = 0;       ///< the predicted tooth matched to it, 0 when none
  double iou = 0;                ///< area intersection over union with the match (0 when none)
  double dice = 0;               ///< area F1 (Dice) with the match (0 when none)
  bool found = false;            ///< `iou >= 0.5`
  /// symmetric mean distance between the two boundary curves in mm (found teeth only, else NaN)
  double boundary_error = std::numeric_limits<double>::quiet_NaN();
  /// distance of the area centroids over the tooth's size (RMS radius); 5 when not found
  double centroid_error = 5;
  double area = 0;               ///< ground-truth tooth area, mm²
};

/*!
  \ingroup PkgDentalSegmentationEvaluation
  \brief The scores of a labelling against a ground truth.

  All areas are face areas, so a dense patch of small faces counts as much as the same surface
  meshed coarsely. Predicted and ground-truth teeth are matched one to one by the Hungarian
  method on their IoU.
*/
struct Segmentation_scores
{
  std::size_t ground_truth_teeth = 0; ///< teeth in the ground truth
  std::size_t predicted_teeth = 0;    ///< teeth in the prediction
  std::size_t found = 0;              ///< ground-truth teeth matched with IoU >= 0.5
  std::size_t missed = 0;             ///< ground-truth teeth not found
  std::size_t spurious = 0;           ///< predicted teeth matched to no found tooth
  /// tooth-versus-gingiva area F1: what the 3DTeethSeg22 evaluation code computes as TSA
  double tsa_binary = 0;
  double mean_iou = 0;                ///< mean IoU over ground-truth teeth (0 for missed ones)
  double instance_f1 = 0;             ///< mean Dice over ground-truth teeth (0 for missed ones)
  /// mean boundary error in mm over found teeth (NaN when no tooth is found)
  double boundary_error = std::numeric_limits<double>::quiet_NaN();
  /// challenge-style localisation term: exp(-mean centroid error), missed teeth count 5
  double exp_minus_tla = 0;
  std::vector<Tooth_score> teeth;     ///< per ground-truth tooth, by increasing label
};

namespace internal {

struct Eval_mesh
{
  std::vector<double> area;
  std::vector<std::array<double, 3> > centroid;
  // edges between two faces: (face a, face b, endpoints p, q)
  struct Edge { std::size_t a, b; std::array<double, 3> p, q; };
  std::vector<Edge> inner_edges;
};

inline Eval_mesh make_eval_mesh(const IO::Triangle_soup& soup)
{
  Eval_mesh m;
  const std::size_t nf = soup.triangles.size();
  m.area.resize(nf);
  m.centroid.resize(nf);
  // weld by position so that unwelded scans still have adjacency
  const std::vector<std::size_t> id = IO::internal::weld_by_position(soup.points);
  // each face's edges (welded ends, smaller first), grouped by their smaller end (a counting
  // sort: a point has a few edges), then by the other end; the faces of an edge in order
  std::vector<std::size_t> first(soup.points.size() + 1, 0);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& t = soup.triangles[f];
    const auto& a = soup.points[t[0]];
    const auto& b = soup.points[t[1]];
    const auto& c = soup.points[t[2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    m.area[f] = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(int k = 0; k < 3; ++k)
      m.centroid[f][k] = (a[k] + b[k] + c[k]) / 3.;
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t i0 = id[t[k]], i1 = id[t[(k + 1) % 3]];
      if(i0 != i1)
        ++first[std::min(i0, i1) + 1];
    }
  }
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    first[i + 1] += first[i];
  std::vector<std::pair<std::size_t, std::size_t> > other_end_and_face(first.back()); // in face order per group
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for(std::size_t f = 0; f < nf; ++f)
      for(int k = 0; k < 3; ++k)
      {
        std::size_t i0 = id[soup.triangles[f][k]], i1 = id[soup.triangles[f][(k + 1) % 3]];
        if(i0 == i1)
          continue;
        if(i0 > i1)
          std::swap(i0, i1);
        other_end_and_face[fill[i0]++] = {i1, f};
      }
  }
  for(std::size_t i0 = 0; i0 < soup.points.size(); ++i0)
  {
    const auto b = other_end_and_face.begin() + long(first[i0]), e = other_end_and_face.begin() + long(first[i0 + 1]);
    std::sort(b, e);
    for(auto x = b; x != e;)
    {
      auto y = x;
      while(y != e && y->first == x->first)
        ++y;
      for(auto u = x; u != y; ++u)
        for(auto w = u + 1; w != y; ++w)
          m.inner_edges.push_back({u->second, w->second, soup.points[i0], soup.points[x->first]});
      x = y;
    }
  }
  // deterministic order
  std::stable_sort(m.inner_edges.begin(), m.inner_edges.end(),
            [](const Eval_mesh::Edge& x, const Eval_mesh::Edge& y) {
              return x.a != y.a ? x.a < y.a : x.b < y.b;
            });
  return m;
}

typedef std::array<std::array<double, 3>, 2> Segment;

inline double point_segment_distance(const std::array<double, 3>& p, const Segment& s)
{
  double d[3], w[3];
  for(int k = 0; k < 3; ++k)
  {
    d[k] = s[1][k] - s[0][k];
    w[k] = p[k] - s[0][k];
  }
  const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double t = dd > 0 ? (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / dd : 0.;
  t = std::max(0., std::min(1., t));
  double r = 0;
  for(int k = 0; k < 3; ++k)
    r += (w[k] - t * d[k]) * (w[k] - t * d[k]);
  return std::sqrt(r);
}

// mean distance from curve A to curve B, length-weighted (Simpson rule on each segment). The
// distance from a point to B is the smallest point_segment_distance() to its segments: on a long B,
// CGAL's AABB tree finds the nearest segment, and the minimum is taken over the segments whose
// boxes meet the ball just larger than that distance, so that it is the same number (a B of fewer
// than `tree_from` segments is searched whole).
inline double mean_curve_distance(const std::vector<Segment>& A, const std::vector<Segment>& B,
                                  std::size_t tree_from = 32)
{
  typedef CGAL::Simple_cartesian<double> K;
  typedef std::vector<K::Segment_3>::const_iterator Iterator;
  typedef CGAL::AABB_segment_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
  std::vector<K::Segment_3> segments;
  std::unique_ptr<Tree> tree;
  if(B.size() >= tree_from)
  {
    for(const Segment& s : B)
      segments.emplace_back(K::Point_3(s[0][0], s[0][1], s[0][2]), K::Point_3(s[1][0], s[1][1], s[1][2]));
    tree.reset(new Tree(segments.begin(), segments.end()));
    tree->accelerate_distance_queries();
  }
  std::vector<Tree::Primitive_id> near;
  auto dist = [&](const std::array<double, 3>& p) {
    double best = std::numeric_limits<double>::infinity();
    if(!tree)
    {
      for(const Segment& s : B)
        best = std::min(best, point_segment_distance(p, s));
      return best;
    }
    const K::Point_3 q(p[0], p[1], p[2]);
    const double r = std::sqrt(tree->squared_distance(q)) * (1. + 1e-9) + 1e-12;
    near.clear();
    tree->all_intersected_primitives(CGAL::Bbox_3(p[0] - r, p[1] - r, p[2] - r, p[0] + r, p[1] + r, p[2] + r),
                                     std::back_inserter(near));
    for(const Iterator& it : near)
      best = std::min(best, point_segment_distance(p, B[std::size_t(it - segments.begin())]));
    return best;
  };
  double sum = 0, length = 0;
  for(const Segment& s : A)
  {
    std::array<double, 3> mid;
    double l2 = 0;
    for(int k = 0; k < 3; ++k)
    {
      mid[k] = 0.5 * (s[0][k] + s[1][k]);
      l2 += (s[1][k] - s[0][k]) * (s[1][k] - s[0][k]);
    }
    const double l = std::sqrt(l2);
    sum += l * (dist(s[0]) + 4. * dist(mid) + dist(s[1])) / 6.;
    length += l;
  }
  return length > 0 ? sum / length : std::numeric_limits<double>::quiet_NaN();
}

// each label's boundary, the edges between its faces and other faces, for every label in one pass
inline std::map<int, std::vector<Segment> > boundaries_by_label(const Eval_mesh& m, const std::vector<int>& labels)
{
  std::map<int, std::vector<Segment> > out;
  for(const auto& e : m.inner_edges)
    if(labels[e.a] != labels[e.b])
    {
      out[labels[e.a]].push_back({{e.p, e.q}});
      out[labels[e.b]].push_back({{e.p, e.q}});
    }
  return out;
}

} // namespace internal

/*!
  \ingroup PkgDentalSegmentationEvaluation
  \brief scores the per-face labels `predicted` against `ground_truth` on the faces of `mesh`.

  Labels are 0 for the gingiva and any positive integer for a tooth; the numbers themselves do
  not matter, teeth are matched. The boundary of a tooth is the set of mesh edges between its
  faces and other faces (points at equal positions are welded first, so unwelded scans work).

  \throws Parameter_error when a label vector does not have one entry per face.
*/
inline Segmentation_scores evaluate_segmentation(const IO::Triangle_soup& mesh,
                                                 const std::vector<int>& ground_truth,
                                                 const std::vector<int>& predicted)
{
  const std::size_t nf = mesh.triangles.size();
  if(ground_truth.size() != nf || predicted.size() != nf)
    throw Parameter_error("evaluate_segmentation(): " + std::to_string(ground_truth.size()) +
                          " ground-truth and " + std::to_string(predicted.size()) + " predicted labels for " +
                          std::to_string(nf) + " faces");
  const internal::Eval_mesh m = internal::make_eval_mesh(mesh);
  Segmentation_scores s;

  // binary tooth / gingiva F1
  double tp = 0, fp = 0, fn = 0;
  std::map<int, std::size_t> gt_index, pr_index;
  for(std::size_t f = 0; f < nf; ++f)
  {
    const bool g = ground_truth[f] > 0, p = predicted[f] > 0;
    tp += (g && p) ? m.area[f] : 0.;
    fp += (!g && p) ? m.area[f] : 0.;
    fn += (g && !p) ? m.area[f] : 0.;
    if(g)
      gt_index.emplace(ground_truth[f], 0);
    if(p)
      pr_index.emplace(predicted[f], 0);
  }
  s.tsa_binary = (tp + fp + fn) > 0 ? 2. * tp / (2. * tp + fp + fn) : 1.;
  std::vector<int> gt_labels, pr_labels;
  for(auto& kv : gt_index)
  {
    kv.second = gt_labels.size();
    gt_labels.push_back(kv.first);
  }
  for(auto& kv : pr_index)
  {
    kv.second = pr_labels.size();
    pr_labels.push_back(kv.first);
  }
  const std::size_t ng = gt_labels.size(), np = pr_labels.size();
  s.ground_truth_teeth = ng;
  s.predicted_teeth = np;

  // areas, intersections, centroids
  std::vector<double> ga(ng, 0.), pa(np, 0.);
  std::vector<std::vector<double> > inter(ng, std::vector<double>(np, 0.));
  std::vector<std::array<double, 3> > gc(ng, {{0, 0, 0}}), pc(np, {{0, 0, 0}});
  for(std::size_t f = 0; f < nf; ++f)
  {
    const double a = m.area[f];
    std::size_t gi = ng, pi = np;
    if(ground_truth[f] > 0)
    {
      gi = gt_index[ground_truth[f]];
      ga[gi] += a;
      for(int k = 0; k < 3; ++k)
        gc[gi][k] += a * m.centroid[f][k];
    }
    if(predicted[f] > 0)
    {
      pi = pr_index[predicted[f]];
      pa[pi] += a;
      for(int k = 0; k < 3; ++k)
        pc[pi][k] += a * m.centroid[f][k];
    }
    if(gi < ng && pi < np)
      inter[gi][pi] += a;
  }
  for(std::size_t i = 0; i < ng; ++i)
    for(int k = 0; k < 3; ++k)
      gc[i][k] /= ga[i] > 0 ? ga[i] : 1.;
  for(std::size_t j = 0; j < np; ++j)
    for(int k = 0; k < 3; ++k)
      pc[j][k] /= pa[j] > 0 ? pa[j] : 1.;
  // tooth size: area-weighted RMS distance of face centroids to the tooth centroid
  std::vector<double> size(ng, 0.);
  for(std::size_t f = 0; f < nf; ++f)
    if(ground_truth[f] > 0)
    {
      const std::size_t gi = gt_index[ground_truth[f]];
      double d2 = 0;
      for(int k = 0; k < 3; ++k)
        d2 += (m.centroid[f][k] - gc[gi][k]) * (m.centroid[f][k] - gc[gi][k]);
      size[gi] += m.area[f] * d2;
    }

  std::vector<std::vector<double> > cost(ng, std::vector<double>(np, 0.));
  std::vector<std::vector<double> > iou(ng, std::vector<double>(np, 0.));
  for(std::size_t i = 0; i < ng; ++i)
    for(std::size_t j = 0; j < np; ++j)
    {
      const double u = ga[i] + pa[j] - inter[i][j];
      iou[i][j] = u > 0 ? inter[i][j] / u : 0.;
      cost[i][j] = -iou[i][j];
    }
  const std::vector<int> match = internal::hungarian_assignment(cost);

  double sum_iou = 0, sum_dice = 0, sum_boundary = 0, sum_centroid = 0;
  std::vector<bool> pred_used(np, false);
  const auto ground_truth_boundaries = internal::boundaries_by_label(m, ground_truth);
  const auto predicted_boundaries = internal::boundaries_by_label(m, predicted);
  const std::vector<internal::Segment> no_boundary;
  const auto boundary_of = [&](const std::map<int, std::vector<internal::Segment> >& b, int label) -> const std::vector<internal::Segment>& {
    const auto it = b.find(label);
    return it == b.end() ? no_boundary : it->second;
  };
  for(std::size_t i = 0; i < ng; ++i)
  {
    Tooth_score t;
    t.ground_truth_label = gt_labels[i];
    t.area = ga[i];
    const int j = (i < match.size()) ? match[i] : -1;
    if(j >= 0 && inter[i][static_cast<std::size_t>(j)] > 0)
    {
      const std::size_t jj = static_cast<std::size_t>(j);
      t.predicted_label = pr_labels[jj];
      t.iou = iou[i][jj];
      t.dice = 2. * inter[i][jj] / (ga[i] + pa[jj]);
      t.found = t.iou >= 0.5;
    }
    if(t.found)
    {
      const std::size_t jj = static_cast<std::size_t>(j);
      pred_used[jj] = true;
      const std::vector<internal::Segment>& gb = boundary_of(ground_truth_boundaries, t.ground_truth_label);
      const std::vector<internal::Segment>& pb = boundary_of(predicted_boundaries, t.predicted_label);
      if(!gb.empty() && !pb.empty())
        t.boundary_error = 0.5 * (internal::mean_curve_distance(gb, pb) + internal::mean_curve_distance(pb, gb));
      else
        t.boundary_error = 0;
      const double rms = std::sqrt(size[i] / (ga[i] > 0 ? ga[i] : 1.));
      double d2 = 0;
      for(int k = 0; k < 3; ++k)
        d2 += (gc[i][k] - pc[jj][k]) * (gc[i][k] - pc[jj][k]);
      t.centroid_error = rms > 0 ? std::sqrt(d2) / rms : 0.;
      ++s.found;
      sum_boundary += t.boundary_error;
    }
    sum_iou += t.iou;
    sum_dice += t.dice;
    sum_centroid += t.centroid_error;
    s.teeth.push_back(t);
  }
  s.missed = ng - s.found;
  s.spurious = static_cast<std::size_t>(std::count(pred_used.begin(), pred_used.end(), false));
  if(ng > 0)
  {
    s.mean_iou = sum_iou / ng;
    s.instance_f1 = sum_dice / ng;
    s.exp_minus_tla = std::exp(-sum_centroid / ng);
  }
  else
  {
    // no tooth in the ground truth: perfect when none is predicted
    s.mean_iou = s.instance_f1 = s.exp_minus_tla = np == 0 ? 1. : 0.;
  }
  if(s.found > 0)
    s.boundary_error = sum_boundary / s.found;
  return s;
}


/*!
  \ingroup PkgDentalSegmentationEvaluation
  \brief The scores of per-tooth constraint groups (seeds) against ground-truth face labels.

  A seed vertex is *inside* tooth `k` when all its faces have label `k`, *on the gingiva* when all
  have label 0, and on a boundary otherwise. Each group is assigned to the ground-truth tooth
  holding most of its vertices (a vertex on a boundary counts for every tooth it touches), or
  to the gingiva when most of its vertices are there. A group *covers* a tooth when at least 10 %
  of its vertices (and 3) are inside it.
*/
struct Seed_scores
{
  std::size_t ground_truth_teeth = 0; ///< teeth in the ground truth
  std::size_t groups = 0;             ///< groups given
  std::size_t correct = 0;            ///< ground-truth teeth with exactly one group, which covers no other tooth
  std::size_t lost = 0;               ///< ground-truth teeth with no group
  std::size_t split = 0;              ///< ground-truth teeth with two or more groups
  std::size_t merged = 0;             ///< groups that cover two or more teeth
  std::size_t spurious = 0;           ///< groups assigned to the gingiva
  std::size_t seed_vertices = 0;      ///< constrained vertices, all groups
  std::size_t in_own_tooth = 0;       ///< of them, inside (or on the boundary of) their group's tooth
  std::size_t on_gingiva = 0;         ///< of them, with only gingiva faces
  std::size_t fdi_checked = 0;        ///< groups whose tooth has a known FDI number
  std::size_t fdi_correct = 0;        ///< of them, with that number
  /// per group: the ground-truth label it is assigned to (0 = gingiva)
  std::vector<int> group_label;
  /// per group: its seed vertices with only gingiva faces (their sum is `on_gingiva`)
  std::vector<std::size_t> group_on_gingiva;
  /// the share of seed vertices inside their own tooth (1 when there are none)
  double precision() const { return seed_vertices == 0 ? 1. : double(in_own_tooth) / double(seed_vertices); }
  /// adds the counts of `other` (the scores of another scan) to these; `group_label` and
  /// `group_on_gingiva` are left as they are
  Seed_scores& operator+=(const Seed_scores& other)
  {
    ground_truth_teeth += other.ground_truth_teeth;
    groups += other.groups;
    correct += other.correct;
    lost += other.lost;
    split += other.split;
    merged += other.merged;
    spurious += other.spurious;
    seed_vertices += other.seed_vertices;
    in_own_tooth += other.in_own_tooth;
    on_gingiva += other.on_gingiva;
    fdi_checked += other.fdi_checked;
    fdi_correct += other.fdi_correct;
    return *this;
  }
};

/*!
  \ingroup PkgDentalSegmentationEvaluation
  \brief the distinct labels (a readable property map from faces to `int`) of the faces around
  vertex `v`, in increasing order: one label when `v` is inside a region, several on a boundary.
*/
template <typename TriangleMesh, typename FaceLabelMap>
std::vector<int> labels_around_vertex(const TriangleMesh& mesh, const FaceLabelMap& face_label,
                                      typename boost::graph_traits<TriangleMesh>::vertex_descriptor v)
{
  std::vector<int> l;
  for(auto f : CGAL::faces_around_target(halfedge(v, mesh), mesh))
    if(f != boost::graph_traits<TriangleMesh>::null_face())
      l.push_back(static_cast<int>(get(face_label, f)));
  std::sort(l.begin(), l.end());
  l.erase(std::unique(l.begin(), l.end()), l.end());
  return l;
}

/*!
  \ingroup PkgDentalSegmentationEvaluation
  \brief scores `seeds` (from `compute_tooth_seeds()` or `detect_teeth()`) against the
  ground-truth labels `face_label` of the same mesh (0 = gingiva).

  `fdi_of_label`, when not empty, gives the FDI number of ground-truth labels; groups assigned to
  a label it has are checked against it.
*/
template <typename TriangleMesh, typename FaceLabelMap, typename VertexDescriptor>
Seed_scores evaluate_seeds(const TriangleMesh& mesh, const FaceLabelMap& face_label,
                           const std::vector<Tooth_seed<VertexDescriptor> >& seeds,
                           const std::map<int, int>& fdi_of_label = std::map<int, int>())
{
  Seed_scores s;
  std::map<int, std::size_t> teeth_faces;
  for(auto f : faces(mesh))
    if(get(face_label, f) > 0)
      ++teeth_faces[get(face_label, f)];
  s.ground_truth_teeth = teeth_faces.size();
  s.groups = seeds.size();
  std::map<int, std::size_t> groups_of_tooth;
  std::vector<bool> merged_group; // per group: it covers two or more teeth
  for(const auto& seed : seeds)
  {
    std::map<int, std::size_t> touch, inside;
    std::size_t gingiva = 0;
    std::vector<std::vector<int> > around;
    for(auto v : seed.vertices)
    {
      around.push_back(labels_around_vertex(mesh, face_label, v));
      const auto& l = around.back();
      if(l.size() == 1)
      {
        ++inside[l[0]];
        if(l[0] == 0)
          ++gingiva;
      }
      for(int x : l)
        if(x > 0)
          ++touch[x];
    }
    int label = 0;
    std::size_t best = gingiva;
    for(const auto& t : touch)
      if(t.second > best)
      {
        best = t.second;
        label = t.first;
      }
    s.group_label.push_back(label);
    s.group_on_gingiva.push_back(gingiva);
    s.seed_vertices += seed.vertices.size();
    s.on_gingiva += gingiva;
    for(const auto& l : around)
      if(label > 0 && std::find(l.begin(), l.end(), label) != l.end())
        ++s.in_own_tooth;
    std::size_t covered = 0;
    for(const auto& t : inside)
      if(t.first > 0 && t.second >= 3 && 10 * t.second >= seed.vertices.size())
        ++covered;
    merged_group.push_back(covered >= 2);
    if(covered >= 2)
      ++s.merged;
    if(label == 0)
      ++s.spurious;
    else
    {
      ++groups_of_tooth[label];
      const auto it = fdi_of_label.find(label);
      if(it != fdi_of_label.end())
      {
        ++s.fdi_checked;
        if(it->second == seed.fdi)
          ++s.fdi_correct;
      }
    }
  }
  // a tooth is correct when exactly one group is assigned to it and that group is not merged
  std::map<int, bool> merged_group_of;
  for(std::size_t k = 0; k < seeds.size(); ++k)
    if(s.group_label[k] > 0)
      merged_group_of[s.group_label[k]] = merged_group_of[s.group_label[k]] || merged_group[k];
  for(const auto& t : teeth_faces)
  {
    const std::size_t g = groups_of_tooth.count(t.first) ? groups_of_tooth[t.first] : 0;
    if(g == 0)
      ++s.lost;
    else if(g >= 2)
      ++s.split;
    else if(!merged_group_of[t.first])
      ++s.correct;
  }
  return s;
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_EVALUATION_H
