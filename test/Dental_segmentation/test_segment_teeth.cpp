// segment_teeth and Segmentation: the whole method on generated jaws in random poses (labels,
// FDI numbers, boundaries against the generator's), corrections, and errors.
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include <CGAL/Dental_segmentation/tooth_meshes.h>
#include "test_helpers.h"

#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>

namespace DS = CGAL::Dental_segmentation;
using test_helpers::posed_jaw;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef CGAL::Epick::Point_3 Point;

namespace {

DS::Segmentation_scores scores(const DS::Synthetic_jaw& jaw, const std::vector<int>& labels)
{
  return DS::evaluate_segmentation(DS::IO::triangle_soup_of_mesh(jaw.mesh), jaw.face_labels, labels);
}

// the IoU by area of the faces labelled a in `x` and b in `y`
double iou(const Mesh& mesh, const std::vector<int>& x, int a, const std::vector<int>& y, int b)
{
  double i = 0, u = 0;
  for(auto f : mesh.faces())
  {
    const bool p = x[f] == a, q = y[f] == b;
    const double area = CGAL::Polygon_mesh_processing::face_area(f, mesh);
    i += (p && q) ? area : 0.;
    u += (p || q) ? area : 0.;
  }
  return u > 0 ? i / u : 0.;
}

} // namespace

// all four kinds of generated jaws in random poses: each segmented tooth covers one generated
// tooth (IoU >= 0.9) and has its FDI number, binary accuracy and boundaries near the generator's,
// one label per face, a closed loop per tooth, labels of cut-away faces 0, every tooth found. The
// jaws have 20000 faces: at 12000 every tooth is found too (since feature_sharpness went from
// 0.25 to 0.15; before, steps 1-2 lost a tooth of every upper plaster jaw tried), but the upper
// plaster jaw is taken for a lower one (its FDI numbers fail) and the boundaries are 0.21-0.22 mm
// off on the coarser plaster meshes.
TEST(SegmentTeeth, GeneratedJawsInRandomPoses)
{
  int k = 0;
  for(DS::Jaw jaw : {DS::Jaw::LOWER, DS::Jaw::UPPER})
    for(DS::Scan_style style : {DS::Scan_style::INTRAORAL, DS::Scan_style::PLASTER})
    {
      const DS::Synthetic_jaw g = posed_jaw(jaw, style, 400 + std::uint64_t(k++), {}, 0., 20000);
      SCOPED_TRACE(DS::to_string(jaw) + (style == DS::Scan_style::PLASTER ? " plaster" : " intraoral"));
      std::vector<int> labels(g.mesh.number_of_faces(), -1);
      const auto s = DS::segment_teeth(g.mesh, CGAL::make_property_map(labels));
      ASSERT_EQ(s.face_labels(), labels);
      ASSERT_EQ(s.teeth().size(), g.teeth.size());
      for(int l : labels)
      {
        ASSERT_GE(l, 0);
        ASSERT_LE(l, int(s.teeth().size()));
      }
      const DS::Segmentation_scores sc = scores(g, labels);
      std::cout << DS::to_string(jaw) << (style == DS::Scan_style::PLASTER ? " plaster" : " intraoral")
                << ": TSA_binary " << sc.tsa_binary << ", mean IoU " << sc.mean_iou << ", boundary "
                << sc.boundary_error << " mm\n";
      EXPECT_EQ(sc.found, s.teeth().size());
      EXPECT_EQ(sc.spurious, 0u);
      EXPECT_GE(sc.tsa_binary, 0.98);
      EXPECT_GE(sc.mean_iou, 0.95);
      EXPECT_LE(sc.boundary_error, 0.2);
      // each tooth matches a generated one, with its FDI number
      for(const DS::Segmented_tooth& t : s.teeth())
      {
        double best = 0;
        int fdi = 0;
        for(const auto& truth : g.teeth)
        {
          const double x = iou(g.mesh, labels, t.label, g.face_labels, truth.label);
          if(x > best)
          {
            best = x;
            fdi = truth.fdi;
          }
        }
        EXPECT_GE(best, 0.9) << "tooth " << t.fdi;
        EXPECT_EQ(t.fdi, fdi);
        EXPECT_EQ(t.isoloops.method, "isoloop");
        EXPECT_GT(t.isoloops.level, 0.5);
        EXPECT_LT(t.isoloops.level, 1.);
        ASSERT_EQ(t.boundary().size(), 1u) << "tooth " << t.fdi;
        EXPECT_GE(t.boundary().front().size(), 10u);
        EXPECT_GT(t.area, 10.);
        EXPECT_GE(t.confidence, 0.);
        EXPECT_LE(t.confidence, 1.);
        EXPECT_FALSE(t.seed_points.empty());
        EXPECT_TRUE(t.value == 0. || t.value == 1.);
      }
      for(std::size_t t = 1; t < s.teeth().size(); ++t)
        EXPECT_NE(s.teeth()[t].value, s.teeth()[t - 1].value) << "values alternate along the arch";
      // on a plaster model, the faces cut away with the gingiva (the base) are labelled gingiva
      const auto& cut = s.gingiva_cut();
      if(style == DS::Scan_style::PLASTER)
      {
        ASSERT_TRUE(cut.clipped);
        std::vector<char> kept(g.mesh.number_of_faces(), 0);
        for(auto f : cut.mesh.faces())
          kept[cut.input_face[f]] = 1;
        for(std::size_t f = 0; f < kept.size(); ++f)
        {
          if(!kept[f])
          {
            ASSERT_EQ(labels[f], 0) << "a face cut away with the gingiva is gingiva";
          }
        }
      }
      EXPECT_GT(s.times().total, 0.);
    }
}

