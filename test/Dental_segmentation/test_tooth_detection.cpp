// Steps 1 and 2 (occlusal frame, features, arch, seeds) against the generator's ground truth, in
// random poses, and their errors; the seed scores of evaluation.h on known configurations.
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>
#include <CGAL/Dental_segmentation/internal/height_bumps.h>

#include "test_helpers.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/transform.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <map>
#include <set>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef CGAL::Epick::Vector_3 Vector;
typedef CGAL::Epick::Point_3 Point;

namespace {

using test_helpers::posed_jaw;

double angle_degrees(const Vector& a, const Vector& b)
{
  const double c = (a * b) / std::sqrt((a * a) * (b * b));
  return std::acos(std::max(-1., std::min(1., c))) * 180. / CGAL_PI;
}

std::map<int, int> fdi_of(const DS::Synthetic_jaw& jaw)
{
  std::map<int, int> m;
  for(const auto& t : jaw.teeth)
    m[t.label] = t.fdi;
  return m;
}

} // namespace

// upper and lower, intraoral and plaster, in random poses: the occlusal direction within 10
// degrees, every seed vertex inside its own tooth, every tooth found exactly once, no other group,
// values alternating (before feature_sharpness went from 0.25 to 0.15, blunt generated cusps were
// missed and an end molar could be split or lost)
// the FDI vocabulary: numbers by jaw, side and position, and the class of each; a number that no
// permanent tooth has (the 0 of a tooth without one, a deciduous 51, a 19) has no class: an error,
// not a silent incisor
TEST(ToothNumbering, FdiNumbersAndTheirClasses)
{
  EXPECT_EQ(DS::fdi_number(DS::Jaw::UPPER, true, 1), 11);
  EXPECT_EQ(DS::fdi_number(DS::Jaw::UPPER, false, 6), 26);
  EXPECT_EQ(DS::fdi_number(DS::Jaw::LOWER, false, 3), 33);
  EXPECT_EQ(DS::fdi_number(DS::Jaw::LOWER, true, 8), 48);
  EXPECT_THROW(DS::fdi_number(DS::Jaw::LOWER, true, 0), DS::Parameter_error);
  EXPECT_THROW(DS::fdi_number(DS::Jaw::UPPER, true, 9), DS::Parameter_error);
  const DS::Tooth_class classes[8] = {DS::Tooth_class::INCISOR,  DS::Tooth_class::INCISOR, DS::Tooth_class::CANINE,
                                      DS::Tooth_class::PREMOLAR, DS::Tooth_class::PREMOLAR, DS::Tooth_class::MOLAR,
                                      DS::Tooth_class::MOLAR,    DS::Tooth_class::MOLAR};
  for(int quadrant = 1; quadrant <= 4; ++quadrant)
    for(int position = 1; position <= 8; ++position)
    {
      ASSERT_TRUE(DS::is_fdi_number(10 * quadrant + position));
      EXPECT_EQ(DS::tooth_class_of_fdi(10 * quadrant + position), classes[position - 1]);
    }
  for(int fdi : {0, 10, 19, 20, 40, 49, 51, 85, -11, 110})
  {
    EXPECT_FALSE(DS::is_fdi_number(fdi)) << fdi;
    EXPECT_THROW(DS::tooth_class_of_fdi(fdi), DS::Parameter_error) << fdi;
  }
}

TEST(ToothDetection, GeneratedJawsInRandomPoses)
{
  const struct
  {
    DS::Jaw jaw;
    DS::Scan_style style;
    std::uint64_t seed;
  } cases[] = {{DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 11},
               {DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 12},
               {DS::Jaw::LOWER, DS::Scan_style::PLASTER, 13},
               {DS::Jaw::UPPER, DS::Scan_style::PLASTER, 14}};
  for(const auto& c : cases)
  {
    SCOPED_TRACE(DS::to_string(c.jaw) + " " + DS::to_string(c.style) + " seed " + std::to_string(c.seed));
    const DS::Synthetic_jaw jaw = posed_jaw(c.jaw, c.style, c.seed);
    const auto d = DS::detect_teeth(jaw.mesh);
    EXPECT_LT(angle_degrees(d.frame.up, jaw.occlusal_up), 10.);
    EXPECT_TRUE(d.frame.refined_from_features);
    const DS::Seed_scores s = DS::evaluate_seeds(jaw.mesh, CGAL::make_property_map(jaw.face_labels), d.teeth, fdi_of(jaw));
    EXPECT_EQ(s.on_gingiva, 0u);
    EXPECT_GE(s.precision(), 0.995);
    EXPECT_EQ(s.merged, 0u);
    EXPECT_EQ(s.spurious, 0u);
    EXPECT_EQ(s.correct, s.ground_truth_teeth);
    EXPECT_EQ(d.teeth.size(), s.ground_truth_teeth);
    for(std::size_t k = 0; k < d.teeth.size(); ++k)
    {
      EXPECT_EQ(d.teeth[k].order, k);
      EXPECT_EQ(d.teeth[k].value, k % 2 == 0 ? 1. : 0.);
      EXPECT_FALSE(d.teeth[k].vertices.empty());
      if(k > 0)
      {
        EXPECT_GT(d.teeth[k].arch_position, d.teeth[k - 1].arch_position);
      }
    }
    // the frame is orthonormal and right-handed
    const auto& f = d.frame;
    EXPECT_NEAR(f.up * f.up, 1., 1e-9);
    EXPECT_NEAR(f.first_axis * f.up, 0., 1e-9);
    EXPECT_NEAR(CGAL::cross_product(f.first_axis, f.second_axis) * f.up, 1., 1e-9);
  }
}

