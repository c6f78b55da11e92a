// Data-driven: every real scan of the evaluation folder loads with all its faces and labels.
// The folder is DENTAL_SEGMENTATION_EVAL_DIR (set by CMake from the cache variable of the same
// name, default ../shared/data/eval next to the source tree); without it the tests are skipped.
#include <CGAL/Dental_segmentation/Harmonic_field.h>
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>

#include "test_helpers.h"
#include "tooth_positions.h"

#include <gtest/gtest.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>

namespace DS = CGAL::Dental_segmentation;
namespace fs = std::filesystem;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {
std::vector<fs::path> eval_files()
{
  const char* dir = std::getenv("DENTAL_SEGMENTATION_EVAL_DIR");
  std::vector<fs::path> files;
  if(dir == nullptr || !fs::is_directory(dir))
    return files;
  for(const auto& e : fs::recursive_directory_iterator(dir))
    if(e.is_regular_file() && e.path().extension() == ".ply")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// where a user clicks a tooth the method missed: the highest vertex, in the occlusal frame, of the
// ground-truth tooth `label`'s faces
CGAL::Epick::Point_3 crown_top(const DS::IO::Scan<Mesh>& scan, int label, const DS::Occlusal_frame& frame)
{
  double top = -std::numeric_limits<double>::infinity();
  CGAL::Epick::Point_3 click(0, 0, 0);
  for(std::size_t i = 0; i < scan.input.triangles.size(); ++i)
    if(scan.input.face_labels[i] == label)
      for(std::size_t c : scan.input.triangles[i])
      {
        const auto& q = scan.input.points[c];
        const CGAL::Epick::Point_3 p(q[0], q[1], q[2]);
        if(frame.height(p) > top)
        {
          top = frame.height(p);
          click = p;
        }
      }
  return click;
}

// a new tooth clicked at `click` on a fresh segmentation, then update(); false when the click's
// vertex was cut away with the gingiva
bool click_new_tooth(DS::Segmentation<Mesh>& c, const CGAL::Epick::Point_3& click)
{
  try
  {
    c.add_seed(c.nearest_vertex(click), int(c.teeth().size()) + 1);
  }
  catch(const DS::Parameter_error&)
  {
    return false;
  }
  c.update();
  return true;
}
} // namespace

TEST(RealScans, EveryScanLoadsWithAllFacesAndLabels)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR to a folder of labelled PLY files "
                    "(default ../shared/data/eval); skipped";
  std::size_t teeth_total = 0, repaired = 0;
  for(const auto& f : files)
  {
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    ASSERT_NO_THROW(DS::IO::read_scan(f.string(), scan));
    ASSERT_TRUE(scan.has_labels());
    ASSERT_EQ(scan.input.face_labels.size(), scan.input.triangles.size());
    ASSERT_GT(scan.input.triangles.size(), 1000u);
    // every input face is in the mesh unless it is degenerate, and maps back to itself
    EXPECT_EQ(scan.mesh.number_of_faces() + scan.report.degenerate_faces + scan.report.duplicate_faces,
              scan.input.triangles.size());
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(scan.mesh));
    std::size_t i = 0;
    for(auto fd : faces(scan.mesh))
    {
      ASSERT_EQ(scan.mesh_face[scan.input_face[i]], fd);
      ++i;
    }
    // labels written back on the input's faces are exactly the input's labels
    const std::vector<int> on_mesh = scan.labels_on_mesh_faces();
    ASSERT_EQ(on_mesh.size(), scan.mesh.number_of_faces());
    const auto back = scan.labels_on_input_faces(CGAL::make_property_map(on_mesh));
    for(std::size_t k = 0; k < back.size(); ++k)
    {
      if(scan.mesh_face[k] != Mesh::null_face())
      {
        ASSERT_EQ(back[k], scan.input.face_labels[k]);
      }
    }
    std::set<int> teeth(scan.input.face_labels.begin(), scan.input.face_labels.end());
    teeth.erase(0);
    EXPECT_GE(teeth.size(), 1u);
    EXPECT_LE(teeth.size(), 16u);
    EXPECT_EQ(*std::min_element(scan.input.face_labels.begin(), scan.input.face_labels.end()), 0);
    teeth_total += teeth.size();
    repaired += scan.report.unchanged() ? 0 : 1;
    std::cout << "  " << fs::relative(f, f.parent_path().parent_path()).string() << ": "
              << scan.input.triangles.size() << " faces, " << teeth.size() << " teeth, merged "
              << scan.report.merged_points << ", non-manifold edges " << scan.report.non_manifold_edges
              << ", degenerate " << scan.report.degenerate_faces << ", reoriented " << scan.report.reoriented_faces
              << ", components " << scan.report.connected_components << " (largest "
              << scan.report.faces_in_largest_component << " faces)\n";
    // after welding, one piece holds nearly all faces. Not all: alsheghri Upper014C has a real
    // 630-face piece (parts of three teeth) cut off by a 0.5-2.5 mm gap in the scan.
    EXPECT_GT(double(scan.report.faces_in_largest_component), 0.9 * double(scan.mesh.number_of_faces()));
  }
  std::cout << files.size() << " real scans, " << teeth_total << " teeth, " << repaired << " repaired\n";
}

