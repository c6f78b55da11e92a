// benchmark_harmonic_field: per-stage times of Harmonic_field on generated jaws (and on labelled
// PLY scans given on the command line), for each weighting and each constraint form, with the
// floor: one Eigen SimplicialLDLT analyse + factorise + solve of the plain cotangent Laplacian
// plus the identity on the same mesh. Prints a table, and JSON with --json FILE.
//
//   benchmark_harmonic_field [--faces 10000,100000] [--repeat 3] [--forms hard,penalty,soft]
//                            [--json OUT.json] [SCAN.ply ...]
//
// Constraints: the teeth alternate 0 / 1 (vertices all of whose faces are of one tooth), the
// scan's boundary 0.5, as the segmentation will set them. Times are the minimum over the repeats.
#include <CGAL/Dental_segmentation/Cotangent_weights.h>
#include <CGAL/Dental_segmentation/Harmonic_field.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/Uniform_weights.h>
#include "benchmark_floor.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef Mesh::Vertex_index Vertex;

namespace {

using benchmark_floor::floor_time;
using benchmark_floor::now;

std::vector<std::pair<Vertex, double> > seeds(const Mesh& m, const std::vector<int>& face_label)
{
  std::vector<std::pair<Vertex, double> > c;
  for(Vertex v : vertices(m))
  {
    if(is_border(v, m))
    {
      c.emplace_back(v, 0.5);
      continue;
    }
    const std::vector<int> l = DS::labels_around_vertex(m, CGAL::make_property_map(face_label), v);
    if(l.size() == 1 && l[0] > 0)
      c.emplace_back(v, l[0] % 2);
  }
  return c;
}

struct Row
{
  std::string mesh, weights, form, solver = "ldlt";
  std::size_t faces = 0, unknowns = 0;
  double assembly = 1e9, precompute = 1e9, solve = 1e9, update = 1e9, refactor = 1e9, floor = 1e9;
  double field_min = 0, field_max = 0;
};

template <typename Weights, typename Solver = DS::Simplicial_LDLT_field_solver>
void run(const std::string& name, const Mesh& m, const std::vector<int>& labels, const Weights& weights,
         const std::string& weights_name, DS::Constraint_form form, const std::string& form_name, int repeat,
         double floor, std::vector<Row>& rows, const std::string& solver_name = "ldlt")
{
  Row r;
  r.solver = solver_name;
  r.mesh = name;
  r.weights = weights_name;
  r.form = form_name;
  r.faces = m.number_of_faces();
  r.floor = floor;
  const auto c = seeds(m, labels);
  std::vector<double> f(m.number_of_vertices());
  for(int k = 0; k < repeat; ++k)
  {
    double t0 = now();
    DS::Harmonic_field<Mesh, Weights, Solver> h(m, weights, DS::parameters::constraint_form(form));
    double t1 = now();
    r.assembly = std::min(r.assembly, t1 - t0);
    for(const auto& vc : c)
      h.add_constraint(vc.first, vc.second);
    t0 = now();
    h.precompute();
    t1 = now();
    r.precompute = std::min(r.precompute, t1 - t0);
    h.update(CGAL::make_property_map(f));
    const double t2 = now();
    r.solve = std::min(r.solve, t2 - t1);
    for(const auto& vc : c) // values changed, same set
      h.add_constraint(vc.first, vc.second == 0.5 ? 0.5 : 1. - vc.second);
    const double t3 = now();
    h.update(CGAL::make_property_map(f));
    const double t4 = now();
    r.update = std::min(r.update, t4 - t3);
    h.remove_constraint(c.front().first); // set changed: re-factor and solve
    const double t5 = now();
    h.update(CGAL::make_property_map(f));
    const double t6 = now();
    r.refactor = std::min(r.refactor, t6 - t5);
    r.unknowns = h.number_of_unknowns();
  }
  r.field_min = *std::min_element(f.begin(), f.end());
  r.field_max = *std::max_element(f.begin(), f.end());
  rows.push_back(r);
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"Per-stage times of the harmonic field, with the ratio to an Eigen SimplicialLDLT floor."};
  std::string faces_list = "10000,100000", json_file, forms_list = "hard,penalty,soft";
  int repeat = 3;
  std::vector<std::string> scans;
  app.add_option("--faces", faces_list, "comma-separated face counts of generated jaws (empty: none)")->capture_default_str();
  app.add_option("--repeat", repeat, "repeats (the minimum is reported)")->capture_default_str();
  app.add_option("--forms", forms_list, "constraint forms to time (hard, penalty, soft)")->capture_default_str();
  app.add_option("--json", json_file, "write the rows as JSON");
  app.add_option("scans", scans, "labelled PLY scans to time as well");
  CLI11_PARSE(app, argc, argv);