// orthodontic brackets on every crown (boxes 1.5 mm out of the buccal faces, at mid-crown): no
// feature point on a bracket, the groups and FDI numbers as without them
TEST(ToothDetection, BracketsOnEveryCrown)
{
  for(DS::Jaw j : {DS::Jaw::UPPER, DS::Jaw::LOWER})
  {
    DS::Synthetic_jaw_options o;
    o.jaw = j;
    o.style = j == DS::Jaw::UPPER ? DS::Scan_style::INTRAORAL : DS::Scan_style::PLASTER;
    o.number_of_faces = 12000;
    o.seed = 31;
    o.crowding = 0.4;
    o.brackets = true;
    o.has_pose = true;
    o.pose = DS::random_rigid_transformation(o.seed);
    SCOPED_TRACE(DS::to_string(j) + " " + DS::to_string(o.style) + " with brackets");
    const DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(o);
    const auto d = DS::detect_teeth(jaw.mesh);
    EXPECT_LT(angle_degrees(d.frame.up, jaw.occlusal_up), 10.);
    EXPECT_EQ(d.arch.jaw, j);
    const DS::Seed_scores s = DS::evaluate_seeds(jaw.mesh, CGAL::make_property_map(jaw.face_labels), d.teeth, fdi_of(jaw));
    EXPECT_EQ(s.correct, s.ground_truth_teeth);
    EXPECT_EQ(s.spurious + s.merged + s.on_gingiva, 0u);
    EXPECT_EQ(s.fdi_correct, s.fdi_checked);
    // a bracket is 3 to 4 mm wide and 2.6 mm high; the cusp tips are 3 mm or more from its middle
    std::size_t on_brackets = 0;
    for(const auto& f : d.features)
      for(const auto& t : jaw.teeth)
      {
        ASSERT_TRUE(t.has_bracket);
        on_brackets += CGAL::squared_distance(jaw.mesh.point(f.vertex), t.bracket) < 2.5 * 2.5 ? 1 : 0;
      }
    EXPECT_EQ(on_brackets, 0u);
  }
}

// the jaw vote without a hint: an upper jaw with its palate (an intraoral scan, a plaster model)
// is upper, by the palate cue too, and its teeth are numbered 11-28; a lower one is lower
TEST(ToothDetection, JawIsFoundWithoutAHint)
{
  for(DS::Jaw j : {DS::Jaw::UPPER, DS::Jaw::LOWER})
    for(DS::Scan_style style : {DS::Scan_style::INTRAORAL, DS::Scan_style::PLASTER})
    {
      const std::uint64_t seed = style == DS::Scan_style::INTRAORAL ? 21 : 22;
      SCOPED_TRACE(DS::to_string(j) + " " + DS::to_string(style) + " seed " + std::to_string(seed));
      const DS::Synthetic_jaw jaw = posed_jaw(j, style, seed);
      const auto d = DS::detect_teeth(jaw.mesh);
      EXPECT_EQ(d.arch.jaw, j);
      if(j == DS::Jaw::UPPER)
        EXPECT_GT(d.arch.palate_coverage, 0.5);
      else
        EXPECT_LT(d.arch.palate_coverage, 0.2);
      const DS::Seed_scores s = DS::evaluate_seeds(jaw.mesh, CGAL::make_property_map(jaw.face_labels), d.teeth, fdi_of(jaw));
      EXPECT_EQ(s.fdi_correct, s.ground_truth_teeth);
    }
}

// the same jaw in two poses gives the same teeth (count, order of FDI numbers up to the arch's
// direction) and a frame that moves with it
TEST(ToothDetection, PoseDoesNotChangeTheTeeth)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 21);
  Mesh moved = jaw.mesh;
  const auto motion = DS::random_rigid_transformation(99);
  CGAL::Polygon_mesh_processing::transform(motion, moved);
  const auto a = DS::detect_teeth(jaw.mesh, DS::parameters::jaw(DS::Jaw::LOWER));
  const auto b = DS::detect_teeth(moved, DS::parameters::jaw(DS::Jaw::LOWER));
  ASSERT_EQ(a.teeth.size(), b.teeth.size());
  std::multiset<int> fa, fb;
  for(const auto& t : a.teeth)
    fa.insert(t.fdi);
  for(const auto& t : b.teeth)
    fb.insert(t.fdi);
  EXPECT_EQ(fa, fb);
  EXPECT_LT(angle_degrees(motion(a.frame.up), b.frame.up), 1.);
}

