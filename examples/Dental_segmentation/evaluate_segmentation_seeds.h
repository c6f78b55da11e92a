// The --seeds mode of evaluate_segmentation (see evaluate_segmentation_seeds.cpp).
#ifndef EVALUATE_SEGMENTATION_SEEDS_H
#define EVALUATE_SEGMENTATION_SEEDS_H

#include <cstddef>
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

struct Seed_evaluation_options
{
  std::string gt_file, gt_dir, json_file;
  std::string dump_dir;               // when set: one picture-ready PLY of the seeds per scan
  int synthetic = 0;                  // generated jaws instead of files
  std::size_t synthetic_faces = 30000;
  bool synthetic_brackets = false;    // generated jaws with orthodontic brackets
  bool verbose = false;
  bool jaw_hint = false;              // give the detection the jaw (generated, or from the file name) as a hint
  std::map<std::string, double> parameters; // detection thresholds by named-parameter name
  // the folder of the scans' originals, where tooth positions (FDI numbers) are read (see
  // tooth_positions.h); "" for none
  std::string positions_dir;
};

// prints the table; returns the exit code (0, or 2 on a file error)
int run_seed_evaluation(const Seed_evaluation_options& options);

// where --dump writes scan `name` (a relative path): DIR/NAME_WITH_UNDERSCORES.SUFFIX; creates DIR
inline std::string dump_path(const std::string& dir, const std::string& name, const std::string& suffix)
{
  std::string file = std::filesystem::path(name).replace_extension().string();
  std::replace(file.begin(), file.end(), '/', '_');
  std::filesystem::create_directories(dir);
  return (std::filesystem::path(dir) / (file + suffix)).string();
}

// the value of `--set name=...`, or `def` when it was not set
inline double parameter_or(const Seed_evaluation_options& options, const std::string& name, double def)
{
  const auto it = options.parameters.find(name);
  return it == options.parameters.end() ? def : it->second;
}

// --cut: the gingiva cut on labelled scans (tooth area kept, gingiva area removed), on unlabelled
// scans (planes only) or on generated jaws
int run_cut_evaluation(const Seed_evaluation_options& options);

// generated case k of the evaluation: jaw, style, crowding, third molars, missing teeth and pose
// vary with k; `name` describes it
CGAL::Dental_segmentation::Synthetic_jaw_options synthetic_case(int k, std::size_t faces, std::string& name, bool brackets = false);

#endif
