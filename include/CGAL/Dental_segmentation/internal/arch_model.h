// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_ARCH_MODEL_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_ARCH_MODEL_H

// Step 2 as one model of the arch: the interstices, the FDI positions and the jaw chosen together
// by one dynamic programme along the depth graph of the inspection spokes.
//
// The arch is cut into segments at candidate boundaries (the depth graph's minima and concave
// steps, and the ends of its crown-high runs). A segment is a tooth at one of 16 slots (positions
// 8..1 on the side where the arch starts, then 1..8), a gap between two teeth, or tissue before
// the first tooth or after the last. The cost of a labelling is a negative log-likelihood of a
// few terms, in nats:
//  - each tooth's width against the typical mesio-distal crown width of its position and jaw
//    (Wheeler's Dental Anatomy, Nelson & Ash), times the patient's tooth-size scale, with the
//    population spread plus our measurement's;
//  - each candidate boundary's evidence (its prominence, or a step's concavity), through a
//    logistic: a chosen boundary costs -log P(interstice), one left inside a tooth -log
//    P(no interstice);
//  - a cost per missing position (a third molar's presence costs instead, since they are absent
//    more often than not);
//  - the feature points (cusp tips, incisal edges) in each segment: as many as the position's
//    cusps on a tooth, few elsewhere (Poisson);
//  - a crown's top near the occlusal plane, a gap's gum well below it, and a gap as wide as the
//    teeth missing in it (or none: a closed space);
//  - the midline lies in the middle of the arch;
//  - crowding: the anterior teeth (incisors and canines) may stand closer along the arch than
//    their widths, by a factor with a prior of its own (chosen for the jaw that the uncrowded
//    widths choose, so that compressed upper incisors cannot pass for lower ones);
//  - a displaced tooth: an incisor, canine or premolar may stand out of the arch line (blocked
//    out, rotated) and show less of its width along the arch (a uniform density below the
//    expected width, mixed with the normal one at a small prevalence);
//  - the jaw: its width table, and a palate as further evidence.
// Plain arrays in, plain structs out; no CGAL type, so that it can be unit-tested alone.

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/tooth_numbering.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

// the terms of the model; lengths in mm, costs in nats
struct Arch_model_options
{
  double crown_depth = 4.0;          // a crown reaches within this depth below the occlusal plane
  double width_measurement = 0.7;    // SD of a crown width read along the arch, beyond the population's spread
  double scale_spread = 0.08;        // SD of the log of a patient's tooth-size scale
  double crowding_spread = 0.15;     // SD of the log of the anterior teeth's compression along the arch (crowding)
  double missing_cost = 3.0;         // a missing tooth (positions 1-7)
  double third_molar_cost = 1.5;     // a third molar that is present (log-odds of its absence, prevalence 18 %)
  double evidence_slope = 10.0;      // per mm: the logistic slope of a minimum's prominence
  double evidence_half = 0.25;       // mm: a minimum this prominent is as likely an interstice as not
  double step_slope = 15.0;          // per mm: the same for a step's concavity
  double step_half = 0.25;           // mm
  double step_ceiling = 0.8;         // a step is an interstice at most this surely
  double step_maximum_slope = 1.0;   // mm per mm: a step is where the profile is flatter than this
  double cusp_detection = 0.85;      // the share of a crown's cusps (incisal edges) found as feature points
  double anterior_top_depth = 3.0;   // mm: an incisor's or canine's one crown top is its feature points within this
                                     //   depth of the segment's top; deeper ones (the gum behind it) are not its cusps
  double tissue_features = 0.3;      // the mean number of feature points on a stretch that is no tooth
  double tissue_cost = 0.5;          // a stretch before the first tooth or after the last that is no tooth
  double gap_width_spread = 2.0;     // mm: a gap between teeth is as wide as the missing teeth, give or take this
  double maximum_gap_width = 40.0;   // mm
  double interstice_width = 1.0;     // mm: candidates this close to a chosen boundary are the same interstice
  double tooth_top = 1.0;            // mm: a crown's top is at most this far below the occlusal plane,
  double tooth_top_spread = 0.75;    //   give or take this
  double gap_top = -3.0;             // mm: the gum in a gap between teeth is at most this high,
  double gap_spread = 1.0;           //   give or take this
  double midline_spread = 4.0;       // mm: SD of the midline about the middle of the arch
  double palate_weight = 2.0;        // how much a palate says upper, its absence lower
  double palate_vault = 1.5;         // mm: a palate's vault is deeper than this
  double maximum_tooth_width = 16.0; // no segment wider is a tooth
  double displaced_share = 0.05;     // the share of incisors, canines and premolars that stand out of the arch line
  double displaced_least = 0.4;      //   (blocked out or rotated): their width along the arch is anything from this
                                     //   share of the expected width up to it
  bool has_jaw_hint = false;
  Jaw jaw_hint = Jaw::LOWER;
};

