// The generated jaws of the tests and of the fuzzer (which does not link GoogleTest, so this
// header does not include it; test_helpers.h does).
#ifndef CGAL_DENTAL_SEGMENTATION_TEST_GENERATED_JAW_H
#define CGAL_DENTAL_SEGMENTATION_TEST_GENERATED_JAW_H

#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace test_helpers {

// a generated jaw of `faces` faces in the random pose of `seed`
inline CGAL::Dental_segmentation::Synthetic_jaw posed_jaw(CGAL::Dental_segmentation::Jaw jaw,
                                                          CGAL::Dental_segmentation::Scan_style style, std::uint64_t seed,
                                                          std::vector<int> missing = {}, double crowding = 0.,
                                                          std::size_t faces = 12000)
{
  namespace DS = CGAL::Dental_segmentation;
  DS::Synthetic_jaw_options o;
  o.jaw = jaw;
  o.style = style;
  o.number_of_faces = faces;
  o.seed = seed;
  o.missing_teeth = missing;
  o.crowding = crowding;
  o.has_pose = true;
  o.pose = DS::random_rigid_transformation(seed);
  return DS::make_synthetic_jaw(o);
}

} // namespace test_helpers

#endif