// The harmonic field on every real scan stays inside the range of its constraints (the maximum
// principle), with no NaN: teeth constrained to alternate 0 / 1 (their vertices all of whose
// faces are of that tooth), the scan's boundary to 0.5, as in the perfect-seed prototype.
TEST(RealScans, HarmonicFieldKeepsTheMaximumPrinciple)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  for(const auto& f : files)
  {
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    const std::vector<int> face_label = scan.labels_on_mesh_faces();
    for(DS::Constraint_form form : {DS::Constraint_form::HARD, DS::Constraint_form::PENALTY})
    {
      DS::Harmonic_field<Mesh> h(scan.mesh, DS::Concavity_aware_cotangent_weights<>(),
                                 DS::parameters::constraint_form(form));
      for(auto v : vertices(scan.mesh))
      {
        if(is_border(v, scan.mesh))
        {
          h.add_constraint(v, 0.5);
          continue;
        }
        const std::vector<int> l = DS::labels_around_vertex(scan.mesh, CGAL::make_property_map(face_label), v);
        if(l.size() == 1 && l[0] > 0)
          h.add_constraint(v, l[0] % 2);
      }
      std::vector<double> field(scan.mesh.number_of_vertices());
      ASSERT_NO_THROW(h.update(CGAL::make_property_map(field)));
      const double lo = *std::min_element(field.begin(), field.end());
      const double hi = *std::max_element(field.begin(), field.end());
      const double tolerance = form == DS::Constraint_form::HARD ? 1e-9 : 1e-6;
      EXPECT_GE(lo, -tolerance);
      EXPECT_LE(hi, 1. + tolerance);
    }
  }
}

