// Reading scans into a mesh with a map back to the input's faces, and writing labelled PLY.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>

#include "test_helpers.h"

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>

#include <iostream>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>

namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {

DS::IO::Triangle_soup square_soup()
{
  DS::IO::Triangle_soup s;
  s.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{2, 0, 0}}};
  s.triangles = {{{0, 1, 2}}, {{0, 2, 3}}, {{1, 4, 2}}};
  s.face_labels = {0, 3, 7};
  return s;
}

std::vector<int> labels_of_mesh(const DS::IO::Scan<Mesh>& scan)
{
  // mesh face labels taken from the input labels through the map
  return scan.labels_on_mesh_faces();
}

} // namespace

TEST(LabeledMeshIO, BinaryPLYRoundTripKeepsEverything)
{
  const auto soup = square_soup();
  const std::string path = test_helpers::temp_path("square.ply");
  DS::IO::write_labeled_PLY(path, soup, soup.face_labels, {"made by a test"});
  const auto back = DS::IO::read_triangle_soup(path);
  EXPECT_EQ(back.points, soup.points);
  EXPECT_EQ(back.triangles, soup.triangles);
  EXPECT_EQ(back.face_labels, soup.face_labels);
  ASSERT_FALSE(back.comments.empty());
  EXPECT_EQ(back.comments.front(), "made by a test");
  // vertex labels: most frequent among the faces, ties to the smallest tooth label
  const auto vl = DS::IO::vertex_labels_from_face_labels(soup.points.size(), soup.triangles, soup.face_labels);
  EXPECT_EQ(vl, (std::vector<int>{3, 7, 3, 3, 7}));
}

TEST(LabeledMeshIO, AsciiPLYWithOtherIntegerTypes)
{
  const std::string path = test_helpers::write_text("ascii.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list uchar uint vertex_indices\nproperty ushort label\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 5\n");
  const auto s = DS::IO::read_triangle_soup(path);
  ASSERT_EQ(s.triangles.size(), 1u);
  EXPECT_EQ(s.face_labels, std::vector<int>{5});
}

TEST(LabeledMeshIO, STLDuplicatePointsAreWelded)
{
  const std::string path = test_helpers::write_text("two.stl",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  DS::IO::Scan<Mesh> scan;
  DS::IO::read_scan(path, scan);
  EXPECT_EQ(scan.input.triangles.size(), 2u);
  EXPECT_EQ(scan.mesh.number_of_faces(), 2u);
  EXPECT_EQ(scan.mesh.number_of_vertices(), 4u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(scan.mesh));
  EXPECT_FALSE(scan.has_labels());
}

TEST(LabeledMeshIO, UnweldedSoupFallsApartWithoutMerging)
{
  DS::IO::Triangle_soup s;
  s.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}};
  s.triangles = {{{0, 1, 2}}, {{3, 4, 5}}};
  const auto merged = DS::IO::repair_triangle_soup(s, true);
  EXPECT_EQ(merged.report.merged_points, 2u);
  EXPECT_EQ(merged.points.size(), 4u);
  EXPECT_EQ(merged.report.connected_components, 1u);
  const auto apart = DS::IO::repair_triangle_soup(s, false);
  EXPECT_EQ(apart.points.size(), 6u);
  EXPECT_EQ(apart.report.connected_components, 2u);
  EXPECT_EQ(apart.report.faces_in_largest_component, 1u);
}

TEST(LabeledMeshIO, NonManifoldEdgeKeepsAllFaces)
{
  // three triangles on one edge (0,1), as in 16 of the real scans
  DS::IO::Triangle_soup s;
  s.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{0.5, 1, 0}}, {{0.5, -1, 0}}, {{0.5, 0, 1}}};
  s.triangles = {{{0, 1, 2}}, {{1, 0, 3}}, {{0, 1, 4}}};
  s.face_labels = {1, 2, 3};
  const std::string path = test_helpers::temp_path("nonmanifold.ply");
  DS::IO::write_labeled_PLY(path, s, s.face_labels);
  DS::IO::Scan<Mesh> scan;
  DS::IO::read_scan(path, scan);
  EXPECT_EQ(scan.mesh.number_of_faces(), 3u);
  EXPECT_GE(scan.report.non_manifold_edges, 1u);
  EXPECT_GT(scan.report.duplicated_points, 0u);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(scan.mesh));
  auto map = scan.mesh.add_property_map<Mesh::Face_index, int>("f:l", 0).first;
  const auto l = labels_of_mesh(scan);
  for(auto f : faces(scan.mesh))
    map[f] = l[f];
  EXPECT_EQ(scan.labels_on_input_faces(map), s.face_labels);
}

