// The --seeds mode of evaluate_segmentation: runs steps 1 and 2 (occlusal frame, features, arch,
// per-tooth seeds) on labelled scans or on generated jaws and scores the groups against the
// ground truth (see Seed_scores).
#include "evaluate_segmentation_seeds.h"
#include "occlusal_frame_view.h"
#include "tooth_positions.h"

#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <limits>
#include <map>
#include <set>

namespace DS = CGAL::Dental_segmentation;
namespace fs = std::filesystem;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {

struct Seed_row
{
  std::string name;
  std::size_t faces = 0;
  DS::Seed_scores scores;
  std::string jaw, expected_jaw; // "" when unknown
  double jaw_confidence = 0;
  std::string fdi_set_check;     // "ok", "differs", or "" when not checked
  double up_error = std::nan("");  // degrees, generated jaws only
  double seconds = 0;
  std::string error;             // when detection threw
  nlohmann::json groups = nlohmann::json::array(); // per group, along the arch: what it is and where it landed
};

// the FDI numbers a file name says are missing ("..._missing_12_26_..."), for a full upper or
// lower arch of 14 teeth; empty when the name says nothing
std::set<int> expected_fdi_from_name(const std::string& file, const std::string& jaw)
{
  std::smatch m;
  const std::string n = fs::path(file).stem().string();
  std::set<int> result;
  if(jaw.empty() || !std::regex_search(n, m, std::regex("missing((_[1-4][1-8])+)")))
    return result;
  const int q0 = jaw == "upper" ? 1 : 3;
  for(int q = q0; q <= q0 + 1; ++q)
    for(int p = 1; p <= 7; ++p)
      result.insert(10 * q + p);
  const std::string list = m[1].str();
  for(std::size_t i = 1; i + 1 < list.size() + 1; i += 3)
    result.erase(std::stoi(list.substr(i, 2)));
  return result;
}

// steps 1 and 2 with the thresholds of `opt.parameters` (name=value, defaults otherwise)
Seed_evaluation_options current;

template <typename M, typename Base>
auto detect_with(const M& mesh, const Base& base)
{
  const DS::internal::Detection_options d;
  auto get = [&](const char* name, double def) { return parameter_or(current, name, def); };
  // the arch model's terms: --set model.NAME=VALUE
  DS::internal::Arch_model_options model;
  for(const auto& kv : current.parameters)
    if(kv.first.rfind("model.", 0) == 0)
      *DS::internal::arch_model_term(model, kv.first.substr(6)) = kv.second;
  namespace P = DS::parameters;
  return DS::detect_teeth(
      mesh, P::feature_radius(get("feature_radius", d.feature_radius),
            P::feature_depth(get("feature_depth", d.feature_depth),
            P::feature_sharpness(get("feature_sharpness", d.feature_sharpness),
            P::feature_rim_margin(get("feature_rim_margin", d.feature_rim_margin),
            P::seed_radius(get("seed_radius", d.seed_radius),
            P::seed_depth(get("seed_depth", d.seed_depth),
            P::seed_saddle_depth(get("seed_saddle_depth", d.seed_saddle_depth),
            P::arch_smoothing(get("arch_smoothing", d.arch_smoothing),
            P::spoke_half_length(get("spoke_half_length", d.spoke_half_length),
            P::spoke_spacing(get("spoke_spacing", d.spoke_spacing),
            P::spoke_rotations(int(get("spoke_rotations", d.spoke_rotations)),
            P::spoke_angle_step(get("spoke_angle_step", d.spoke_angle_step),
            P::spoke_width_weight(get("spoke_width_weight", d.spoke_width_weight),
            P::arch_model_options(model,
                                  base)))))))))))))));
}

template <typename M>
auto detect(const M& mesh, bool verbose, const DS::Jaw* jaw_hint = nullptr)
{
  namespace P = DS::parameters;
  if(jaw_hint == nullptr)
    return detect_with(mesh, P::verbose(verbose));
  // the same result type: the hint is read by value, its absence by type
  return detect_with(mesh, P::verbose(verbose, P::jaw(*jaw_hint)));
}

// --dump: the scan in the occlusal frame (z up, y anterior, origin on the midline) with face labels
// 0 gingiva, 1 teeth, 2 seeds inside their own tooth, 3 seeds on the gingiva, 4 seeds on another tooth
template <typename Teeth>
void dump_seeds(const std::string& name, const Mesh& mesh, const std::vector<int>& labels, const Teeth& d,
                const DS::Seed_scores& scores)
{
  if(current.dump_dir.empty())
    return;
  std::vector<int> out(mesh.number_of_faces(), 0);
  for(auto f : faces(mesh))
    out[f] = labels[f] > 0 ? 1 : 0;
  for(std::size_t k = 0; k < d.teeth.size(); ++k)
  {
    const int own = k < scores.group_label.size() ? scores.group_label[k] : 0;
    for(auto v : d.teeth[k].vertices)
    {
      const auto around = DS::labels_around_vertex(mesh, CGAL::make_property_map(labels), v);
      const int code = std::find(around.begin(), around.end(), own) != around.end() && own > 0 ? 2
                       : (around.size() == 1 && around[0] == 0) ? 3 : 4;
      for(auto f : CGAL::faces_around_target(halfedge(v, mesh), mesh))
        if(f != Mesh::null_face())
          out[f] = std::max(out[f], code);
    }
  }
  Mesh aligned = mesh;
  move_to_arch_frame(aligned, d.frame, d.arch);
  DS::IO::write_labeled_PLY(dump_path(current.dump_dir, name, ".seeds.ply"), aligned, CGAL::make_property_map(out),
                            {"evaluate_segmentation --seeds --dump: 0 gingiva, 1 teeth, 2 seeds in their tooth, "
                             "3 seeds on the gingiva, 4 seeds on another tooth; occlusal frame, z up"});
}

// the tooth a vertex lies on: the ground-truth label of its first incident face on a tooth, 0 when
// all of them are gingiva
int tooth_label_at(Mesh::Vertex_index v, const Mesh& mesh, const std::vector<int>& labels)
{
  for(auto fd : CGAL::faces_around_target(halfedge(v, mesh), mesh))
    if(fd != Mesh::null_face() && labels[fd] > 0)
      return labels[fd];
  return 0;
}

// --dump: also NAME.arch.json, what the arch model sees: the profiles along the arch, the feature
// points' arc lengths, and each ground-truth tooth's extent along the arch (the arc lengths of its
// vertices within the spokes' reach, 5th / 50th / 95th percentiles) and FDI number where known
template <typename Detection>
void dump_arch(const std::string& name, const Mesh& mesh, const std::vector<int>& labels, const Detection& d,
               const std::map<int, int>& fdi_of_label, const std::string& expected_jaw)
{
  if(current.dump_dir.empty() || d.arch.curve.size() < 2)
    return;
  const auto& f = d.frame;
  const auto& arch = d.arch;
  auto plane = [&](const CGAL::Epick::Point_3& p) {
    const auto v = p - f.origin;
    return std::array<double, 3>{{v * f.first_axis, v * f.second_axis, v * f.up}};
  };
  std::vector<std::array<double, 3> > curve;
  for(const auto& c : arch.curve)
    curve.push_back(plane(c));
  // arc length of the nearest curve sample, and the distance to it in the plane
  auto locate = [&](const CGAL::Epick::Point_3& p, double& r) {
    const auto q = plane(p);
    std::size_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < curve.size(); ++k)
    {
      const double dx = q[0] - curve[k][0], dy = q[1] - curve[k][1], dd = dx * dx + dy * dy;
      if(dd < bd)
      {
        bd = dd;
        best = k;
      }
    }
    r = std::sqrt(bd);
    return arch.spacing * double(best);
  };
  std::map<int, std::vector<double> > arc_of_label;
  for(auto v : vertices(mesh))
  {
    const int l = tooth_label_at(v, mesh, labels);
    double r = 0;
    if(l <= 0)
      continue;
    const double s = locate(mesh.point(v), r);
    if(r <= 7.)
      arc_of_label[l].push_back(s);
  }
  nlohmann::json j;
  j["scan"] = name;
  j["expected_jaw"] = expected_jaw;
  j["jaw"] = DS::to_string(arch.jaw);
  j["spacing"] = arch.spacing;
  j["palate_coverage"] = arch.palate_coverage;
  j["midline"] = arch.midline_position;
  auto nan_null = [](const std::vector<double>& x) {
    nlohmann::json a = nlohmann::json::array();
    for(double y : x)
      a.push_back(std::isnan(y) ? nlohmann::json() : nlohmann::json(y));
    return a;
  };
  j["height"] = nan_null(arch.depth_profile);
  j["contact"] = nan_null(arch.contact_profile);
  j["angle"] = arch.spoke_angle;
  for(const auto& c : curve)
    j["curve"].push_back({c[0], c[1]});
  for(const auto& ft : d.features)
  {
    double r = 0;
    const double s = locate(ft.point, r);
    j["features"].push_back({{"s", s}, {"r", r}, {"height", ft.height}, {"sharpness", ft.sharpness},
                             {"label", tooth_label_at(ft.vertex, mesh, labels)}});
  }
  for(auto& [l, arc] : arc_of_label)
  {
    std::sort(arc.begin(), arc.end());
    auto q = [&](double x) { return arc[std::min(arc.size() - 1, std::size_t(x * double(arc.size())))]; };
    j["teeth"].push_back({{"label", l}, {"fdi", fdi_of_label.count(l) ? fdi_of_label.at(l) : 0},
                          {"s05", q(0.05)}, {"s50", q(0.5)}, {"s95", q(0.95)}, {"vertices", arc.size()}});
  }
  for(const auto& t : d.teeth)
    j["groups"].push_back({{"fdi", t.fdi}, {"begin", t.arch_begin}, {"end", t.arch_end}});
  std::ofstream os(dump_path(current.dump_dir, name, ".arch.json"));
  os << j.dump() << "\n";
}