// Steps 1 and 2 on every real scan: floors under the measured scores (97.8 % of teeth with exactly
// one group, 0.2 % spurious groups, 99.75 % of seed vertices in their own tooth, 38 of the 40 full
// arches numbered 7-7; see the manual), so that a change that loses or misnumbers teeth fails here.
TEST(RealScans, ToothSeedsFindTheTeeth)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  DS::Seed_scores total;
  // the scans whose 14 teeth all have one group each and no group is spurious: most are full
  // arches of second molar to second molar, which the numbering should give as one full set
  // (17-27 or 37-47) rather than skip a position next to a last molar
  std::size_t full_arches = 0, numbered_as_full_set = 0;
  std::set<int> upper_set, lower_set;
  for(int q : {1, 2})
    for(int p = 1; p <= 7; ++p)
    {
      upper_set.insert(10 * q + p);
      lower_set.insert(10 * (q + 2) + p);
    }
  for(const auto& f : files)
  {
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    const std::vector<int> face_label = scan.labels_on_mesh_faces();
    const auto d = DS::detect_teeth(scan.mesh);
    const DS::Seed_scores s = DS::evaluate_seeds(scan.mesh, CGAL::make_property_map(face_label), d.teeth);
    EXPECT_GE(s.correct, s.ground_truth_teeth / 2) << "fewer than half the teeth found";
    total += s;
    if(s.ground_truth_teeth == 14 && s.correct == 14 && s.groups == 14)
    {
      std::set<int> fdi;
      for(const auto& t : d.teeth)
        fdi.insert(t.fdi);
      ++full_arches;
      numbered_as_full_set += fdi == upper_set || fdi == lower_set;
    }
  }
  std::cout << total.correct << " of " << total.ground_truth_teeth << " teeth with one group, " << total.spurious
            << " spurious of " << total.groups << " groups, seed precision " << total.precision() << ", "
            << total.on_gingiva << " seed vertices on the gingiva; "
            << numbered_as_full_set << " of " << full_arches << " arches of 14 numbered 7-7\n";
  // measured 836 of 854 with the arch model, per-cusp caps of 2.5 mm and one crown top per
  // anterior tooth (835 without it; 838 with the rules the model replaced, and the patches cut at
  // one depth below the tooth's highest tip)
  EXPECT_GE(double(total.correct), 0.972 * double(total.ground_truth_teeth));
  EXPECT_LE(double(total.spurious), 0.01 * double(total.groups));
  EXPECT_GE(total.precision(), 0.99);
  // measured 23 of 19343, one group on a retromolar pad that has feature points (31 before one
  // crown top per anterior tooth, 8 of them on the gum behind upper incisors; 7 of 18889 with the
  // patches cut at one depth below the tooth's highest tip, which left upper molars' buccal cusps
  // out of their patches)
  EXPECT_LE(total.on_gingiva, 27u);
  // measured 1: a tooth of the arch model that reaches over the next tooth's cusp
  EXPECT_LE(total.merged, 3u);
  // measured 38 of 40 with the arch model (36 of 41 before it; 33 of 38 before the step splits of front groups, 30 before a skipped
  // position had a cost); the other 5 skip a premolar on
  // both sides or a canine, with third molars (orthodontic extractions, most likely), and keep
  // that numbering at any gap cost up to 3
  EXPECT_GE(double(numbered_as_full_set), 0.8 * double(full_arches));
}

// the whole method on every real scan: floors a little below what it reaches (see the user
// manual's table), so that a regression fails
TEST(RealScans, SegmentationAccuracyFloors)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  double tsa = 0, iou = 0, boundary = 0;
  std::size_t teeth = 0, found = 0, with_boundary = 0, new_teeth = 0;
  for(const auto& f : files)
  {
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    std::vector<int> labels;
    try
    {
      const DS::Segmentation<Mesh> s(scan.mesh);
      labels = scan.labels_on_input_faces(CGAL::make_property_map(s.face_labels()));
      new_teeth += s.review().new_teeth;
    }
    catch(const DS::Error& e)
    {
      ADD_FAILURE() << e.what();
      continue;
    }
    const DS::Segmentation_scores sc = DS::evaluate_segmentation(scan.input, scan.input.face_labels, labels);
    EXPECT_GE(sc.found, sc.ground_truth_teeth / 2);
    // the worst scan, wei546 22_down (0.817), has a retromolar pad as high as the last molar's
    // cusps, with feature points on it in that molar's group
    EXPECT_GE(sc.tsa_binary, 0.80);
    tsa += sc.tsa_binary;
    iou += sc.mean_iou;
    teeth += sc.ground_truth_teeth;
    found += sc.found;
    if(!std::isnan(sc.boundary_error))
    {
      boundary += sc.boundary_error;
      ++with_boundary;
    }
  }
  const double n = double(files.size());
  std::cout << "segment_teeth on " << files.size() << " scans: TSA_binary " << tsa / n << ", found " << found << " of "
            << teeth << ", mean IoU " << iou / n << ", boundary " << boundary / double(with_boundary) << " mm\n";
  // measured 0.972, 834 of 854, 0.937 and 0.169 mm (0.970, 832, 0.933, 0.178 without the gum far
  // from the teeth at 0.5; 0.954, 815, 0.909, 0.229 before the arch
  // model and the per-cusp caps of the seed patches)
  EXPECT_GE(tsa / n, 0.96);
  EXPECT_GE(double(found), 0.96 * double(teeth));
  EXPECT_GE(iou / n, 0.92);
  EXPECT_LE(boundary / double(with_boundary), 0.2);
  // crowns left in the gingiva that the check against the model made teeth (3 measured: 12_down,
  // 14_down, 18_down, each a tooth found)
  EXPECT_GE(new_teeth, 2u);
}