TEST(LabeledMeshIO, InconsistentOrientationIsRepaired)
{
  DS::IO::Triangle_soup s;
  s.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}};
  s.triangles = {{{0, 1, 2}}, {{0, 3, 2}}}; // the second is flipped
  const auto r = DS::IO::repair_triangle_soup(s);
  EXPECT_EQ(r.report.reoriented_faces, 1u);
  EXPECT_EQ(r.triangles.size(), 2u);
}

TEST(LabeledMeshIO, DegenerateFaceIsLeftOutButKeepsALabel)
{
  DS::IO::Triangle_soup s = square_soup();
  s.points.push_back({{1, 1, 0}}); // 5: same position as 2
  s.triangles.push_back({{2, 5, 3}}); // degenerate after welding
  s.face_labels.push_back(0);
  const std::string path = test_helpers::temp_path("degenerate.ply");
  DS::IO::write_labeled_PLY(path, s, s.face_labels);
  DS::IO::Scan<Mesh> scan;
  DS::IO::read_scan(path, scan);
  EXPECT_EQ(scan.input.triangles.size(), 4u);
  EXPECT_EQ(scan.mesh.number_of_faces(), 3u);
  EXPECT_EQ(scan.report.degenerate_faces, 1u);
  EXPECT_EQ(scan.mesh_face[3], Mesh::null_face());
  auto map = scan.mesh.add_property_map<Mesh::Face_index, int>("f:l", 0).first;
  const auto l = labels_of_mesh(scan);
  for(auto f : faces(scan.mesh))
    map[f] = l[f];
  const auto back = scan.labels_on_input_faces(map);
  ASSERT_EQ(back.size(), 4u);
  EXPECT_EQ(back[0], 0);
  EXPECT_EQ(back[1], 3);
  EXPECT_EQ(back[2], 7);
  EXPECT_EQ(back[3], 3); // the most frequent label around its points
}

TEST(LabeledMeshIO, GeneratedJawRoundTrip)
{
  const auto& jaw = test_helpers::small_jaw();
  const std::string path = test_helpers::temp_path("jaw.ply");
  DS::IO::write_labeled_PLY(path, DS::IO::triangle_soup_of_mesh(jaw.mesh), jaw.face_labels);
  DS::IO::Scan<Mesh> scan;
  DS::IO::read_scan(path, scan);
  EXPECT_TRUE(scan.report.unchanged());
  ASSERT_EQ(scan.mesh.number_of_faces(), jaw.mesh.number_of_faces());
  EXPECT_EQ(scan.input.face_labels, jaw.face_labels);
  for(std::size_t i = 0; i < scan.input_face.size(); ++i)
    ASSERT_EQ(scan.input_face[i], i);
}

namespace {
// the mesh of a soup as the general path builds it, one Euler::add_face() per triangle
Mesh mesh_by_add_face(const DS::IO::Repaired_soup& r)
{
  Mesh m;
  m.reserve(Mesh::size_type(r.points.size()), Mesh::size_type(3 * r.triangles.size() / 2 + r.triangles.size() / 50 + 1024),
            Mesh::size_type(r.triangles.size()));
  for(const auto& q : r.points)
    m.add_vertex(CGAL::Epick::Point_3(q[0], q[1], q[2]));
  std::vector<Mesh::Vertex_index> f(3);
  for(const auto& t : r.triangles)
  {
    for(std::size_t k = 0; k < 3; ++k)
      f[k] = Mesh::Vertex_index(Mesh::size_type(t[k]));
    EXPECT_NE(CGAL::Euler::add_face(f, m), Mesh::null_face());
  }
  return m;
}
} // namespace