struct Arch_profile
{
  double spacing = 0.5;
  std::vector<double> contact;   // per sample, what interstices are minima of (NaN: no surface)
  std::vector<double> height;    // per sample, the spoke's highest point above the occlusal plane
  std::vector<double> feature_s; // arc lengths of the feature points
  std::vector<double> feature_height; // their heights above the occlusal plane (empty: not known)
  double midline_prior = 0;      // arc length where the midline is expected: the middle of the crowns' extent
  double palate_coverage = -1;   // share of the plan area inside the arch covered by surface; < 0 unknown
  double palate_vault = 0;       // mm: how much deeper that surface lies in the middle than near the teeth
};

enum class Arch_candidate_kind
{
  CROWN_BEGIN, // where a crown-high run of the profile begins
  CROWN_END,   // where it ends
  MINIMUM,     // a minimum of the contact profile
  STEP         // a concave step of it (no minimum)
};

struct Arch_candidate
{
  long bin = 0;
  Arch_candidate_kind kind = Arch_candidate_kind::MINIMUM;
  double prominence = 0;  // mm, minima: lower than the highest point on both sides before a deeper one, within 6 mm
  double concavity = 0;   // mm, the mean of the profile 1 mm before and after, minus its value
  double chosen_cost = 0; // -log P(interstice), when it bounds two segments
  double kept_cost = 0;   // -log P(no interstice), when it lies inside a tooth or tissue
  bool chosen = false;
};

enum class Arch_segment_kind
{
  TOOTH,
  GAP,    // between teeth, no tooth
  TISSUE  // before the first tooth or after the last, no tooth
};

struct Arch_segment
{
  Arch_segment_kind kind = Arch_segment_kind::TOOTH;
  std::size_t first = 0, last = 0; // candidate indices of its ends
  double begin = 0, end = 0;       // arc lengths
  int slot = -1;                   // teeth: 0..15 along the arch
  int position = 0;                // teeth: 1 (central incisor) .. 8 (third molar)
  bool second_side = false;        // teeth: on the side of the midline where the arch ends
  std::size_t features = 0;        // feature points in it
  double width_z = 0;              // teeth: (width - expected) / spread
};

struct Arch_model_fit
{
  Jaw jaw = Jaw::LOWER;
  double jaw_confidence = 0;      // in [0, 1]
  std::string jaw_source;         // "hint", "widths", "widths and palate"
  double scale = 1;               // the patient's tooth-size scale
  double crowding = 1;            // the anterior teeth's widths along the arch over their crown widths (<= 1)
  double cost = 0;                // of the best labelling
  double other_jaw_cost = 0;      // of the best labelling with the other jaw's widths, without crowding (`cost`
                                  // may include it; the jaw confidence compares the two jaws' uncrowded costs)
  double midline = 0;             // arc length
  std::vector<Arch_candidate> candidates;
  std::vector<Arch_segment> segments; // along the arch
};

// the term called `name` (its field's name), or nullptr: for experiments that set terms by name
inline double* arch_model_term(Arch_model_options& o, const std::string& name)
{
  const std::pair<const char*, double*> terms[] = {
      {"crown_depth", &o.crown_depth}, {"width_measurement", &o.width_measurement}, {"scale_spread", &o.scale_spread},
      {"crowding_spread", &o.crowding_spread},
      {"missing_cost", &o.missing_cost}, {"third_molar_cost", &o.third_molar_cost}, {"evidence_slope", &o.evidence_slope},
      {"evidence_half", &o.evidence_half}, {"step_slope", &o.step_slope}, {"step_half", &o.step_half},
      {"step_ceiling", &o.step_ceiling}, {"step_maximum_slope", &o.step_maximum_slope},
      {"cusp_detection", &o.cusp_detection}, {"anterior_top_depth", &o.anterior_top_depth}, {"tissue_features", &o.tissue_features}, {"tissue_cost", &o.tissue_cost},
      {"gap_width_spread", &o.gap_width_spread}, {"maximum_gap_width", &o.maximum_gap_width},
      {"interstice_width", &o.interstice_width}, {"tooth_top", &o.tooth_top}, {"tooth_top_spread", &o.tooth_top_spread},
      {"gap_top", &o.gap_top}, {"gap_spread", &o.gap_spread}, {"midline_spread", &o.midline_spread},
      {"palate_weight", &o.palate_weight}, {"palate_vault", &o.palate_vault},
      {"maximum_tooth_width", &o.maximum_tooth_width}, {"displaced_share", &o.displaced_share},
      {"displaced_least", &o.displaced_least}};
  for(const auto& t : terms)
    if(name == t.first)
      return t.second;
  return nullptr;
}

