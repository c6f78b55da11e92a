// Step 3, the gingiva cut: no tooth lost on generated jaws (plaster and intraoral, random poses),
// most of a plaster model's base and gingiva removed, the cut loop closed and on the plane, the
// face map's round trip, the 0.5 values in the harmonic field, and the fallbacks.
#include <CGAL/Dental_segmentation/gingiva_cut.h>
#include <CGAL/Dental_segmentation/Harmonic_field.h>
#include <CGAL/Dental_segmentation/internal/level_sets.h>
#include <CGAL/Dental_segmentation/occlusal_frame.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>

#include "test_helpers.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/generators.h>

#include <cmath>
#include <set>

namespace DS = CGAL::Dental_segmentation;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef CGAL::Epick::Point_3 Point;
typedef CGAL::Epick::Vector_3 Vector;

namespace {

using test_helpers::posed_jaw;

// area of the input's teeth (label > 0) and gingiva, and of the kept parts of each
struct Areas
{
  double teeth = 0, gum = 0, teeth_kept = 0, gum_kept = 0;
};

Areas areas(const Mesh& input, const std::vector<int>& labels, const DS::Gingiva_cut& cut)
{
  Areas a;
  for(auto f : faces(input))
    (labels[f] > 0 ? a.teeth : a.gum) += PMP::face_area(f, input);
  for(auto f : cut.mesh.faces())
    (labels[cut.input_face[f]] > 0 ? a.teeth_kept : a.gum_kept) += PMP::face_area(f, cut.mesh);
  return a;
}

} // namespace

// plaster and intraoral, upper and lower, random poses: every tooth kept, most of a plaster
// model's base removed, and the cut vertices on the plane, on the border, in closed loops
TEST(GingivaCut, GeneratedJawsKeepEveryTooth)
{
  const struct
  {
    DS::Jaw jaw;
    DS::Scan_style style;
    std::uint64_t seed;
  } cases[] = {{DS::Jaw::LOWER, DS::Scan_style::PLASTER, 11}, {DS::Jaw::UPPER, DS::Scan_style::PLASTER, 12},
               {DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 13}, {DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 14}};
  for(const auto& c : cases)
  {
    SCOPED_TRACE(DS::to_string(c.jaw) + " " + DS::to_string(c.style) + " seed " + std::to_string(c.seed));
    const DS::Synthetic_jaw jaw = posed_jaw(c.jaw, c.style, c.seed);
    const DS::Occlusal_frame frame = DS::compute_occlusal_frame(jaw.mesh);
    const DS::Gingiva_cut cut = DS::cut_gingiva(jaw.mesh, frame);
    ASSERT_TRUE(cut.clipped) << cut.message;
    EXPECT_EQ(cut.method, "energy");
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(cut.mesh));
    EXPECT_TRUE(CGAL::is_triangle_mesh(cut.mesh));
    // the chosen plane is an admissible one, and the cut is below it
    ASSERT_LT(cut.chosen_plane, cut.planes.size());
    EXPECT_TRUE(cut.planes[cut.chosen_plane].admissible);
    EXPECT_LE(cut.cut_height, cut.planes[cut.chosen_plane].height);
    EXPECT_LE(cut.cut_height, -13.);
    const Areas a = areas(jaw.mesh, jaw.face_labels, cut);
    EXPECT_GE(a.teeth_kept / a.teeth, 0.999);
    if(c.style == DS::Scan_style::PLASTER)
    {
      EXPECT_FALSE(cut.open_scan);
      EXPECT_GE(1. - a.gum_kept / a.gum, 0.4); // the base and its walls go
    }
    else
      EXPECT_GE(1. - a.gum_kept / a.gum, 0.1);
    // the cut loop: border vertices on the plane; each one has two border neighbours on the
    // plane or on the rim (the loop is closed, or runs rim to rim on an open scan)
    ASSERT_GE(cut.cut_vertices.size(), 100u);
    std::set<Mesh::Vertex_index> on_cut(cut.cut_vertices.begin(), cut.cut_vertices.end());
    std::set<Mesh::Vertex_index> constrained(on_cut);
    constrained.insert(cut.rim_vertices.begin(), cut.rim_vertices.end());
    for(auto v : cut.cut_vertices)
    {
      EXPECT_TRUE(cut.mesh.is_border(v));
      EXPECT_NEAR(frame.height(cut.mesh.point(v)), cut.cut_height, 1e-6);
      int border_neighbours = 0;
      for(auto h : CGAL::halfedges_around_target(cut.mesh.halfedge(v), cut.mesh))
        if(cut.mesh.is_border(h) || cut.mesh.is_border(cut.mesh.opposite(h)))
          border_neighbours += constrained.count(cut.mesh.source(h)) ? 1 : 0;
      EXPECT_EQ(border_neighbours, 2);
    }
    if(!cut.open_scan)
    {
      // a plaster model: the kept part's border is the cut loop alone
      for(auto v : cut.mesh.vertices())
      {
        if(cut.mesh.is_border(v))
        {
          EXPECT_TRUE(on_cut.count(v));
        }
      }
    }
    // every kept vertex not on the plane is an input vertex at the same place
    for(auto v : cut.mesh.vertices())
      if(!on_cut.count(v))
      {
        ASSERT_NE(cut.input_vertex[v], DS::Gingiva_cut::no_input_vertex);
        const Point& p = jaw.mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(cut.input_vertex[v])));
        EXPECT_EQ(p, cut.mesh.point(v));
      }
  }
}

