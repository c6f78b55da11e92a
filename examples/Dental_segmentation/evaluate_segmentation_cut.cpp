// The --cut mode of evaluate_segmentation: runs the occlusal frame and the gingiva cut (step 3) on
// labelled scans, unlabelled scans or generated jaws, and reports per scan the share of tooth area
// kept above the cut (a tooth cut away cannot be recovered), the share of gingiva area removed, the
// planes tried and admissible, the chosen plane and the time.
#include "evaluate_segmentation_seeds.h"
#include "occlusal_frame_view.h"

#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/gingiva_cut.h>
#include <CGAL/Dental_segmentation/occlusal_frame.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
namespace fs = std::filesystem;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {

struct Cut_row
{
  std::string name;
  std::size_t faces = 0, kept_faces = 0;
  double teeth_kept = std::nan(""), gum_removed = std::nan(""); // shares of area, NaN when unlabelled
  std::size_t planes = 0, admissible = 0;
  double height = std::nan("");
  double chosen = std::nan(""); // the plane the energy rule chose, before cut_margin and minimum_cut_depth
  std::string method;
  bool open_scan = false;
  std::size_t constraints = 0;
  double seconds = 0, frame_seconds = 0;
  std::string error;
};

// --dump: the input in the occlusal frame, faces labelled 1 (kept teeth), 2 (kept gingiva),
// 3 (removed teeth: lost), 0 (removed gingiva); unlabelled scans: 1 kept, 0 removed
void dump_cut(const std::string& name, const Mesh& mesh, const std::vector<int>* labels, const DS::Occlusal_frame& frame,
              const DS::Gingiva_cut& cut, const std::string& dir)
{
  std::vector<int> kept(cut.mesh.number_of_faces(), 1);
  const std::vector<int> on_input = cut.labels_on_input_faces(kept);
  std::vector<int> out(mesh.number_of_faces(), 0);
  for(auto f : faces(mesh))
  {
    const bool tooth = labels == nullptr || (*labels)[f] > 0;
    out[f] = on_input[f] ? (tooth ? 1 : 2) : (tooth && labels ? 3 : 0);
  }
  Mesh aligned = mesh;
  move_to_occlusal_frame(aligned, frame);
  DS::IO::write_labeled_PLY(dump_path(dir, name, ".cut.ply"), aligned,
                            CGAL::make_property_map(out),
                            {"evaluate_segmentation --cut --dump: 1 kept teeth, 2 kept gingiva, 3 teeth cut away, "
                             "0 gingiva cut away; occlusal frame, z up"});
}

Cut_row evaluate_mesh(const std::string& name, const Mesh& mesh, const std::vector<int>* labels,
                      const Seed_evaluation_options& opt, const DS::Occlusal_frame* given_frame = nullptr)
{
  Cut_row row;
  row.name = name;
  row.faces = mesh.number_of_faces();
  namespace P = DS::parameters;
  CGAL::Real_timer timer;
  timer.start();
  const DS::Occlusal_frame frame = given_frame ? *given_frame : DS::compute_occlusal_frame(mesh);
  row.frame_seconds = timer.time();
  timer.reset();
  const DS::internal::Gingiva_cut_options d; // the defaults
  auto get = [&](const char* n, double def) { return parameter_or(opt, n, def); };
  const DS::Gingiva_cut cut = DS::cut_gingiva(
      mesh, frame,
      P::cut_step(get("cut_step", d.step),
      P::cut_energy_threshold(get("cut_energy_threshold", d.energy_threshold),
      P::cut_margin(get("cut_margin", d.margin),
      P::minimum_cut_depth(get("minimum_cut_depth", d.minimum_depth),
      P::curvature_rings(int(get("curvature_rings", d.curvature_rings)),
      P::minimum_loop_length(get("minimum_loop_length", d.minimum_loop_length), P::verbose(opt.verbose))))))));
  row.seconds = timer.time();
  row.kept_faces = cut.mesh.number_of_faces();
  row.planes = cut.planes.size();
  for(const auto& p : cut.planes)
    row.admissible += p.admissible ? 1 : 0;
  row.method = cut.method;
  row.open_scan = cut.open_scan;
  row.height = cut.clipped ? cut.cut_height : std::nan("");
  if(cut.chosen_plane < cut.planes.size() && cut.planes[cut.chosen_plane].admissible)
    row.chosen = cut.planes[cut.chosen_plane].height;
  row.constraints = cut.cut_vertices.size() + cut.rim_vertices.size();
  if(labels)
  {
    // kept area by the input face's label: the kept faces' own areas
    double teeth = 0, gum = 0, teeth_kept = 0, gum_kept = 0;
    for(auto f : faces(mesh))
      ((*labels)[f] > 0 ? teeth : gum) += CGAL::Polygon_mesh_processing::face_area(f, mesh);
    for(auto f : cut.mesh.faces())
      ((*labels)[cut.input_face[f]] > 0 ? teeth_kept : gum_kept) += CGAL::Polygon_mesh_processing::face_area(f, cut.mesh);
    row.teeth_kept = teeth > 0 ? teeth_kept / teeth : std::nan("");
    row.gum_removed = gum > 0 ? 1. - gum_kept / gum : std::nan("");
  }
  if(!opt.dump_dir.empty())
    dump_cut(name, mesh, labels, frame, cut, opt.dump_dir);
  return row;
}

std::string pct(double x)
{
  if(std::isnan(x))
    return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", 100. * x);
  return buf;
}

} // namespace