// throws Parameter_error when a term is out of range
inline void check_arch_model_options(const Arch_model_options& o)
{
  const double positive[] = {o.width_measurement, o.scale_spread, o.crowding_spread, o.evidence_slope, o.step_slope, o.cusp_detection,
                             o.tissue_features, o.tooth_top_spread, o.gap_spread, o.gap_width_spread, o.midline_spread,
                             o.maximum_tooth_width, o.maximum_gap_width, o.palate_vault, o.anterior_top_depth};
  const double non_negative[] = {o.missing_cost, o.evidence_half, o.step_half, o.tissue_cost, o.palate_weight,
                                 o.interstice_width, o.step_maximum_slope};
  bool ok = o.step_ceiling > 0 && o.step_ceiling < 1 && o.displaced_share >= 0 && o.displaced_share < 1 &&
            o.displaced_least >= 0 && o.displaced_least < 1;
  for(double x : positive)
    ok = ok && x > 0;
  for(double x : non_negative)
    ok = ok && x >= 0;
  if(!ok)
    throw Parameter_error("dental arch model: the spreads, slopes, rates and widths must be positive, the costs and "
                          "thresholds zero or more, and the step ceiling in (0, 1)");
}

// typical mesio-distal crown widths, mm, positions 1..8 (central incisor .. third molar), after
// Wheeler's Dental Anatomy, Physiology and Occlusion (Nelson & Ash, 9th ed., 2010)
inline double typical_crown_width(Jaw jaw, int position)
{
  static const double lower[8] = {5.0, 5.5, 7.0, 7.0, 7.0, 11.0, 10.5, 10.0};
  static const double upper[8] = {8.5, 6.5, 7.5, 7.0, 6.5, 10.0, 9.0, 8.5};
  const int i = position < 1 ? 0 : position > 8 ? 7 : position - 1;
  return jaw == Jaw::UPPER ? upper[i] : lower[i];
}

// the population spread of that width, mm: about 0.5 for incisors, canines and premolars, 0.6 for
// first and second molars (the order of the standard deviations in odontometric surveys), 0.9 for
// third molars, whose size varies most
inline double crown_width_spread(int position) { return position <= 5 ? 0.5 : position <= 7 ? 0.6 : 0.9; }

// the width a tooth at `position` (1..8) takes along the arch, and its SD: the typical width times
// the patient's tooth size (and, for the incisors and canines, the crowding), give or take the
// population's spread (scaled alike) and the measurement's
struct Expected_width
{
  double mean = 0, sd = 0;
};
inline Expected_width expected_crown_width(Jaw jaw, int position, double scale, double crowding, double measurement)
{
  const double size = position <= 3 ? scale * crowding : scale;
  const double sp = crown_width_spread(position) * size;
  return {size * typical_crown_width(jaw, position), std::sqrt(sp * sp + measurement * measurement)};
}

// the cusps of a crown at each position (an incisor's incisal edge counts one), after Wheeler's
// Dental Anatomy: upper premolars have two, the lower first premolar one large and one small, the
// lower second two or three; upper molars four, the lower first molar five, the second four
inline double typical_cusps(Jaw jaw, int position)
{
  static const double lower[8] = {1, 1, 1, 1.5, 2.5, 5, 4, 4};
  static const double upper[8] = {1, 1, 1, 2, 2, 4, 4, 4};
  const int i = position < 1 ? 0 : position > 8 ? 7 : position - 1;
  return jaw == Jaw::UPPER ? upper[i] : lower[i];
}

inline int position_of_slot(int slot) { return slot < 8 ? 8 - slot : slot - 7; }