// the scan's Surface_mesh built halfedge by halfedge is the one Euler::add_face() builds, link for
// link (the field and the boundaries go round vertices and faces from these links, so the labels
// are the same), with the triangles in their order and shuffled; a soup that is no 2-manifold is
// left to Euler::add_face()
TEST(LabeledMeshIO, DirectMeshBuildIsEulerAddFaces)
{
  const auto& jaw = test_helpers::small_jaw();
  DS::IO::Repaired_soup r = DS::IO::repair_triangle_soup(DS::IO::triangle_soup_of_mesh(jaw.mesh));
  ASSERT_GT(r.triangles.size(), 1000u);
  for(int order = 0; order < 2; ++order)
  {
    if(order == 1)
      std::shuffle(r.triangles.begin(), r.triangles.end(), std::mt19937(7));
    Mesh direct;
    ASSERT_TRUE(DS::IO::internal::build_surface_mesh_directly(r, direct));
    const Mesh euler = mesh_by_add_face(r);
    ASSERT_EQ(direct.number_of_halfedges(), euler.number_of_halfedges());
    ASSERT_EQ(direct.number_of_faces(), euler.number_of_faces());
    EXPECT_TRUE(direct.is_valid(false));
    std::size_t differ = 0;
    for(auto v : euler.vertices())
      differ += direct.halfedge(v) != euler.halfedge(v) ? 1 : 0;
    for(auto h : euler.halfedges())
      differ += direct.next(h) != euler.next(h) || direct.target(h) != euler.target(h) || direct.face(h) != euler.face(h) ? 1 : 0;
    for(auto f : euler.faces())
      differ += direct.halfedge(f) != euler.halfedge(f) ? 1 : 0;
    EXPECT_EQ(differ, 0u) << (order == 0 ? "triangles in order" : "triangles shuffled");
  }
  // two triangles that share one point only: a point with two borders
  DS::IO::Repaired_soup bowtie;
  bowtie.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{-1, 0, 0}}, {{0, -1, 0}}};
  bowtie.triangles = {{{0, 1, 2}}, {{0, 3, 4}}};
  Mesh m;
  EXPECT_FALSE(DS::IO::internal::build_surface_mesh_directly(bowtie, m));
  // the same directed edge twice (two triangles of the same orientation over an edge)
  DS::IO::Repaired_soup twice;
  twice.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, -1, 0}}};
  twice.triangles = {{{0, 1, 2}}, {{0, 1, 3}}};
  Mesh m2;
  EXPECT_FALSE(DS::IO::internal::build_surface_mesh_directly(twice, m2));
}

// faces that are not triangles (a quad in OFF, a pentagon and a quad in an ASCII PLY with labels):
// split into triangles in place, which share the face's label; the file's faces are kept
TEST(LabeledMeshIO, PolygonsAreSplitIntoTriangles)
{
  const DS::IO::Triangle_soup off =
      DS::IO::read_triangle_soup(test_helpers::write_text("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"));
  ASSERT_EQ(off.triangles.size(), 2u);
  EXPECT_EQ(off.triangulated_faces, 1u);
  ASSERT_EQ(off.polygons.size(), 1u);
  EXPECT_EQ(off.triangle_polygon, (std::vector<std::size_t>{0, 0}));
  const DS::IO::Triangle_soup ply = DS::IO::read_triangle_soup(test_helpers::write_text(
      "polygons.ply", "ply\nformat ascii 1.0\nelement vertex 7\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 3\nproperty list uchar int vertex_indices\nproperty int label\nend_header\n"
                      "0 0 0\n2 0 0\n3 1 0\n1 2 0\n-1 1 0\n0 -2 0\n2 -2 0\n"
                      "5 0 1 2 3 4 7\n3 0 5 1 0\n4 5 6 1 0 2\n"));
  ASSERT_EQ(ply.triangles.size(), 3u + 1u + 2u);
  EXPECT_EQ(ply.triangulated_faces, 2u);
  EXPECT_EQ(ply.face_labels, (std::vector<int>{7, 7, 7, 0, 2, 2}));
  EXPECT_EQ(ply.triangle_polygon, (std::vector<std::size_t>{0, 0, 0, 1, 2, 2}));
  for(std::size_t t = 0; t < 3; ++t) // the pentagon's triangles are on its points, none twice
    for(std::size_t v : ply.triangles[t])
      EXPECT_LT(v, 5u);
  EXPECT_EQ(ply.labels_on_file_faces(ply.face_labels), (std::vector<int>{7, 0, 2}));
  const DS::IO::Repaired_soup repaired = DS::IO::repair_triangle_soup(ply);
  EXPECT_EQ(repaired.report.input_faces, 3u);
  EXPECT_EQ(repaired.report.triangulated_faces, 2u);
  EXPECT_FALSE(repaired.report.unchanged());
  // written back: the file's three faces, with their labels
  const std::string back = test_helpers::temp_path("polygons_back.ply");
  DS::IO::write_labeled_PLY(back, ply, ply.face_labels);
  const DS::IO::Triangle_soup again = DS::IO::read_triangle_soup(back);
  ASSERT_EQ(again.polygons.size(), 3u);
  EXPECT_EQ(again.polygons, ply.polygons);
  EXPECT_EQ(again.face_labels, ply.face_labels);
  // a face that repeats a vertex, one that repeats a position, one with no area (the first
  // crashed CGAL's triangulation; found by the fuzzer): a fan each, no crash
  const DS::IO::Triangle_soup odd = DS::IO::read_triangle_soup(test_helpers::write_text(
      "odd_faces.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1 1 0\nv 2 0 0\nv 3 0 0\n"
                       "f 1 2 3 3 4 1\nf 1 2 5 3 4\nf 1 2 6 7\n"));
  EXPECT_EQ(odd.triangulated_faces, 3u);
  EXPECT_EQ(odd.triangles.size(), 4u + 3u + 2u);
}