// the boundary refinement: on a generated jaw it moves the boundaries onto the generator's
// (boundary error and binary accuracy better than the isoloops' alone), the teeth stay the same,
// and each tooth's boundary is a closed polyline through vertices of the kept mesh
// the refinement's phases: no two teeth near each other in one phase, every refined tooth in one
TEST(SegmentTeeth, RefinementPhasesKeepNearTeethApart)
{
  namespace I = DS::internal;
  // six teeth 6 mm wide along a line, 0.5 mm apart (faces: one centroid at each end), the third
  // without a chosen level, and a seventh over the first two (a tooth added by a correction)
  std::vector<CGAL::Epick::Point_3> centroid;
  std::vector<std::vector<std::size_t> > members(8);
  std::vector<DS::Tooth_boundary> boundaries(7);
  for(std::size_t t = 0; t < 6; ++t)
    for(double x : {6.5 * double(t), 6.5 * double(t) + 6.})
    {
      members[t + 1].push_back(centroid.size());
      centroid.emplace_back(x, 0., 0.);
    }
  members[7] = {0, 3};
  for(auto& b : boundaries)
    b.chosen = 0;
  boundaries[2].chosen = -1;
  I::Boundary_options o;
  const auto phases = I::refinement_phases(boundaries, members, centroid, o);
  const std::vector<std::vector<std::size_t> > expected = {{0, 3, 5}, {1, 4}, {6}};
  EXPECT_EQ(phases, expected);
  // a band wider than a tooth: second neighbours are near too (the fourth and the sixth, with the
  // third left out only 7 mm apart)
  o.refinement_band = 7.5;
  const std::vector<std::vector<std::size_t> > wide = {{0, 3}, {1, 4}, {5, 6}};
  EXPECT_EQ(I::refinement_phases(boundaries, members, centroid, o), wide);
}

TEST(SegmentTeeth, RefinementMovesBoundariesOntoTheCreases)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 410, {}, 0., 20000);
  std::vector<int> refined(g.mesh.number_of_faces(), -1), isoloops(refined);
  const auto r = DS::segment_teeth(g.mesh, CGAL::make_property_map(refined));
  const auto i = DS::segment_teeth(g.mesh, CGAL::make_property_map(isoloops), DS::parameters::refinement_band(0.));
  const DS::Segmentation_scores a = scores(g, refined), b = scores(g, isoloops);
  std::cout << "isoloops: TSA_binary " << b.tsa_binary << ", boundary " << b.boundary_error
            << " mm; refined: TSA_binary " << a.tsa_binary << ", boundary " << a.boundary_error << " mm\n";
  ASSERT_EQ(r.teeth().size(), i.teeth().size());
  EXPECT_EQ(a.found, b.found);
  EXPECT_GT(a.tsa_binary, b.tsa_binary + 0.01);
  EXPECT_LT(a.boundary_error, 0.7 * b.boundary_error);
  std::set<Point> kept_points;
  for(auto v : r.gingiva_cut().mesh.vertices())
    kept_points.insert(r.gingiva_cut().mesh.point(v));
  for(std::size_t t = 0; t < r.teeth().size(); ++t)
  {
    const DS::Segmented_tooth& x = r.teeth()[t];
    EXPECT_EQ(x.isoloops.level, i.teeth()[t].isoloops.level) << "the refinement keeps the chosen level";
    EXPECT_EQ(x.isoloops.level_loops.size(), i.teeth()[t].boundary().size());
    ASSERT_EQ(x.boundary().size(), 1u) << "tooth " << x.fdi;
    for(const Point& p : x.boundary().front())
      ASSERT_TRUE(kept_points.count(p)) << "a refined boundary runs along mesh edges";
  }
  std::vector<int> l(g.mesh.number_of_faces());
  EXPECT_THROW(DS::segment_teeth(g.mesh, CGAL::make_property_map(l), DS::parameters::refinement_band(-1.)),
               DS::Parameter_error);
  EXPECT_THROW(DS::segment_teeth(g.mesh, CGAL::make_property_map(l), DS::parameters::refinement_curvature(0.)),
               DS::Parameter_error);
  EXPECT_THROW(DS::segment_teeth(g.mesh, CGAL::make_property_map(l), DS::parameters::refinement_field_weight(-1.)),
               DS::Parameter_error);
}

