// The --seeds mode of evaluate_segmentation (see evaluate_segmentation_seeds.cpp).
#ifndef EVALUATE_SEGMENTATION_SEEDS_H
#define EVALUATE_SEGMENTATION_SEEDS_H

#include <cstddef>
#include <map>
#include <string>

struct Seed_evaluation_options
{
  std::string gt_file, gt_dir, json_file;
  std::string dump_dir;               // when set: one picture-ready PLY of the seeds per scan
  int synthetic = 0;                  // generated jaws instead of files
  std::size_t synthetic_faces = 30000;
  bool verbose = false;
  bool jaw_hint = false;              // generated jaws: give the detection their jaw as a hint
  std::map<std::string, double> parameters; // detection thresholds by named-parameter name
};

// prints the table; returns the exit code (0, or 2 on a file error)
int run_seed_evaluation(const Seed_evaluation_options& options);

#endif