// the same jaw in two poses is cut at the same height and keeps nearly the same faces
TEST(GingivaCut, PoseDoesNotChangeTheCut)
{
  DS::Synthetic_jaw_options o;
  o.style = DS::Scan_style::PLASTER;
  o.number_of_faces = 12000;
  o.seed = 21;
  const DS::Synthetic_jaw a = DS::make_synthetic_jaw(o);
  o.has_pose = true;
  o.pose = DS::random_rigid_transformation(77);
  const DS::Synthetic_jaw b = DS::make_synthetic_jaw(o);
  ASSERT_EQ(a.mesh.number_of_faces(), b.mesh.number_of_faces());
  const DS::Gingiva_cut ca = DS::cut_gingiva(a.mesh, DS::compute_occlusal_frame(a.mesh));
  const DS::Gingiva_cut cb = DS::cut_gingiva(b.mesh, DS::compute_occlusal_frame(b.mesh));
  ASSERT_TRUE(ca.clipped && cb.clipped);
  EXPECT_NEAR(ca.cut_height, cb.cut_height, 1e-6);
  const std::vector<int> ka = ca.labels_on_input_faces(std::vector<int>(ca.mesh.number_of_faces(), 1));
  const std::vector<int> kb = cb.labels_on_input_faces(std::vector<int>(cb.mesh.number_of_faces(), 1));
  std::size_t same = 0;
  for(std::size_t i = 0; i < ka.size(); ++i)
    same += ka[i] == kb[i] ? 1 : 0;
  EXPECT_GE(double(same), 0.995 * double(ka.size()));
}

// labels on the kept faces pushed back to the input: every input face gets exactly one label,
// the label of the kept faces inside it, and 0 when it was cut away whole
TEST(GingivaCut, FaceMapRoundTrip)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::PLASTER, 31);
  const DS::Gingiva_cut cut = DS::cut_gingiva(jaw.mesh, DS::compute_occlusal_frame(jaw.mesh));
  ASSERT_TRUE(cut.clipped);
  ASSERT_EQ(cut.number_of_input_faces, jaw.mesh.number_of_faces());
  ASSERT_EQ(cut.input_face.size(), cut.mesh.number_of_faces());
  // the input's own labels, carried to the kept faces and back
  std::vector<int> kept_labels(cut.mesh.number_of_faces());
  std::vector<char> touched(jaw.mesh.number_of_faces(), 0);
  for(auto f : cut.mesh.faces())
  {
    ASSERT_LT(cut.input_face[f], jaw.mesh.number_of_faces());
    kept_labels[f] = jaw.face_labels[cut.input_face[f]];
    touched[cut.input_face[f]] = 1;
  }
  const std::vector<int> back = cut.labels_on_input_faces(kept_labels);
  ASSERT_EQ(back.size(), jaw.mesh.number_of_faces());
  std::size_t removed = 0;
  for(std::size_t i = 0; i < back.size(); ++i)
  {
    if(touched[i])
      EXPECT_EQ(back[i], jaw.face_labels[i]);
    else
    {
      EXPECT_EQ(back[i], 0);
      ++removed;
    }
  }
  EXPECT_GT(removed, jaw.mesh.number_of_faces() / 4);
  // the kept area of each input face is at most its area, and the split faces sum up to it
  std::vector<double> kept_area(jaw.mesh.number_of_faces(), 0.);
  for(auto f : cut.mesh.faces())
    kept_area[cut.input_face[f]] += PMP::face_area(f, cut.mesh);
  for(auto f : faces(jaw.mesh))
    EXPECT_LE(kept_area[f], PMP::face_area(f, jaw.mesh) * (1 + 1e-6) + 1e-12);
  // a wrong number of labels is an error
  EXPECT_THROW(cut.labels_on_input_faces(std::vector<int>(3, 1)), DS::Parameter_error);
}