// missing teeth leave gaps: no group on them, and the numbering does not shift the others on a
// lower jaw (its tooth widths are what the numbering expects)
TEST(ToothDetection, MissingTeethAreSkippedInTheNumbering)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 31, {35, 44});
  const auto d = DS::detect_teeth(jaw.mesh, DS::parameters::jaw(DS::Jaw::LOWER));
  const DS::Seed_scores s = DS::evaluate_seeds(jaw.mesh, CGAL::make_property_map(jaw.face_labels), d.teeth, fdi_of(jaw));
  EXPECT_EQ(s.ground_truth_teeth, 12u);
  EXPECT_GE(s.correct, 11u);
  EXPECT_GE(s.fdi_correct + 2, s.fdi_checked);
  for(const auto& t : d.teeth)
  {
    EXPECT_NE(t.fdi, 35);
    EXPECT_NE(t.fdi, 44);
    EXPECT_TRUE(t.fdi / 10 == 3 || t.fdi / 10 == 4) << t.fdi;
  }
}

// a missing central incisor leaves a gap at the midline: one end of it is the midline, so with
// the jaw given every tooth keeps its FDI number (before the gap's ends were midline candidates,
// the gap's middle or the next interstice was chosen and one side was numbered one tooth off)
TEST(ToothDetection, MissingCentralIncisorKeepsTheNumbering)
{
  const struct
  {
    DS::Jaw jaw;
    std::uint64_t seed;
    std::vector<int> missing;
    double crowding;
  } cases[] = {{DS::Jaw::LOWER, 1010, {31}, 0.}, {DS::Jaw::UPPER, 1013, {21}, 0.6}, {DS::Jaw::UPPER, 1005, {14, 21}, 0.}};
  for(const auto& c : cases)
  {
    SCOPED_TRACE(DS::to_string(c.jaw) + " seed " + std::to_string(c.seed));
    const DS::Synthetic_jaw jaw = posed_jaw(c.jaw, DS::Scan_style::INTRAORAL, c.seed, c.missing, c.crowding, 20000);
    const auto d = DS::detect_teeth(jaw.mesh, DS::parameters::jaw(c.jaw));
    const DS::Seed_scores s = DS::evaluate_seeds(jaw.mesh, CGAL::make_property_map(jaw.face_labels), d.teeth, fdi_of(jaw));
    EXPECT_EQ(s.correct, s.ground_truth_teeth);
    EXPECT_EQ(s.fdi_checked, s.ground_truth_teeth);
    EXPECT_EQ(s.fdi_correct, s.fdi_checked);
  }
}

// hints: an up direction hint sets the sign, a jaw hint the FDI quadrants
TEST(ToothDetection, HintsAreFollowed)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 41);
  const auto d = DS::detect_teeth(jaw.mesh, DS::parameters::jaw(DS::Jaw::UPPER));
  EXPECT_EQ(d.arch.jaw, DS::Jaw::UPPER);
  EXPECT_EQ(d.arch.jaw_source, "hint");
  for(const auto& t : d.teeth)
    EXPECT_TRUE(t.fdi / 10 == 1 || t.fdi / 10 == 2) << t.fdi;
  const DS::Occlusal_frame f = DS::compute_occlusal_frame(jaw.mesh, DS::parameters::up_direction(jaw.occlusal_up));
  EXPECT_EQ(f.sign_source, "hint");
  EXPECT_LT(angle_degrees(f.up, jaw.occlusal_up), 10.);
  // the stages one by one give what detect_teeth gives
  const auto features = DS::detect_tooth_features(jaw.mesh, d.frame);
  EXPECT_EQ(features.size(), d.features.size());
  const DS::Dental_arch arch = DS::fit_dental_arch(jaw.mesh, d.frame, features, DS::parameters::jaw(DS::Jaw::UPPER));
  EXPECT_EQ(arch.interstices.size(), d.arch.interstices.size());
  const auto teeth = DS::compute_tooth_seeds(jaw.mesh, d.frame, features, arch);
  ASSERT_EQ(teeth.size(), d.teeth.size());
  for(std::size_t k = 0; k < teeth.size(); ++k)
    EXPECT_EQ(teeth[k].vertices, d.teeth[k].vertices);
}

// the arch model's documented terms are named parameters, read and checked
TEST(ToothDetection, ArchModelTermsAreParameters)
{
  namespace P = DS::parameters;
  const auto o = DS::internal::detection_options(
      P::interstice_prominence(0.4, P::missing_tooth_cost(2.5, P::crown_width_tolerance(0.9))));
  EXPECT_DOUBLE_EQ(o.arch_model.evidence_half, 0.4);
  EXPECT_DOUBLE_EQ(o.arch_model.missing_cost, 2.5);
  EXPECT_DOUBLE_EQ(o.arch_model.width_measurement, 0.9);
  DS::internal::Arch_model_options all;
  all.midline_spread = 7.;
  EXPECT_DOUBLE_EQ(DS::internal::detection_options(P::arch_model_options(all)).arch_model.midline_spread, 7.);
  EXPECT_NE(DS::internal::arch_model_term(all, "gap_width_spread"), nullptr);
  EXPECT_EQ(DS::internal::arch_model_term(all, "no such term"), nullptr);
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 12);
  EXPECT_THROW(DS::detect_teeth(jaw.mesh, P::crown_width_tolerance(0.)), DS::Parameter_error);
  EXPECT_THROW(DS::detect_teeth(jaw.mesh, P::missing_tooth_cost(-1.)), DS::Parameter_error);
  EXPECT_THROW(DS::detect_teeth(jaw.mesh, P::interstice_prominence(-0.1)), DS::Parameter_error);
}