template <typename Teeth>
void score_detection(Seed_row& row, const Mesh& mesh, const std::vector<int>& labels, const Teeth& d,
                     const std::map<int, int>& fdi_of_label)
{
  row.scores = DS::evaluate_seeds(mesh, CGAL::make_property_map(labels), d.teeth, fdi_of_label);
  row.jaw = DS::to_string(d.arch.jaw);
  const auto& up = d.frame.up;
  const double un = std::sqrt(up * up);
  for(std::size_t k = 0; k < d.teeth.size(); ++k)
  {
    const auto& t = d.teeth[k];
    row.groups.push_back({{"order", t.order},
                          {"label", row.scores.group_label[k]},
                          {"fdi", t.fdi},
                          {"ground_truth_fdi", fdi_of_label.count(row.scores.group_label[k]) ? fdi_of_label.at(row.scores.group_label[k]) : 0},
                          {"arch_position", t.arch_position},
                          {"arch_begin", t.arch_begin},
                          {"arch_end", t.arch_end},
                          {"feature_points", t.features.size()},
                          {"seed_vertices", t.vertices.size()},
                          {"seeds_on_gingiva", row.scores.group_on_gingiva[k]},
                          {"tip_height", ((t.tip - CGAL::ORIGIN) * up) / un},
                          {"confidence", t.confidence},
                          {"numbering_confidence", t.numbering_confidence}});
  }
  row.jaw_confidence = d.arch.jaw_confidence;
}