// a Surface_mesh is copied as it is (connectivity and points, no other property map), and any
// other one, or one with an isolated vertex, through copy_face_graph(): both keep the input's
// vertices and faces (a property the input already has under a name the cut uses does not leak
// in), and the two give the same planes and the same cut
TEST(GingivaCut, CopiesOnlyTheSurface)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 35);
  const DS::Occlusal_frame frame = DS::compute_occlusal_frame(jaw.mesh);
  Mesh with_properties = jaw.mesh;
  with_properties.add_property_map<Mesh::Vertex_index, std::size_t>("v:ds_input_vertex", 0);
  with_properties.add_property_map<Mesh::Vertex_index, int>("v:user_colour", 7);
  Mesh with_isolated = jaw.mesh;
  with_isolated.add_vertex(Point(1000, 1000, 1000)); // far away: it would move the sweep's floor
  for(const Mesh* input : {&with_properties, &with_isolated})
  {
    const DS::Gingiva_cut cut = DS::cut_gingiva(*input, frame);
    ASSERT_TRUE(cut.clipped);
    const bool has_colour = cut.mesh.property_map<Mesh::Vertex_index, int>("v:user_colour").second;
    EXPECT_FALSE(has_colour);
    std::size_t created = 0;
    for(auto v : cut.mesh.vertices())
    {
      const std::size_t i = cut.input_vertex[v];
      if(i == DS::Gingiva_cut::no_input_vertex)
      {
        ++created;
        EXPECT_NEAR(frame.height(cut.mesh.point(v)), cut.cut_height, 1e-6);
        continue;
      }
      ASSERT_LT(i, jaw.mesh.number_of_vertices());
      EXPECT_EQ(cut.mesh.point(v), jaw.mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(i))));
    }
    EXPECT_GT(created, 0u);
    for(auto f : cut.mesh.faces())
      ASSERT_LT(cut.input_face[f], jaw.mesh.number_of_faces());
  }
  const DS::Gingiva_cut a = DS::cut_gingiva(with_properties, frame), b = DS::cut_gingiva(with_isolated, frame);
  EXPECT_EQ(a.cut_height, b.cut_height);
  ASSERT_EQ(a.planes.size(), b.planes.size());
  EXPECT_EQ(a.mesh.number_of_faces(), b.mesh.number_of_faces());
}

// seeds from the detection on the input, moved to the kept mesh, plus the cut loop at 0.5: the
// field is 0.5 on the loop and keeps the seeds' values
TEST(GingivaCut, LoopVerticesCarryOneHalfInTheField)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::PLASTER, 41);
  const auto detection = DS::detect_teeth(jaw.mesh);
  ASSERT_GE(detection.teeth.size(), 10u);
  const DS::Gingiva_cut cut = DS::cut_gingiva(jaw.mesh, detection.frame);
  ASSERT_TRUE(cut.clipped);
  std::vector<int> kept_of_input(jaw.mesh.number_of_vertices(), -1);
  for(auto v : cut.mesh.vertices())
    if(cut.input_vertex[v] != DS::Gingiva_cut::no_input_vertex)
      kept_of_input[cut.input_vertex[v]] = int(v);
  DS::Harmonic_field<DS::Gingiva_cut::Mesh> field(cut.mesh);
  std::size_t seeds = 0;
  for(const auto& t : detection.teeth)
    for(auto v : t.vertices)
      if(kept_of_input[v] >= 0)
      {
        field.add_constraint(DS::Gingiva_cut::Mesh::Vertex_index(kept_of_input[v]), t.value);
        ++seeds;
      }
  ASSERT_GE(seeds, 100u);
  for(auto v : cut.constraint_vertices())
    field.add_constraint(v, 0.5);
  std::vector<double> phi(cut.mesh.number_of_vertices(), -1.);
  field.update(CGAL::make_property_map(phi));
  for(auto v : cut.cut_vertices)
    EXPECT_NEAR(phi[v], 0.5, 0.01);
  for(const auto& t : detection.teeth)
    for(auto v : t.vertices)
    {
      if(kept_of_input[v] >= 0)
      {
        EXPECT_NEAR(phi[std::size_t(kept_of_input[v])], t.value, 0.01);
      }
    }
  for(double x : phi)
  {
    EXPECT_GE(x, -1e-6);
    EXPECT_LE(x, 1 + 1e-6);
  }
}