// the jaw and the FDI numbers of steps 1-2: the jaw against the file names, the numbers against the
// tooth positions the originals keep (the wei546 and Alsheghri VTPs, in ../real next to the
// evaluation folder), with and without the jaw as a hint
TEST(RealScans, JawAndFdiNumbers)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  const fs::path originals = fs::path(std::getenv("DENTAL_SEGMENTATION_EVAL_DIR")) / ".." / "real";
  std::size_t jaw_known = 0, jaw_right = 0, checked[2] = {0, 0}, right[2] = {0, 0};
  for(const auto& f : files)
  {
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    const std::string jaw = tooth_positions::jaw_from_name(f.string());
    const std::vector<int> face_label = scan.labels_on_mesh_faces();
    const std::map<int, int> fdi = fs::is_directory(originals)
        ? tooth_positions::fdi_of_labels(scan.input.face_labels,
                                         tooth_positions::original_file(scan.input.comments, originals.string()), jaw)
        : std::map<int, int>();
    for(int hint = 0; hint < 2; ++hint)
    {
      if(hint && (jaw.empty() || fdi.empty()))
        continue;
      const DS::Jaw j = jaw == "upper" ? DS::Jaw::UPPER : DS::Jaw::LOWER;
      const auto d = hint ? DS::detect_teeth(scan.mesh, DS::parameters::jaw(j)) : DS::detect_teeth(scan.mesh);
      if(!hint && !jaw.empty())
      {
        ++jaw_known;
        jaw_right += DS::to_string(d.arch.jaw) == jaw ? 1 : 0;
      }
      const DS::Seed_scores s = DS::evaluate_seeds(scan.mesh, CGAL::make_property_map(face_label), d.teeth, fdi);
      if(f.string().find("wei546") != std::string::npos)
      {
        checked[hint] += s.fdi_checked;
        right[hint] += s.fdi_correct;
      }
    }
  }
  std::cout << "jaw right on " << jaw_right << " of " << jaw_known << " scans; FDI right on the wei546 scans " << right[0]
            << " of " << checked[0] << " groups, with the jaw as a hint " << right[1] << " of " << checked[1] << "\n";
  // measured 61 of 61 (60 with the vote of incisor width and palate before the arch model)
  EXPECT_GE(jaw_right + 1, jaw_known);
  if(!fs::is_directory(originals))
    return; // no tooth positions to check the numbers against
  // measured 573 of 583 without and with the hint (548 of 586 before the arch model)
  EXPECT_GE(double(right[0]), 0.97 * double(checked[0]));
  EXPECT_GE(double(right[1]), 0.97 * double(checked[1]));
  EXPECT_GT(checked[0], 500u);
}

// one click on each tooth the method misses and labels gingiva (at the crown's highest point in
// the occlusal frame, as a new tooth) brings it back: its seeds are the crown top around the click,
// as a detected tooth's. Measured 7 of the 19 such teeth of the 62 scans (with the click's ring
// alone, 5 of 17 before one crown top per anterior tooth); the others are third molars of under 250 faces and crowded incisors, where the new
// region takes a neighbour's faces
TEST(RealScans, OneClickBringsBackAMissedTooth)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  std::size_t clicks = 0, back = 0;
  for(const auto& f : files)
  {
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    const DS::Segmentation<Mesh> s(scan.mesh);
    const std::vector<int> labels = scan.labels_on_input_faces(CGAL::make_property_map(s.face_labels()));
    const DS::Segmentation_scores sc = DS::evaluate_segmentation(scan.input, scan.input.face_labels, labels);
    const auto& frame = s.detection().frame;
    for(const DS::Tooth_score& t : sc.teeth)
    {
      if(t.found)
        continue;
      // the missed tooth's faces are mostly gingiva
      std::size_t on_gingiva = 0, faces = 0;
      for(std::size_t i = 0; i < scan.input.triangles.size(); ++i)
        if(scan.input.face_labels[i] == t.ground_truth_label)
        {
          ++faces;
          on_gingiva += labels[i] == 0 ? 1 : 0;
        }
      if(2 * on_gingiva < faces)
        continue;
      DS::Segmentation<Mesh> c(scan.mesh);
      if(!click_new_tooth(c, crown_top(scan, t.ground_truth_label, frame)))
        continue; // cut away with the gingiva
      ++clicks;
      const std::vector<int> after = scan.labels_on_input_faces(CGAL::make_property_map(c.face_labels()));
      const DS::Segmentation_scores sa = DS::evaluate_segmentation(scan.input, scan.input.face_labels, after);
      for(const DS::Tooth_score& u : sa.teeth)
        if(u.ground_truth_label == t.ground_truth_label && u.found)
          ++back;
    }
  }
  std::cout << "one click on a missed tooth labelled gingiva: " << back << " of " << clicks << " found\n";
  EXPECT_GE(clicks, 5u);
  // measured 7 of 19 (5 of 17 with the click's ring alone, before one crown top per anterior tooth)
  EXPECT_GE(3 * back, clicks);
}