int run_cut_evaluation(const Seed_evaluation_options& opt)
{
  std::vector<Cut_row> rows;
  auto run_file = [&](const fs::path& file, const std::string& name) {
    DS::IO::Scan<Mesh> scan;
    try
    {
      DS::IO::read_scan(file.string(), scan);
      if(scan.has_labels())
      {
        const std::vector<int> labels = scan.labels_on_mesh_faces();
        rows.push_back(evaluate_mesh(name, scan.mesh, &labels, opt));
      }
      else
        rows.push_back(evaluate_mesh(name, scan.mesh, nullptr, opt));
    }
    catch(const DS::Error& e)
    {
      Cut_row r;
      r.name = name;
      r.error = e.what();
      rows.push_back(r);
    }
  };
  try
  {
    if(opt.synthetic > 0)
      for(int k = 0; k < opt.synthetic; ++k)
      {
        std::string name;
        const DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(synthetic_case(k, opt.synthetic_faces, name, opt.synthetic_brackets));
        rows.push_back(evaluate_mesh(name, jaw.mesh, &jaw.face_labels, opt));
      }
    else if(!opt.gt_dir.empty())
    {
      if(!fs::is_directory(opt.gt_dir))
        throw DS::Input_error(opt.gt_dir + ": not a folder");
      std::vector<fs::path> files;
      for(const auto& e : fs::recursive_directory_iterator(opt.gt_dir))
      {
        const std::string ext = e.path().extension().string();
        if(e.is_regular_file() && (ext == ".ply" || ext == ".obj" || ext == ".stl" || ext == ".off"))
          files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      if(files.empty())
        throw DS::Input_error(opt.gt_dir + ": no mesh file");
      for(const auto& f : files)
        run_file(f, fs::relative(f, opt.gt_dir).string());
    }
    else
      run_file(opt.gt_file, fs::path(opt.gt_file).filename().string());
  }
  catch(const DS::Error& e)
  {
    std::cerr << "evaluate_segmentation: " << e.what() << std::endl;
    return 2;
  }
  std::printf("%-52s %7s %7s %8s %8s %6s %5s %7s %7s %-10s %-6s %6s %6s\n", "scan", "faces", "kept", "teeth%", "gumCut%",
              "planes", "adm", "chosen", "cut_mm", "method", "style", "0.5", "ms");
  double worst = 1, gum_sum = 0, seconds = 0;
  std::size_t labelled = 0, below = 0, failures = 0;
  for(const Cut_row& r : rows)
  {
    if(!r.error.empty())
    {
      std::printf("%-52s  error: %s\n", r.name.c_str(), r.error.c_str());
      ++failures;
      continue;
    }
    std::printf("%-52s %7zu %7zu %8s %8s %6zu %5zu %7.1f %7.1f %-10s %-6s %6zu %6.0f\n", r.name.c_str(), r.faces, r.kept_faces,
                pct(r.teeth_kept).c_str(), pct(r.gum_removed).c_str(), r.planes, r.admissible, r.chosen, r.height,
                r.method.c_str(), r.open_scan ? "open" : "closed", r.constraints, 1000. * r.seconds);
    if(!std::isnan(r.teeth_kept))
    {
      ++labelled;
      worst = std::min(worst, r.teeth_kept);
      below += r.teeth_kept < 0.995 ? 1 : 0;
      gum_sum += std::isnan(r.gum_removed) ? 0. : r.gum_removed;
    }
    seconds += r.seconds;
  }
  std::printf("\n%zu scans", rows.size());
  if(labelled)
    std::printf(", %zu labelled: tooth area kept worst %.2f %%, %zu scan(s) below 99.5 %%; gingiva area removed "
                "mean %.1f %%",
                labelled, 100. * worst, below, 100. * gum_sum / labelled);
  std::printf("; %zu failure(s); mean %.0f ms per scan (cut only)\n", failures,
              rows.size() > failures ? 1000. * seconds / double(rows.size() - failures) : 0.);
  if(!opt.json_file.empty())
  {
    nlohmann::json j = nlohmann::json::array();
    for(const Cut_row& r : rows)
    {
      auto num = [](double x) { return std::isnan(x) ? nlohmann::json() : nlohmann::json(x); };
      j.push_back({{"scan", r.name}, {"faces", r.faces}, {"kept_faces", r.kept_faces},
                   {"tooth_area_kept", num(r.teeth_kept)}, {"gingiva_area_removed", num(r.gum_removed)},
                   {"planes", r.planes}, {"admissible_planes", r.admissible}, {"chosen_plane_mm", num(r.chosen)}, {"cut_height_mm", num(r.height)},
                   {"method", r.method}, {"open_scan", r.open_scan}, {"constraint_vertices", r.constraints},
                   {"seconds", r.seconds}, {"error", r.error}});
    }
    std::ofstream(opt.json_file) << j.dump(2) << "\n";
  }
  return failures == 0 ? 0 : 3;
}