namespace {

// a depth graph made of crowns: each a bump `top` high, `width` mm wide, with a contact `dip` mm
// below its neighbours' tops at its end, and `cusps` feature points spread over it at its top
// (and `deep` more, 3.5 mm below it: the gum behind an incisor); a stretch of top below -4 mm is
// a gap
struct Profile_crown
{
  double width, top, dip;
  int cusps;
  int deep = 0;
};

DS::internal::Arch_profile profile_of(const std::vector<Profile_crown>& crowns)
{
  DS::internal::Arch_profile p;
  p.spacing = 0.5;
  const double start = 4.;
  double s0 = start;
  std::vector<double> h(std::size_t(start / p.spacing), -6.);
  for(const Profile_crown& c : crowns)
  {
    const std::size_t n = std::size_t(std::lround(c.width / p.spacing));
    for(std::size_t k = 0; k < n; ++k)
    {
      const double x = (double(k) + 0.5) / double(n); // 0..1 across the crown
      // flat top, falling by `dip` at both ends
      h.push_back(c.top - c.dip * std::pow(std::abs(2. * x - 1.), 6.));
    }
    for(int f = 0; f < c.cusps; ++f)
    {
      p.feature_s.push_back(s0 + c.width * (double(f) + 0.5) / double(c.cusps));
      p.feature_height.push_back(c.top);
    }
    for(int f = 0; f < c.deep; ++f)
    {
      p.feature_s.push_back(s0 + c.width * (double(f) + 0.5) / double(c.deep));
      p.feature_height.push_back(c.top - 3.5);
    }
    s0 += c.width;
  }
  for(int k = 0; k < 8; ++k)
    h.push_back(-6.);
  p.height = h;
  p.contact = h;
  p.midline_prior = 0.5 * (start + s0);
  return p;
}

std::vector<int> positions(const DS::internal::Arch_model_fit& fit)
{
  std::vector<int> out;
  for(const auto& g : fit.segments)
    if(g.kind == DS::internal::Arch_segment_kind::TOOTH)
      out.push_back(g.second_side ? g.position : -g.position);
  return out;
}

} // namespace

// the arch model on made-up depth graphs: it finds each tooth and its position, the jaw from the
// widths, a missing tooth with an open or a closed space, and the contact of two lower incisors
// that barely shows; a featureless fold past the last molar is no tooth
TEST(ToothDetection, ArchModelLabelsMadeUpArches)
{
  namespace I = DS::internal;
  const double lower[] = {10.5, 11.0, 7.0, 7.0, 7.0, 5.5, 5.0, 5.0, 5.5, 7.0, 7.0, 7.0, 11.0, 10.5};
  const int lower_cusps[] = {4, 5, 2, 1, 1, 1, 1, 1, 1, 1, 1, 2, 5, 4};
  const double upper[] = {9.0, 10.0, 6.5, 7.0, 7.5, 6.5, 8.5, 8.5, 6.5, 7.5, 7.0, 6.5, 10.0, 9.0};
  const int upper_cusps[] = {4, 4, 2, 2, 1, 1, 1, 1, 1, 1, 2, 2, 4, 4};
  auto arch = [](const double* w, const int* cusps) {
    std::vector<Profile_crown> c;
    for(int k = 0; k < 14; ++k)
      c.push_back({w[k], 0., 1.5, cusps[k]});
    return c;
  };
  const std::vector<int> full{-7, -6, -5, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6, 7};
  I::Arch_model_options o;
  {
    const I::Arch_model_fit fit = I::fit_arch_model(profile_of(arch(lower, lower_cusps)), o);
    EXPECT_EQ(positions(fit), full);
    EXPECT_EQ(fit.jaw, DS::Jaw::LOWER);
    EXPECT_GT(fit.jaw_confidence, 0.9);
    EXPECT_NEAR(fit.midline, 4. + 53., 0.6); // the first crown begins at 4 mm
  }
  {
    const I::Arch_model_fit fit = I::fit_arch_model(profile_of(arch(upper, upper_cusps)), o);
    EXPECT_EQ(positions(fit), full);
    EXPECT_EQ(fit.jaw, DS::Jaw::UPPER);
  }
  {
    // the lower left first premolar missing, its space open (a gap) or closed (none)
    std::vector<Profile_crown> open = arch(lower, lower_cusps), closed = open;
    open[10] = {7.0, -6., 0., 0};
    closed.erase(closed.begin() + 10);
    const std::vector<int> expected{-7, -6, -5, -4, -3, -2, -1, 1, 2, 3, 5, 6, 7};
    EXPECT_EQ(positions(I::fit_arch_model(profile_of(open), o)), expected);
    // closed: the premolar that is left is the 4 or the 5 (their widths are equal); 13 teeth, the
    // molars 6 and 7
    const std::vector<int> got = positions(I::fit_arch_model(profile_of(closed), o));
    ASSERT_EQ(got.size(), 13u);
    EXPECT_EQ(std::vector<int>(got.begin(), got.begin() + 10), std::vector<int>(expected.begin(), expected.begin() + 10));
    EXPECT_EQ(std::vector<int>(got.end() - 2, got.end()), (std::vector<int>{6, 7}));
  }
  {
    // two lower central incisors whose contact is only 0.1 mm deep: their widths split them
    std::vector<Profile_crown> c = arch(lower, lower_cusps);
    c[6].dip = 0.1;
    c[7].dip = 0.1;
    EXPECT_EQ(positions(I::fit_arch_model(profile_of(c), o)), full);
  }
  {
    // a featureless fold of gum past the last molar, 5 mm wide and as high as the crowns
    std::vector<Profile_crown> c = arch(lower, lower_cusps);
    c.push_back({5., 0., 1.5, 0});
    const I::Arch_model_fit fit = I::fit_arch_model(profile_of(c), o);
    EXPECT_EQ(positions(fit), full);
    EXPECT_EQ(fit.segments.back().kind, I::Arch_segment_kind::TISSUE);
  }
  // a hint fixes the jaw
  o.has_jaw_hint = true;
  o.jaw_hint = DS::Jaw::UPPER;
  EXPECT_EQ(I::fit_arch_model(profile_of(arch(lower, lower_cusps)), o).jaw, DS::Jaw::UPPER);
}