// a new tooth clicked on each tooth the method misses (at the crown's highest point, as above,
// whatever its faces are labelled) is numbered: beyond the arch's end the next position, between
// two teeth the free one, between two consecutively numbered teeth the neighbour's, one side's
// numbers moving outwards (internal::number_new_tooth()). Scored against the tooth positions the
// wei546 originals keep: the found teeth numbered right, before and after the click
TEST(RealScans, ANewToothIsNumbered)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  const fs::path originals = fs::path(std::getenv("DENTAL_SEGMENTATION_EVAL_DIR")) / ".." / "real";
  if(!fs::is_directory(originals))
    GTEST_SKIP() << "no tooth positions (" << originals.string() << "); skipped";
  std::size_t clicks = 0, right_before = 0, found_before = 0, right_after = 0, found_after = 0, clicked_right = 0,
              clicked_found = 0;
  for(const auto& f : files)
  {
    if(f.string().find("wei546") == std::string::npos)
      continue;
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    const std::map<int, int> fdi = tooth_positions::fdi_of_labels(
        scan.input.face_labels, tooth_positions::original_file(scan.input.comments, originals.string()),
        tooth_positions::jaw_from_name(f.string()));
    if(fdi.empty())
      continue;
    const DS::Segmentation<Mesh> s(scan.mesh);
    const std::vector<int> labels = scan.labels_on_input_faces(CGAL::make_property_map(s.face_labels()));
    const DS::Segmentation_scores sc = DS::evaluate_segmentation(scan.input, scan.input.face_labels, labels);
    // the found teeth numbered right (a tooth's FDI number by its label)
    const auto numbered_right = [&](const DS::Segmentation<Mesh>& x, const DS::Segmentation_scores& scores,
                                    std::size_t& found, int only) {
      std::size_t right = 0;
      for(const DS::Tooth_score& t : scores.teeth)
      {
        const auto truth = fdi.find(t.ground_truth_label);
        if(!t.found || truth == fdi.end() || (only > 0 && t.ground_truth_label != only))
          continue;
        ++found;
        for(const DS::Segmented_tooth& u : x.teeth())
          if(u.label == t.predicted_label && u.fdi == truth->second)
            ++right;
      }
      return right;
    };
    const auto& frame = s.detection().frame;
    for(const DS::Tooth_score& t : sc.teeth)
    {
      if(t.found || fdi.count(t.ground_truth_label) == 0)
        continue;
      DS::Segmentation<Mesh> c(scan.mesh);
      if(!click_new_tooth(c, crown_top(scan, t.ground_truth_label, frame)))
        continue; // cut away with the gingiva
      ++clicks;
      right_before += numbered_right(s, sc, found_before, 0);
      const std::vector<int> after = scan.labels_on_input_faces(CGAL::make_property_map(c.face_labels()));
      const DS::Segmentation_scores sa = DS::evaluate_segmentation(scan.input, scan.input.face_labels, after);
      right_after += numbered_right(c, sa, found_after, 0);
      clicked_right += numbered_right(c, sa, clicked_found, t.ground_truth_label);
    }
  }
  std::cout << clicks << " clicks on missed teeth with known positions: found teeth numbered right " << right_before
            << " of " << found_before << " before, " << right_after << " of " << found_after << " after; the clicked "
            << "tooth found " << clicked_found << " times, numbered right " << clicked_right << "\n";
  EXPECT_GE(clicks, 5u);
  EXPECT_EQ(clicked_right, clicked_found);
  EXPECT_GE(right_after, right_before + 2);
  EXPECT_GE(double(right_after), 0.98 * double(found_after));
}