// one closed mesh per tooth: each tooth's faces cut out and closed, with a volume near the
// generator's tooth's (its crown above the gingiva, closed by a faired patch); a label in two
// parts keeps the larger; gingiva (0) gives no mesh
TEST(SegmentTeeth, ClosedToothMeshes)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 411, {}, 0., 20000);
  const std::vector<DS::Tooth_mesh> truth = DS::extract_tooth_meshes(g.mesh, CGAL::make_property_map(g.face_labels));
  ASSERT_EQ(truth.size(), g.teeth.size());
  std::vector<int> labels(g.mesh.number_of_faces(), -1);
  const auto s = DS::segment_teeth(g.mesh, CGAL::make_property_map(labels));
  const std::vector<DS::Tooth_mesh> teeth = DS::extract_tooth_meshes(g.mesh, CGAL::make_property_map(labels));
  ASSERT_EQ(teeth.size(), s.teeth().size());
  for(std::size_t t = 0; t < teeth.size(); ++t)
  {
    const DS::Tooth_mesh& m = teeth[t];
    SCOPED_TRACE("tooth " + std::to_string(s.teeth()[t].fdi));
    EXPECT_EQ(m.label, int(t) + 1);
    EXPECT_TRUE(m.closed);
    EXPECT_TRUE(CGAL::is_closed(m.mesh));
    EXPECT_EQ(m.holes, 1u);
    EXPECT_EQ(m.faired_holes, 1u);
    EXPECT_EQ(m.dropped_faces, 0u);
    EXPECT_EQ(m.scan_faces, std::size_t(std::count(labels.begin(), labels.end(), m.label)));
    EXPECT_GT(m.mesh.number_of_faces(), m.scan_faces);
    // the generated tooth with the same FDI number, closed the same way
    for(const auto& gt : g.teeth)
      if(gt.fdi == s.teeth()[t].fdi)
      {
        const DS::Tooth_mesh& x = truth[std::size_t(gt.label - 1)];
        EXPECT_TRUE(x.closed);
        EXPECT_NEAR(m.volume, x.volume, 0.1 * x.volume);
      }
  }
  // a label in two parts: the larger is kept, the other counted as left out
  std::vector<int> two(g.face_labels);
  std::size_t moved = 0;
  for(std::size_t f = 0; f < two.size(); ++f)
    if(two[f] == 5 && moved < 10)
    {
      two[f] = 0;
      ++moved;
    }
  const int lone = 5;
  std::size_t far_face = 0;
  for(std::size_t f = 0; f < two.size(); ++f)
    if(two[f] == 12)
    {
      far_face = f;
      break;
    }
  two[far_face] = lone;
  const std::vector<DS::Tooth_mesh> split = DS::extract_tooth_meshes(g.mesh, CGAL::make_property_map(two));
  EXPECT_EQ(split[std::size_t(lone - 1)].dropped_faces, 1u);
  EXPECT_TRUE(split[std::size_t(lone - 1)].closed);
  std::vector<int> none(g.mesh.number_of_faces(), 0);
  EXPECT_TRUE(DS::extract_tooth_meshes(g.mesh, CGAL::make_property_map(none)).empty());
  std::vector<int> wrong(3, 1);
  EXPECT_THROW(DS::internal::tooth_meshes_core(DS::IO::triangle_soup_of_mesh(g.mesh), wrong, true), DS::Parameter_error);

  // written: one file per tooth, named by FDI number (a label without one by its label), each a
  // closed mesh as it was; no temporary file left; a folder that cannot be made is an Error
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "dental_segmentation_tooth_meshes";
  std::filesystem::remove_all(dir);
  std::vector<int> fdi(s.teeth().size() + 1, 0);
  for(const auto& tooth : s.teeth())
    fdi[std::size_t(tooth.label)] = tooth.label == 2 ? 0 : tooth.fdi;
  const std::vector<std::string> files = DS::IO::write_tooth_meshes((dir / "teeth").string(), teeth, fdi, "test");
  ASSERT_EQ(files.size(), teeth.size());
  for(std::size_t t = 0; t < teeth.size(); ++t)
  {
    const std::string name = t == 1 ? "tooth_label2.ply" : "tooth_" + std::to_string(s.teeth()[t].fdi) + ".ply";
    EXPECT_EQ(std::filesystem::path(files[t]).filename().string(), name);
    DS::Tooth_mesh::Mesh back;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(files[t], back)) << files[t];
    EXPECT_EQ(back.number_of_faces(), teeth[t].mesh.number_of_faces());
    EXPECT_TRUE(CGAL::is_closed(back));
  }
  std::size_t entries = 0;
  for(const auto& e : std::filesystem::directory_iterator(dir / "teeth"))
  {
    ++entries;
    EXPECT_EQ(e.path().extension(), ".ply") << e.path();
  }
  EXPECT_EQ(entries, teeth.size());
  {
    std::ofstream((dir / "a_file").string()) << "x";
  }
  EXPECT_THROW(DS::IO::write_tooth_meshes((dir / "a_file" / "teeth").string(), teeth, fdi, "test"), DS::Error);
  std::filesystem::remove_all(dir);
}

// the exact cut along the isoloops: the kept mesh with its edges split on each tooth's chosen
// isoline, so that every point of the isoline is a vertex of the cut mesh, the old vertices are
// unchanged, and each tooth's faces make as much area as its isoloop region
TEST(SegmentTeeth, IsoloopCutRunsAlongTheIsolines)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::PLASTER, 412, {}, 0., 20000);
  std::vector<int> labels(g.mesh.number_of_faces(), -1);
  const auto s = DS::segment_teeth(g.mesh, CGAL::make_property_map(labels), DS::parameters::refinement_band(0.));
  DS::Gingiva_cut::Mesh cut;
  const std::vector<int> cut_labels = s.cut_along_isoloops(cut);
  const auto& kept = s.gingiva_cut().mesh;
  ASSERT_EQ(cut_labels.size(), cut.number_of_faces());
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(cut));
  EXPECT_TRUE(CGAL::is_triangle_mesh(cut));
  EXPECT_GT(cut.number_of_faces(), kept.number_of_faces());
  for(auto v : kept.vertices())
    ASSERT_EQ(cut.point(v), kept.point(v));
  std::vector<double> area(s.teeth().size() + 1, 0.);
  for(auto f : cut.faces())
    area[std::size_t(cut_labels[f])] += CGAL::Polygon_mesh_processing::face_area(f, cut);
  for(const DS::Segmented_tooth& t : s.teeth())
  {
    SCOPED_TRACE("tooth " + std::to_string(t.fdi));
    ASSERT_EQ(t.isoloops.method, "isoloop");
    const double region = t.isoloops.levels[std::size_t(t.isoloops.chosen)].area;
    EXPECT_NEAR(area[std::size_t(t.label)], region, 0.1 * region);
    std::size_t on_vertex = 0, points = 0;
    for(const auto& loop : t.isoloops.level_loops)
      for(const Point& p : loop)
      {
        ++points;
        for(auto v : cut.vertices())
          if(CGAL::squared_distance(cut.point(v), p) < 1e-12)
          {
            ++on_vertex;
            break;
          }
      }
    EXPECT_GT(points, 10u);
    EXPECT_EQ(on_vertex, points) << "every isoline point is a vertex of the cut mesh";
  }
}

