// The procedural jaw's surfaces are free of self-intersections; the plaster one is closed and
// bounds a volume with outward normals.
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include "test_helpers.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/boost/graph/helpers.h>

namespace DS = CGAL::Dental_segmentation;
namespace PMP = CGAL::Polygon_mesh_processing;

TEST(SyntheticJawGeometry, IntraoralHasNoSelfIntersection)
{
  EXPECT_FALSE(PMP::does_self_intersect(test_helpers::small_jaw().mesh));
}

TEST(SyntheticJawGeometry, CrowdedNoisyJawHasNoSelfIntersection)
{
  DS::Synthetic_jaw_options o;
  o.number_of_faces = 15000;
  o.crowding = 1.0;
  o.noise_amplitude = 0.03;
  o.seed = 5;
  const auto jaw = DS::make_synthetic_jaw(o);
  EXPECT_FALSE(PMP::does_self_intersect(jaw.mesh));
}

TEST(SyntheticJawGeometry, PlasterIsClosedOutwardAndSelfIntersectionFree)
{
  DS::Synthetic_jaw_options o;
  o.number_of_faces = 15000;
  o.style = DS::Scan_style::PLASTER;
  for(DS::Jaw j : {DS::Jaw::LOWER, DS::Jaw::UPPER})
  {
    o.jaw = j;
    const auto jaw = DS::make_synthetic_jaw(o);
    EXPECT_TRUE(CGAL::is_closed(jaw.mesh));
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(jaw.mesh));
    EXPECT_TRUE(PMP::is_outward_oriented(jaw.mesh));
    EXPECT_FALSE(PMP::does_self_intersect(jaw.mesh));
    EXPECT_EQ(jaw.teeth.size(), 14u);
  }
}