Seed_row evaluate_file(const fs::path& file, const std::string& name, bool verbose)
{
  Seed_row row;
  row.name = name;
  if(verbose)
    std::cerr << "== " << name << "\n";
  DS::IO::Scan<Mesh> scan;
  DS::IO::read_scan(file.string(), scan);
  if(!scan.has_labels())
    throw DS::Input_error(file.string() + ": no face property 'label'");
  row.faces = scan.input.triangles.size();
  const std::vector<int> labels = scan.labels_on_mesh_faces();
  row.expected_jaw = tooth_positions::jaw_from_name(file.string());
  CGAL::Real_timer timer;
  timer.start();
  try
  {
    DS::Jaw hint = row.expected_jaw == "upper" ? DS::Jaw::UPPER : DS::Jaw::LOWER;
    const bool give_jaw = current.jaw_hint && !row.expected_jaw.empty();
    const auto d = detect(scan.mesh, verbose, give_jaw ? &hint : nullptr);
    row.seconds = timer.time();
    const std::map<int, int> fdi = current.positions_dir.empty() ? std::map<int, int>()
        : tooth_positions::fdi_of_labels(scan.input.face_labels,
                                         tooth_positions::original_file(scan.input.comments, current.positions_dir),
                                         row.expected_jaw);
    score_detection(row, scan.mesh, labels, d, fdi);
    dump_seeds(name, scan.mesh, labels, d, row.scores);
    dump_arch(name, scan.mesh, labels, d, fdi, row.expected_jaw);
    if(verbose)
    {
      std::set<int> lost(labels.begin(), labels.end());
      lost.erase(0);
      std::cerr << "  groups on labels";
      for(int l : row.scores.group_label)
      {
        std::cerr << " " << l;
        lost.erase(l);
      }
      // a lost tooth with feature points on it lost them to a neighbour's group or to the
      // filters; one without any was never seen by the feature detector
      std::map<int, int> features_on;
      for(const auto& f : d.features)
        ++features_on[tooth_label_at(f.vertex, scan.mesh, labels)];
      std::cerr << "\n  lost labels (feature points on them)";
      for(int l : lost)
        std::cerr << " " << l << "(" << features_on[l] << ")";
      std::cerr << "\n";
    }
    if(std::getenv("DS_DUMP_FEATURES"))
      for(const auto& f : d.features)
      {
        std::printf("FEATURE %d %.3f %.3f\n", tooth_label_at(f.vertex, scan.mesh, labels) > 0 ? 1 : 0, f.sharpness, f.height);
      }
    const std::set<int> expected = expected_fdi_from_name(file.string(), row.expected_jaw);
    std::set<int> gt_teeth(labels.begin(), labels.end());
    gt_teeth.erase(0);
    if(!expected.empty() && expected.size() == gt_teeth.size())
    {
      std::set<int> got;
      for(const auto& t : d.teeth)
        got.insert(t.fdi);
      row.fdi_set_check = got == expected ? "ok" : "differs";
      if(verbose && got != expected)
      {
        std::cerr << "  FDI expected";
        for(int x : expected)
          std::cerr << " " << x;
        std::cerr << "\n  FDI found   ";
        for(int x : got)
          std::cerr << " " << x;
        std::cerr << "\n";
      }
    }
  }
  catch(const DS::Input_error& e)
  {
    row.seconds = timer.time();
    row.error = e.what();
    std::set<int> gt_teeth(labels.begin(), labels.end());
    gt_teeth.erase(0);
    row.scores.ground_truth_teeth = gt_teeth.size();
    row.scores.lost = gt_teeth.size();
  }
  return row;
}

} // namespace

