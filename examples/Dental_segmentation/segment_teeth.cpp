// segment_teeth: the whole method on one scan, or on many. Writes the scan with a label per face
// (0 = gingiva, 1..K = teeth in arch order), optionally Teeth3DS-style per-vertex FDI labels and the
// harmonic field; applies corrections from a seeds file; prints per-stage times and, when the input
// carries per-face labels (a ground truth, e.g. a generated jaw), the scores against them.
//
//   segment_teeth IN [-o OUT.ply] [--json OUT.json] [--field FIELD.ply [--field-lines isolines|isoloops]]
//                 [--seeds SEEDS.json] [--teeth-dir DIR] [--isoloop-cut CUT.ply] [--refinement-band MM]
//                 [--jaw upper|lower] [--up X Y Z] [--quiet]
//   segment_teeth DIR_OR_FILES... -o OUT_DIR [-j N] [--force] [--teeth] [--refinement-band MM]
//                 [--jaw upper|lower] [--up X Y Z] [--quiet]
//
// The second form (several inputs, a folder, or -j) is the batch mode of batch.h: N scans at a
// time, each one's labelled PLY and JSON under its relative path in OUT_DIR, written whole or not
// at all, scans already done skipped, OUT_DIR/summary.csv and summary.json.
//
// SEEDS.json: [{"point": [x, y, z], "label": n}, ...]: the scan's vertex nearest to each point is
// constrained to tooth n (1..K), to the gingiva (0) or to a new tooth (K + 1), in file order.
//
// Exit codes: 0 success, 1 bad command line, 2 unreadable input or output, 3 not a dental arch,
// 4 no tooth found, 5 a bad seeds file, 6 (batch) some scans failed, 130 / 143 (batch) interrupted.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include <CGAL/Dental_segmentation/tooth_meshes.h>
#include "batch.h"
#include "figure_overlay.h"
#include "process_memory.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;
typedef DS::Segmentation<Mesh> Segmentation;