// a minimum's prominence is topographic: each side is read up to a deeper point or 6 mm. In a wide
// interstice whose floor has a bump, the shallower dip is only as prominent as the bump (it cost
// a tooth its place, `Upper012C`'s 17, when it counted the crowns 6 mm away)
TEST(ToothDetection, ArchCandidatesHaveTopographicProminence)
{
  namespace I = DS::internal;
  I::Arch_profile p;
  p.spacing = 0.5;
  std::vector<double> d(12, 2.0);
  for(double x : {1.5, 1.0, 0.5, 0.1, 0.4, 0.6, 0.55, 0.5, 0.8, 1.2, 1.5})
    d.push_back(x);
  d.insert(d.end(), 12, 1.5);
  p.contact = p.height = d;
  const std::vector<I::Arch_candidate> c = I::arch_model::find_candidates(p, I::Arch_model_options());
  std::vector<std::pair<long, double> > minima;
  for(const I::Arch_candidate& k : c)
    if(k.kind == I::Arch_candidate_kind::MINIMUM)
      minima.emplace_back(k.bin, k.prominence);
  ASSERT_EQ(minima.size(), 2u);
  EXPECT_EQ(minima[0].first, 15);
  EXPECT_NEAR(minima[0].second, 1.5 - 0.1, 1e-12); // the valley's floor: to the lower side's top
  EXPECT_EQ(minima[1].first, 19);
  EXPECT_NEAR(minima[1].second, 0.6 - 0.5, 1e-12); // the dip beside it: to the bump between them
}

// an incisor has one crown top: feature points on the gum behind it, 3.5 mm below its incisal edge
// (the palatal gum and papilla of upper incisors), are not its cusps. An upper arch whose four
// incisors each carry two such points is labelled as without them, at the same cost; counted as
// cusps (the term off), they cost the upper labelling more than the lower one, whose narrower
// incisors share them out: the jaw is less sure (on `Upper014C` with 5 um of noise, the lower jaw)
TEST(ToothDetection, ArchModelCountsOneTopPerIncisor)
{
  namespace I = DS::internal;
  const double upper[] = {9.0, 10.0, 6.5, 7.0, 7.5, 6.5, 8.5, 8.5, 6.5, 7.5, 7.0, 6.5, 10.0, 9.0};
  const int upper_cusps[] = {4, 4, 2, 2, 1, 1, 1, 1, 1, 1, 2, 2, 4, 4};
  std::vector<Profile_crown> c, clean;
  for(int k = 0; k < 14; ++k)
  {
    clean.push_back({upper[k], 0., 1.5, upper_cusps[k]});
    c.push_back({upper[k], 0., 1.5, upper_cusps[k], k >= 5 && k <= 8 ? 2 : 0});
  }
  const std::vector<int> full{-7, -6, -5, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6, 7};
  I::Arch_model_options o;
  const I::Arch_model_fit fit = I::fit_arch_model(profile_of(c), o);
  EXPECT_EQ(positions(fit), full);
  EXPECT_EQ(fit.jaw, DS::Jaw::UPPER);
  EXPECT_NEAR(fit.cost, I::fit_arch_model(profile_of(clean), o).cost, 1e-9);
  I::Arch_model_options off = o;
  off.anterior_top_depth = 100.;
  const I::Arch_model_fit counted = I::fit_arch_model(profile_of(c), off);
  EXPECT_GT(counted.cost, fit.cost + 1.);
  EXPECT_LT(counted.other_jaw_cost - counted.cost, fit.other_jaw_cost - fit.cost);
  // a term out of range is refused
  I::Arch_model_options bad = o;
  bad.anterior_top_depth = 0.;
  EXPECT_THROW(I::check_arch_model_options(bad), DS::Parameter_error);
}