// a user's numbers: the wei546 scans (whose originals keep the tooth positions) segmented with the
// wrong jaw as a hint, as issue 23 saw three lower jaws called upper on scans kept aside (all their
// numbers wrong), then one set_fdi_number() on the first found tooth along the arch, its true
// number: the jaw and the sides are put right for every tooth; then, while a found tooth's number
// is wrong, one more on the first such tooth (at most three per scan)
TEST(RealScans, OneNumberPutsTheWrongJawRight)
{
  const auto files = eval_files();
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  const fs::path originals = fs::path(std::getenv("DENTAL_SEGMENTATION_EVAL_DIR")) / ".." / "real";
  if(!fs::is_directory(originals))
    GTEST_SKIP() << "no tooth positions (" << originals.string() << "); skipped";
  std::size_t scans = 0, found = 0, right_before = 0, right_one = 0, right_after = 0, corrections = 0;
  for(const auto& f : files)
  {
    if(f.string().find("wei546") == std::string::npos)
      continue;
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    const std::string jaw = tooth_positions::jaw_from_name(f.string());
    const std::map<int, int> fdi = tooth_positions::fdi_of_labels(
        scan.input.face_labels, tooth_positions::original_file(scan.input.comments, originals.string()), jaw);
    if(fdi.empty() || jaw.empty())
      continue;
    DS::Segmentation<Mesh> s(scan.mesh, DS::parameters::jaw(jaw == "upper" ? DS::Jaw::LOWER : DS::Jaw::UPPER));
    const std::vector<int> labels = scan.labels_on_input_faces(CGAL::make_property_map(s.face_labels()));
    const DS::Segmentation_scores sc = DS::evaluate_segmentation(scan.input, scan.input.face_labels, labels);
    // the found teeth, in label order (detected teeth are in arch order), with their true numbers
    std::vector<std::pair<int, int> > truth; // (predicted label, true FDI)
    for(const DS::Tooth_score& t : sc.teeth)
      if(t.found && fdi.count(t.ground_truth_label))
        truth.push_back({t.predicted_label, fdi.at(t.ground_truth_label)});
    std::sort(truth.begin(), truth.end());
    const auto right = [&]() {
      std::size_t n = 0;
      for(const auto& x : truth)
        n += s.teeth()[std::size_t(x.first - 1)].fdi == x.second ? 1 : 0;
      return n;
    };
    ++scans;
    found += truth.size();
    right_before += right();
    for(int k = 0; k < 3; ++k)
    {
      const auto wrong = std::find_if(truth.begin(), truth.end(), [&](const std::pair<int, int>& x) {
        return s.teeth()[std::size_t(x.first - 1)].fdi != x.second;
      });
      if(wrong == truth.end())
        break;
      try
      {
        s.set_fdi_number(wrong->first, wrong->second);
      }
      catch(const DS::Parameter_error&)
      {
        break;
      }
      ++corrections;
      if(k == 0)
        right_one += right();
    }
    right_after += right();
  }
  std::cout << scans << " wei546 scans segmented with the wrong jaw as a hint: " << found << " teeth found, numbered right "
            << right_before << "; after one number " << right_one << " (of the scans that needed one), after at most three ("
            << corrections << " in all) " << right_after << "\n";
  // measured on the 62 scans: 42 scans, 566 teeth found, 0 numbered right; after one number 531
  // (94 %), after at most three (56 in all) 545 (96 %)
  EXPECT_GE(scans, 20u);
  EXPECT_LE(double(right_before), 0.2 * double(found));
  EXPECT_GE(double(right_one), 0.9 * double(found));
  EXPECT_GE(double(right_after), 0.95 * double(found));
}

