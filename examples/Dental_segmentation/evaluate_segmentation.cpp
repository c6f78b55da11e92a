// evaluate_segmentation: scores per-face tooth labels against a ground truth.
//
//   evaluate_segmentation GT.ply PRED.ply [--json OUT.json]
//   evaluate_segmentation --gt-dir D --pred-dir D [--json OUT.json]
//   evaluate_segmentation --seeds (GT.ply | --gt-dir D | --synthetic N [--faces F]) [--json OUT.json] [--dump DIR]
//   evaluate_segmentation --cut (SCAN | --gt-dir D | --synthetic N [--faces F]) [--json OUT.json] [--dump DIR]
//
// --seeds runs steps 1 and 2 (occlusal frame, feature points, arch and spokes, one seed group per
// tooth, FDI numbers) on each labelled scan, or on N generated jaws in random poses with missing
// teeth and crowding, and scores the groups: teeth with exactly one group (correct), none (lost),
// several (split), groups covering two teeth (merged) or on the gingiva (spurious), the share of
// seed vertices inside their own tooth, the jaw and FDI numbers where known (a file name saying
// upper/up or lower/down/_L, and "missing_12_26"; the generator's ground truth).
// --cut runs the occlusal frame and the gingiva cut (step 3) and reports the share of tooth area
// kept above the cut, the share of gingiva area removed, the planes tried and admissible, the cut
// height and the time; unlabelled scans (OBJ, STL, PLY) get the planes only.
//
// Both files are labelled meshes (face property `label`, 0 = gingiva) with the same faces in the
// same order. In batch mode every .ply under --gt-dir is matched by its relative path under
// --pred-dir; a missing prediction counts as all gingiva and is listed.
// Exit codes: 0 success, 1 bad command line, 2 file error.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>
#include <CGAL/Dental_segmentation/internal/arch_model.h>

#include "evaluate_segmentation_seeds.h"
#include "tooth_positions.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

namespace DS = CGAL::Dental_segmentation;
namespace fs = std::filesystem;

// the ground truth's mesh with one colour per face: right (pale yellow and pale green for teeth by
// the parity of their label, grey for gingiva), a tooth's face called gingiva (red), gingiva called
// tooth (orange), or a tooth's face given to another tooth (blue); teeth are matched as in the scores
static void write_error_map(const std::string& file, const DS::IO::Triangle_soup& gt, const std::vector<int>& predicted,
                            const DS::Segmentation_scores& sc)
{
  std::map<int, int> match; // ground-truth label -> predicted label
  for(const DS::Tooth_score& t : sc.teeth)
    match[t.ground_truth_label] = t.predicted_label;
  std::ofstream out(file, std::ios::binary);
  if(!out)
    throw DS::Input_error(file + ": cannot write");
  out << "ply\nformat binary_little_endian 1.0\ncomment evaluate_segmentation --errors: grey, pale yellow, pale green right, "
         "red tooth called gingiva, orange gingiva called tooth, blue another tooth\nelement vertex "
      << gt.points.size() << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << gt.triangles.size()
      << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "end_header\n";
  for(const auto& p : gt.points)
    for(double x : p)
    {
      const float f = float(x);
      out.write(reinterpret_cast<const char*>(&f), sizeof f);
    }
  for(std::size_t f = 0; f < gt.triangles.size(); ++f)
  {
    const int g = gt.face_labels[f], q = predicted[f];
    std::array<unsigned char, 3> c;
    if(g == 0)
      c = q == 0 ? std::array<unsigned char, 3>{{200, 190, 185}} : std::array<unsigned char, 3>{{255, 140, 0}};
    else if(q == 0)
      c = {{230, 0, 0}};
    else if(match[g] == q)
      c = g % 2 ? std::array<unsigned char, 3>{{235, 235, 165}} : std::array<unsigned char, 3>{{165, 220, 165}};
    else
      c = {{0, 60, 255}};
    const unsigned char n = 3;
    out.write(reinterpret_cast<const char*>(&n), 1);
    for(std::size_t v : gt.triangles[f])
    {
      const std::int32_t i = std::int32_t(v);
      out.write(reinterpret_cast<const char*>(&i), sizeof i);
    }
    out.write(reinterpret_cast<const char*>(c.data()), 3);
  }
  if(!out)
    throw DS::Input_error(file + ": cannot write");
}