// corrections: removing a tooth's seeds drops it, a seed for a new tooth brings it back, a
// gingiva seed on a tooth's seeds shrinks it away; update() without a change of the constrained
// set does not factor again
// a user's number for a tooth: the teeth beyond it move on only as far as they must to stay in
// order along the arch; a number of the other jaw moves every tooth to it, the sides swapped; the
// numbers hold through update() and seeds(), and a bad number changes nothing
TEST(SegmentTeeth, SetFdiNumber)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 311);
  DS::Segmentation<Mesh> s(g.mesh);
  const auto numbers = [&]() {
    std::vector<int> n;
    for(const auto& t : s.teeth())
      n.push_back(t.fdi);
    return n;
  };
  typedef std::vector<int> N;
  const N first = numbers();
  ASSERT_EQ(first, (N{47, 46, 45, 44, 43, 42, 41, 31, 32, 33, 34, 35, 36, 37}));
  const std::vector<int> labels = s.face_labels();
  const DS::Segmentation<Mesh>::Seeds kept = s.seeds();
  // the third tooth is 44: the teeth towards the midline and past it move on by one, up to 38
  s.set_fdi_number(3, 44);
  EXPECT_EQ(numbers(), (N{47, 46, 44, 43, 42, 41, 31, 32, 33, 34, 35, 36, 37, 38}));
  EXPECT_EQ(s.teeth()[2].tooth_class, DS::Tooth_class::PREMOLAR);
  EXPECT_EQ(s.teeth()[5].tooth_class, DS::Tooth_class::INCISOR);
  EXPECT_EQ(s.face_labels(), labels);
  // back to 45: the teeth beyond it are in order already and stay
  s.set_fdi_number(3, 45);
  EXPECT_EQ(numbers(), (N{47, 46, 45, 43, 42, 41, 31, 32, 33, 34, 35, 36, 37, 38}));
  // no place left past the third molar: nothing changes
  EXPECT_THROW(s.set_fdi_number(1, 38), DS::Parameter_error);
  EXPECT_EQ(numbers(), (N{47, 46, 45, 43, 42, 41, 31, 32, 33, 34, 35, 36, 37, 38}));
  EXPECT_THROW(s.set_fdi_number(0, 35), DS::Parameter_error);
  EXPECT_THROW(s.set_fdi_number(15, 35), DS::Parameter_error);
  EXPECT_THROW(s.set_fdi_number(1, 39), DS::Parameter_error);
  EXPECT_THROW(s.set_fdi_number(1, 50), DS::Parameter_error);
  // kept by update() (which changes no label), given back by set_seeds()
  s.update();
  EXPECT_EQ(numbers(), (N{47, 46, 45, 43, 42, 41, 31, 32, 33, 34, 35, 36, 37, 38}));
  EXPECT_EQ(s.face_labels(), labels);
  s.set_seeds(kept);
  s.update();
  EXPECT_EQ(numbers(), first);
  // the jaw was wrong: the first tooth (47, the patient's right) is 27, as a detection that took
  // the jaw for the other finds it (the sides swap with it): every tooth to the upper jaw, mirrored
  s.set_fdi_number(1, 27);
  EXPECT_EQ(numbers(), (N{27, 26, 25, 24, 23, 22, 21, 11, 12, 13, 14, 15, 16, 17}));
  EXPECT_THROW(s.set_fdi_number(1, 17), DS::Parameter_error); // the other end: no place
  // back; and to the upper jaw on the same side, as the number says
  s.set_fdi_number(1, 47);
  EXPECT_EQ(numbers(), first);
  s.set_fdi_number(1, 17);
  EXPECT_EQ(numbers(), (N{17, 16, 15, 14, 13, 12, 11, 21, 22, 23, 24, 25, 26, 27}));
  // a new tooth then is numbered in that jaw: tooth 4 (14) removed, the three before it numbered
  // one place inwards (16, 15, 14: no number left free between 14 and 13), and clicked back
  const DS::Segmented_tooth t4 = s.teeth()[3];
  CGAL::Epick::Vector_3 sum(0, 0, 0);
  for(const Point& p : t4.seed_points)
    sum = sum + (p - CGAL::ORIGIN);
  const Point c = CGAL::ORIGIN + sum / double(t4.seed_points.size());
  double radius = 0;
  for(const Point& p : t4.seed_points)
    radius = (std::max)(radius, std::sqrt(CGAL::squared_distance(p, c)));
  const Mesh::Vertex_index v = s.nearest_vertex(c);
  s.remove_seeds(v, radius + 0.01);
  s.update();
  ASSERT_EQ(s.teeth().size(), 13u);
  s.set_fdi_number(3, 14);
  s.set_fdi_number(2, 15);
  s.set_fdi_number(1, 16);
  EXPECT_EQ(numbers(), (N{16, 15, 14, 13, 12, 11, 21, 22, 23, 24, 25, 26, 27}));
  s.add_seed(v, 14);
  s.update();
  ASSERT_EQ(s.teeth().size(), 14u);
  const N back = numbers();
  EXPECT_NE(back.back(), 0);
  for(int f : back)
    EXPECT_TRUE(f / 10 == 1 || f / 10 == 2) << "tooth " << f << " not of the upper jaw";
  N sorted = back;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "two teeth have one number";
}

TEST(SegmentTeeth, CorrectionsWithUpdate)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 311);
  DS::Segmentation<Mesh> s(g.mesh);
  const std::size_t K = s.teeth().size();
  ASSERT_GE(K, 12u);
  const std::vector<int> before = s.face_labels();
  const std::size_t factorizations = s.harmonic_field().number_of_factorizations();
  s.update();
  EXPECT_EQ(s.harmonic_field().number_of_factorizations(), factorizations);
  EXPECT_EQ(s.face_labels(), before);

  // tooth 4: remove all its seeds
  const DS::Segmented_tooth t4 = s.teeth()[3];
  double radius = 0;
  Point c = CGAL::ORIGIN;
  {
    CGAL::Epick::Vector_3 sum(0, 0, 0);
    for(const Point& p : t4.seed_points)
      sum = sum + (p - CGAL::ORIGIN);
    c = CGAL::ORIGIN + sum / double(t4.seed_points.size());
    for(const Point& p : t4.seed_points)
      radius = (std::max)(radius, std::sqrt(CGAL::squared_distance(p, c)));
  }
  const Mesh::Vertex_index v = s.nearest_vertex(c);
  s.remove_seeds(v, radius + 0.01);
  s.update();
  EXPECT_EQ(s.teeth().size(), K - 1);
  // the first change of the constrained set factors again (with CHOLMOD: the factor that the
  // next changes modify in place)
  EXPECT_EQ(s.harmonic_field().number_of_factorizations(), factorizations + 1);
  // the faces of the removed tooth are now mostly gingiva or its neighbours'
  for(const auto& t : s.teeth())
    EXPECT_LT(iou(g.mesh, s.face_labels(), t.label, before, t4.label), 0.5);

  // a seed for a new tooth at the same place brings it back, valued opposite to its neighbours
  const int added = int(s.teeth().size()) + 1;
  s.add_seed(v, added);
  s.update();
  ASSERT_EQ(s.teeth().size(), K);
  // numbered: its neighbours leave its number free
  EXPECT_EQ(s.teeth().back().fdi, t4.fdi);
  EXPECT_EQ(s.teeth().back().tooth_class, t4.tooth_class);
  EXPECT_EQ(s.teeth().back().value, t4.value);
  EXPECT_GE(iou(g.mesh, s.face_labels(), added, before, t4.label), 0.9); // 1 measured
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
  // the second change modified the factor in place
  EXPECT_EQ(s.harmonic_field().number_of_factorizations(), factorizations + 1);
  EXPECT_GT(s.harmonic_field().number_of_updates(), 0u);