// crowding: the six anterior teeth of a lower arch stand at 65 % of their widths along the arch
// (some 12 mm of crowding), two of their contacts weak (0.3 mm). The model finds all 14 teeth and
// says how crowded; without the crowding term (its prior made narrow) it takes the narrow teeth
// for one fewer. An aligned arch is fitted with no crowding. (Upper incisors compressed that much
// are as narrow as lower ones: the jaw is chosen on the uncrowded widths.)
TEST(ToothDetection, ArchModelFindsCrowdedIncisors)
{
  namespace I = DS::internal;
  const double lower[] = {10.5, 11.0, 7.0, 7.0, 7.0, 5.5, 5.0, 5.0, 5.5, 7.0, 7.0, 7.0, 11.0, 10.5};
  const int lower_cusps[] = {4, 5, 2, 1, 1, 1, 1, 1, 1, 1, 1, 2, 5, 4};
  std::vector<Profile_crown> c;
  for(int k = 0; k < 14; ++k)
    c.push_back({(k >= 4 && k <= 9 ? 0.65 : 1.) * lower[k], 0., k == 4 || k == 5 ? 0.3 : 1.5, lower_cusps[k]});
  const std::vector<int> full{-7, -6, -5, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6, 7};
  I::Arch_model_options o;
  const I::Arch_model_fit fit = I::fit_arch_model(profile_of(c), o);
  EXPECT_EQ(positions(fit), full);
  EXPECT_EQ(fit.jaw, DS::Jaw::LOWER);
  EXPECT_LT(fit.crowding, 0.8);
  EXPECT_GT(fit.crowding, 0.7);
  I::Arch_model_options off = o;
  off.crowding_spread = 1e-3;
  const I::Arch_model_fit uncrowded = I::fit_arch_model(profile_of(c), off);
  EXPECT_DOUBLE_EQ(uncrowded.crowding, 1.);
  EXPECT_LT(positions(uncrowded).size(), full.size());
  // not crowded: no crowding
  std::vector<Profile_crown> aligned;
  for(int k = 0; k < 14; ++k)
    aligned.push_back({lower[k], 0., 1.5, lower_cusps[k]});
  EXPECT_DOUBLE_EQ(I::fit_arch_model(profile_of(aligned), o).crowding, 1.);
}

// a blocked-out tooth: a lower first premolar stands out of the arch line, between two deep
// contacts, and shows 2.5 mm of its 7 mm along the arch (its neighbours have closed the rest of
// its space). With the displaced-tooth term the model keeps it (14 teeth at their positions);
// without it (share 0) the narrow crown is no tooth, and the canine takes its place. A 1.5 mm
// sliver is no tooth either way; an aligned arch is labelled alike with and without the term
TEST(ToothDetection, ArchModelKeepsABlockedOutPremolar)
{
  namespace I = DS::internal;
  const double lower[] = {10.5, 11.0, 7.0, 7.0, 7.0, 5.5, 5.0, 5.0, 5.5, 7.0, 7.0, 7.0, 11.0, 10.5};
  const int lower_cusps[] = {4, 5, 2, 1, 1, 1, 1, 1, 1, 1, 1, 2, 5, 4};
  auto arch = [&](double premolar_width) {
    std::vector<Profile_crown> c;
    for(int k = 0; k < 14; ++k)
      c.push_back({k == 3 ? premolar_width : lower[k], 0., 1.5, lower_cusps[k]});
    return c;
  };
  const std::vector<int> full{-7, -6, -5, -4, -3, -2, -1, 1, 2, 3, 4, 5, 6, 7};
  I::Arch_model_options o;
  ASSERT_GT(o.displaced_share, 0.);
  EXPECT_EQ(positions(I::fit_arch_model(profile_of(arch(2.5)), o)), full);
  I::Arch_model_options off = o;
  off.displaced_share = 0;
  EXPECT_EQ(positions(I::fit_arch_model(profile_of(arch(2.5)), off)).size(), full.size() - 1);
  EXPECT_EQ(positions(I::fit_arch_model(profile_of(arch(1.5)), o)).size(), full.size() - 1);
  EXPECT_EQ(positions(I::fit_arch_model(profile_of(arch(1.5)), off)).size(), full.size() - 1);
  // and an aligned arch is labelled as before
  EXPECT_EQ(positions(I::fit_arch_model(profile_of(arch(7.0)), o)), full);
  EXPECT_EQ(positions(I::fit_arch_model(profile_of(arch(7.0)), off)), full);
  // out-of-range terms are refused
  I::Arch_model_options bad = o;
  bad.displaced_share = 1.;
  EXPECT_THROW(I::check_arch_model_options(bad), DS::Parameter_error);
}

// no teeth: a clear Input_error, not a crash
TEST(ToothDetection, MeshesWithoutTeethAreRejected)
{
  Mesh empty;
  EXPECT_THROW(DS::detect_teeth(empty), DS::Input_error);
  Mesh plate;
  CGAL::make_grid(40, 30, plate, [](int i, int j) { return Point(i, j, 0.); }, true);
  EXPECT_THROW(DS::detect_teeth(plate), DS::Input_error);
  Mesh sphere;
  CGAL::make_icosahedron(sphere, Point(0, 0, 0), 20.);
  EXPECT_THROW(DS::detect_teeth(sphere), DS::Input_error);
  // a bad threshold is a Parameter_error
  const DS::Synthetic_jaw& jaw = test_helpers::small_jaw();
  EXPECT_THROW(DS::detect_teeth(jaw.mesh, DS::parameters::spoke_spacing(0.)), DS::Parameter_error);
  EXPECT_THROW(DS::detect_teeth(jaw.mesh, DS::parameters::seed_depth(-1.)), DS::Parameter_error);
  EXPECT_THROW(DS::detect_teeth(jaw.mesh, DS::parameters::seed_saddle_depth(-0.1)), DS::Parameter_error);
  EXPECT_THROW(DS::detect_teeth(jaw.mesh, DS::parameters::missing_tooth_cost(-1.)), DS::Parameter_error);
}