struct Row
{
  std::string name;
  std::size_t faces = 0;
  bool missing_prediction = false;
  DS::Segmentation_scores scores;
  std::string jaw, expected_jaw; // the prediction's (from its Teeth3DS JSON) and the file name's; "" when unknown
  std::size_t fdi_checked = 0;   // found teeth whose ground truth has an FDI number and whose prediction one too
  std::size_t fdi_correct = 0;   // of them, with the same number
};

// FDI-right of the found teeth: the ground truth's numbers from the original's tooth positions, the
// prediction's from its Teeth3DS JSON (PRED.json beside PRED.ply; per vertex, the most frequent
// number on each predicted tooth's vertices)
static void score_numbering(Row& row, const DS::IO::Triangle_soup& gt, const std::vector<int>& predicted,
                            const std::string& pred_file, const std::string& positions_dir)
{
  row.expected_jaw = tooth_positions::jaw_from_name(row.name);
  const std::string json = fs::path(pred_file).replace_extension(".json").string();
  if(positions_dir.empty() || !fs::exists(json))
    return;
  const DS::IO::Teeth3DS_labels p = DS::IO::read_teeth3ds_json(json);
  row.jaw = p.jaw;
  if(p.labels.size() != gt.points.size())
    return;
  const std::map<int, int> gt_fdi = tooth_positions::fdi_of_labels(
      gt.face_labels, tooth_positions::original_file(gt.comments, positions_dir), row.expected_jaw);
  if(gt_fdi.empty())
    return;
  std::map<int, std::map<int, std::size_t> > votes;
  for(std::size_t f = 0; f < gt.triangles.size(); ++f)
    if(predicted[f] > 0)
      for(std::size_t v : gt.triangles[f])
        ++votes[predicted[f]][p.labels[v]];
  for(const DS::Tooth_score& t : row.scores.teeth)
  {
    const auto g = gt_fdi.find(t.ground_truth_label);
    if(!t.found || g == gt_fdi.end() || !votes.count(t.predicted_label))
      continue;
    const auto& v = votes[t.predicted_label];
    const int fdi = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    ++row.fdi_checked;
    row.fdi_correct += fdi == g->second ? 1 : 0;
  }
}

// scores `pred_file` against `gt_file`, and writes the error map to `errors_file` unless it is empty
static Row evaluate_pair(const std::string& name, const std::string& gt_file, const std::string& pred_file,
                         const std::string& positions_dir, const std::string& errors_file = "")
{
  Row row;
  row.name = name;
  const DS::IO::Triangle_soup gt = DS::IO::read_triangle_soup(gt_file);
  if(gt.face_labels.empty())
    throw DS::Input_error(gt_file + ": the ground truth has no face property 'label'");
  row.faces = gt.triangles.size();
  std::vector<int> predicted(gt.triangles.size(), 0);
  if(pred_file.empty() || !fs::exists(pred_file))
    row.missing_prediction = true;
  else
  {
    const DS::IO::Triangle_soup pred = DS::IO::read_triangle_soup(pred_file);
    if(pred.face_labels.empty())
      throw DS::Input_error(pred_file + ": the prediction has no face property 'label'");
    if(pred.triangles.size() != gt.triangles.size())
      throw DS::Input_error(pred_file + ": " + std::to_string(pred.triangles.size()) + " faces, but the ground truth " +
                            gt_file + " has " + std::to_string(gt.triangles.size()));
    predicted = pred.face_labels;
  }
  row.scores = DS::evaluate_segmentation(gt, gt.face_labels, predicted);
  if(!row.missing_prediction)
    score_numbering(row, gt, predicted, pred_file, positions_dir);
  if(!errors_file.empty() && !row.missing_prediction)
    write_error_map(errors_file, gt, predicted, row.scores);
  return row;
}