DS::Synthetic_jaw_options synthetic_case(int k, std::size_t faces, std::string& name, bool brackets)
{
  DS::Synthetic_jaw_options o;
  o.brackets = brackets;
  o.seed = 1000 + std::uint64_t(k);
  o.jaw = k % 2 ? DS::Jaw::UPPER : DS::Jaw::LOWER;
  o.style = k % 3 == 2 ? DS::Scan_style::PLASTER : DS::Scan_style::INTRAORAL;
  o.number_of_faces = faces;
  o.third_molars = k % 4 == 3;
  o.crowding = 0.2 * double(k % 5);
  // up to two missing teeth, drawn from the seed
  const int q0 = o.jaw == DS::Jaw::UPPER ? 1 : 3;
  const int missing = k % 3;
  for(int m = 0; m < missing; ++m)
    o.missing_teeth.push_back(10 * (q0 + (k + m) % 2) + 1 + (k * 7 + m * 3) % 7);
  std::sort(o.missing_teeth.begin(), o.missing_teeth.end());
  o.missing_teeth.erase(std::unique(o.missing_teeth.begin(), o.missing_teeth.end()), o.missing_teeth.end());
  o.has_pose = true;
  o.pose = DS::random_rigid_transformation(o.seed);
  name = "synthetic-" + std::to_string(k) + "-" + DS::to_string(o.jaw) + "-" + DS::to_string(o.style) +
         "-crowding" + std::to_string(int(10 * o.crowding)) + (o.third_molars ? "-m3" : "") + (brackets ? "-brackets" : "");
  for(int m : o.missing_teeth)
    name += "-no" + std::to_string(m);
  return o;
}