// a tooth of the arch without a feature point over a stretch that holds only gum gets no seed
// patch: a generated lower jaw without its 35, and an arch to which a 35 is added over the gap
// (the gum there lies more than feature_depth below the occlusal plane); the other teeth keep
// theirs. With a feature_depth deeper than the gap's gum, the made-up tooth has a patch (on the gum)
TEST(ToothDetection, NoSeedPatchWhereNoCrownReaches)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 31, {35});
  const auto d = DS::detect_teeth(jaw.mesh, DS::parameters::jaw(DS::Jaw::LOWER));
  const auto features = DS::detect_tooth_features(jaw.mesh, d.frame);
  DS::Dental_arch arch = DS::fit_dental_arch(jaw.mesh, d.frame, features, DS::parameters::jaw(DS::Jaw::LOWER));
  std::size_t k34 = arch.teeth.size(), k36 = arch.teeth.size();
  for(std::size_t k = 0; k < arch.teeth.size(); ++k)
  {
    k34 = arch.teeth[k].fdi == 34 ? k : k34;
    k36 = arch.teeth[k].fdi == 36 ? k : k36;
  }
  ASSERT_LT(k34, arch.teeth.size());
  ASSERT_LT(k36, arch.teeth.size());
  ASSERT_EQ(k34 < k36 ? k36 - k34 : k34 - k36, 1u); // the gap lies between them
  const auto before = DS::compute_tooth_seeds(jaw.mesh, d.frame, features, arch);
  DS::Arch_tooth gap;
  const DS::Arch_tooth& a = arch.teeth[std::min(k34, k36)];
  const DS::Arch_tooth& b = arch.teeth[std::max(k34, k36)];
  gap.begin = a.end;
  gap.end = b.begin;
  gap.fdi = 35;
  gap.position = 5;
  ASSERT_GT(gap.end - gap.begin, 3.); // an open space
  arch.teeth.insert(arch.teeth.begin() + long(std::max(k34, k36)), gap);
  const auto after = DS::compute_tooth_seeds(jaw.mesh, d.frame, features, arch);
  EXPECT_EQ(after.size(), before.size());
  for(const auto& t : after)
    EXPECT_NE(t.fdi, 35);
  const auto deep = DS::compute_tooth_seeds(jaw.mesh, d.frame, features, arch, DS::parameters::feature_depth(30.));
  EXPECT_EQ(deep.size(), before.size() + 1);
}

// the bumps of a seed patch's height: one without a feature point is left out when a saddle
// deeper than the threshold parts it from the rest, and kept otherwise
TEST(ToothDetection, FeaturelessBumpsLeaveTheSeedPatch)
{
  // vertices on a path: 0 - 1 - 2 - 3 - 4 - 5
  std::vector<std::vector<std::size_t> > path(6);
  for(std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    path[i].push_back(i + 1);
    path[i + 1].push_back(i);
  }
  // a crown top at 1 (2 mm), a saddle at 3 (1 mm), a second bump at 4 (1.6 mm)
  const std::vector<double> height{1.0, 2.0, 1.5, 1.0, 1.6, 1.2};
  auto kept = [&](std::vector<std::size_t> marked, double saddle_depth) {
    std::vector<std::size_t> patch{0, 1, 2, 3, 4, 5};
    DS::internal::drop_featureless_bumps(patch, height, path, marked, saddle_depth);
    std::sort(patch.begin(), patch.end());
    return patch;
  };
  EXPECT_EQ(kept({1}, 0.3), (std::vector<std::size_t>{0, 1, 2, 3}));   // 0.6 mm deep saddle
  EXPECT_EQ(kept({1}, 0.8), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5})); // shallower than 0.8
  EXPECT_EQ(kept({1, 4}, 0.3), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5})); // a feature on it
  EXPECT_EQ(kept({4}, 0.3), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5})); // the highest one stays
  // vertices outside the patch are not walked over: without 3, the two bumps are two parts, and
  // parts are not this function's business
  std::vector<std::size_t> parts{0, 1, 2, 4, 5};
  DS::internal::drop_featureless_bumps(parts, height, path, {1}, 0.3);
  EXPECT_EQ(parts.size(), 5u);
  // the threshold is a named parameter of detect_teeth() (a negative one is refused above)
  EXPECT_DOUBLE_EQ(DS::internal::detection_options(DS::parameters::seed_saddle_depth(0.7)).seed_saddle_depth, 0.7);
  EXPECT_DOUBLE_EQ(DS::internal::detection_options(DS::parameters::default_values()).seed_saddle_depth, 0.3);
}

