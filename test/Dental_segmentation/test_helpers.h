// Helpers shared by the test files.
#ifndef CGAL_DENTAL_SEGMENTATION_TEST_HELPERS_H
#define CGAL_DENTAL_SEGMENTATION_TEST_HELPERS_H

#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <string>
#include <vector>

namespace test_helpers {

inline std::string temp_path(const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path() / "dental_segmentation_tests";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline std::string write_text(const std::string& name, const std::string& text)
{
  const std::string path = temp_path(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// One small generated jaw per configuration, made once for the whole test program.
inline const CGAL::Dental_segmentation::Synthetic_jaw& small_jaw()
{
  static const CGAL::Dental_segmentation::Synthetic_jaw jaw = [] {
    CGAL::Dental_segmentation::Synthetic_jaw_options o;
    o.number_of_faces = 12000;
    o.seed = 7;
    return CGAL::Dental_segmentation::make_synthetic_jaw(o);
  }();
  return jaw;
}

// fdi[k] is the FDI number of label k of a generated jaw (fdi[0] = 0, the gingiva)
inline std::vector<int> fdi_of_labels(const CGAL::Dental_segmentation::Synthetic_jaw& jaw)
{
  std::vector<int> fdi(jaw.teeth.size() + 1, 0);
  for(const auto& t : jaw.teeth)
    fdi[t.label] = t.fdi;
  return fdi;
}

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