TEST(LabeledMeshIO, ClearErrors)
{
  auto expect_error = [](const std::string& path, const std::string& words) {
    try
    {
      DS::IO::read_triangle_soup(path);
      ADD_FAILURE() << path << ": no error";
    }
    catch(const DS::Input_error& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
    }
  };
  expect_error(test_helpers::temp_path("does_not_exist.ply"), "cannot open");
  expect_error(test_helpers::write_text("empty.ply", ""), "empty");
  expect_error(test_helpers::write_text("empty.stl", ""), "empty");
  expect_error(test_helpers::write_text("x.xyz", "0 0 0\n"), "unsupported file format");
  expect_error(test_helpers::write_text("notply.ply", "hello\n"), "not a valid PLY");
  expect_error(test_helpers::write_text("edge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n2 0 1\n"),
               "face 0 has 2 vertices; a face needs at least three");
  {
    DS::IO::Triangle_soup nan_soup = square_soup();
    nan_soup.points[1][0] = std::numeric_limits<double>::quiet_NaN();
    const std::string nan_path = test_helpers::temp_path("nan.ply");
    DS::IO::write_labeled_PLY(nan_path, nan_soup, nan_soup.face_labels);
    expect_error(nan_path, "not finite");
  }
  expect_error(test_helpers::write_text("noface.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "no face");
  expect_error(test_helpers::write_text("index.ply",
                   "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"),
               "refers to vertex 9");
  // a truncated binary PLY
  const auto soup = square_soup();
  const std::string full = test_helpers::temp_path("full.ply");
  DS::IO::write_labeled_PLY(full, soup, soup.face_labels);
  std::ifstream is(full, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  expect_error(test_helpers::write_text("truncated.ply", bytes.substr(0, bytes.size() - 10)), "truncated");
  // writing: wrong label count, unwritable path
  EXPECT_THROW(DS::IO::write_labeled_PLY(test_helpers::temp_path("w.ply"), soup, {1}), DS::Parameter_error);
  EXPECT_THROW(DS::IO::write_labeled_PLY("/no/such/folder/w.ply", soup, soup.face_labels), DS::Input_error);
}

namespace {

std::string file_bytes(const std::string& path)
{
  std::ifstream is(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
}

// the message of the Input_error that reading `path` throws, or "" when it reads
std::string read_error(const std::string& path)
{
  try
  {
    DS::IO::read_triangle_soup(path);
  }
  catch(const DS::Input_error& e)
  {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to)
{
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

} // namespace

// the bad-input matrix's file rows: binary and ASCII STL, truncated and zero-byte files, a PLY
// whose header names the other encoding, a wrong extension, a header that does not fit the file
TEST(LabeledMeshIO, FormatMismatchesAndBrokenFiles)
{
  const auto soup = square_soup();
  std::vector<CGAL::Epick::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  DS::IO::internal::to_polygon_soup(soup.points, soup.triangles, points, polygons);
  const std::string binary_stl = test_helpers::temp_path("binary.stl"), ascii_stl = test_helpers::temp_path("ascii.stl");
  ASSERT_TRUE(CGAL::IO::write_polygon_soup(binary_stl, points, polygons, CGAL::parameters::use_binary_mode(true)));
  ASSERT_TRUE(CGAL::IO::write_polygon_soup(ascii_stl, points, polygons, CGAL::parameters::use_binary_mode(false)));
  EXPECT_EQ(DS::IO::read_triangle_soup(binary_stl).triangles.size(), 3u);
  EXPECT_EQ(DS::IO::read_triangle_soup(ascii_stl).triangles.size(), 3u);
  const std::string stl = file_bytes(binary_stl);
  // a binary STL whose 80-byte header starts with "solid", as some exporters write it, still reads
  EXPECT_EQ(DS::IO::read_triangle_soup(test_helpers::write_text("solid_binary.stl", "solid" + stl.substr(5))).triangles.size(), 3u);
  // zero bytes, truncated
  EXPECT_NE(read_error(test_helpers::write_text("zero.stl", "")).find("empty"), std::string::npos);
  EXPECT_NE(read_error(test_helpers::write_text("zero.ply", "")).find("empty"), std::string::npos);
  const std::string truncated_stl = read_error(test_helpers::write_text("truncated.stl", stl.substr(0, stl.size() - 30)));
  std::cout << "truncated binary STL: " << truncated_stl << "\n";
  EXPECT_NE(truncated_stl, "");
  // ASCII/binary mismatch: the header names the other encoding
  const std::string ascii_ply = test_helpers::temp_path("ascii.ply"), binary_ply = test_helpers::temp_path("binary.ply");
  ASSERT_TRUE(CGAL::IO::write_polygon_soup(ascii_ply, points, polygons, CGAL::parameters::use_binary_mode(false)));
  DS::IO::write_labeled_PLY(binary_ply, soup, soup.face_labels);
  const std::string says_binary = read_error(test_helpers::write_text(
      "says_binary.ply", replaced(file_bytes(ascii_ply), "format ascii", "format binary_little_endian")));
  const std::string says_ascii = read_error(test_helpers::write_text(
      "says_ascii.ply", replaced(file_bytes(binary_ply), "format binary_little_endian", "format ascii")));
  std::cout << "ASCII body, binary header: " << says_binary << "\nbinary body, ASCII header: " << says_ascii << "\n";
  EXPECT_NE(says_binary, "");
  EXPECT_NE(says_ascii, "");
  // a wrong extension: named after another format than its content
  EXPECT_NE(read_error(test_helpers::write_text("ply_named.stl", file_bytes(binary_ply))).find("named .stl but its content is ply"),
            std::string::npos);
  EXPECT_NE(read_error(test_helpers::write_text("stl_named.ply", file_bytes(ascii_stl))).find("named .ply but its content is stl"),
            std::string::npos);
  EXPECT_NE(read_error(test_helpers::write_text("stl_named.obj", stl)).find("named .obj but its content is stl"),
            std::string::npos);
  // a header that the file cannot hold, a property before any element (CGAL's PLY reader trusted
  // both: it allocated without bound, or crashed)
  const std::string huge = read_error(test_helpers::write_text(
      "huge.ply", replaced(file_bytes(binary_ply), "element vertex 5", "element vertex 4000000000")));
  EXPECT_NE(huge.find("do not fit"), std::string::npos) << huge;
  const std::string orphan = read_error(test_helpers::write_text(
      "orphan.ply", replaced(file_bytes(ascii_ply), "element vertex", "elemXnt vertex")));
  EXPECT_NE(orphan.find("not a valid PLY"), std::string::npos) << orphan;
  // an OFF header with 2^31 - 1 vertices in a 40-byte file (found by the fuzzer: CGAL's reader
  // allocated 16 GB for it)
  const std::string off = read_error(test_helpers::write_text("huge.off", "OFF\n2147483647 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_NE(off.find("do not fit"), std::string::npos) << off;
  // a face with 2^32 - 1 vertices, in OFF and in PLY (also found by the fuzzer)
  const std::string off_face =
      read_error(test_helpers::write_text("huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4294967295 0 1 2\n"));
  EXPECT_NE(off_face.find("a face has 3 to 1000 vertices"), std::string::npos) << off_face;
  const std::string ply_face = read_error(test_helpers::write_text(
      "huge_face.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                       "2147483647 0 1 2\n"));
  EXPECT_NE(ply_face.find("a face has 3 to 1000 vertices"), std::string::npos) << ply_face;
  const std::string ply_negative = read_error(test_helpers::write_text(
      "negative_face.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list int int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                           "-1 0 1 2\n"));
  EXPECT_NE(ply_negative.find("a face has 3 to 1000 vertices"), std::string::npos) << ply_negative;
}

// a soup with the same triangle twice (in either orientation): the copy is left out of the mesh
// (PMP's clip ran for minutes on the coincident faces) and takes its twin's label
TEST(LabeledMeshIO, DuplicateFacesAreLeftOut)
{
  DS::IO::Triangle_soup s = square_soup();
  s.triangles.push_back({{2, 1, 0}});
  s.face_labels.push_back(5);
  const DS::IO::Repaired_soup r = DS::IO::repair_triangle_soup(s);
  EXPECT_EQ(r.triangles.size(), 3u);
  EXPECT_EQ(r.report.duplicate_faces, 1u);
  EXPECT_NE(r.report.summary().find("1 duplicate face left out"), std::string::npos) << r.report.summary();
  DS::IO::Scan<Mesh> scan;
  scan.input = s;
  DS::IO::build_scan_mesh(r, scan);
  std::vector<int> mesh_labels(scan.mesh.number_of_faces());
  for(std::size_t f = 0; f < mesh_labels.size(); ++f)
    mesh_labels[f] = s.face_labels[scan.input_face[f]];
  const std::vector<int> back = scan.labels_on_input_faces(CGAL::make_property_map(mesh_labels));
  EXPECT_EQ(back.size(), 4u);
  EXPECT_EQ(back[3], 0); // its twin's
}

// duplicates are found among the faces of each face's smallest point; around a point with many
// faces (a fan of 48 triangles here) that group is sorted instead of compared pairwise: the same
// faces are left out either way, the first of each set of copies kept
TEST(LabeledMeshIO, DuplicateFacesAroundAPointWithManyFaces)
{
  for(std::size_t spokes : {std::size_t(8), std::size_t(48)})
  {
    DS::IO::Triangle_soup s;
    s.points.push_back({{0., 0., 0.}});
    for(std::size_t k = 0; k < spokes; ++k)
    {
      const double a = 2. * CGAL_PI * double(k) / double(spokes);
      s.points.push_back({{std::cos(a), std::sin(a), 0.}});
    }
    for(std::size_t k = 0; k < spokes; ++k)
      s.triangles.push_back({{0, 1 + k, 1 + (k + 1) % spokes}});
    s.triangles.push_back({{1 + 5 % spokes, 0, 1 + 6 % spokes}}); // a copy of face 5, turned
    s.triangles.push_back({{0, 1, 2}});                          // and of face 0, twice
    s.triangles.push_back({{2, 0, 1}});
    const DS::IO::Repaired_soup r = DS::IO::repair_triangle_soup(s);
    EXPECT_EQ(r.report.duplicate_faces, 3u) << spokes;
    ASSERT_EQ(r.input_face.size(), spokes) << spokes;
    for(std::size_t k = 0; k < spokes; ++k)
      EXPECT_EQ(r.input_face[k], k) << spokes; // the originals kept, the copies left out
  }
}
namespace {

// a binary PLY of the square soup, written byte by byte in a chosen layout
std::string binary_square_ply(const std::string& name, bool big_endian, bool doubles, bool label_first,
                              bool extra_element)
{
  const auto soup = square_soup();
  std::string header = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\ncomment a test\nelement vertex 5\nproperty " + (doubles ? "double" : "float") +
                       " x\nproperty " + (doubles ? "double" : "float") + " y\nproperty uchar flag\nproperty " +
                       (doubles ? "double" : "float") + " z\nelement face 3\n";
  header += label_first ? "property short label\nproperty list uchar int vertex_indices\n"
                        : "property list int uint vertex_indices\nproperty int label\n";
  if(extra_element)
    header += "element material 2\nproperty uchar red\n";
  header += "end_header\n";
  std::string body;
  auto put = [&](const void* p, std::size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if(big_endian)
      std::reverse(b.begin(), b.end());
    body += b;
  };
  for(const auto& p : soup.points)
  {
    for(int k = 0; k < 3; ++k)
    {
      if(k == 2)
        body.push_back(char(1)); // flag, before z
      if(doubles)
        put(&p[k], 8);
      else
      {
        const float f = float(p[k]);
        put(&f, 4);
      }
    }
  }
  for(std::size_t j = 0; j < soup.triangles.size(); ++j)
  {
    if(label_first)
    {
      const std::int16_t l = std::int16_t(soup.face_labels[j]);
      put(&l, 2);
      body.push_back(char(3));
    }
    else
    {
      const std::int32_t n = 3;
      put(&n, 4);
    }
    for(std::size_t v : soup.triangles[j])
    {
      const std::int32_t i = std::int32_t(v);
      put(&i, 4);
    }
    if(!label_first)
    {
      const std::int32_t l = soup.face_labels[j];
      put(&l, 4);
    }
  }
  if(extra_element)
    body += std::string("\x05\x06", 2);
  return test_helpers::write_text(name, header + body);
}

} // namespace

// binary PLYs are read at once when their layout allows it: labels before or after the indices,
// float or double coordinates, other scalar properties and elements, both byte orders, the same
// soup each time
TEST(LabeledMeshIO, BinaryPLYLayoutsReadAlike)
{
  const auto soup = square_soup();
  for(int big = 0; big < 2; ++big)
    for(int doubles = 0; doubles < 2; ++doubles)
      for(int label_first = 0; label_first < 2; ++label_first)
        for(int extra = 0; extra < 2; ++extra)
        {
          SCOPED_TRACE(std::to_string(big) + std::to_string(doubles) + std::to_string(label_first) + std::to_string(extra));
          const auto s = DS::IO::read_triangle_soup(binary_square_ply("layout.ply", big, doubles, label_first, extra));
          EXPECT_EQ(s.points, soup.points);
          EXPECT_EQ(s.triangles, soup.triangles);
          EXPECT_EQ(s.face_labels, soup.face_labels);
          EXPECT_EQ(s.comments, std::vector<std::string>{"a test"});
        }
  // a truncated body is an error, not a short soup
  const std::string path = binary_square_ply("layout.ply", false, false, false, false);
  std::ifstream in(path, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string cut = test_helpers::write_text("truncated.ply", all.substr(0, all.size() - 6));
  EXPECT_THROW(DS::IO::read_triangle_soup(cut), DS::Input_error);
}

// the one-pass check that lets a clean soup skip PMP's orientation: clean meshes pass; a flipped
// face, an edge of three faces and two fans on one point do not
TEST(LabeledMeshIO, CleanSoupsAreRecognised)
{
  using DS::IO::internal::is_oriented_manifold_soup;
  typedef std::vector<std::vector<std::size_t> > Polygons;
  // a square of two triangles, and a closed tetrahedron
  EXPECT_TRUE(is_oriented_manifold_soup(4, Polygons{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_TRUE(is_oriented_manifold_soup(4, Polygons{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}));
  EXPECT_FALSE(is_oriented_manifold_soup(4, Polygons{{0, 1, 2}, {0, 3, 2}}));          // flipped
  EXPECT_FALSE(is_oriented_manifold_soup(5, Polygons{{0, 1, 2}, {1, 0, 3}, {0, 1, 4}})); // three faces on 0-1
  EXPECT_FALSE(is_oriented_manifold_soup(5, Polygons{{0, 1, 2}, {0, 3, 4}}));          // two fans at 0
  // a generated jaw is clean, and reads into the same mesh as through PMP's repair
  const DS::Synthetic_jaw& jaw = test_helpers::small_jaw();
  const DS::IO::Triangle_soup soup = DS::IO::triangle_soup_of_mesh(jaw.mesh);
  Polygons p;
  for(const auto& t : soup.triangles)
    p.push_back({t[0], t[1], t[2]});
  EXPECT_TRUE(is_oriented_manifold_soup(soup.points.size(), p));
  const DS::IO::Repaired_soup r = DS::IO::repair_triangle_soup(soup, true);
  EXPECT_TRUE(r.report.unchanged());
  EXPECT_EQ(r.triangles, soup.triangles);
}

namespace {
struct Whole_soup_counts
{
  std::size_t edges = 0, vertices = 0, reversed = 0;
};
struct Counting : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Whole_soup_counts* c;
  explicit Counting(Whole_soup_counts* counts) : c(counts) {}
  void non_manifold_edge(std::size_t, std::size_t, std::size_t) { ++c->edges; }
  void non_manifold_vertex(std::size_t, std::size_t) { ++c->vertices; }
  void polygon_orientation_reversed(std::size_t) { ++c->reversed; }
};
} // namespace

// defects in a large clean soup are repaired around them only, with what PMP on the whole soup
// would report: a grid of 40 x 40 squares with one triangle flipped, one edge given a third
// triangle and one point where two fans meet
TEST(LabeledMeshIO, DefectsAreRepairedWhereTheyAre)
{
  DS::IO::Triangle_soup soup;
  const int n = 40;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
      soup.points.push_back({{double(i), double(j), 0.}});
  auto at = [&](int i, int j) { return std::size_t(j * (n + 1) + i); };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      soup.triangles.push_back({{at(i, j), at(i + 1, j), at(i + 1, j + 1)}});
      soup.triangles.push_back({{at(i, j), at(i + 1, j + 1), at(i, j + 1)}});
    }
  std::swap(soup.triangles[500][1], soup.triangles[500][2]); // flipped
  soup.points.push_back({{10.5, 10.5, 3.}});                  // a fin on the edge (10,10)-(11,11)
  soup.triangles.push_back({{at(10, 10), at(11, 11), soup.points.size() - 1}});
  // a cone standing on the grid's point (30, 30): two fans there
  soup.points.push_back({{30., 30., 5.}});
  soup.points.push_back({{31., 30., 5.}});
  soup.points.push_back({{30., 31., 5.}});
  const std::size_t a = soup.points.size() - 3;
  soup.triangles.push_back({{at(30, 30), a + 1, a + 2}});
  soup.triangles.push_back({{a, a + 2, a + 1}});
  const DS::IO::Repaired_soup local = DS::IO::repair_triangle_soup(soup, false);
  // PMP on the whole soup
  std::vector<CGAL::Epick::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  for(const auto& t : soup.triangles)
    polygons.push_back({t[0], t[1], t[2]});
  Whole_soup_counts whole;
  CGAL::Polygon_mesh_processing::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(Counting(&whole)));
  EXPECT_EQ(local.points.size(), points.size());
  EXPECT_EQ(local.triangles.size(), soup.triangles.size());
  EXPECT_EQ(local.report.non_manifold_edges, whole.edges);
  EXPECT_EQ(local.report.non_manifold_vertices, whole.vertices);
  EXPECT_EQ(local.report.reoriented_faces, whole.reversed);
  EXPECT_GE(whole.edges, 1u);
  EXPECT_GE(whole.vertices, 1u);
  EXPECT_GE(whole.reversed, 1u);
  std::vector<std::vector<std::size_t> > result;
  for(const auto& t : local.triangles)
    result.push_back({t[0], t[1], t[2]});
  EXPECT_TRUE(DS::IO::internal::is_oriented_manifold_soup(local.points.size(), result));
  // away from the defects nothing changed
  for(std::size_t f = 0; f < 400; ++f)
    EXPECT_EQ(local.triangles[f], soup.triangles[f]);
}

// a written file is whole or absent: no ".part" is left after a write, a file that cannot be
// written throws and leaves nothing under its name, and a failed write keeps the old file
// the files NAME.part* beside `path`
std::size_t parts_of(const std::string& path)
{
  const std::filesystem::path p(path);
  std::size_t n = 0;
  for(const auto& e : std::filesystem::directory_iterator(p.parent_path()))
    n += e.path().filename().string().rfind(p.filename().string() + ".part", 0) == 0 ? 1 : 0;
  return n;
}

TEST(LabeledMeshIO, WritesAreWholeOrNothing)
{
  const auto soup = square_soup();
  const std::string path = test_helpers::temp_path("whole.ply");
  DS::IO::write_labeled_PLY(path, soup, soup.face_labels, {});
  EXPECT_EQ(parts_of(path), 0u);
  EXPECT_EQ(DS::IO::read_triangle_soup(path).face_labels, soup.face_labels);
  const std::string missing = test_helpers::temp_path("no_such_folder") + "/out.ply";
  EXPECT_THROW(DS::IO::write_labeled_PLY(missing, soup, soup.face_labels, {}), DS::Input_error);
  EXPECT_FALSE(std::ifstream(missing).good());
  // the target is a folder: the rename fails, the folder stays, no ".part" is left
  const std::string folder = test_helpers::temp_path("a_folder.ply");
  std::filesystem::create_directories(folder);
  EXPECT_THROW(DS::IO::write_labeled_PLY(folder, soup, soup.face_labels, {}), DS::Input_error);
  EXPECT_TRUE(std::filesystem::is_directory(folder));
  EXPECT_EQ(parts_of(folder), 0u);
  // wrong sizes write nothing
  const std::string other = test_helpers::temp_path("never.ply");
  std::filesystem::remove(other);
  EXPECT_THROW(DS::IO::write_labeled_PLY(other, soup, {1}, {}), DS::Parameter_error);
  EXPECT_FALSE(std::ifstream(other).good());
}