namespace arch_model {

inline double softplus(double x) { return x > 30 ? x : std::log1p(std::exp(x)); }

// -log of the Poisson probability of k events at rate `lambda`
inline double poisson_cost(std::size_t k, double lambda)
{
  return lambda - double(k) * std::log(std::max(lambda, 1e-9)) + std::lgamma(double(k) + 1.);
}

// the candidates of a profile, in arch order, with their evidence
inline std::vector<Arch_candidate> find_candidates(const Arch_profile& p, const Arch_model_options& o)
{
  const std::vector<double>& D = p.contact;
  const long n = long(D.size());
  auto crown = [&](long b) { return b >= 0 && b < n && !std::isnan(p.height[b]) && p.height[b] >= -o.crown_depth; };
  auto valid = [&](long b) { return b >= 0 && b < n && !std::isnan(D[b]); };
  const long W = std::lround(6. / p.spacing), r = std::max(1L, std::lround(1. / p.spacing));
  // on one side of b (step -1 or +1), the highest point before a deeper sample or 6 mm
  auto highest_before_deeper = [&](long b, long step) {
    double top = D[b];
    for(long k = b + step; k >= 0 && k < n && std::abs(k - b) <= W; k += step)
      if(valid(k))
      {
        if(D[k] < D[b])
          break;
        top = std::max(top, D[k]);
      }
    return top;
  };
  // topographic prominence: a dip beside a deeper one, in the same valley, is as prominent as the
  // rise between them
  auto prominence = [&](long b) { return std::min(highest_before_deeper(b, -1), highest_before_deeper(b, 1)) - D[b]; };
  auto concavity = [&](long b) {
    return valid(b - r) && valid(b + r) && valid(b) ? 0.5 * (D[b - r] + D[b + r]) - D[b] : 0.;
  };
  std::vector<Arch_candidate> c;
  for(long b = 0; b < n; ++b)
  {
    const bool in = crown(b);
    if(in && !crown(b - 1))
      c.push_back({b, Arch_candidate_kind::CROWN_BEGIN, 0., 0., 0., 0., true});
    if(in && crown(b - 1) && crown(b + 1) && valid(b - 1) && valid(b + 1) && valid(b))
    {
      if(D[b] <= D[b - 1] && D[b] < D[b + 1])
      {
        Arch_candidate m{b, Arch_candidate_kind::MINIMUM, prominence(b), concavity(b), 0., 0., false};
        const double x = o.evidence_slope * (m.prominence - o.evidence_half);
        m.chosen_cost = softplus(-x);
        m.kept_cost = softplus(x);
        c.push_back(m);
      }
      else
      {
        // a step: a local maximum of the concavity where the profile has no minimum
        // (the flank where the arch's end falls to the gum is curved, not a step)
        const double k0 = concavity(b);
        const double slope = valid(b - r) && valid(b + r) ? std::abs(D[b + r] - D[b - r]) / (2. * double(r) * p.spacing) : 0.;
        if(k0 > 0 && k0 >= concavity(b - 1) && k0 > concavity(b + 1) && slope < o.step_maximum_slope)
        {
          Arch_candidate s{b, Arch_candidate_kind::STEP, 0., k0, 0., 0., false};
          const double q = o.step_ceiling / (1. + std::exp(-o.step_slope * (k0 - o.step_half)));
          s.chosen_cost = -std::log(q);
          s.kept_cost = -std::log1p(-q);
          c.push_back(s);
        }
      }
    }
    if(in && !crown(b + 1))
      c.push_back({b, Arch_candidate_kind::CROWN_END, 0., 0., 0., 0., true});
  }
  return c;
}

struct Labelling
{
  double cost = std::numeric_limits<double>::infinity();
  double midline = 0;
  std::vector<Arch_segment> segments;
};

// the best labelling for one jaw and one tooth-size scale: a dynamic programme over the teeth in
// arch order. Its state is (the candidate where the last tooth ends, that tooth's slot + 1); 0 =
// the start, before any tooth. Between two teeth lies a gap (or nothing, when they touch), whose
// width the missing teeth between them explain, or not (a missing tooth whose space has closed).
// `crowding` scales the expected widths (and their spreads) of the incisors and canines.
inline Labelling best_labelling(const Arch_profile& p, const std::vector<Arch_candidate>& c, Jaw jaw, double scale,
                                const Arch_model_options& o, double crowding = 1.)
{
  const std::size_t n = c.size();
  const double inf = std::numeric_limits<double>::infinity();
  Labelling result;
  if(n < 2)
    return result;
  // per slot: the expected width and cusps, the width's spread, the cost of the tooth's absence
  std::array<double, 16> mu, sigma, cusps;
  std::array<bool, 16> anterior; // an incisor or a canine
  std::array<double, 17> cumulative_missing, cumulative_width; // [k]: of slots 0..k-1
  cumulative_missing[0] = cumulative_width[0] = 0;
  for(int k = 0; k < 16; ++k)
  {
    const int q = position_of_slot(k);
    const Expected_width w = expected_crown_width(jaw, q, scale, crowding, o.width_measurement);
    mu[k] = w.mean;
    sigma[k] = w.sd;
    cusps[k] = o.cusp_detection * typical_cusps(jaw, q);
    anterior[k] = q <= 3;
    cumulative_missing[k + 1] = cumulative_missing[k] + (q == 8 ? -o.third_molar_cost : o.missing_cost);
    cumulative_width[k + 1] = cumulative_width[k] + mu[k];
  }
  // -log of a width's density at slot k (less log sqrt(2 pi)): Gaussian about the expected width;
  // for an incisor, canine or premolar, a mixture: in the arch line (1 - share), its Gaussian, or
  // displaced (share), uniform from displaced_least of the expected width up to it. Per slot, the
  // logs that do not depend on the width: the Gaussian's log sigma, and for the mixture's slots
  // log(1 - share) and the log of the displaced part's density (with the same offset)
  std::array<double, 16> log_sigma, displaced_log;
  std::array<bool, 16> mixed;
  const double in_line_log = o.displaced_share > 0 ? std::log1p(-o.displaced_share) : 0.;
  for(int k = 0; k < 16; ++k)
  {
    log_sigma[k] = std::log(sigma[k]);
    mixed[k] = o.displaced_share > 0 && position_of_slot(k) <= 5;
    const double half_log_two_pi = 0.918938533204672742;
    displaced_log[k] = mixed[k] ? std::log(o.displaced_share) - (std::log((1. - o.displaced_least) * mu[k]) - half_log_two_pi) : 0.;
  }
  auto width_cost = [&](double width, int k) {
    const double z = (width - mu[k]) / sigma[k];
    const double g = 0.5 * z * z + log_sigma[k];
    if(!mixed[k])
      return g;
    const double a = in_line_log - g; // log of the in-line part
    if(width > mu[k] || width < o.displaced_least * mu[k])
      return -a;
    // -log((1 - share) e^-g + share e^-u), without underflow
    const double b = displaced_log[k];
    const double m = std::max(a, b);
    return -(m + std::log(std::exp(a - m) + std::exp(b - m)));
  };
  // over the slots strictly between a and b (a = -1: from the first; b = 16: to the last)
  auto skipped = [&](int a, int b) { return b > a + 1 ? cumulative_missing[b] - cumulative_missing[a + 1] : 0.; };
  auto skipped_width = [&](int a, int b) { return b > a + 1 ? cumulative_width[b] - cumulative_width[a + 1] : 0.; };
  auto midline_cost = [&](double s) { const double z = (s - p.midline_prior) / o.midline_spread; return 0.5 * z * z; };
  auto at = [&](std::size_t k) { return p.spacing * double(c[k].bin); };
  // the feature points' bins, in order, with their heights
  std::vector<std::pair<long, double> > feature_bins;
  for(std::size_t f = 0; f < p.feature_s.size(); ++f)
    feature_bins.push_back({std::lround(p.feature_s[f] / p.spacing), f < p.feature_height.size() ? p.feature_height[f] : 0.});
  std::sort(feature_bins.begin(), feature_bins.end());
  auto first_at = [&](long a) {
    return std::lower_bound(feature_bins.begin(), feature_bins.end(), std::make_pair(a, -inf));
  };
  auto features_in = [&](long a, long b) { // in [a, b]
    return std::size_t(first_at(b + 1) - first_at(a));
  };
  // those in [a, b] at least as high as `lowest`
  auto features_above = [&](long a, long b, double lowest) {
    std::size_t count = 0;
    for(auto f = first_at(a), end = first_at(b + 1); f != end; ++f)
      count += f->second >= lowest ? 1 : 0;
    return count;
  };
  auto is_evidence = [&](std::size_t k) {
    return c[k].kind == Arch_candidate_kind::MINIMUM || c[k].kind == Arch_candidate_kind::STEP;
  };
  auto chosen = [&](std::size_t k) { return is_evidence(k) ? c[k].chosen_cost : 0.; };
  // the kept costs of the candidates inside (a, b), but for those within `interstice_width` of its
  // ends: two minima that close are one interstice
  std::vector<double> kept_prefix(n + 1, 0.);
  for(std::size_t k = 0; k < n; ++k)
    kept_prefix[k + 1] = kept_prefix[k] + (is_evidence(k) ? c[k].kept_cost : 0.);
  const long near = std::lround(o.interstice_width / p.spacing);
  auto kept = [&](std::size_t a, std::size_t b) {
    std::size_t lo = a + 1, hi = b;
    while(lo < hi && c[lo].bin - c[a].bin <= near)
      ++lo;
    while(hi > lo && c[b].bin - c[hi - 1].bin <= near)
      --hi;
    return lo < hi ? kept_prefix[hi] - kept_prefix[lo] : 0.;
  };
  // the highest profile sample in [a, b]
  auto top_of = [&](long a, long b) {
    double t = -inf;
    for(long x = std::max(0L, a); x <= std::min(long(p.height.size()) - 1, b); ++x)
      if(!std::isnan(p.height[x]))
        t = std::max(t, p.height[x]);
    return t;
  };
  auto excess = [](double x, double spread) { const double z = std::max(0., x) / spread; return 0.5 * z * z; };
  // a tooth lies within one crown-high run
  std::vector<int> run(n, 0);
  for(std::size_t k = 1; k < n; ++k)
    run[k] = run[k - 1] + (c[k].kind == Arch_candidate_kind::CROWN_BEGIN ? 1 : 0);

  std::vector<std::array<double, 17> > cost(n);
  struct Back
  {
    long tooth_begin = -1; // candidate
    long previous_end = -1;
    int previous_state = -1;
  };
  std::vector<std::array<Back, 17> > back(n);
  for(auto& a : cost)
    a.fill(inf);
  cost[0][0] = 0;
  // arrival[k]: the best cost of reaching candidate i as the start of a tooth at slot k
  std::vector<std::array<double, 16> > arrival(n);
  std::vector<std::array<std::pair<long, int>, 16> > arrival_from(n);
  for(std::size_t i = 0; i + 1 < n; ++i)
  {
    arrival[i].fill(inf);
    if(c[i].kind == Arch_candidate_kind::CROWN_END)
      continue;
    // from the start: what lies before is tissue
    {
      const double before = i == 0 ? 0. : o.tissue_cost + poisson_cost(features_in(c[0].bin, c[i].bin - 1), o.tissue_features) + chosen(i);
      for(int k = 0; k < 16; ++k)
      {
        double v = before + skipped(-1, k);
        if(k >= 8)
          v += midline_cost(at(i) - skipped_width(7, k));
        if(v < arrival[i][k])
        {
          arrival[i][k] = v;
          arrival_from[i][k] = {0L, 0};
        }
      }
    }
    // from the end of a tooth at candidate e <= i
    for(std::size_t e = i + 1; e-- > 1;)
    {
      const double w = at(i) - at(e);
      if(w > o.maximum_gap_width)
        break;
      double stretch = 0;
      if(e != i)
        stretch = poisson_cost(features_in(c[e].bin + 1, c[i].bin - 1), o.tissue_features) + chosen(i) +
                  excess(top_of(c[e].bin + 1, c[i].bin - 1) - o.gap_top, o.gap_spread);
      for(int s = 1; s <= 16; ++s)
      {
        const double here = cost[e][s];
        if(!std::isfinite(here))
          continue;
        for(int k = s; k < 16; ++k)
        {
          // the gap's width against the missing teeth's: space kept open; touching teeth: closed
          const double missing_width = skipped_width(s - 1, k);
          double v = here + stretch + skipped(s - 1, k);
          if(e != i)
          {
            const double z = (w - missing_width) / o.gap_width_spread;
            v += 0.5 * z * z;
          }
          if(s - 1 < 8 && k >= 8) // the midline is crossed in the gap
            v += midline_cost(at(e) + skipped_width(s - 1, 8) + 0.5 * (w - missing_width));
          if(v < arrival[i][k])
          {
            arrival[i][k] = v;
            arrival_from[i][k] = {long(e), s};
          }
        }
      }
    }
    // the teeth that begin at i
    for(std::size_t j = i + 1; j < n && run[j] == run[i] && c[j].kind != Arch_candidate_kind::CROWN_BEGIN; ++j)
    {
      const double width = at(j) - at(i);
      if(width > o.maximum_tooth_width)
        break;
      const double top = top_of(c[i].bin, c[j].bin);
      const std::size_t f = features_in(c[i].bin, c[j].bin);
      // an incisor or a canine has one crown top: its feature points far below the top are not cusps
      const std::size_t f_anterior = p.feature_height.empty() ? f : features_above(c[i].bin, c[j].bin, top - o.anterior_top_depth);
      const double common = kept(i, j) + (j + 1 < n ? chosen(j) : 0.) + excess(-o.tooth_top - top, o.tooth_top_spread);
      for(int k = 0; k < 16; ++k)
      {
        if(!std::isfinite(arrival[i][k]))
          continue;
        const double v = arrival[i][k] + common + width_cost(width, k) + poisson_cost(anterior[k] ? f_anterior : f, cusps[k]);
        if(v < cost[j][k + 1])
        {
          cost[j][k + 1] = v;
          back[j][k + 1] = {long(i), arrival_from[i][k].first, arrival_from[i][k].second};
        }
      }
    }
  }
  // the end: after the last tooth, tissue; the slots after it are missing; a labelling that
  // never crosses the midline has it past the end
  long best_end = -1;
  int best_state = -1;
  for(std::size_t e = 1; e < n; ++e)
    for(int s = 1; s <= 16; ++s)
    {
      if(!std::isfinite(cost[e][s]))
        continue;
      double v = cost[e][s] + skipped(s - 1, 16) +
                 (e + 1 < n ? o.tissue_cost + poisson_cost(features_in(c[e].bin + 1, c[n - 1].bin), o.tissue_features) : 0.);
      if(s - 1 < 8)
        v += midline_cost(at(e) + skipped_width(s - 1, 8));
      if(v < result.cost)
      {
        result.cost = v;
        best_end = long(e);
        best_state = s;
      }
    }
  if(best_end < 0)
    return result;
  // trace back: teeth, and the gaps and tissue between them
  auto stretch_segment = [&](long a, long b, Arch_segment_kind kind) {
    Arch_segment g;
    g.kind = kind;
    g.first = std::size_t(a);
    g.last = std::size_t(b);
    g.begin = at(g.first);
    g.end = at(g.last);
    g.features = features_in(c[g.first].bin, c[g.last].bin);
    return g;
  };
  if(best_end + 1 < long(n))
    result.segments.push_back(stretch_segment(best_end, long(n - 1), Arch_segment_kind::TISSUE));
  for(long j = best_end, s = best_state; s > 0;)
  {
    const Back bk = back[j][s];
    Arch_segment g = stretch_segment(bk.tooth_begin, j, Arch_segment_kind::TOOTH);
    g.slot = int(s) - 1;
    g.position = position_of_slot(g.slot);
    g.second_side = g.slot >= 8;
    g.width_z = (g.end - g.begin - mu[g.slot]) / sigma[g.slot];
    result.segments.push_back(g);
    if(bk.previous_end != bk.tooth_begin)
      result.segments.push_back(stretch_segment(bk.previous_end, bk.tooth_begin,
                                                bk.previous_state == 0 ? Arch_segment_kind::TISSUE : Arch_segment_kind::GAP));
    j = bk.previous_end;
    s = bk.previous_state;
  }
  std::reverse(result.segments.begin(), result.segments.end());
  // the midline: between the last tooth of the first side and the first of the second
  result.midline = p.midline_prior;
  double before = -inf, after = inf;
  for(const Arch_segment& g : result.segments)
    if(g.kind == Arch_segment_kind::TOOTH)
    {
      if(!g.second_side)
        before = std::max(before, g.end);
      else
        after = std::min(after, g.begin);
    }
  if(std::isfinite(before) && std::isfinite(after))
    result.midline = 0.5 * (before + after);
  else if(std::isfinite(before))
    result.midline = before;
  else if(std::isfinite(after))
    result.midline = after;
  return result;
}

} // namespace arch_model