static std::string fmt(double x, int prec = 3)
{
  if(std::isnan(x))
    return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

static nlohmann::json to_json(const Row& r)
{
  nlohmann::json j;
  const auto& s = r.scores;
  j["file"] = r.name;
  j["faces"] = r.faces;
  j["missing_prediction"] = r.missing_prediction;
  j["ground_truth_teeth"] = s.ground_truth_teeth;
  j["predicted_teeth"] = s.predicted_teeth;
  j["found"] = s.found;
  j["missed"] = s.missed;
  j["spurious"] = s.spurious;
  j["tsa_binary"] = s.tsa_binary;
  j["mean_iou"] = s.mean_iou;
  j["instance_f1"] = s.instance_f1;
  j["boundary_error_mm"] = std::isnan(s.boundary_error) ? nlohmann::json() : nlohmann::json(s.boundary_error);
  j["exp_minus_tla"] = s.exp_minus_tla;
  j["jaw"] = r.jaw;
  j["expected_jaw"] = r.expected_jaw;
  j["fdi_checked"] = r.fdi_checked;
  j["fdi_correct"] = r.fdi_correct;
  for(const auto& t : s.teeth)
    j["teeth"].push_back({{"ground_truth_label", t.ground_truth_label},
                          {"predicted_label", t.predicted_label},
                          {"iou", t.iou},
                          {"dice", t.dice},
                          {"found", t.found},
                          {"boundary_error_mm", std::isnan(t.boundary_error) ? nlohmann::json() : nlohmann::json(t.boundary_error)},
                          {"centroid_error", t.centroid_error}});
  return j;
}

int main(int argc, char** argv)
{
  CLI::App app{"Score per-face tooth labels against a ground truth (TSA_binary, teeth found, IoU, boundary error in mm)."};
  std::string gt_file, pred_file, gt_dir, pred_dir, json_file, errors_file;
  app.add_option("gt", gt_file, "ground-truth labelled PLY");
  app.add_option("pred", pred_file, "predicted labelled PLY");
  app.add_option("--gt-dir", gt_dir, "folder of ground-truth PLY files (searched recursively)");
  app.add_option("--pred-dir", pred_dir, "folder of predictions, same relative paths");
  app.add_option("--json", json_file, "write all scores as JSON (with --seeds also each group: its FDI number, arch interval, feature points, seed vertices, those on the gingiva, tip height, confidences and the ground-truth label it landed on, 0 = gingiva)");
  app.add_option("--errors", errors_file, "with GT.ply PRED.ply: write the ground truth's mesh coloured by error (PLY)");
  bool seeds = false, verbose = false;
  int synthetic = 0;
  std::size_t synthetic_faces = 30000;
  app.add_flag("--seeds", seeds, "score the per-tooth seed groups of steps 1-2 instead of labels");
  bool cut = false;
  app.add_flag("--cut", cut, "score the gingiva cut of step 3 (tooth area kept, gingiva area removed) instead of labels");
  app.add_option("--synthetic", synthetic, "with --seeds or --cut: score N generated jaws instead of files")->check(CLI::Range(1, 100000));
  app.add_option("--faces", synthetic_faces, "with --synthetic: faces per generated jaw")->check(CLI::Range(5000, 5000000));
  bool brackets = false;
  app.add_flag("--brackets", brackets, "with --synthetic: an orthodontic bracket on every generated crown");
  app.add_flag("--verbose", verbose, "with --seeds or --cut: print what each stage found");
  bool jaw_hint = false;
  app.add_flag("--jaw-hint", jaw_hint, "give the detection the jaw (the generated one, or the one a file name says): scores the rest alone");
  std::string dump_dir;
  app.add_option("--dump", dump_dir, "with --seeds: write per scan DIR/NAME.seeds.ply in the occlusal frame "
                                     "(gingiva, teeth, seeds in their tooth, seeds on the gingiva or a neighbour); "
                                     "with --cut: DIR/NAME.cut.ply (kept and removed teeth and gingiva)");
  std::string positions_dir;
  app.add_option("--positions-dir", positions_dir, "the folder of the scans' originals, where the FDI number of each "
                                                   "ground-truth tooth is read (the wei546 VTPs' tooth positions); by "
                                                   "default GT_DIR/../real when it exists, \"none\" for none");
  std::vector<std::string> settings;
  app.add_option("--set", settings, "with --seeds or --cut: a threshold NAME=VALUE (a named parameter of "
                                    "detect_teeth(), e.g. interstice_prominence=0.4); repeatable");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 1;
  }
  if(positions_dir.empty())
  {
    const fs::path base = !gt_dir.empty() ? fs::path(gt_dir) : fs::path(gt_file).parent_path();
    for(fs::path p = base; !p.empty() && p != p.parent_path(); p = p.parent_path())
      if(fs::is_directory(p / ".." / "real"))
      {
        positions_dir = (p / ".." / "real").string();
        break;
      }
  }
  else if(positions_dir == "none")
    positions_dir.clear();
  if(seeds && cut)
  {
    std::cerr << "evaluate_segmentation: --seeds and --cut are exclusive\n";
    return 1;
  }
  if(seeds || cut)
  {
    if(!pred_file.empty() || !pred_dir.empty() || (synthetic > 0) + !gt_file.empty() + !gt_dir.empty() != 1)
    {
      std::cerr << "evaluate_segmentation: --seeds and --cut take one of GT.ply, --gt-dir D, --synthetic N\n" << app.help();
      return 1;
    }
    Seed_evaluation_options o;
    o.gt_file = gt_file;
    o.gt_dir = gt_dir;
    o.json_file = json_file;
    o.synthetic = synthetic;
    o.synthetic_faces = synthetic_faces;
    o.synthetic_brackets = brackets;
    o.verbose = verbose;
    o.jaw_hint = jaw_hint;
    o.dump_dir = dump_dir;
    o.positions_dir = positions_dir;
    static const std::set<std::string> known_cut{"cut_step", "cut_energy_threshold", "cut_margin", "minimum_cut_depth", "curvature_rings",
                                                 "minimum_loop_length"};
    static const std::set<std::string> known_seeds{"feature_radius", "feature_depth", "feature_sharpness", "feature_rim_margin", "seed_depth", "seed_radius", "seed_saddle_depth", "spoke_half_length", "arch_smoothing",
                                             "spoke_spacing", "spoke_rotations", "spoke_angle_step", "spoke_width_weight"};
    const std::set<std::string>& known = cut ? known_cut : known_seeds;
    for(const std::string& kv : settings)
    {
      const auto eq = kv.find('=');
      const std::string name = kv.substr(0, eq);
      char* end = nullptr;
      const double value = eq == std::string::npos ? 0. : std::strtod(kv.c_str() + eq + 1, &end);
      const bool model_term = !cut && name.rfind("model.", 0) == 0 && [&] {
        DS::internal::Arch_model_options m;
        return DS::internal::arch_model_term(m, name.substr(6)) != nullptr;
      }();
      if(eq == std::string::npos || !(known.count(name) || model_term) || end == kv.c_str() + eq + 1 || *end != '\0')
      {
        std::cerr << "evaluate_segmentation: --set " << kv << ": expected NAME=VALUE with NAME one of";
        for(const auto& k : known)
          std::cerr << " " << k;
        std::cerr << (cut ? "" : ", or model.TERM for a term of the arch model (internal/arch_model.h)") << "\n";
        return 1;
      }
      o.parameters[name] = value;
    }
    return cut ? run_cut_evaluation(o) : run_seed_evaluation(o);
  }
  if(synthetic > 0 || verbose)
  {
    std::cerr << "evaluate_segmentation: --synthetic and --verbose need --seeds\n";
    return 1;
  }
  const bool batch = !gt_dir.empty() || !pred_dir.empty();
  if(batch == (!gt_file.empty() || !pred_file.empty()) || (batch && (gt_dir.empty() || pred_dir.empty())) ||
     (!batch && (gt_file.empty() || pred_file.empty())))
  {
    std::cerr << "evaluate_segmentation: give either GT.ply PRED.ply or --gt-dir D --pred-dir D\n" << app.help();
    return 1;
  }

  std::vector<Row> rows;
  try
  {
    if(!batch)
    {
      if(!fs::exists(pred_file))
        throw DS::Input_error(pred_file + ": no such file");
      rows.push_back(evaluate_pair(fs::path(gt_file).filename().string(), gt_file, pred_file, positions_dir, errors_file));
    }
    else
    {
      if(!fs::is_directory(gt_dir))
        throw DS::Input_error(gt_dir + ": not a folder");
      std::vector<fs::path> files;
      for(const auto& e : fs::recursive_directory_iterator(gt_dir))
        if(e.is_regular_file() && e.path().extension() == ".ply")
          files.push_back(e.path());
      std::sort(files.begin(), files.end());
      if(files.empty())
        throw DS::Input_error(gt_dir + ": no .ply file");
      for(const auto& f : files)
      {
        const fs::path rel = fs::relative(f, gt_dir);
        rows.push_back(evaluate_pair(rel.string(), f.string(), (fs::path(pred_dir) / rel).string(), positions_dir));
      }
    }
  }
  catch(const DS::Error& e)
  {
    std::cerr << "evaluate_segmentation: " << e.what() << std::endl;
    return 2;
  }

  std::printf("%-48s %7s %3s %4s %5s %6s %4s %6s %6s %6s %8s %6s\n", "file", "faces", "gt", "pred", "found",
              "missed", "spur", "TSA", "mIoU", "F1", "bound_mm", "expTLA");
  for(const Row& r : rows)
  {
    const auto& s = r.scores;
    std::printf("%-48s %7zu %3zu %4zu %5zu %6zu %4zu %6s %6s %6s %8s %6s%s\n", r.name.c_str(), r.faces,
                s.ground_truth_teeth, s.predicted_teeth, s.found, s.missed, s.spurious, fmt(s.tsa_binary).c_str(),
                fmt(s.mean_iou).c_str(), fmt(s.instance_f1).c_str(), fmt(s.boundary_error).c_str(),
                fmt(s.exp_minus_tla).c_str(), r.missing_prediction ? "  (no prediction: all gingiva)" : "");
  }
  // summary over the set
  auto stat = [&](auto get, bool higher_is_better) {
    std::vector<double> v;
    for(const Row& r : rows)
    {
      const double x = get(r.scores);
      if(!std::isnan(x))
        v.push_back(x);
    }
    std::array<double, 3> out{{std::nan(""), std::nan(""), std::nan("")}};
    if(v.empty())
      return out;
    std::sort(v.begin(), v.end());
    double sum = 0;
    for(double x : v)
      sum += x;
    out[0] = sum / v.size();
    out[1] = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    out[2] = higher_is_better ? v.front() : v.back();
    return out;
  };
  std::size_t gt_teeth = 0, found = 0, missing = 0;
  for(const Row& r : rows)
  {
    gt_teeth += r.scores.ground_truth_teeth;
    found += r.scores.found;
    missing += r.missing_prediction ? 1 : 0;
  }
  const auto tsa = stat([](const DS::Segmentation_scores& s) { return s.tsa_binary; }, true);
  const auto iou = stat([](const DS::Segmentation_scores& s) { return s.mean_iou; }, true);
  const auto f1 = stat([](const DS::Segmentation_scores& s) { return s.instance_f1; }, true);
  const auto bnd = stat([](const DS::Segmentation_scores& s) { return s.boundary_error; }, false);
  const auto tla = stat([](const DS::Segmentation_scores& s) { return s.exp_minus_tla; }, true);
  std::printf("\n%zu files, %zu ground-truth teeth, %zu found (%.1f %%)%s\n", rows.size(), gt_teeth, found,
              gt_teeth ? 100. * found / gt_teeth : 0., missing ? (", " + std::to_string(missing) + " without prediction").c_str() : "");
  std::size_t fdi_checked = 0, fdi_correct = 0, jaw_known = 0, jaw_right = 0;
  for(const Row& r : rows)
  {
    fdi_checked += r.fdi_checked;
    fdi_correct += r.fdi_correct;
    jaw_known += !r.jaw.empty() && !r.expected_jaw.empty() ? 1 : 0;
    jaw_right += !r.jaw.empty() && r.jaw == r.expected_jaw ? 1 : 0;
  }
  if(fdi_checked > 0 || jaw_known > 0)
    std::printf("FDI number right for %zu of %zu found teeth with known positions (%.1f %%); jaw right %zu of %zu\n",
                fdi_correct, fdi_checked, fdi_checked ? 100. * double(fdi_correct) / double(fdi_checked) : 0., jaw_right,
                jaw_known);
  std::printf("%-8s %8s %8s %8s %9s %8s\n", "", "TSA", "mIoU", "F1", "bound_mm", "expTLA");
  const char* names[3] = {"mean", "median", "worst"};
  for(int k = 0; k < 3; ++k)
    std::printf("%-8s %8s %8s %8s %9s %8s\n", names[k], fmt(tsa[k]).c_str(), fmt(iou[k]).c_str(), fmt(f1[k]).c_str(),
                fmt(bnd[k]).c_str(), fmt(tla[k]).c_str());

  // per dataset: the first folder of each file's path (when there are several)
  std::map<std::string, std::vector<const Row*> > datasets;
  for(const Row& r : rows)
  {
    const fs::path p(r.name);
    datasets[p.has_parent_path() ? p.begin()->string() : std::string(".")].push_back(&r);
  }
  if(datasets.size() > 1)
  {
    std::printf("\n%-32s %5s %6s %6s %6s %5s %7s %7s %9s\n", "dataset (means)", "files", "teeth", "found", "missed",
                "spur", "TSA", "mIoU", "bound_mm");
    for(const auto& d : datasets)
    {
      std::size_t teeth = 0, f = 0, missed = 0, spurious = 0, nb = 0;
      double t = 0, u = 0, b = 0;
      for(const Row* r : d.second)
      {
        teeth += r->scores.ground_truth_teeth;
        f += r->scores.found;
        missed += r->scores.missed;
        spurious += r->scores.spurious;
        t += r->scores.tsa_binary;
        u += r->scores.mean_iou;
        if(!std::isnan(r->scores.boundary_error))
        {
          b += r->scores.boundary_error;
          ++nb;
        }
      }
      const double n = double(d.second.size());
      std::printf("%-32s %5zu %6zu %6zu %6zu %5zu %7.3f %7.3f %9s\n", d.first.c_str(), d.second.size(), teeth, f, missed,
                  spurious, t / n, u / n, nb ? fmt(b / double(nb)).c_str() : "-");
    }
  }

  if(!json_file.empty())
  {
    nlohmann::json j;
    for(const Row& r : rows)
      j["files"].push_back(to_json(r));
    j["summary"] = {{"files", rows.size()}, {"ground_truth_teeth", gt_teeth}, {"found", found},
                    {"tsa_binary_mean", tsa[0]}, {"mean_iou_mean", iou[0]}, {"instance_f1_mean", f1[0]},
                    {"exp_minus_tla_mean", tla[0]}};
    std::ofstream os(json_file);
    os << j.dump(1) << "\n";
    if(!os)
    {
      std::cerr << "evaluate_segmentation: " << json_file << ": cannot write" << std::endl;
      return 2;
    }
  }
  return 0;
}