#endif

  // gingiva seeds on every seed of a tooth drop it (it was kept with no seed and no face, and a
  // caller that picked one of its seed points divided by zero), the later teeth's labels go down
  {
    const DS::Segmented_tooth t6 = s.teeth()[5], t7 = s.teeth()[6];
    const std::size_t before_gingiva = s.teeth().size();
    for(const Point& p : t6.seed_points)
      s.add_seed(s.nearest_vertex(p), 0);
    s.update();
    ASSERT_EQ(s.teeth().size(), before_gingiva - 1);
    for(const auto& t : s.teeth())
    {
      EXPECT_FALSE(t.seed_points.empty()) << "tooth " << t.label;
      EXPECT_GT(t.area, 0.) << "tooth " << t.label;
    }
    EXPECT_EQ(s.teeth()[5].seed_points, t7.seed_points);
  }
  // several corrections before one update() use the labels of the last result: a stroke that
  // takes every seed of tooth 2, then a seed for tooth 9, which is tooth 8 after the update
  {
    const DS::Segmented_tooth t2 = s.teeth()[1], t9 = s.teeth()[8];
    const std::size_t teeth_before = s.teeth().size();
    for(const Point& p : t2.seed_points)
      s.add_seed(s.nearest_vertex(p), 0);
    const Point far_side = t9.seed_points.front();
    s.add_seed(s.nearest_vertex(far_side), t9.label);
    s.update();
    ASSERT_EQ(s.teeth().size(), teeth_before - 1);
    const auto& seeds8 = s.teeth()[7].seed_points;
    for(const Point& p : t9.seed_points)
      EXPECT_NE(std::find(seeds8.begin(), seeds8.end(), p), seeds8.end()) << "tooth 9's seed is not tooth 8's";
  }

  // bad corrections
  EXPECT_THROW(s.add_seed(v, int(K) + 2), DS::Parameter_error);
  EXPECT_THROW(s.add_seed(v, -1), DS::Parameter_error);
  EXPECT_THROW(s.remove_seeds(v, -1.), DS::Parameter_error);
}

// a crown that the scan's rim cuts (a plaster cast trimmed right behind its last molars, a scan
// that ends on a crown): a generated lower jaw cut across its last molar, through the crown's
// middle. Steps 1-2 take no feature point within feature_rim_margin of the rim, so the half
// crown has no seeds and stays in the gingiva. A new tooth clicked on the rim at the crown's top
// takes the half crown: the crown cap around the click reaches over the rim, and the rim near
// the new tooth is no longer held at the gum's 0.5 (it was: the region was the click's few
// faces, 0.2 and 0.6 mm^2 on the first real plaster cast's two rim-cut molars). Beyond the arch's
// last tooth, the new tooth is numbered as the next position outwards
TEST(SegmentTeeth, NewToothOnACrownCutByTheRim)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 314);
  ASSERT_GE(g.teeth.size(), 14u);
  const DS::Synthetic_tooth& last = g.teeth.back();
  const DS::Synthetic_tooth& previous = g.teeth[g.teeth.size() - 2];
  const CGAL::Epick::Vector_3 up = g.occlusal_up;
  CGAL::Epick::Vector_3 along = last.crown_tip - previous.crown_tip;
  along = along - (along * up) * up;
  along = along / std::sqrt(along.squared_length());
  // the faces mesial of the plane across the arch through the last molar's crown tip
  std::vector<Point> points(g.mesh.points().begin(), g.mesh.points().end());
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<int> truth;
  for(auto f : g.mesh.faces())
  {
    std::array<std::size_t, 3> t;
    CGAL::Epick::Vector_3 c(0, 0, 0);
    int k = 0;
    for(auto v : CGAL::vertices_around_face(g.mesh.halfedge(f), g.mesh))
    {
      t[std::size_t(k++)] = std::size_t(v);
      c = c + (g.mesh.point(v) - CGAL::ORIGIN) / 3.;
    }
    if((c - (last.crown_tip - CGAL::ORIGIN)) * along < 0.)
    {
      triangles.push_back(t);
      truth.push_back(g.face_labels[std::size_t(f)]);
    }
  }
  Mesh cut;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, cut);
  CGAL::Polygon_mesh_processing::remove_isolated_vertices(cut);
  ASSERT_EQ(cut.number_of_faces(), truth.size());
  DS::Segmentation<Mesh> s(cut);
  const std::size_t K = s.teeth().size();
  // no region holds the half crown
  for(const auto& t : s.teeth())
    EXPECT_LT(iou(cut, s.face_labels(), t.label, truth, last.label), 0.5) << "tooth " << t.fdi;
  // the click: the highest vertex of the rim on the half crown
  Mesh::Vertex_index click;
  double highest = -std::numeric_limits<double>::infinity();
  for(auto h : cut.halfedges())
  {
    if(!cut.is_border(h) || truth[std::size_t(cut.face(cut.opposite(h)))] != last.label)
      continue;
    const Mesh::Vertex_index v = cut.target(h);
    const double height = (cut.point(v) - CGAL::ORIGIN) * up;
    if(height > highest)
    {
      highest = height;
      click = v;
    }
  }
  ASSERT_TRUE(click != Mesh::null_vertex());
  s.add_seed(click, int(K) + 1);
  s.update();
  ASSERT_EQ(s.teeth().size(), K + 1);
  const double taken = iou(cut, s.face_labels(), int(K) + 1, truth, last.label);
  RecordProperty("new_tooth_iou", std::to_string(taken)); // (--gtest_output=xml:FILE)
  EXPECT_GE(taken, 0.9); // 0.97 measured; 0.27 when the rim was held at 0.5 everywhere
  // beyond the arch's last tooth, the next position outwards: the molar's own number
  EXPECT_EQ(s.teeth().back().fdi, last.fdi);
  EXPECT_EQ(s.teeth().back().tooth_class, DS::Tooth_class::MOLAR);
  // the other teeth keep their regions
  for(std::size_t t = 0; t + 1 < s.teeth().size(); ++t)
    EXPECT_GE(iou(cut, s.face_labels(), s.teeth()[t].label, truth, s.teeth()[t].label), 0.8) << "tooth " << s.teeth()[t].fdi;
}

