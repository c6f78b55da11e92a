// The --seeds mode of evaluate_segmentation (see evaluate_segmentation_seeds.cpp).
#ifndef EVALUATE_SEGMENTATION_SEEDS_H
#define EVALUATE_SEGMENTATION_SEEDS_H

#include <cstddef>
#include <map>
#include <string>

#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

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

// --cut: the gingiva cut on labelled scans (tooth area kept, gingiva area removed), on unlabelled
// scans (planes only) or on generated jaws
int run_cut_evaluation(const Seed_evaluation_options& options);

// generated case k of the evaluation: jaw, style, crowding, third molars, missing teeth and pose
// vary with k; `name` describes it
CGAL::Dental_segmentation::Synthetic_jaw_options synthetic_case(int k, std::size_t faces, std::string& name);

#endif