// the model's best labelling of a profile: for each jaw (or the hinted one) and tooth-size scale,
// one dynamic programme; the jaw whose best labelling costs less, with the palate's evidence; then,
// for that jaw, the crowding factors with the chosen tooth size and its neighbours. `for_each`
// (called as const) runs each pass's independent programmes
// `for_each(n, f)` calls f(0), ..., f(n - 1), in any order or at once (the default: in order)
struct Sequential_for_each
{
  template <typename F>
  void operator()(std::size_t n, const F& f) const
  {
    for(std::size_t i = 0; i < n; ++i)
      f(i);
  }
};

template <typename ForEach = Sequential_for_each>
Arch_model_fit fit_arch_model(const Arch_profile& profile, const Arch_model_options& o,
                              const ForEach& for_each = ForEach())
{
  using namespace arch_model;
  Arch_model_fit fit;
  fit.candidates = find_candidates(profile, o);
  double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Labelling best_labelling_of[2];
  double best_scale[2] = {1, 1}, best_crowding[2] = {1, 1};
  double uncrowded[2] = {0, 0}; // the best costs without crowding, which choose the jaw
  // a palate says upper: an inner area covered by surface (+1 at a coverage of 0.35 and more, -1
  // at 0.15 and less) that deepens into a vault (+1 at 3 mm and more, -1 at none: the flat base
  // filling a plaster cast's tongue space covers the area but is no vault); its absence says lower
  // less surely (upper scans are sometimes trimmed)
  double palate = 0;
  if(profile.palate_coverage >= 0)
  {
    const double covered = std::max(-1., std::min(1., (profile.palate_coverage - 0.25) / 0.1));
    const double vault = std::max(-1., std::min(1., (profile.palate_vault - o.palate_vault) / o.palate_vault));
    const double cue = std::min(covered, vault);
    palate = o.palate_weight * (cue > 0 ? cue : 0.5 * cue);
  }
  // two passes: the first expects the midline in the middle of the crowns' extent, the second in
  // the middle of the full arch that the first pass's teeth imply (their extent, widened by the
  // typical widths of the positions missing at its ends, so that a retromolar pad or a missing
  // last molar on one side does not move it)
  Arch_profile p = profile;
  // the grids: tooth sizes exp(0.04 k), |k| <= 4 (0.85 to 1.17); crowding factors exp(-0.05 c),
  // c = 1..6 (down to 0.74)
  const int scale_steps = 4, crowding_steps = 6;
  const double scale_step = 0.04, crowding_step = 0.05;
  // one dynamic programme per jaw, tooth size and crowding: independent runs, which `for_each`
  // may run at once; the best is then taken in the runs' order, so that the result does not
  // depend on how they ran
  struct Run
  {
    int jaw = 0; // 0 lower, 1 upper
    double log_scale = 0, log_crowding = 0;
    Labelling labelling;
    double cost = 0;
  };
  auto run_all = [&](std::vector<Run>& runs) {
    for_each(runs.size(), [&](std::size_t r) {
      Run& x = runs[r];
      const Jaw jaw = x.jaw == 1 ? Jaw::UPPER : Jaw::LOWER;
      x.labelling = best_labelling(p, fit.candidates, jaw, std::exp(x.log_scale), o, std::exp(x.log_crowding));
      const double z = x.log_scale / o.scale_spread, zc = x.log_crowding / o.crowding_spread;
      x.cost = x.labelling.cost + 0.5 * z * z + 0.5 * zc * zc +
               (o.has_jaw_hint ? 0. : (jaw == Jaw::UPPER ? -palate : palate) * 0.5);
    });
    for(Run& x : runs)
      if(x.cost < best[x.jaw])
      {
        best[x.jaw] = x.cost;
        best_labelling_of[x.jaw] = std::move(x.labelling);
        best_scale[x.jaw] = std::exp(x.log_scale);
        best_crowding[x.jaw] = std::exp(x.log_crowding);
      }
  };
  for(int pass = 0; pass < 2; ++pass)
  {
    std::vector<Run> runs;
    for(int jw = 0; jw < 2; ++jw)
    {
      best[jw] = std::numeric_limits<double>::infinity();
      if(o.has_jaw_hint && (jw == 1 ? Jaw::UPPER : Jaw::LOWER) != o.jaw_hint)
        continue;
      for(int k = -scale_steps; k <= scale_steps; ++k)
      {
        runs.emplace_back();
        runs.back().jaw = jw;
        runs.back().log_scale = scale_step * double(k);
      }
    }
    run_all(runs);
    uncrowded[0] = best[0];
    uncrowded[1] = best[1];
    const int win = best[1] < best[0] ? 1 : 0;
    // crowding, in the last pass, for the jaw the uncrowded widths chose: compressions of the
    // anterior teeth's widths down to exp(-0.3) = 0.74 (some 9 mm over the six anterior teeth of
    // a lower arch), with the tooth size the uncrowded fit chose and its two neighbours (the
    // posterior teeth set it)
    if(pass == 1)
    {
      const int k0 = int(std::lround(std::log(best_scale[win]) / scale_step));
      runs.clear();
      for(int ci = 1; ci <= crowding_steps; ++ci)
        for(int k = std::max(-scale_steps, k0 - 1); k <= std::min(scale_steps, k0 + 1); ++k)
        {
          runs.emplace_back();
          runs.back().jaw = win;
          runs.back().log_scale = scale_step * double(k);
          runs.back().log_crowding = -crowding_step * double(ci);
        }
      run_all(runs);
    }
    const std::vector<Arch_segment>& g = best_labelling_of[win].segments;
    const Arch_segment *first = nullptr, *last = nullptr;
    for(const Arch_segment& t : g)
      if(t.kind == Arch_segment_kind::TOOTH)
      {
        first = first ? first : &t;
        last = &t;
      }
    if(pass == 1 || first == nullptr)
      break;
    const Jaw jaw = win == 1 ? Jaw::UPPER : Jaw::LOWER;
    double before = 0, after = 0;
    for(int k = 0; k < first->slot; ++k)
      before += best_scale[win] * typical_crown_width(jaw, position_of_slot(k));
    for(int k = last->slot + 1; k < 16; ++k)
      after += best_scale[win] * typical_crown_width(jaw, position_of_slot(k));
    p.midline_prior = 0.5 * ((first->begin - before) + (last->end + after));
  }
  const int win = best[1] < best[0] ? 1 : 0;
  fit.jaw = win == 1 ? Jaw::UPPER : Jaw::LOWER;
  fit.cost = best[win];
  fit.other_jaw_cost = best[1 - win];
  fit.scale = best_scale[win];
  fit.crowding = best_crowding[win];
  fit.segments = best_labelling_of[win].segments;
  fit.midline = best_labelling_of[win].midline;
  if(o.has_jaw_hint)
  {
    fit.jaw_confidence = 1;
    fit.jaw_source = "hint";
  }
  else
  {
    fit.jaw_confidence = std::isfinite(uncrowded[1 - win]) ? std::tanh(0.5 * (uncrowded[1 - win] - uncrowded[win])) : 1.;
    fit.jaw_source = profile.palate_coverage >= 0 ? "widths and palate" : "widths";
  }
  for(const Arch_segment& g : fit.segments)
  {
    if(g.first < fit.candidates.size())
      fit.candidates[g.first].chosen = true;
    if(g.last < fit.candidates.size())
      fit.candidates[g.last].chosen = true;
  }
  return fit;
}

} // namespace internal
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_ARCH_MODEL_H