// no admissible plane (every plane cuts two loops: two separate spheres) and a sweep that leaves
// the mesh at once (the mesh lies above the occlusal plane): nothing clipped, a message, the rim
// (none on closed meshes) as the 0.5 set
TEST(GingivaCut, FallbacksWithAMessage)
{
  Mesh two;
  CGAL::make_icosahedron(two, Point(0, 0, 0), 10.);
  CGAL::make_icosahedron(two, Point(40, 0, 0), 10.);
  DS::Occlusal_frame frame;
  frame.origin = Point(0, 0, 20);
  frame.up = Vector(0, 0, 1);
  DS::Gingiva_cut cut = DS::cut_gingiva(two, frame, DS::parameters::minimum_loop_length(1.));
  EXPECT_FALSE(cut.clipped);
  EXPECT_EQ(cut.method, "none");
  EXPECT_FALSE(cut.message.empty());
  EXPECT_EQ(cut.mesh.number_of_faces(), two.number_of_faces());
  EXPECT_TRUE(cut.rim_vertices.empty());
  for(const auto& p : cut.planes)
    EXPECT_FALSE(p.admissible);
  EXPECT_FALSE(cut.planes.empty());
  // all labels map back one to one
  std::vector<int> ones(cut.mesh.number_of_faces(), 1);
  for(int l : cut.labels_on_input_faces(ones))
    EXPECT_EQ(l, 1);

  frame.origin = Point(0, 0, -50);
  cut = DS::cut_gingiva(two, frame);
  EXPECT_FALSE(cut.clipped);
  EXPECT_TRUE(cut.planes.empty());
  EXPECT_FALSE(cut.message.empty());

  // an open generated scan whose rim is within a few mm of the teeth: no plane as deep as
  // minimum_cut_depth, so nothing is clipped and the rim is the 0.5 set
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 51);
  cut = DS::cut_gingiva(jaw.mesh, DS::compute_occlusal_frame(jaw.mesh), DS::parameters::minimum_cut_depth(60.));
  EXPECT_FALSE(cut.clipped);
  EXPECT_FALSE(cut.message.empty());
  EXPECT_GE(cut.rim_vertices.size(), 50u);

  // bad parameters
  EXPECT_THROW(DS::cut_gingiva(jaw.mesh, frame, DS::parameters::cut_step(0.)), DS::Parameter_error);
  EXPECT_THROW(DS::cut_gingiva(jaw.mesh, frame, DS::parameters::curvature_rings(7)), DS::Parameter_error);
  EXPECT_THROW(DS::cut_gingiva(Mesh(), frame), DS::Input_error);
}

// the level-set tracer on a generated scan: no curve above the mesh; below, each crossed edge once,
// open curves from border to border
TEST(LevelSets, ClosedAndOpenCurves)
{
  const DS::Synthetic_jaw jaw = posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 61);
  const DS::Occlusal_frame frame = DS::compute_occlusal_frame(jaw.mesh);
  std::vector<double> h(jaw.mesh.number_of_vertices());
  for(auto v : vertices(jaw.mesh))
    h[v] = frame.height(jaw.mesh.point(v));
  const auto height = CGAL::make_property_map(h);
  // far above: nothing; in the gingiva: curves, every crossing on an edge whose ends straddle the level
  EXPECT_TRUE(DS::internal::trace_level_set(jaw.mesh, height, 100.).empty());
  const auto curves = DS::internal::trace_level_set(jaw.mesh, height, -8.);
  ASSERT_FALSE(curves.empty());
  std::set<std::size_t> edges_seen;
  for(const auto& c : curves)
  {
    EXPECT_GE(c.crossings.size(), 1u);
    for(auto hd : c.crossings)
    {
      const double a = h[source(hd, jaw.mesh)], b = h[target(hd, jaw.mesh)];
      EXPECT_TRUE((a < -8. && b >= -8.) || (b < -8. && a >= -8.));
      // each edge is crossed once, by one curve
      const std::size_t e = std::size_t(edge(hd, jaw.mesh));
      EXPECT_TRUE(edges_seen.insert(e).second);
    }
    if(!c.closed)
    {
      EXPECT_TRUE(is_border(opposite(c.crossings.front(), jaw.mesh), jaw.mesh));
      EXPECT_TRUE(is_border(opposite(c.crossings.back(), jaw.mesh), jaw.mesh));
    }
  }
}
