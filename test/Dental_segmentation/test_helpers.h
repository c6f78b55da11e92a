// Helpers shared by the test files.
#ifndef CGAL_DENTAL_SEGMENTATION_TEST_HELPERS_H
#define CGAL_DENTAL_SEGMENTATION_TEST_HELPERS_H

#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include "generated_jaw.h"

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

} // namespace test_helpers

#endif
