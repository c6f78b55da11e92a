// The same scan in another pose, mirrored, twice, with its faces in another order, or moved by a
// few micrometres gets the same labels: on a generated jaw and on real scans (when present).
// Agreement is counted on the FDI number of each face's tooth (0 for gingiva), which does not
// depend on the pose; a mirrored jaw's FDI numbers are mirrored (quadrants 1 <-> 2, 3 <-> 4).
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include "test_helpers.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <numeric>
#include <random>
#include <sstream>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef CGAL::Epick::Aff_transformation_3 Transformation;

namespace {

// the FDI number of each face's tooth (1000 + label when the tooth has none), 0 for gingiva
std::vector<int> fdi_per_face(const DS::Segmentation<Mesh>& s)
{
  std::vector<int> fdi;
  for(int l : s.face_labels())
  {
    const int n = l > 0 ? s.teeth()[std::size_t(l - 1)].fdi : 0;
    fdi.push_back(l > 0 && n == 0 ? 1000 + l : n);
  }
  return fdi;
}

int mirrored_fdi(int fdi)
{
  if(fdi < 11 || fdi > 48)
    return fdi;
  static const int quadrant[5] = {0, 2, 1, 4, 3};
  return quadrant[fdi / 10] * 10 + fdi % 10;
}

// `mesh` moved by `t`, and mirrored in its x coordinate (with its faces reversed so that they stay
// outward) when `mirror`; faces keep their indices
Mesh moved(const Mesh& mesh, const Transformation& t, bool mirror)
{
  Mesh m = mesh;
  for(auto v : m.vertices())
  {
    CGAL::Epick::Point_3 p = m.point(v);
    if(mirror)
      p = CGAL::Epick::Point_3(-p.x(), p.y(), p.z());
    m.point(v) = t.transform(p);
  }
  if(mirror)
    CGAL::Polygon_mesh_processing::reverse_face_orientations(m);
  return m;
}

// `mesh` with every vertex moved by a uniform offset in [-amplitude, amplitude] along each axis
Mesh with_noise(const Mesh& mesh, double amplitude, std::uint32_t seed)
{
  Mesh m = mesh;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> offset(-amplitude, amplitude);
  for(auto v : m.vertices())
  {
    const CGAL::Epick::Point_3 p = m.point(v);
    const double dx = offset(random), dy = offset(random), dz = offset(random);
    m.point(v) = CGAL::Epick::Point_3(p.x() + dx, p.y() + dy, p.z() + dz);
  }
  return m;
}

double agreement(const std::vector<int>& a, const std::vector<int>& b, bool mirror)
{
  std::size_t same = 0;
  for(std::size_t f = 0; f < a.size(); ++f)
    same += (mirror ? mirrored_fdi(a[f]) : a[f]) == b[f] ? 1 : 0;
  return double(same) / double(a.size());
}

// the agreements of `mesh` with itself under `motions` rigid motions, mirrored under one more
std::vector<double> pose_agreements(const Mesh& mesh, int motions, std::uint64_t seed)
{
  const std::vector<int> base = fdi_per_face(DS::Segmentation<Mesh>(mesh));
  std::vector<double> r;
  for(int k = 0; k <= motions; ++k)
  {
    const bool mirror = k == motions;
    const Mesh m = moved(mesh, DS::random_rigid_transformation(seed + std::uint64_t(k)), mirror);
    r.push_back(agreement(base, fdi_per_face(DS::Segmentation<Mesh>(m)), mirror));
  }
  return r;
}

} // namespace

TEST(Invariance, GeneratedJawUnderRigidMotionsAndMirror)
{
  const DS::Synthetic_jaw g =
      test_helpers::posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 420, {}, 0., 12000);
  const std::vector<double> a = pose_agreements(g.mesh, 100, 4200);
  for(std::size_t k = 0; k < a.size(); ++k)
    EXPECT_GE(a[k], 0.995) << (k + 1 == a.size() ? "mirrored" : "rigid motion ") << k;
  std::cout << "100 rigid motions: at worst " << *std::min_element(a.begin(), a.end() - 1)
            << " of the faces agree; mirrored: " << a.back() << "\n";
  // far from the origin (1e6 mm): the same labels
  const Transformation far(CGAL::TRANSLATION, CGAL::Epick::Vector_3(1e6, -1e6, 1e6));
  const std::vector<int> base = fdi_per_face(DS::Segmentation<Mesh>(g.mesh));
  const double x = agreement(base, fdi_per_face(DS::Segmentation<Mesh>(moved(g.mesh, far, false))), false);
  std::cout << "1e6 mm away: " << x << " of the faces agree\n";
  EXPECT_GE(x, 0.995);
}