// merging two neighbouring teeth in the middle of the arch: one region, their union; the teeth
// beyond take the opposite values (else the merged tooth and its new neighbour, of one value, run
// into each other); no factorisation; the labels are a fresh extraction's; at the arch's end too
TEST(SegmentTeeth, MergeTwoTeeth)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 311);
  DS::Segmentation<Mesh> s(g.mesh);
  const std::size_t K = s.teeth().size();
  ASSERT_GE(K, 12u);
  const std::vector<int> before = s.face_labels();
  const std::vector<DS::Segmented_tooth> teeth = s.teeth();
  s.prepare_corrections();
  const std::size_t factorizations = s.harmonic_field().number_of_factorizations();
  // tooth 5 into tooth 4
  s.merge_teeth(4, 5);
  s.update();
  ASSERT_EQ(s.teeth().size(), K - 1);
  EXPECT_EQ(s.harmonic_field().number_of_factorizations(), factorizations);
  std::vector<int> both = before;
  for(int& l : both)
    l = l == 5 ? 4 : l;
  const double merged = iou(g.mesh, s.face_labels(), 4, both, 4);
  EXPECT_GE(merged, 0.9) << "merged";
  // the other teeth as they were (the later ones one label lower, with the opposite value)
  for(std::size_t t = 0; t < K; ++t)
  {
    if(t == 3 || t == 4)
      continue;
    const int now = t < 3 ? int(t) + 1 : int(t);
    EXPECT_GE(iou(g.mesh, s.face_labels(), now, before, int(t) + 1), 0.9) << "tooth " << t + 1;
    EXPECT_EQ(s.teeth()[std::size_t(now - 1)].value, t < 3 ? teeth[t].value : 1. - teeth[t].value) << "tooth " << t + 1;
  }
  const std::vector<int> incremental = s.face_labels();
  s.update_all();
  EXPECT_EQ(s.face_labels(), incremental);
  // the first tooth into the second, at the arch's end: no value changes
  s.merge_teeth(2, 1);
  s.update();
  ASSERT_EQ(s.teeth().size(), K - 2);
  std::vector<int> ends = before;
  for(int& l : ends)
    l = l == 1 ? 2 : l;
  EXPECT_GE(iou(g.mesh, s.face_labels(), 1, ends, 2), 0.9);
  EXPECT_THROW(s.merge_teeth(1, 1), DS::Parameter_error);
  EXPECT_THROW(s.merge_teeth(0, 2), DS::Parameter_error);
  EXPECT_THROW(s.merge_teeth(1, int(K)), DS::Parameter_error);
}

// undo and redo with seeds() / set_seeds(): after three corrections, the constraints taken before
// each give back its labels and teeth, in any order; another segmentation's are refused
TEST(SegmentTeeth, SeedsGiveBackAnEarlierResult)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 312);
  DS::Segmentation<Mesh> s(g.mesh);
  ASSERT_GE(s.teeth().size(), 12u);
  std::vector<DS::Segmentation<Mesh>::Seeds> seeds{s.seeds()};
  std::vector<std::vector<int> > labels{s.face_labels()};
  std::vector<std::size_t> teeth{s.teeth().size()};
  // a removal (gingiva seeds on tooth 5's seeds), a new tooth there, a merge
  const std::vector<Point> t5 = s.teeth()[4].seed_points;
  for(const Point& p : t5)
    s.add_seed(s.nearest_vertex(p), 0);
  s.update();
  seeds.push_back(s.seeds());
  labels.push_back(s.face_labels());
  teeth.push_back(s.teeth().size());
  s.add_seed(s.nearest_vertex(t5.front()), int(s.teeth().size()) + 1);
  s.update();
  seeds.push_back(s.seeds());
  labels.push_back(s.face_labels());
  teeth.push_back(s.teeth().size());
  s.merge_teeth(1, 2);
  s.update();
  seeds.push_back(s.seeds());
  labels.push_back(s.face_labels());
  teeth.push_back(s.teeth().size());
  EXPECT_EQ(teeth[1], teeth[0] - 1);
  EXPECT_EQ(teeth[3], teeth[2] - 1);
  for(std::size_t k : {2u, 0u, 3u, 1u, 0u})
  {
    s.set_seeds(seeds[k]);
    s.update();
    EXPECT_EQ(s.teeth().size(), teeth[k]) << "state " << k;
    EXPECT_EQ(s.face_labels(), labels[k]) << "state " << k;
  }
  const DS::Synthetic_jaw other = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 313);
  DS::Segmentation<Mesh> t(other.mesh);
  EXPECT_THROW(s.set_seeds(t.seeds()), DS::Parameter_error);
}