  std::vector<std::pair<std::string, std::pair<Mesh, std::vector<int> > > > meshes;
  std::stringstream ss(faces_list);
  std::string item;
  while(std::getline(ss, item, ','))
    if(!item.empty())
    {
      DS::Synthetic_jaw_options o;
      o.number_of_faces = std::stoul(item);
      DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(o);
      meshes.push_back({"synthetic " + item, {jaw.mesh, jaw.face_labels}});
    }
  for(const std::string& file : scans)
  {
    try
    {
      DS::IO::Scan<Mesh> scan;
      DS::IO::read_scan(file, scan);
      std::vector<int> l(scan.mesh.number_of_faces(), 0);
      if(scan.has_labels())
        for(std::size_t i = 0; i < scan.input_face.size(); ++i)
          l[i] = scan.input.face_labels[scan.input_face[i]];
      meshes.push_back({file.substr(file.find_last_of('/') + 1), {scan.mesh, l}});
    }
    catch(const DS::Error& e)
    {
      std::cerr << "benchmark_harmonic_field: " << e.what() << std::endl;
      return 2;
    }
  }

  std::vector<Row> rows;
  for(const auto& mm : meshes)
  {
    const Mesh& m = mm.second.first;
    double floor = 1e9;
    for(int k = 0; k < repeat; ++k)
      floor = std::min(floor, floor_time(m));
    const std::vector<std::pair<DS::Constraint_form, std::string> > forms = {
        {DS::Constraint_form::HARD, "hard"}, {DS::Constraint_form::PENALTY, "penalty"},
        {DS::Constraint_form::SOFT_LEAST_SQUARES, "soft"}};
    for(const auto& fm : forms)
    {
      if(("," + forms_list + ",").find("," + fm.second + ",") == std::string::npos)
        continue;
      run(mm.first, m, mm.second.second, DS::Uniform_weights(), "uniform", fm.first, fm.second, repeat, floor, rows);
      run(mm.first, m, mm.second.second, DS::Cotangent_weights(), "cotangent", fm.first, fm.second, repeat, floor, rows);
      run(mm.first, m, mm.second.second, DS::Concavity_aware_cotangent_weights<>(), "concavity", fm.first,
          fm.second, repeat, floor, rows);
#if defined(CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
      if(fm.first != DS::Constraint_form::SOFT_LEAST_SQUARES)
        run<DS::Concavity_aware_cotangent_weights<>, DS::Cholmod_field_solver>(
            mm.first, m, mm.second.second, DS::Concavity_aware_cotangent_weights<>(), "concavity", fm.first,
            fm.second, repeat, floor, rows, "cholmod");
      if(fm.first == DS::Constraint_form::HARD)
        run<DS::Concavity_aware_cotangent_weights<>, DS::Cholmod_updatable_field_solver>(
            mm.first, m, mm.second.second, DS::Concavity_aware_cotangent_weights<>(), "concavity", fm.first,
            fm.second, repeat, floor, rows, "updatable");
#endif
    }
  }

  std::printf("%-22s %8s %-10s %-8s %-7s %8s | %9s %9s %9s %9s %9s %9s | %6s %6s %6s | %6s %6s\n", "mesh", "faces",
              "weights", "form", "solver", "unknowns", "floor_ms", "assem_ms", "factor_ms", "solve_ms", "update_ms",
              "refac_ms", "as/fl", "pre/fl", "upd/fl", "min", "max");
  for(const Row& r : rows)
    std::printf("%-22s %8zu %-10s %-8s %-7s %8zu | %9.2f %9.2f %9.2f %9.2f %9.2f %9.2f | %6.2f %6.2f %6.2f | %6.3f %6.3f\n",
                r.mesh.c_str(), r.faces, r.weights.c_str(), r.form.c_str(), r.solver.c_str(), r.unknowns, 1e3 * r.floor,
                1e3 * r.assembly, 1e3 * r.precompute, 1e3 * r.solve, 1e3 * r.update, 1e3 * r.refactor,
                r.assembly / r.floor, r.precompute / r.floor, r.update / r.floor, r.field_min, r.field_max);
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak memory: %.1f MB\n", usage.ru_maxrss / 1024.);
  if(!json_file.empty())
  {
    nlohmann::json j;
    for(const Row& r : rows)
      j["rows"].push_back({{"mesh", r.mesh}, {"faces", r.faces}, {"weights", r.weights}, {"form", r.form}, {"solver", r.solver},
                           {"unknowns", r.unknowns}, {"floor_s", r.floor}, {"assembly_s", r.assembly},
                           {"precompute_s", r.precompute}, {"solve_s", r.solve}, {"update_s", r.update},
                           {"refactor_s", r.refactor}, {"field_min", r.field_min}, {"field_max", r.field_max}});
    j["peak_memory_mb"] = usage.ru_maxrss / 1024.;
    std::ofstream(json_file) << j.dump(1) << "\n";
  }
  return 0;
}