namespace {

Seed_row evaluate_synthetic(int k, std::size_t faces, bool brackets, bool verbose)
{
  std::string case_name;
  const DS::Synthetic_jaw_options o = synthetic_case(k, faces, case_name, brackets);
  const DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(o);
  Seed_row row;
  row.name = std::string(current.jaw_hint ? "hint-" : "") + case_name;
  row.faces = jaw.mesh.number_of_faces();
  row.expected_jaw = DS::to_string(o.jaw);
  std::map<int, int> fdi;
  for(const auto& t : jaw.teeth)
    fdi[t.label] = t.fdi;
  CGAL::Real_timer timer;
  timer.start();
  const auto d = detect(jaw.mesh, verbose, current.jaw_hint ? &o.jaw : nullptr);
  row.seconds = timer.time();
  score_detection(row, jaw.mesh, jaw.face_labels, d, fdi);
  dump_seeds(row.name, jaw.mesh, jaw.face_labels, d, row.scores);
  dump_arch(row.name, jaw.mesh, jaw.face_labels, d, fdi, row.expected_jaw);
  const auto& u = d.frame.up;
  const auto& g = jaw.occlusal_up;
  row.up_error = std::acos(std::max(-1., std::min(1., (u * g) / std::sqrt((u * u) * (g * g))))) * 180. / CGAL_PI;
  return row;
}

std::string fmt(double x, int prec)
{
  if(std::isnan(x))
    return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

} // namespace

int run_seed_evaluation(const Seed_evaluation_options& opt)
{
  std::vector<Seed_row> rows;
  current = opt;
  try
  {
    if(opt.synthetic > 0)
    {
      for(int k = 0; k < opt.synthetic; ++k)
        rows.push_back(evaluate_synthetic(k, opt.synthetic_faces, opt.synthetic_brackets, opt.verbose));
    }
    else if(!opt.gt_dir.empty())
    {
      if(!fs::is_directory(opt.gt_dir))
        throw DS::Input_error(opt.gt_dir + ": not a folder");
      std::vector<fs::path> files;
      for(const auto& e : fs::recursive_directory_iterator(opt.gt_dir))
        if(e.is_regular_file() && e.path().extension() == ".ply")
          files.push_back(e.path());
      std::sort(files.begin(), files.end());
      if(files.empty())
        throw DS::Input_error(opt.gt_dir + ": no .ply file");
      for(const auto& f : files)
        rows.push_back(evaluate_file(f, fs::relative(f, opt.gt_dir).string(), opt.verbose));
    }
    else
      rows.push_back(evaluate_file(opt.gt_file, fs::path(opt.gt_file).filename().string(), opt.verbose));
  }
  catch(const DS::Error& e)
  {
    std::cerr << "evaluate_segmentation: " << e.what() << std::endl;
    return 2;
  }
  std::printf("%-52s %6s %3s %4s %4s %4s %5s %5s %4s %7s %5s %-12s %-7s %5s %6s\n", "scan", "faces", "gt", "grp",
              "ok", "lost", "split", "merge", "spur", "seedP", "onGum", "jaw", "FDI", "up°", "ms");
  DS::Seed_scores total;
  std::size_t jaw_known = 0, jaw_right = 0, fdi_sets = 0, fdi_sets_ok = 0, failures = 0;
  double up_worst = 0, seconds = 0;
  for(const Seed_row& r : rows)
  {
    const auto& s = r.scores;
    std::string jaw = r.jaw.empty() ? "-" : r.jaw + (r.expected_jaw.empty() ? "" : r.jaw == r.expected_jaw ? " ok" : " NO");
    std::string fdi = s.fdi_checked ? std::to_string(s.fdi_correct) + "/" + std::to_string(s.fdi_checked)
                                    : r.fdi_set_check.empty() ? "-" : "set " + r.fdi_set_check;
    std::printf("%-52s %6zu %3zu %4zu %4zu %4zu %5zu %5zu %4zu %7s %5zu %-12s %-7s %5s %6.0f%s\n", r.name.c_str(),
                r.faces, s.ground_truth_teeth, s.groups, s.correct, s.lost, s.split, s.merged, s.spurious,
                fmt(100. * s.precision(), 2).c_str(), s.on_gingiva, jaw.c_str(), fdi.c_str(), fmt(r.up_error, 1).c_str(),
                1000. * r.seconds, r.error.empty() ? "" : ("  " + r.error).c_str());
    total += s;
    if(!r.expected_jaw.empty() && !r.jaw.empty())
    {
      ++jaw_known;
      jaw_right += r.jaw == r.expected_jaw ? 1 : 0;
    }
    if(!r.fdi_set_check.empty())
    {
      ++fdi_sets;
      fdi_sets_ok += r.fdi_set_check == "ok" ? 1 : 0;
    }
    failures += r.error.empty() ? 0 : 1;
    if(!std::isnan(r.up_error))
      up_worst = std::max(up_worst, r.up_error);
    seconds += r.seconds;
  }
  const double gt = double(std::max<std::size_t>(1, total.ground_truth_teeth));
  std::printf("\n%zu scans, %zu ground-truth teeth: correct %zu (%.1f %%), lost %zu, split %zu; %zu groups: merged %zu, "
              "spurious %zu (%.1f %%)\n",
              rows.size(), total.ground_truth_teeth, total.correct, 100. * total.correct / gt, total.lost, total.split,
              total.groups, total.merged, total.spurious, total.groups ? 100. * total.spurious / total.groups : 0.);
  std::printf("seed vertices %zu: in their own tooth %.2f %%, on the gingiva %zu\n", total.seed_vertices,
              100. * total.precision(), total.on_gingiva);
  std::printf("jaw right %zu of %zu", jaw_right, jaw_known);
  if(total.fdi_checked)
    std::printf("; FDI right %zu of %zu groups", total.fdi_correct, total.fdi_checked);
  if(fdi_sets)
    std::printf("; FDI set as the file name says %zu of %zu", fdi_sets_ok, fdi_sets);
  if(opt.synthetic > 0)
    std::printf("; occlusal direction worst %.1f deg", up_worst);
  std::printf("; %zu scan(s) without an arch; mean %.0f ms per scan\n", failures, rows.empty() ? 0. : 1000. * seconds / rows.size());
  if(!opt.json_file.empty())
  {
    nlohmann::json j;
    for(const Seed_row& r : rows)
    {
      const auto& s = r.scores;
      j["scans"].push_back({{"scan", r.name},         {"faces", r.faces},
                            {"ground_truth_teeth", s.ground_truth_teeth},
                            {"groups", s.groups},     {"correct", s.correct},
                            {"lost", s.lost},         {"split", s.split},
                            {"merged", s.merged},     {"spurious", s.spurious},
                            {"seed_vertices", s.seed_vertices},
                            {"seed_precision", s.precision()},
                            {"seeds_on_gingiva", s.on_gingiva},
                            {"jaw", r.jaw},           {"expected_jaw", r.expected_jaw},
                            {"fdi_checked", s.fdi_checked},
                            {"fdi_correct", s.fdi_correct},
                            {"fdi_set", r.fdi_set_check},
                            {"up_error_degrees", std::isnan(r.up_error) ? nlohmann::json() : nlohmann::json(r.up_error)},
                            {"seconds", r.seconds},   {"error", r.error},
                            {"seed_groups", r.groups}});
    }
    j["summary"] = {{"scans", rows.size()},
                    {"ground_truth_teeth", total.ground_truth_teeth},
                    {"correct", total.correct},
                    {"lost", total.lost},
                    {"split", total.split},
                    {"groups", total.groups},
                    {"merged", total.merged},
                    {"spurious", total.spurious},
                    {"seed_precision", total.precision()},
                    {"seeds_on_gingiva", total.on_gingiva}};
    std::ofstream os(opt.json_file);
    os << j.dump(1) << "\n";
    if(!os)
    {
      std::cerr << "evaluate_segmentation: " << opt.json_file << ": cannot write" << std::endl;
      return 2;
    }
  }
  return 0;
}