// the gum farther than gingiva_distance from every tooth's seeds is at 0.5: on a generated upper
// jaw the palate is (most of it; none with gingiva_distance(0)), the teeth are the same, and a
// field value there is exactly 0.5
TEST(SegmentTeeth, GumFarFromTheTeethIsGingiva)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 5, {}, 0., 20000);
  DS::Segmentation<Mesh> with(g.mesh), without(g.mesh, DS::parameters::gingiva_distance(0.));
  ASSERT_EQ(with.teeth().size(), 14u);
  ASSERT_EQ(without.teeth().size(), 14u);
  const std::size_t extra = with.harmonic_field().number_of_constraints() - without.harmonic_field().number_of_constraints();
  EXPECT_GT(extra, g.mesh.number_of_vertices() / 20) << "the palate is farther than 14 mm from the seeds";
  EXPECT_LT(extra, g.mesh.number_of_vertices() / 2);
  // the vertices at exactly 0.5 that are not on the cut or the rim: far from every seed point
  std::vector<Point> seeds;
  for(const auto& t : with.teeth())
    seeds.insert(seeds.end(), t.seed_points.begin(), t.seed_points.end());
  std::size_t at_half = 0;
  for(auto v : g.mesh.vertices())
  {
    const double phi = with.field_at(v);
    if(std::isnan(phi) || phi != 0.5 || CGAL::is_border(v, g.mesh))
      continue;
    double nearest = std::numeric_limits<double>::infinity();
    for(const Point& p : seeds)
      nearest = (std::min)(nearest, CGAL::squared_distance(p, g.mesh.point(v)));
    if(std::sqrt(nearest) < 5.)
      continue; // the cut loop may pass near a seed
    ++at_half;
  }
  EXPECT_GT(at_half, extra / 2);
  const double a = scores(g, with.face_labels()).tsa_binary, b = scores(g, without.face_labels()).tsa_binary;
  EXPECT_GT(a, 0.98);
  EXPECT_GE(a, b - 0.002);
  EXPECT_THROW(DS::Segmentation<Mesh>(g.mesh, DS::parameters::gingiva_distance(-1.)), DS::Parameter_error);
}

// a correction gives the labels a segmentation that factors its system again gives: the same
// field (to rounding) whether the factor is modified in place or computed anew
TEST(SegmentTeeth, CorrectionsInPlaceMatchFactoringAgain)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 312);
  DS::Segmentation<Mesh> s(g.mesh);
  DS::Segmentation<Mesh, DS::Concavity_aware_cotangent_weights<>, DS::Simplicial_LDLT_field_solver> f(g.mesh);
  ASSERT_EQ(s.face_labels(), f.face_labels());
  ASSERT_GE(s.teeth().size(), 10u);
  // a gingiva seed on tooth 2, a removal of tooth 5's seeds, a new tooth where tooth 5 was, a
  // seed moved between two teeth
  const auto centre = [&](const DS::Segmented_tooth& t) {
    CGAL::Epick::Vector_3 sum(0, 0, 0);
    for(const Point& p : t.seed_points)
      sum = sum + (p - CGAL::ORIGIN);
    return CGAL::ORIGIN + sum / double(t.seed_points.size());
  };
  const Point c2 = centre(s.teeth()[1]), c5 = centre(s.teeth()[4]), c7 = centre(s.teeth()[6]);
  const int l8 = s.teeth()[7].label;
  for(int step = 0; step < 4; ++step)
  {
    const auto apply = [&](auto& seg) {
      switch(step)
      {
      case 0: seg.add_seed(seg.nearest_vertex(c2), 0); break;
      case 1: seg.remove_seeds(seg.nearest_vertex(c5), 2.5); break;
      case 2: seg.add_seed(seg.nearest_vertex(c5), int(seg.teeth().size()) + 1); break;
      default: seg.add_seed(seg.nearest_vertex(c7), l8); break;
      }
      seg.update();
    };
    apply(s);
    apply(f);
    EXPECT_EQ(s.face_labels(), f.face_labels()) << "after correction " << step;
    EXPECT_EQ(s.teeth().size(), f.teeth().size()) << "after correction " << step;
    // and those of a segmentation that extracts every tooth again
    const auto recomputed = s.recomputed_teeth();
    EXPECT_LT(recomputed.second, s.teeth().size()) << "after correction " << step << ": every tooth refined again";
    const std::vector<int> incremental = s.face_labels();
    s.update_all();
    EXPECT_EQ(s.recomputed_teeth().first, s.teeth().size());
    EXPECT_EQ(incremental, s.face_labels()) << "after correction " << step;
  }
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
  // SimplicialLDLT's first, then CHOLMOD's, changed in place by the corrections
  EXPECT_EQ(s.harmonic_field().number_of_factorizations(), 2u);
  EXPECT_TRUE(s.harmonic_field().updates_prepared());
#endif
  EXPECT_GE(f.harmonic_field().number_of_factorizations(), 3u);
}


// the same jaw at 16 times the faces (a midpoint subdivision twice: the same surface) gets the
// same teeth and, on the original faces (the label of most of each face's children), the same
// labels but for a thin band along the boundaries (the generated jaws' creases are sharp enough
// for the per-edge concavity test too; RealScans.SameLabelsAtSixteenTimesTheFaces is the test of
// its millimetre form)
TEST(SegmentTeeth, SameLabelsAtSixteenTimesTheFaces)
{
  const DS::Synthetic_jaw g = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 413, {}, 0., 20000);
  const Mesh fine = test_helpers::midpoint_subdivision(test_helpers::midpoint_subdivision(g.mesh));
  ASSERT_EQ(fine.number_of_faces(), 16 * g.mesh.number_of_faces());
  const DS::Segmentation<Mesh> coarse_s(g.mesh), fine_s(fine);
  ASSERT_EQ(fine_s.teeth().size(), coarse_s.teeth().size());
  // each original face: the label of most of its 16 descendants (children 4i..4i+3, their
  // children 4(4i+k)..)
  double agree = 0, total = 0;
  std::size_t i = 0;
  for(auto f : g.mesh.faces())
  {
    std::map<int, int> count;
    for(std::size_t k = 0; k < 16; ++k)
      ++count[fine_s.face_labels()[16 * i + k]];
    int best = 0, label = 0;
    for(const auto& c : count)
      if(c.second > best)
      {
        best = c.second;
        label = c.first;
      }
    const double a = CGAL::Polygon_mesh_processing::face_area(f, g.mesh);
    total += a;
    agree += label == coarse_s.face_labels()[i] ? a : 0.;
    ++i;
  }
  std::cout << "labels agreeing at 16 times the faces: " << agree / total << " of the area\n";
  EXPECT_GE(agree / total, 0.97);
}