namespace {

enum Exit { OK = 0, COMMAND_LINE = 1, UNREADABLE = 2, NOT_AN_ARCH = 3, NO_TEETH = 4, BAD_SEEDS = 5 };

// from this many faces of the file on, freed memory is given back from the factorisation on
constexpr std::size_t large_scan_faces = 500000;

struct Failure
{
  Exit code;
  std::string why;
};

// the corrections of a seeds file, applied in order: the seeds ({"point", "label"}), then update(),
// then the numbers ({"label", "fdi"}: that tooth is that number; {"point", "fdi"}: the tooth whose
// region holds the point, most of the faces around its nearest vertex)
void apply_seeds_file(const std::string& file, Segmentation& s, const Mesh& mesh)
{
  std::ifstream in(file);
  if(!in)
    throw Failure{BAD_SEEDS, file + ": cannot open"};
  nlohmann::json j;
  try
  {
    in >> j;
  }
  catch(const std::exception& e)
  {
    throw Failure{BAD_SEEDS, file + ": not JSON (" + e.what() + ")"};
  }
  if(!j.is_array())
    throw Failure{BAD_SEEDS, file + ": expected an array of {\"point\": [x, y, z], \"label\": n} or {\"point\": [x, y, z], \"fdi\": n}"};
  struct Number
  {
    bool by_label;
    int label;
    CGAL::Epick::Point_3 point;
    int fdi;
    std::string where;
  };
  std::vector<Number> numbers;
  std::size_t k = 0;
  for(const auto& e : j)
  {
    const std::string where = file + ": entry " + std::to_string(k++);
    const bool object = e.is_object();
    const bool label = object && e.contains("label") && e["label"].is_number_integer();
    const bool fdi = object && e.contains("fdi") && e["fdi"].is_number_integer();
    const bool point = object && e.contains("point") && e["point"].is_array() && e["point"].size() == 3 &&
                       std::all_of(e["point"].begin(), e["point"].end(), [](const nlohmann::json& x) { return x.is_number(); });
    const bool known = object && std::all_of(e.items().begin(), e.items().end(), [](const auto& x) {
                         return x.key() == "point" || x.key() == "label" || x.key() == "fdi";
                       });
    if(!known || (fdi ? label == point : !(label && point)))
      throw Failure{BAD_SEEDS, where + ": needs \"point\": [x, y, z] and an integer \"label\" (a seed), or an integer "
                                       "\"fdi\" and either \"label\" or \"point\" (the tooth's number)"};
    const CGAL::Epick::Point_3 p = point ? CGAL::Epick::Point_3(e["point"][0].get<double>(), e["point"][1].get<double>(),
                                                                e["point"][2].get<double>())
                                         : CGAL::ORIGIN;
    if(fdi)
    {
      numbers.push_back({label, label ? e["label"].get<int>() : 0, p, e["fdi"].get<int>(), where});
      continue;
    }
    try
    {
      s.add_seed(s.nearest_vertex(p), e["label"].get<int>());
    }
    catch(const DS::Parameter_error& x)
    {
      throw Failure{BAD_SEEDS, where + ": " + x.what()};
    }
  }
  s.update();
  for(const Number& n : numbers)
  {
    int tooth = n.label;
    if(!n.by_label)
    {
      const Mesh::Vertex_index v = s.nearest_vertex(n.point);
      std::map<int, int> votes;
      for(Mesh::Face_index f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
        if(f != Mesh::null_face() && std::size_t(f) < s.face_labels().size())
          ++votes[s.face_labels()[std::size_t(f)]];
      int most = 0;
      for(const auto& x : votes)
        if(x.second > most)
        {
          most = x.second;
          tooth = x.first;
        }
      if(tooth <= 0)
        throw Failure{BAD_SEEDS, n.where + ": the point is on the gingiva, not on a tooth to number"};
    }
    try
    {
      s.set_fdi_number(tooth, n.fdi);
    }
    catch(const DS::Parameter_error& x)
    {
      throw Failure{BAD_SEEDS, n.where + ": " + x.what()};
    }
  }
}

// the scan with the field as a vertex property and a blue (0) - white (0.5) - red (1) colour;
// `lines` draws in the isolines at 0.1, 0.2, 0.3, 0.4, 0.6, ..., 0.9 in yellow ("isolines"; 0.5 is the gingiva's level) or each tooth's chosen isoloop
// ("isoloops", from the kept part cut along them, `cut` and its `cut_labels`) as thin black tubes
void write_field(const std::string& file, const Mesh& mesh, const Segmentation& s, const std::string& lines,
                 const DS::Gingiva_cut::Mesh& cut, const std::vector<int>& cut_labels)
{
  Figure_overlay view(mesh);
  Mesh& m = view.mesh();
  auto field = m.add_property_map<Mesh::Vertex_index, float>("v:field", 0.5f).first;
  for(auto v : mesh.vertices())
  {
    const double x = s.field_at(v);
    const double f = std::isnan(x) ? 0.5 : x;
    field[v] = float(f);
    const double r = f > 0.5 ? 1. : 2. * f, b = f < 0.5 ? 1. : 2. * (1. - f), g = std::min(r, b);
    view.set_colour(v, CGAL::IO::Color((unsigned char)(255 * r), (unsigned char)(255 * g), (unsigned char)(255 * b)));
  }
  const CGAL::IO::Color black(0, 0, 0);
  if(lines == "isolines")
    view.add_level_lines(s.gingiva_cut().mesh, s.field(), {0.1, 0.2, 0.3, 0.4, 0.6, 0.7, 0.8, 0.9}, 0.06, CGAL::IO::Color(255, 215, 0), 0.02);
  else if(lines == "isoloops")
    view.add_label_boundaries(cut, cut_labels, 0.09, black, 0.02);
  std::ofstream out(file, std::ios::binary);
  CGAL::IO::set_binary_mode(out);
  if(!out || !CGAL::IO::write_PLY(out, m, "segment_teeth --field: the harmonic field (0.5 where the gingiva was cut away)"))
    throw Failure{UNREADABLE, file + ": cannot write"};
}

// one closed mesh per tooth, named tooth_<FDI>.ply (tooth_label<k>.ply when it has no FDI number)
// (`whole`: into DIR.part, then renamed to DIR, replacing an older DIR: the batch mode's)
std::size_t write_tooth_meshes(const std::string& final_dir, const Mesh& mesh, const Segmentation& s, bool quiet, bool whole = false)
{
  std::error_code error;
  const std::string dir = whole ? final_dir + ".part" : final_dir;
  if(whole)
    std::filesystem::remove_all(dir, error);
  std::filesystem::create_directories(dir, error);
  if(error)
    throw Failure{UNREADABLE, dir + ": cannot create the folder (" + error.message() + ")"};
  CGAL::Real_timer timer;
  timer.start();
  const std::vector<DS::Tooth_mesh> teeth = DS::extract_tooth_meshes(mesh, CGAL::make_property_map(s.face_labels()));
  std::vector<std::string> files;
  try
  {
    files = DS::IO::write_tooth_meshes(dir, teeth, DS::IO::fdi_of_labels(s),
                                       "segment_teeth --teeth-dir");
  }
  catch(const DS::Error& e)
  {
    throw Failure{UNREADABLE, e.what()};
  }
  std::size_t open = 0;
  for(std::size_t i = 0; i < teeth.size(); ++i)
  {
    const DS::Tooth_mesh& t = teeth[i];
    open += t.closed ? 0 : 1;
    if(!quiet)
      std::printf("wrote %s: %zu faces from the scan, %zu left out, %zu hole(s) filled (%zu faired), %s, %.1f mm3\n",
                  files[i].c_str(), t.scan_faces, t.dropped_faces, t.holes, t.faired_holes,
                  t.closed ? "closed" : "NOT closed", t.volume);
  }
  if(whole)
  {
    std::filesystem::remove_all(final_dir, error);
    std::filesystem::rename(dir, final_dir, error);
    if(error)
      throw Failure{UNREADABLE, final_dir + ": cannot rename " + dir + " to it (" + error.message() + ")"};
  }
  if(!quiet)
    std::fprintf(stderr, "segment_teeth: %-20s %8.1f ms\n", "tooth meshes", 1e3 * timer.time());
  return open;
}

// what every scan is segmented with
struct Run_options
{
  std::string jaw;          // "", "upper" or "lower"
  std::vector<double> up;   // empty or 3 values
  double refinement_band = 4.;
  DS::internal::Arch_model_options model;
  DS::internal::Detection_options detection; // its seed_radius and seed_depth
  double gingiva_distance = 14.;
  bool review = true;       // the result checked against the arch model (Segmentation::review())
  DS::internal::Tooth_review_options review_bounds; // and its bounds
};

// what one scan writes (empty: not written)
struct Outputs
{
  std::string ply, json, teeth_dir, field, field_lines, isoloop_cut, seeds;
  bool whole_teeth_dir = false; // the tooth meshes' folder whole or not at all (batch)
};

// one scan, file to files: the result (teeth, jaw, warnings) or the failure; prints the stages'
// times, the teeth and what it wrote when `print`
Batch_result segment_file(const std::string& in, const Outputs& out, const Run_options& r, bool print)
{
  CGAL::Real_timer wall;
  wall.start();
  Batch_result result;
  try
  {
    DS::IO::Scan<Mesh> scan;
    try
    {
      DS::IO::read_scan(in, scan);
    }
    catch(const DS::Error& e)
    {
      throw Failure{UNREADABLE, e.what()};
    }
    result.faces = scan.input.triangles.size();
    if(!scan.report.unchanged())
      result.warnings.push_back("the mesh was repaired (" + scan.report.summary() + "); every face of the file keeps a label");
    if(print)
    {
      std::fprintf(stderr, "segment_teeth: %-20s %8.1f ms\n", "read", 1e3 * scan.times.read);
      std::fprintf(stderr, "segment_teeth: %-20s %8.1f ms\n", "repair", 1e3 * scan.times.repair);
      std::fprintf(stderr, "segment_teeth: %-20s %8.1f ms\n", "mesh", 1e3 * scan.times.mesh);
    }
    namespace P = DS::parameters;
    const std::function<void(const std::string&, double)> progress = [&](const std::string& stage, double seconds) {
      if(print)
        std::fprintf(stderr, "segment_teeth: %-20s %8.1f ms\n", stage.c_str(), 1e3 * seconds);
      // the field's factorisation follows the cut: on a large scan, what the detection freed goes
      // back to the system first, and so does what is freed later (process_memory.h)
      if(stage == "gingiva cut" && result.faces >= large_scan_faces)
        Dental_segmentation_examples::use_lean_allocation();
    };
    const CGAL::Epick::Vector_3 up_vector = r.up.size() == 3 ? CGAL::Epick::Vector_3(r.up[0], r.up[1], r.up[2])
                                                             : CGAL::Epick::Vector_3(0, 0, 0);
    std::unique_ptr<Segmentation> s;
    try
    {
      const auto np = P::review_teeth(r.review, P::review_options(r.review_bounds, P::gingiva_distance(r.gingiva_distance, P::refinement_band(r.refinement_band, P::progress_callback(progress, P::arch_model_options(r.model,
                                         P::seed_radius(r.detection.seed_radius, P::seed_depth(r.detection.seed_depth))))))));
      // the hints, when given
      if(!r.jaw.empty() && r.up.size() == 3)
        s.reset(new Segmentation(scan.mesh, P::jaw(r.jaw == "upper" ? DS::Jaw::UPPER : DS::Jaw::LOWER,
                                                   P::up_direction(up_vector, np))));
      else if(!r.jaw.empty())
        s.reset(new Segmentation(scan.mesh, P::jaw(r.jaw == "upper" ? DS::Jaw::UPPER : DS::Jaw::LOWER, np)));
      else if(r.up.size() == 3)
        s.reset(new Segmentation(scan.mesh, P::up_direction(up_vector, np)));
      else
        s.reset(new Segmentation(scan.mesh, np));
    }
    catch(const DS::Parameter_error& e)
    {
      throw Failure{COMMAND_LINE, e.what()};
    }
    catch(const DS::Error& e)
    {
      const std::string why = e.what();
      throw Failure{why.find("no tooth") != std::string::npos ? NO_TEETH : NOT_AN_ARCH, why};
    }
    for(const std::string& w : s->warnings())
      result.warnings.push_back(w);
    // the segmentation's own times (update() keeps only its own), and the corrections' in all
    const auto first_times = s->times();
    double corrections_ms = -1;
    if(!out.seeds.empty())
    {
      CGAL::Real_timer corrections_timer;
      corrections_timer.start();
      apply_seeds_file(out.seeds, *s, scan.mesh);
      corrections_ms = 1e3 * corrections_timer.time();
    }

    CGAL::Real_timer output_timer;
    output_timer.start();
    const std::vector<int> labels = scan.labels_on_input_faces(CGAL::make_property_map(s->face_labels()));
    if(print)
      std::fprintf(stderr, "segment_teeth: %-20s %8.1f ms\n", "labels on the file", 1e3 * output_timer.time());
    result.jaw = DS::to_string(s->detection().arch.jaw);
    for(const auto& tooth : s->teeth())
      result.fdi.push_back(tooth.fdi);
    result.teeth = s->teeth().size();
    if(print)
    {
      const auto& t = first_times;
      const auto& cut = s->gingiva_cut();
      std::printf("%zu teeth (%s jaw); gingiva %s; %.0f ms in all (detection %.0f, cut %.0f, factor %.0f, solve %.0f, "
                  "boundaries %.0f)",
                  s->teeth().size(), DS::to_string(s->detection().arch.jaw).c_str(),
                  cut.clipped ? ("cut at " + std::to_string(int(std::lround(cut.cut_height))) + " mm").c_str()
                              : "not cut",
                  1e3 * t.total, 1e3 * t.detection, 1e3 * t.cut, 1e3 * t.factor, 1e3 * t.solve, 1e3 * t.boundaries);
      if(corrections_ms >= 0)
        std::printf("; then the corrections of %s, %.0f ms (their update() %.0f)", out.seeds.c_str(), corrections_ms,
                    1e3 * s->times().total);
      std::printf("\n");
      const DS::Occlusal_frame& frame = s->detection().frame;
      std::printf("occlusal frame: origin %.3f %.3f %.3f, up %.4f %.4f %.4f, axes %.4f %.4f %.4f and %.4f %.4f %.4f\n",
                  frame.origin.x(), frame.origin.y(), frame.origin.z(), frame.up.x(), frame.up.y(), frame.up.z(),
                  frame.first_axis.x(), frame.first_axis.y(), frame.first_axis.z(), frame.second_axis.x(),
                  frame.second_axis.y(), frame.second_axis.z());
      std::printf("%5s %4s %-8s %5s %7s %9s %6s %10s\n", "label", "FDI", "class", "value", "level", "area_mm2",
                  "loops", "confidence");
      for(const auto& tooth : s->teeth())
        std::printf("%5d %4d %-8s %5.0f %7.3f %9.1f %6zu %10.2f%s\n", tooth.label, tooth.fdi,
                    DS::to_string(tooth.tooth_class).c_str(), tooth.value, tooth.isoloops.level, tooth.area,
                    tooth.boundary().size(), tooth.confidence,
                    tooth.isoloops.method == "isoloop" ? "" : "   (no valid isoloop: its seeds)");
      const DS::Tooth_review& review = s->review();
      std::printf("review (the result checked with the arch model): %zu split, %zu merged, %zu back to the gingiva, %zu new\n",
                  review.splits, review.merges, review.to_gingiva, review.new_teeth);
      for(const std::string& c : review.changes)
        std::printf("  %s\n", c.c_str());
      if(scan.has_labels())
      {
        const DS::Segmentation_scores sc = DS::evaluate_segmentation(scan.input, scan.input.face_labels, labels);
        std::printf("against the file's labels: TSA_binary %.3f, teeth found %zu of %zu, missed %zu, spurious %zu, "
                    "mean IoU %.3f, boundary error %.3f mm\n",
                    sc.tsa_binary, sc.found, sc.ground_truth_teeth, sc.missed, sc.spurious, sc.mean_iou,
                    sc.boundary_error);
      }
    }
    try
    {
      // the two files at the same time (with TBB; the PLY's errors first)
      output_timer.reset();
      DS::internal::parallel_invoke(
          DS::internal::Thread_limit::threads() > 1 && !out.ply.empty() && !out.json.empty(),
          [&] {
            if(!out.ply.empty())
              DS::IO::write_labeled_PLY(out.ply, scan.input, labels,
                                        {"segment_teeth: label 0 = gingiva, 1..K = teeth in arch order"});
          },
          [&] {
            if(out.json.empty())
              return;
            DS::IO::write_teeth3ds_json(out.json, DS::IO::teeth3ds_labels_of_segmentation(
                                                      *s, scan.input.points.size(), scan.input.triangles, labels));
          });
      if(print && (!out.ply.empty() || !out.json.empty()))
      {
        std::fprintf(stderr, "segment_teeth: %-20s %8.1f ms\n", "write", 1e3 * output_timer.time());
        if(!out.ply.empty())
          std::printf("wrote %s\n", out.ply.c_str());
        if(!out.json.empty())
          std::printf("wrote %s\n", out.json.c_str());
      }
    }
    catch(const DS::Error& e)
    {
      throw Failure{UNREADABLE, e.what()};
    }
    if(!out.teeth_dir.empty())
    {
      const std::size_t open = write_tooth_meshes(out.teeth_dir, scan.mesh, *s, !print, out.whole_teeth_dir);
      if(open > 0)
        result.warnings.push_back(std::to_string(open) + " tooth mesh(es) could not be closed");
    }
    // the kept part cut along the isoloops, once, for --isoloop-cut and --field-lines isoloops
    DS::Gingiva_cut::Mesh cut;
    std::vector<int> cut_labels;
    if(!out.isoloop_cut.empty() || (!out.field.empty() && out.field_lines == "isoloops"))
      cut_labels = s->cut_along_isoloops(cut);
    if(!out.isoloop_cut.empty())
    {
      try
      {
        DS::IO::write_labeled_PLY(out.isoloop_cut, DS::IO::triangle_soup_of_mesh(cut), cut_labels,
                                  {"segment_teeth --isoloop-cut: the kept part cut along the isoloops"});
      }
      catch(const DS::Error& e)
      {
        throw Failure{UNREADABLE, e.what()};
      }
      if(print)
        std::printf("wrote %s (%zu faces)\n", out.isoloop_cut.c_str(), std::size_t(cut.number_of_faces()));
    }
    if(!out.field.empty())
    {
      write_field(out.field, scan.mesh, *s, out.field_lines, cut, cut_labels);
      if(print)
        std::printf("wrote %s\n", out.field.c_str());
    }
  }
  catch(const Failure& f)
  {
    result.code = f.code;
    result.error = f.why;
  }
  catch(const std::bad_alloc&)
  {
    result.code = UNREADABLE;
    result.error = in + ": out of memory";
  }
  result.seconds = wall.time();
  return result;
}

} // namespace

int main(int argc, char** argv)
{
  Dental_segmentation_examples::use_fast_allocation(argv); // (process_memory.h)
  CLI::App app{"Segment a dental scan into the gingiva and its teeth (Liao et al. 2015, harmonic fields); "
               "with several scans or a folder, segment them all (batch mode)."};
  std::vector<std::string> inputs;
  std::string out;
  Outputs single; // the outputs of one scan but its labelled PLY (`out`)
  Run_options r;
  bool quiet = false, force = false, teeth = false;
  std::size_t jobs = 0;
  app.add_option("input", inputs, "the scan (PLY, STL, OBJ, OFF), in mm; or several scans and folders of scans (batch mode)")->required();
  app.add_option("-o,--output", out, "the scan as a labelled PLY (0 = gingiva, 1..K = teeth), faces in the input's order; "
                                     "in batch mode the output folder");
  app.add_option("-j,--jobs", jobs, "batch mode: scans segmented at a time (default 1; each in its own process)")
      ->check(CLI::Range(1, 256));
  app.add_flag("--force", force, "batch mode: segment again the scans whose outputs are already complete");
  app.add_flag("--teeth", teeth, "batch mode: also one closed mesh per tooth, in OUT_DIR/PATH/NAME_teeth/");
  app.add_option("--json", single.json, "Teeth3DS-style per-vertex FDI labels and instances");
  app.add_option("--teeth-dir", single.teeth_dir, "one closed mesh per tooth (PLY, named by FDI number), holes filled and faired");
  app.add_option("--isoloop-cut", single.isoloop_cut,
                 "the kept part of the scan cut exactly along the chosen isolines, with their labels (PLY; before the refinement)");
  app.add_option("--field", single.field, "the harmonic field as a vertex property and colours (PLY)");
  app.add_option("--field-lines", single.field_lines, "draw into the field's PLY its isolines (0.1, ..., 0.9 but 0.5) or the chosen isoloops")
      ->check(CLI::IsMember({"isolines", "isoloops"}));
  app.add_option("--seeds", single.seeds, "corrections: [{\"point\": [x, y, z], \"label\": n}, ...] (0 = gingiva, K + 1 = a new tooth), and {\"label\": k, \"fdi\": n} or {\"point\": [x, y, z], \"fdi\": n}: that tooth is n (after the seeds; the teeth beyond it move on as far as they must)");
  app.add_option("--jaw", r.jaw, "a hint: upper or lower")->check(CLI::IsMember({"upper", "lower"}));
  app.add_option("--up", r.up, "a hint for the occlusal direction (from the gum to the biting surfaces)")->expected(3);
  app.add_option("--refinement-band", r.refinement_band,
                 "how far (mm) the refinement may move a boundary from its isoloop; 0: no refinement")
      ->check(CLI::Range(0., 1000.))
      ->capture_default_str();
  bool no_review = false;
  app.add_flag("--no-review", no_review,
               "do not check the result against the arch model (no split, merge, region given back to the gingiva or new tooth)");
  app.add_flag("--quiet", quiet, "print nothing but errors (in batch mode: no progress line)");
  int thread_count = 0;
  app.add_option("--threads", thread_count,
                 "threads of the parallel stages (TBB; 0: all of the machine's, 1: one; the labels are the same); "
                 "in batch mode per scan, by default the machine's divided by -j")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  std::vector<std::string> settings;
  app.add_option("--set", settings, "a term of the arch model, model.TERM=VALUE (internal/arch_model.h), or "
                                    "seed_radius=MM, seed_depth=MM, gingiva_distance=MM, review=0|1, review.BOUND=VALUE (internal/tooth_review.h): for experiments such as scripts/fold_out.py; repeatable");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? OK : COMMAND_LINE;
  }
  double review_setting = no_review ? 0. : 1.;
  for(const std::string& kv : settings)
  {
    const auto eq = kv.find('=');
    const std::string name = kv.substr(0, eq);
    double* term = eq == std::string::npos ? nullptr
                   : name.rfind("model.", 0) == 0 ? DS::internal::arch_model_term(r.model, name.substr(6))
                   : name.rfind("review.", 0) == 0 ? DS::internal::review_term(r.review_bounds, name.substr(7))
                   : name == "seed_radius" ? &r.detection.seed_radius
                   : name == "seed_depth" ? &r.detection.seed_depth
                   : name == "gingiva_distance" ? &r.gingiva_distance
                   : name == "review" ? &review_setting : nullptr;
    char* end = nullptr;
    const double value = term ? std::strtod(kv.c_str() + eq + 1, &end) : 0.;
    if(!term || end == kv.c_str() + eq + 1 || *end != '\0')
    {
      std::cerr << "segment_teeth: --set " << kv << ": expected model.TERM=VALUE with TERM a term of the arch model, "
                   "seed_radius=VALUE, seed_depth=VALUE, gingiva_distance=VALUE, review=0|1 or review.BOUND=VALUE with BOUND one of the check's bounds\n";
      return COMMAND_LINE;
    }
    *term = value;
  }
  r.review = review_setting != 0.;