// corrections on real scans (the largest, and one of each dataset; every scan with
// DENTAL_SEGMENTATION_CORRECTIONS_ON_ALL_SCANS set, about 35 s): twenty of the kinds the
// benchmark times (a gingiva seed on a tooth, a tooth's seed somewhere, a new tooth, a removal, a
// new tooth on the gingiva),
// each with update(), give the labels of a segmentation that extracts every tooth again; and most
// corrections leave most teeth as they were
TEST(RealScans, CorrectionsGiveTheLabelsOfAFreshExtraction)
{
  const auto all = eval_files();
  if(all.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  std::vector<fs::path> files;
  std::set<std::string> datasets;
  for(const auto& f : all)
    if(std::getenv("DENTAL_SEGMENTATION_CORRECTIONS_ON_ALL_SCANS") || f.filename() == "Example_01.ply" || datasets.insert(f.parent_path().filename().string()).second)
      files.push_back(f);
  std::size_t corrections = 0, refined = 0, teeth = 0;
  for(const auto& f : files)
  {
    const std::size_t refined_before = refined, teeth_before = teeth;
    SCOPED_TRACE(f.string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(f.string(), scan);
    DS::Segmentation<Mesh> s(scan.mesh), fresh(scan.mesh);
    ASSERT_EQ(s.face_labels(), fresh.face_labels());
    std::mt19937 random(11);
    std::vector<Mesh::Vertex_index> vertices(scan.mesh.vertices().begin(), scan.mesh.vertices().end());
    for(int k = 0; k < 20 && !s.teeth().empty(); ++k)
    {
      const auto& tooth = s.teeth()[std::size_t(random()) % s.teeth().size()];
      const Mesh::Vertex_index on_tooth = s.nearest_vertex(tooth.seed_points[std::size_t(random()) % tooth.seed_points.size()]);
      const Mesh::Vertex_index anywhere = s.nearest_vertex(scan.mesh.point(vertices[std::size_t(random()) % vertices.size()]));
      const int label = tooth.label, added = int(s.teeth().size()) + 1;
      // for a new tooth on the gingiva: a vertex of a gingiva face about 5 mm from the seed
      Mesh::Vertex_index on_gingiva = on_tooth;
      if(k % 5 == 4)
      {
        double best = 1e300;
        std::size_t fi = 0;
        for(auto f : scan.mesh.faces())
        {
          const auto v = scan.mesh.target(scan.mesh.halfedge(f));
          const double d = std::abs(std::sqrt(CGAL::squared_distance(scan.mesh.point(v), scan.mesh.point(on_tooth))) - 5.);
          if(s.face_labels()[fi++] == 0 && d < best)
          {
            best = d;
            on_gingiva = v;
          }
        }
      }
      const auto apply = [&](DS::Segmentation<Mesh>& seg) {
        switch(k % 5)
        {
        case 0: seg.add_seed(on_tooth, 0); break;
        case 1: seg.add_seed(anywhere, label); break;
        case 2: seg.add_seed(on_tooth, added); break;
        case 3: seg.remove_seeds(on_tooth, 1.); break;
        default: seg.add_seed(seg.nearest_vertex(scan.mesh.point(on_gingiva)), added);
        }
      };
      try
      {
        apply(s);
        apply(fresh);
      }
      catch(const DS::Parameter_error&)
      {
        continue; // a vertex the gingiva cut removed
      }
      s.update();
      fresh.update_all();
      ++corrections;
      refined += s.recomputed_teeth().second;
      teeth += s.teeth().size();
      ASSERT_EQ(s.face_labels(), fresh.face_labels()) << "correction " << k;
    }
    std::cout << f.filename().string() << ": " << refined - refined_before << " of " << teeth - teeth_before
              << " teeth refined again\n";
    // on the 100k-face scan a correction reaches a few teeth (a removal's field reaches farther
    // on the small scans, where the whole extraction takes 10-20 ms anyway)
    if(f.filename() == "Example_01.ply")
    {
      EXPECT_LT(double(refined - refined_before), 0.5 * double(teeth - teeth_before));
    }
  }
  ASSERT_GT(corrections, 40u);
  std::cout << corrections << " corrections on " << files.size() << " scans: " << refined << " of " << teeth
            << " teeth refined again\n";
  EXPECT_LT(double(refined), 0.7 * double(teeth));
}

// with TBB, the labels of every fourth real scan and of the 100k-face one are those of the
// sequential run (CGAL::Sequential_tag) and of a run on one thread
TEST(RealScans, ParallelGivesTheSequentialLabels)
{
  const auto all = eval_files();
  if(all.empty())
    GTEST_SKIP() << "no real scans (DENTAL_SEGMENTATION_EVAL_DIR); skipped";
  if(!DS::internal::tbb_available)
    GTEST_SKIP() << "built without TBB: every run is sequential";
  std::size_t scans = 0;
  for(std::size_t i = 0; i < all.size(); ++i)
  {
    if(i % 4 != 0 && all[i].filename() != "Example_01.ply")
      continue;
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(all[i].string(), scan);
    const DS::Segmentation<Mesh> sequential(scan.mesh, DS::parameters::concurrency_tag(CGAL::Sequential_tag()));
    const DS::Segmentation<Mesh> parallel(scan.mesh);
    EXPECT_EQ(parallel.face_labels(), sequential.face_labels()) << all[i];
    const DS::internal::Thread_limit one(1);
    const DS::Segmentation<Mesh> one_thread(scan.mesh);
    EXPECT_EQ(one_thread.face_labels(), sequential.face_labels()) << all[i];
    ++scans;
  }
  std::cout << scans << " scans: the parallel labels are the sequential ones\n";
}

// the same answer at every resolution: the 100k-face scan subdivided twice at its edges'
// midpoints (1.6M faces, the same surface), its labels carried back to the scan's faces (the
// label of most of each face's 16 descendants), scores within 0.005 of TSA_binary of the scan
// itself and a boundary error of 0.25 mm at most (with the concavity test counting in edges:
// 0.927 and 0.67 mm)
TEST(RealScans, SameLabelsAtSixteenTimesTheFaces)
{
  fs::path file;
  for(const auto& f : eval_files())
    if(f.filename() == "Example_01.ply")
      file = f;
  if(file.empty())
    GTEST_SKIP() << "no Example_01.ply among the real scans (DENTAL_SEGMENTATION_EVAL_DIR); skipped";
  DS::IO::Scan<Mesh> scan;
  DS::IO::read_scan(file.string(), scan);
  const Mesh fine = test_helpers::midpoint_subdivision(test_helpers::midpoint_subdivision(scan.mesh));
  ASSERT_EQ(fine.number_of_faces(), 16 * scan.mesh.number_of_faces());
  const DS::Segmentation<Mesh> coarse(scan.mesh), subdivided(fine);
  std::vector<int> carried(scan.mesh.number_of_faces(), 0);
  for(std::size_t i = 0; i < carried.size(); ++i)
  {
    std::map<int, int> count;
    for(std::size_t k = 0; k < 16; ++k)
      ++count[subdivided.face_labels()[16 * i + k]];
    int best = 0;
    for(const auto& c : count)
      if(c.second > best)
      {
        best = c.second;
        carried[i] = c.first;
      }
  }
  const auto score = [&](const std::vector<int>& on_mesh) {
    return DS::evaluate_segmentation(scan.input, scan.input.face_labels,
                                     scan.labels_on_input_faces(CGAL::make_property_map(on_mesh)));
  };
  const DS::Segmentation_scores a = score(coarse.face_labels()), b = score(carried);
  std::cout << "100k faces: TSA " << a.tsa_binary << ", boundary " << a.boundary_error << " mm; 1.6M faces: TSA "
            << b.tsa_binary << ", boundary " << b.boundary_error << " mm\n";
  EXPECT_EQ(subdivided.teeth().size(), coarse.teeth().size());
  EXPECT_GE(b.tsa_binary, a.tsa_binary - 0.005);
  EXPECT_LE(b.boundary_error, 0.25);
}