// a feature is the highest point of the surface around it as reached over the surface: a higher
// point within feature_radius across the air (a neighbouring crown's flank beside a crowded incisor)
// does not hide it, a higher point reached over the surface within that radius does
TEST(ToothDetection, FeaturesAreTopsOverTheSurface)
{
  // a bump 1 mm high at the origin, and beside it a ramp 1.6 mm high at x = 1.4 (grid of 0.2 mm)
  auto height = [](double x, double y) { return x < 1.3 ? std::exp(-(x * x + y * y) / 2.) : 1.6 - 0.2 * (x - 1.4); };
  // the grid over [-2.4, 40] x [-2.4, 4.4] (as wide as an arch), without the cells between x = 1 and 1.4 below y = 2.4
  // when `slit`: then the bump and the ramp meet only over 2.4 mm from the bump's top
  auto surface = [&](bool slit) {
    std::vector<Point> points;
    std::vector<std::vector<std::size_t> > faces;
    const int nx = 212, ny = 34;
    for(int i = 0; i <= nx; ++i)
      for(int j = 0; j <= ny; ++j)
      {
        const double x = -2.4 + 0.2 * i, y = -2.4 + 0.2 * j;
        points.push_back(Point(x, y, height(x, y)));
      }
    auto id = [&](int i, int j) { return std::size_t(i * (ny + 1) + j); };
    for(int i = 0; i < nx; ++i)
      for(int j = 0; j < ny; ++j)
      {
        const double x = -2.4 + 0.2 * i, y = -2.4 + 0.2 * j;
        if(slit && x > 0.99 && x < 1.39 && y < 2.39)
          continue;
        faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    Mesh m;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, m);
    return m;
  };
  DS::Occlusal_frame frame;
  frame.origin = Point(0, 0, 1);
  auto has_tip_at_origin = [&](const Mesh& m) {
    for(const auto& f : DS::detect_tooth_features(m, frame, DS::parameters::feature_rim_margin(0.)))
      if(CGAL::squared_distance(f.point, Point(0, 0, 1)) < 0.01)
        return true;
    return false;
  };
  // the ramp 1.4 mm away across the slit: the bump's top is a feature
  EXPECT_TRUE(has_tip_at_origin(surface(true)));
  // the ramp reached over the surface within 2 mm: it is not
  EXPECT_FALSE(has_tip_at_origin(surface(false)));
}

// evaluate_seeds on configurations whose answer is known
TEST(SeedScores, KnownConfigurations)
{
  const DS::Synthetic_jaw& jaw = test_helpers::small_jaw();
  const Mesh& m = jaw.mesh;
  typedef Mesh::Vertex_index V;
  // one group per tooth: its vertices all of whose faces are that tooth
  std::map<int, DS::Tooth_seed<V> > by_tooth;
  std::vector<V> gum;
  for(V v : vertices(m))
  {
    const std::vector<int> l = DS::labels_around_vertex(m, CGAL::make_property_map(jaw.face_labels), v);
    if(l.size() == 1 && l[0] > 0)
      by_tooth[l[0]].vertices.push_back(v);
    if(l.size() == 1 && l[0] == 0 && gum.size() < 10)
      gum.push_back(v);
  }
  std::vector<DS::Tooth_seed<V> > seeds;
  for(auto& t : by_tooth)
  {
    t.second.fdi = jaw.teeth[t.first - 1].fdi;
    seeds.push_back(t.second);
  }
  const auto labels = CGAL::make_property_map(jaw.face_labels);
  DS::Seed_scores s = DS::evaluate_seeds(m, labels, seeds, fdi_of(jaw));
  EXPECT_EQ(s.correct, jaw.teeth.size());
  EXPECT_EQ(s.lost + s.split + s.merged + s.spurious + s.on_gingiva, 0u);
  EXPECT_EQ(s.precision(), 1.);
  EXPECT_EQ(s.fdi_correct, jaw.teeth.size());
  // two teeth in one group: one merged group, one lost tooth
  std::vector<DS::Tooth_seed<V> > merged(seeds.begin() + 2, seeds.end());
  DS::Tooth_seed<V> two = seeds[0];
  two.vertices.insert(two.vertices.end(), seeds[1].vertices.begin(), seeds[1].vertices.end());
  merged.push_back(two);
  s = DS::evaluate_seeds(m, labels, merged);
  EXPECT_EQ(s.merged, 1u);
  EXPECT_EQ(s.lost, 1u);
  EXPECT_EQ(s.correct, jaw.teeth.size() - 2);
  // a tooth in two groups: split; a group on the gingiva: spurious
  std::vector<DS::Tooth_seed<V> > split = seeds;
  split.push_back(seeds[0]);
  DS::Tooth_seed<V> on_gum;
  on_gum.vertices = gum;
  split.push_back(on_gum);
  s = DS::evaluate_seeds(m, labels, split);
  EXPECT_EQ(s.split, 1u);
  EXPECT_EQ(s.spurious, 1u);
  EXPECT_EQ(s.on_gingiva, gum.size());
  ASSERT_EQ(s.group_on_gingiva.size(), split.size());
  EXPECT_EQ(s.group_on_gingiva.back(), gum.size()); // all of them in the group on the gum
  EXPECT_EQ(s.group_on_gingiva.front(), 0u);
  EXPECT_LT(s.precision(), 1.);
}