  std::error_code error;
  const bool batch = inputs.size() > 1 || jobs > 0 || std::filesystem::is_directory(inputs[0], error);
  if(!batch)
  {
    if(force || teeth)
    {
      std::cerr << "segment_teeth: --force and --teeth are for the batch mode (several scans, a folder or -j); "
                   "for one scan use --teeth-dir DIR\n";
      return COMMAND_LINE;
    }
    const DS::internal::Thread_limit thread_limit{std::size_t(thread_count)};
    single.ply = out;
    const Batch_result result = segment_file(inputs[0], single, r, !quiet);
    if(!quiet)
      for(const std::string& w : result.warnings)
        std::fprintf(stderr, "segment_teeth: warning: %s: %s\n", inputs[0].c_str(), w.c_str());
    if(result.code != OK)
    {
      std::cerr << "segment_teeth: " << result.error << std::endl;
      return result.code;
    }
    return OK;
  }

  // batch mode
  if(out.empty())
  {
    std::cerr << "segment_teeth: batch mode (several scans, a folder or -j) needs -o OUT_DIR\n";
    return COMMAND_LINE;
  }
  if(!single.json.empty() || !single.teeth_dir.empty() || !single.field.empty() || !single.isoloop_cut.empty() ||
     !single.seeds.empty())
  {
    std::cerr << "segment_teeth: --json, --teeth-dir, --field, --isoloop-cut and --seeds are for one scan; "
                 "the batch mode writes each scan's labelled PLY and JSON (and with --teeth its tooth meshes)\n";
    return COMMAND_LINE;
  }
  Batch_options b;
  b.inputs = inputs;
  b.output_dir = out;
  b.jobs = jobs == 0 ? 1 : jobs;
  b.force = force;
  b.teeth = teeth;
  b.quiet = quiet;
  b.threads_per_scan = thread_count > 0 ? std::size_t(thread_count)
                                         : std::max<std::size_t>(1, std::thread::hardware_concurrency() / b.jobs);
  return run_batch(b, [&](const Batch_job& job) {
    const DS::internal::Thread_limit thread_limit{b.threads_per_scan};
    Outputs o;
    o.ply = job.ply;
    o.json = job.json;
    o.teeth_dir = job.teeth_dir;
    o.whole_teeth_dir = true;
    return segment_file(job.input, o, r, false);
  });
}