// the parallel stages (TBB: steps 1-2 beside the gingiva cut, the cut's sweep, the per-tooth
// families and loops) give exactly the sequential result, with any number of threads, and so do
// the corrections after them; without TBB both runs are sequential and the test checks the tag
TEST(SegmentTeeth, ParallelGivesTheSequentialLabels)
{
  std::cout << (DS::internal::tbb_available ? "TBB linked: the default run is parallel\n"
                                            : "no TBB: the default run is sequential too\n");
  for(int seed : {5, 29})
  {
    const DS::Synthetic_jaw g = posed_jaw(seed == 5 ? DS::Jaw::LOWER : DS::Jaw::UPPER, DS::Scan_style::INTRAORAL,
                                          std::uint64_t(seed), {}, 0., 20000);
    DS::Segmentation<Mesh> sequential(g.mesh, DS::parameters::concurrency_tag(CGAL::Sequential_tag()));
    DS::Segmentation<Mesh> parallel(g.mesh);
    ASSERT_FALSE(sequential.teeth().empty());
    EXPECT_EQ(parallel.face_labels(), sequential.face_labels());
    ASSERT_EQ(parallel.teeth().size(), sequential.teeth().size());
    for(std::size_t t = 0; t < parallel.teeth().size(); ++t)
    {
      EXPECT_EQ(parallel.teeth()[t].fdi, sequential.teeth()[t].fdi);
      EXPECT_EQ(parallel.teeth()[t].isoloops.level, sequential.teeth()[t].isoloops.level);
      EXPECT_EQ(parallel.teeth()[t].isoloops.loops, sequential.teeth()[t].isoloops.loops);
    }
    EXPECT_EQ(parallel.gingiva_cut().chosen_plane, sequential.gingiva_cut().chosen_plane);
    ASSERT_EQ(parallel.gingiva_cut().planes.size(), sequential.gingiva_cut().planes.size());
    for(std::size_t k = 0; k < parallel.gingiva_cut().planes.size(); ++k)
    {
      const double a = parallel.gingiva_cut().planes[k].energy, b = sequential.gingiva_cut().planes[k].energy;
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << "plane " << k << ": " << a << " and " << b;
    }
    // a correction on both: the same labels again
    const auto& tooth = sequential.teeth().front();
    const auto v = sequential.nearest_vertex(tooth.seed_points.front());
    sequential.add_seed(v, 0);
    sequential.update();
    parallel.add_seed(v, 0);
    parallel.update();
    EXPECT_EQ(parallel.face_labels(), sequential.face_labels());
  }
}

// what is not a dental arch, and bad parameters
TEST(SegmentTeeth, Errors)
{
  Mesh sphere;
  CGAL::make_icosahedron(sphere, Point(0, 0, 0), 20.);
  std::vector<int> labels(sphere.number_of_faces());
  EXPECT_THROW(DS::segment_teeth(sphere, CGAL::make_property_map(labels)), DS::Input_error);
  Mesh empty;
  EXPECT_THROW(DS::segment_teeth(empty, CGAL::make_property_map(labels)), DS::Input_error);
  const DS::Synthetic_jaw& g = test_helpers::small_jaw();
  std::vector<int> l(g.mesh.number_of_faces());
  EXPECT_THROW(DS::segment_teeth(g.mesh, CGAL::make_property_map(l), DS::parameters::boundary_level(1.5)),
               DS::Parameter_error);
  EXPECT_THROW(DS::segment_teeth(g.mesh, CGAL::make_property_map(l), DS::parameters::isoline_count(1)),
               DS::Parameter_error);
  EXPECT_THROW(DS::segment_teeth(g.mesh, CGAL::make_property_map(l), DS::parameters::concavity_factor(0.)),
               DS::Parameter_error);
}

// named parameters reach the stages: other weights, a progress callback, the isoline count
TEST(SegmentTeeth, NamedParametersReachTheStages)
{
  const DS::Synthetic_jaw& g = test_helpers::small_jaw();
  std::vector<int> labels(g.mesh.number_of_faces());
  std::vector<std::string> stages;
  const std::function<void(const std::string&, double)> progress = [&](const std::string& name, double seconds) {
    stages.push_back(name);
    EXPECT_GE(seconds, 0.);
  };
  const auto s = DS::segment_teeth(g.mesh, CGAL::make_property_map(labels),
                                   DS::parameters::progress_callback(progress, DS::parameters::isoline_count(20)));
  EXPECT_EQ(stages, (std::vector<std::string>{"detection", "gingiva cut", "field factorisation", "field solve",
                                               "boundaries", "review"}));
  for(const auto& t : s.teeth())
    EXPECT_EQ(t.isoloops.levels.size(), 20u);
  // plain cotangent weights through weight_traits: a different segmentation type, still labels
  std::vector<int> cot(g.mesh.number_of_faces());
  const auto c = DS::segment_teeth(g.mesh, CGAL::make_property_map(cot),
                                   DS::parameters::weight_traits(DS::Cotangent_weights()));
  EXPECT_EQ(c.teeth().size(), s.teeth().size());
  EXPECT_NE(cot, labels);
}
