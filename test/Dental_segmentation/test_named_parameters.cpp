// The package's named parameters chain with each other and with CGAL's, and a pack holding them
// can be passed to CGAL functions unchanged.
#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

namespace DS = CGAL::Dental_segmentation;
using DS::parameters::choose_parameter;
using DS::parameters::get_parameter;

TEST(NamedParameters, OwnParametersChainAndAreRead)
{
  const auto np = DS::parameters::jaw(DS::Jaw::UPPER, DS::parameters::number_of_faces(1234));
  EXPECT_EQ(choose_parameter(get_parameter(np, DS::internal_np::jaw), DS::Jaw::LOWER), DS::Jaw::UPPER);
  EXPECT_EQ(choose_parameter(get_parameter(np, DS::internal_np::number_of_faces), 0), 1234);
  // absent: the default
  EXPECT_DOUBLE_EQ(choose_parameter(get_parameter(np, DS::internal_np::crowding), 0.25), 0.25);
}

TEST(NamedParameters, ChainWithCGALParametersAndPassToPMP)
{
  CGAL::Surface_mesh<CGAL::Epick::Point_3> mesh;
  auto a = mesh.add_vertex({0, 0, 0});
  auto b = mesh.add_vertex({2, 0, 0});
  auto c = mesh.add_vertex({0, 2, 0});
  mesh.add_face(a, b, c);
  // ours first, then CGAL's member functions
  const auto np = DS::parameters::noise_amplitude(0.1).vertex_point_map(mesh.points());
  EXPECT_DOUBLE_EQ(choose_parameter(get_parameter(np, DS::internal_np::noise_amplitude), 0.), 0.1);
  // the pack goes to PMP unchanged: PMP reads its vertex_point_map and ignores our tag
  EXPECT_DOUBLE_EQ(CGAL::Polygon_mesh_processing::area(mesh, np), 2.);
  // CGAL's first, ours added to it
  const auto np2 = DS::parameters::random_seed(5, CGAL::parameters::vertex_point_map(mesh.points()));
  EXPECT_EQ(choose_parameter(get_parameter(np2, DS::internal_np::random_seed), 0), 5);
  EXPECT_DOUBLE_EQ(CGAL::Polygon_mesh_processing::area(mesh, np2), 2.);
}