// 5 micrometres, far below a scanner's accuracy: the same teeth, the same FDI numbers (the real
// scans' figures under such noise are in the manual's section on stability)
TEST(Invariance, GeneratedJawUnderMicrometreNoise)
{
  const DS::Synthetic_jaw g =
      test_helpers::posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 423, {}, 0., 12000);
  const DS::Segmentation<Mesh> exact(g.mesh);
  const std::vector<int> base = fdi_per_face(exact);
  double worst = 1;
  for(std::uint32_t seed = 1; seed <= 8; ++seed)
  {
    const DS::Segmentation<Mesh> noisy(with_noise(g.mesh, 0.005, seed));
    EXPECT_EQ(noisy.teeth().size(), exact.teeth().size()) << "noise seed " << seed;
    const double x = agreement(base, fdi_per_face(noisy), false);
    worst = (std::min)(worst, x);
    EXPECT_GE(x, 0.995) << "noise seed " << seed;
  }
  std::cout << "8 draws of 5 um noise: at worst " << worst << " of the faces agree\n";
}

TEST(Invariance, TwoRunsGiveIdenticalFiles)
{
  const DS::Synthetic_jaw g =
      test_helpers::posed_jaw(DS::Jaw::UPPER, DS::Scan_style::PLASTER, 421, {}, 0., 20000);
  std::string bytes[2];
  for(int run = 0; run < 2; ++run)
  {
    const DS::Segmentation<Mesh> s(g.mesh);
    const std::string file = test_helpers::temp_path("twice_" + std::to_string(run) + ".ply");
    DS::IO::write_labeled_PLY(file, DS::IO::triangle_soup_of_mesh(g.mesh), s.face_labels(), {"run"});
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    bytes[run] = text.str();
  }
  ASSERT_GT(bytes[0].size(), 100000u);
  EXPECT_TRUE(bytes[0] == bytes[1]) << "two runs wrote different files";
}

TEST(Invariance, LabelsFollowShuffledFaces)
{
  const DS::Synthetic_jaw g =
      test_helpers::posed_jaw(DS::Jaw::LOWER, DS::Scan_style::PLASTER, 422, {}, 0., 20000);
  // the same mesh with its faces added in a random order: face order[i] of g.mesh is face i
  std::vector<std::size_t> order(g.mesh.number_of_faces());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(422));
  std::vector<Mesh::Face_index> original(g.mesh.faces().begin(), g.mesh.faces().end());
  Mesh shuffled;
  for(auto v : g.mesh.vertices())
    shuffled.add_vertex(g.mesh.point(v));
  for(std::size_t i : order)
  {
    std::vector<Mesh::Vertex_index> face;
    for(auto v : CGAL::vertices_around_face(g.mesh.halfedge(original[i]), g.mesh))
      face.push_back(v);
    ASSERT_NE(shuffled.add_face(face), Mesh::null_face());
  }
  const std::vector<int> base = fdi_per_face(DS::Segmentation<Mesh>(g.mesh));
  const std::vector<int> other = fdi_per_face(DS::Segmentation<Mesh>(shuffled));
  std::vector<int> back(base.size());
  for(std::size_t i = 0; i < order.size(); ++i)
    back[order[i]] = other[i];
  const double x = agreement(base, back, false);
  std::cout << "shuffled faces: " << x << " of the faces agree\n";
  EXPECT_GE(x, 0.995);
}

// five real scans (every twelfth of the evaluation folder) under 20 rigid motions each (100 in all) and mirrored
TEST(RealScans, PoseAndMirrorInvariance)
{
  const char* dir = std::getenv("DENTAL_SEGMENTATION_EVAL_DIR");
  std::vector<std::filesystem::path> files;
  if(dir != nullptr && std::filesystem::is_directory(dir))
    for(const auto& e : std::filesystem::recursive_directory_iterator(dir))
      if(e.is_regular_file() && e.path().extension() == ".ply")
        files.push_back(e.path());
  if(files.empty())
    GTEST_SKIP() << "no real scans: set DENTAL_SEGMENTATION_EVAL_DIR; skipped";
  std::sort(files.begin(), files.end());
  double worst = 1;
  for(std::size_t i = 0; i < files.size() && i < 60; i += 12)
  {
    SCOPED_TRACE(files[i].string());
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(files[i].string(), scan);
    const std::vector<double> a = pose_agreements(scan.mesh, 20, 5000 + i);
    for(std::size_t k = 0; k < a.size(); ++k)
    {
      worst = (std::min)(worst, a[k]);
      EXPECT_GE(a[k], 0.995) << (k + 1 == a.size() ? "mirrored" : "rigid motion ") << k;
    }
  }
  std::cout << "real scans under motions and mirrored: at worst " << worst << " of the faces agree\n";
}
