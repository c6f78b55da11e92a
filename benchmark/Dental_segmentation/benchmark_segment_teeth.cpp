// benchmark_segment_teeth: the whole segment_teeth command and the method alone, per stage, on scan
// files and generated jaws, each as a ratio to a floor measured in the same run; the time of 20
// corrections; the process's peak memory. Medians of --repeat runs.
//
// The floor: a plain read of the file into arrays (a binary PLY's bytes decoded with no check
// and no repair; for other formats and generated jaws, nothing) plus one SimplicialLDLT analyse +
// factorise + solve of the plain cotangent Laplacian of the scan (benchmark_floor.h). The whole
// command is what `segment_teeth SCAN -o OUT.ply --json OUT.json` does: read, repair, build the
// mesh, segment, map the labels back to the file's faces, write the labelled PLY and the JSON.
//
//   benchmark_segment_teeth [SCAN ...] [--faces 10000,100000] [--repeat 3] [--corrections 20] [--threads N]
//   benchmark_segment_teeth --executable PATH/segment_teeth --folder DIR [--repeat 3]
//       (the executable end to end on every scan of DIR, as a process: min / median / max per size)
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include "benchmark_floor.h"
#include "../../examples/Dental_segmentation/process_memory.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>


namespace DS = CGAL::Dental_segmentation;
namespace fs = std::filesystem;
typedef DS::Synthetic_jaw::Mesh Mesh;

namespace {

std::string threads()
{
  return DS::internal::tbb_available ? "TBB, " + std::to_string(DS::internal::Thread_limit::threads()) + " threads"
                                     : "no TBB: both in order";
}

bool labels_differ = false; // a parallel run's labels are not the sequential run's

double peak_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;
}

double median(std::vector<double> x)
{
  if(x.empty())
    return 0;
  std::sort(x.begin(), x.end());
  return x.size() % 2 ? x[x.size() / 2] : 0.5 * (x[x.size() / 2 - 1] + x[x.size() / 2]);
}

// one run's times, seconds
struct Run
{
  double plain_read = 0, floor_ldlt = 0;                  // the floor's two parts
  double read = 0, repair = 0, mesh = 0;                   // read_scan()
  double detection = 0, cut = 0, factor = 0, solve = 0, boundaries = 0, method = 0;
  double labels = 0, write = 0;                            // back on the file's faces, the two files
  double whole = 0;                                        // all of the command
  double sequential = 0;                                   // the method with CGAL::Sequential_tag
  bool same_labels = true;                                 // its labels are the parallel run's
  std::size_t faces = 0, teeth = 0;
};

// one timed correction: its kind, and its time per stage (seconds)
struct Correction
{
  int kind = 0;
  double seed = 0;       // add_seed() / remove_seeds()
  double solve = 0;      // the field's update (its factor changed in place, or factored again) and solve
  double boundaries = 0; // isoloops, refinement and labels
  double total = 0;      // all of it, seed to labels
  bool factored = false; // the update factored the system again
  std::size_t families = 0, refined = 0; // teeth whose isoloops were computed, whose boundary was refined
};
const char* const correction_kinds[] = {"gingiva seed on a tooth", "tooth seed anywhere", "new tooth on a tooth",
                                        "removal", "new tooth on the gingiva"};

// `count` corrections of the segmentation `s`, as a user makes them, in turn: a gingiva seed on a
// tooth, a tooth's seed anywhere, a new tooth on a tooth, a removal, a new tooth on the gingiva
// (a vertex of a gingiva face near a tooth: a tooth the method missed)
std::vector<Correction> corrections(DS::Segmentation<Mesh>& s, const Mesh& mesh, int count)
{
  std::vector<Correction> times;
  std::mt19937 random(7);
  std::vector<Mesh::Vertex_index> all(mesh.vertices().begin(), mesh.vertices().end());
  std::vector<Mesh::Face_index> faces(mesh.faces().begin(), mesh.faces().end());
  for(int k = 0; k < count && !s.teeth().empty(); ++k)
  {
    const auto& teeth = s.teeth();
    const auto& tooth = teeth[std::size_t(random()) % teeth.size()];
    const Mesh::Vertex_index on_tooth = s.nearest_vertex(tooth.seed_points[std::size_t(random()) % tooth.seed_points.size()]);
    Correction c;
    c.kind = k % 5;
    Mesh::Vertex_index on_gingiva;
    if(c.kind == 4)
    {
      // the gingiva face nearest to a point 3 to 8 mm from this tooth's seed, on the mesh
      const auto p = mesh.point(on_tooth);
      double best = 1e300;
      const double r = 3. + 5. * double(random() % 1000) / 1000.;
      for(std::size_t f = 0; f < faces.size(); ++f)
      {
        if(s.face_labels()[f] != 0)
          continue;
        const auto v = mesh.target(mesh.halfedge(faces[f]));
        const double d = std::abs(std::sqrt(CGAL::squared_distance(mesh.point(v), p)) - r);
        if(d < best)
        {
          best = d;
          on_gingiva = v;
        }
      }
      if(best == 1e300)
        continue;
    }
    const std::size_t factorizations = s.harmonic_field().number_of_factorizations();
    const double t0 = benchmark_floor::now();
    try
    {
      switch(c.kind)
      {
      case 0: // this spot is gingiva
        s.add_seed(on_tooth, 0);
        break;
      case 1: // this spot belongs to the tooth (a vertex of the mesh, maybe cut away: then another)
        s.add_seed(s.nearest_vertex(mesh.point(all[std::size_t(random()) % all.size()])), tooth.label);
        break;
      case 2: // a new tooth here
        s.add_seed(on_tooth, int(teeth.size()) + 1);
        break;
      case 3: // remove the seeds around here
        s.remove_seeds(on_tooth, 1.);
        break;
      default: // a tooth the method missed, on the gingiva
        s.add_seed(s.nearest_vertex(mesh.point(on_gingiva)), int(teeth.size()) + 1);
      }
      c.seed = benchmark_floor::now() - t0;
      s.update();
    }
    catch(const DS::Parameter_error&)
    {
      continue; // a vertex cut away with the gingiva: not a correction a user could make
    }
    c.total = benchmark_floor::now() - t0;
    c.solve = s.times().factor + s.times().solve;
    c.boundaries = s.times().boundaries;
    c.factored = s.harmonic_field().number_of_factorizations() != factorizations;
    c.families = s.recomputed_teeth().first;
    c.refined = s.recomputed_teeth().second;
    times.push_back(c);
  }
  return times;
}

// the corrections' stages, median per kind
void print_corrections(const std::string& name, const std::vector<Correction>& corrections)
{
  std::printf("  corrections of %s, median ms per stage (seed: add_seed/remove_seeds; solve: the field's update,\n"
              "  the factor changed in place and the solve; bounds: isoloops, refinement, labels; total: all of it, with\n"
              "  the constraints set on the field before the solve; refactored: how many factored again; teeth: the\n"
              "  median number of teeth whose isoloops were computed again / whose boundary was refined again):\n",
              name.c_str());
  std::printf("  %-26s %3s %7s %7s %7s %7s %7s %10s %s\n", "kind", "n", "seed", "solve", "bounds", "total", "worst", "refactored",
              "teeth");
  for(int kind = 0; kind < 5; ++kind)
  {
    std::vector<double> seed, solve, bounds, total, families, refined;
    int factored = 0;
    for(const Correction& c : corrections)
      if(c.kind == kind)
      {
        seed.push_back(c.seed);
        solve.push_back(c.solve);
        bounds.push_back(c.boundaries);
        total.push_back(c.total);
        families.push_back(double(c.families));
        refined.push_back(double(c.refined));
        factored += c.factored ? 1 : 0;
      }
    if(total.empty())
      continue;
    std::printf("  %-26s %3zu %7.1f %7.1f %7.1f %7.1f %7.1f %10d %g / %g\n", correction_kinds[kind], total.size(), 1e3 * median(seed),
                1e3 * median(solve), 1e3 * median(bounds), 1e3 * median(total),
                1e3 * *std::max_element(total.begin(), total.end()), factored, median(families), median(refined));
  }
}

// the method again in order (CGAL::Sequential_tag), after `s` is timed: its time, and whether its
// labels are the same
void take_sequential_run(const Mesh& mesh, const DS::Segmentation<Mesh>& s, Run& r)
{
  const double t0 = benchmark_floor::now();
  DS::Segmentation<Mesh> q(mesh, DS::parameters::concurrency_tag(CGAL::Sequential_tag()));
  r.sequential = benchmark_floor::now() - t0;
  r.same_labels = q.face_labels() == s.face_labels();
}

// the method's stages, as the segmentation timed them
void take_stage_times(const DS::Segmentation<Mesh>& s, Run& r)
{
  const auto& t = s.times();
  r.detection = t.detection;
  r.cut = t.cut;
  r.factor = t.factor;
  r.solve = t.solve;
  r.boundaries = t.boundaries;
}

Run run_file(const std::string& file, const fs::path& out_dir)
{
  Run r;
  const double t_start = benchmark_floor::now();
  DS::IO::Scan<Mesh> scan;
  DS::IO::read_scan(file, scan);
  r.read = scan.times.read;
  r.repair = scan.times.repair;
  r.mesh = scan.times.mesh;
  const double t0 = benchmark_floor::now();
  DS::Segmentation<Mesh> s(scan.mesh);
  r.method = benchmark_floor::now() - t0;
  take_stage_times(s, r);
  double t1 = benchmark_floor::now();
  const std::vector<int> labels = scan.labels_on_input_faces(CGAL::make_property_map(s.face_labels()));
  r.labels = benchmark_floor::now() - t1;
  t1 = benchmark_floor::now();
  // the two files at the same time, as segment_teeth writes them
  DS::internal::parallel_invoke(
      DS::internal::Thread_limit::threads() > 1,
      [&] { DS::IO::write_labeled_PLY((out_dir / "out.ply").string(), scan.input, labels, {"benchmark_segment_teeth"}); },
      [&] {
        DS::IO::write_teeth3ds_json((out_dir / "out.json").string(),
                                    DS::IO::teeth3ds_labels_of_segmentation(
                                        s, scan.input.points.size(), scan.input.triangles, labels));
      });
  r.write = benchmark_floor::now() - t1;
  r.whole = benchmark_floor::now() - t_start;
  r.faces = scan.input.triangles.size();
  r.teeth = s.teeth().size();
  take_sequential_run(scan.mesh, s, r);
  // the floor, last: it does not warm the caches for the command
  const double p0 = benchmark_floor::now();
  const bool plain = benchmark_floor::plain_read(file);
  r.plain_read = plain ? benchmark_floor::now() - p0 : 0.;
  r.floor_ldlt = benchmark_floor::floor_time(scan.mesh);
  return r;
}

Run run_generated(std::size_t faces)
{
  Run r;
  DS::Synthetic_jaw_options o;
  o.number_of_faces = faces;
  o.seed = 1;
  const DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(o);
  const double t0 = benchmark_floor::now();
  DS::Segmentation<Mesh> s(jaw.mesh);
  r.method = r.whole = benchmark_floor::now() - t0;
  take_stage_times(s, r);
  take_sequential_run(jaw.mesh, s, r);
  r.faces = jaw.mesh.number_of_faces();
  r.teeth = s.teeth().size();
  r.floor_ldlt = benchmark_floor::floor_time(jaw.mesh);
  return r;
}

void print(const std::string& name, const std::vector<Run>& runs, const std::vector<double>& correction,
           double prepare = 0)
{
  auto med = [&](double Run::*field) {
    std::vector<double> x;
    for(const Run& r : runs)
      x.push_back(r.*field);
    return median(x);
  };
  const double floor = med(&Run::plain_read) + med(&Run::floor_ldlt);
  const double whole = med(&Run::whole), method = med(&Run::method);
  std::printf("%-28s %8zu %5zu | %6.0f %6.0f %6.0f | %6.0f %6.0f %6.0f %6.0f %6.1f %6.0f | %6.0f %6.0f | %6.0f %5.2f %6.0f %5.2f %6.0f",
              name.substr(0, 28).c_str(), runs.front().faces, runs.front().teeth, 1e3 * med(&Run::read),
              1e3 * med(&Run::repair), 1e3 * med(&Run::mesh), 1e3 * med(&Run::detection), 1e3 * med(&Run::cut),
              1e3 * med(&Run::factor), 1e3 * med(&Run::boundaries), 1e3 * med(&Run::solve), 1e3 * method,
              1e3 * med(&Run::labels), 1e3 * med(&Run::write), 1e3 * whole, whole / floor, 1e3 * method, method / floor,
              1e3 * floor);
  if(!correction.empty())
    std::printf(" | %5.0f %5.1f %5.1f", 1e3 * prepare, 1e3 * median(correction),
                1e3 * *std::max_element(correction.begin(), correction.end()));
  else
    std::printf(" |     -     -     -");
  bool same = true;
  for(const Run& r : runs)
    same = same && r.same_labels;
  if(!same)
    labels_differ = true;
  std::printf(" %7.0f | %6.0f %5.2f%s\n", peak_mb(), 1e3 * med(&Run::sequential), method / med(&Run::sequential),
              same ? "" : "  LABELS DIFFER from the sequential run's");
}

// --folder: the executable on every scan of a folder, as a user runs it, grouped by face count
int run_folder(const std::string& executable, const std::string& folder, int repeat)
{
  std::map<std::size_t, std::vector<double> > by_size; // faces rounded to a power of 10 -> seconds
  std::size_t scans = 0;
  const fs::path out = fs::temp_directory_path() / "benchmark_segment_teeth";
  fs::create_directories(out);
  for(const auto& e : fs::recursive_directory_iterator(folder))
  {
    const std::string ext = e.path().extension().string();
    if(!e.is_regular_file() || (ext != ".ply" && ext != ".obj" && ext != ".stl" && ext != ".off"))
      continue;
    std::size_t faces = 0;
    try
    {
      faces = DS::IO::read_triangle_soup(e.path().string()).triangles.size();
    }
    catch(const DS::Error&)
    {
      continue;
    }
    std::size_t bucket = 1;
    while(bucket * 10 <= faces)
      bucket *= 10;
    const std::string command = "'" + executable + "' '" + e.path().string() + "' -o '" + (out / "out.ply").string() +
                                "' --json '" + (out / "out.json").string() + "' --quiet > /dev/null 2>&1";
    for(int k = 0; k < repeat; ++k)
    {
      const double t0 = benchmark_floor::now();
      const int rc = std::system(command.c_str());
      const double t = benchmark_floor::now() - t0;
      if(rc == 0)
        by_size[bucket].push_back(t);
    }
    ++scans;
  }
  std::printf("%zu scans of %s, %d run(s) each, `segment_teeth SCAN -o OUT.ply --json OUT.json --quiet` as a process:\n",
              scans, folder.c_str(), repeat);
  std::printf("%-22s %6s %9s %9s %9s\n", "faces", "runs", "min s", "median s", "max s");
  for(auto& [bucket, t] : by_size)
  {
    std::sort(t.begin(), t.end());
    std::printf("%9zu - %-10zu %6zu %9.3f %9.3f %9.3f\n", bucket, 10 * bucket - 1, t.size(), t.front(), median(t), t.back());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  // the allocator of segment_teeth, for the floor, the method and the whole command alike
  Dental_segmentation_examples::use_fast_allocation(argv);
  CLI::App app{"The whole segment_teeth command and the method, per stage, as ratios to a floor measured in the same run."};
  std::vector<std::size_t> faces;
  std::vector<std::string> files;
  int repeat = 3, correction_count = 20;
  std::string executable, folder;
  app.add_option("--faces", faces, "generated jaws of these face counts")->delimiter(',');
  app.add_option("scans", files, "scan files");
  app.add_option("--repeat", repeat, "runs per scan (medians are printed)")->check(CLI::Range(1, 100));
  app.add_option("--corrections", correction_count, "corrections timed per scan (first run only)")->check(CLI::Range(0, 1000));
  app.add_option("--executable", executable, "with --folder: the segment_teeth executable");
  app.add_option("--folder", folder, "run the executable on every scan of this folder instead");
  int thread_count = 0;
  app.add_option("--threads", thread_count, "threads of the parallel stages (TBB; 0: all of the machine's)")
      ->check(CLI::Range(0, 1024));
  CLI11_PARSE(app, argc, argv);
  const DS::internal::Thread_limit limit{std::size_t(thread_count)};
  if(!folder.empty())
  {
    if(executable.empty())
    {
      std::cerr << "benchmark_segment_teeth: --folder needs --executable PATH/segment_teeth\n";
      return 1;
    }
    return run_folder(executable, folder, repeat);
  }
  if(files.empty() && faces.empty())
    faces = {10000, 100000};
  std::printf("%-28s %8s %5s | %6s %6s %6s | %6s %6s %6s %6s %6s %6s | %6s %6s | %6s %5s %6s %5s %6s | %5s %5s %5s %7s | %6s %5s\n",
              "mesh", "faces", "teeth", "read", "repair", "mesh", "detect", "cut", "factor", "bounds", "solve", "method",
              "labels", "write", "whole", "/flr", "method", "/flr", "floor", "prep", "corr", "worst", "peak_MB", "seq", "/seq");
  std::printf("%-28s %8s %5s | %6s %6s %6s | %6s %6s %6s %6s %6s %6s | %6s %6s | %6s %5s %6s %5s %6s | %5s %5s %5s %7s | %6s %5s\n", "",
              "", "", "ms", "ms", "ms", "ms", "ms", "ms", "ms", "ms", "ms", "ms", "ms", "ms", "", "ms", "", "ms", "ms", "med", "ms", "", "ms", "");
  try
  {
    const fs::path out = fs::temp_directory_path() / "benchmark_segment_teeth";
    fs::create_directories(out);
    for(const std::string& f : files)
    {
      std::vector<Run> runs;
      for(int k = 0; k < repeat; ++k)
        runs.push_back(run_file(f, out));
      std::vector<double> correction;
      std::vector<Correction> timed;
      double prepare = 0;
      if(correction_count > 0)
      {
        DS::IO::Scan<Mesh> scan;
        DS::IO::read_scan(f, scan);
        DS::Segmentation<Mesh> s(scan.mesh);
        const double t0 = benchmark_floor::now();
        s.prepare_corrections();
        prepare = benchmark_floor::now() - t0;
        timed = corrections(s, scan.mesh, correction_count);
        for(const Correction& c : timed)
          correction.push_back(c.total);
      }
      print(fs::path(f).filename().string(), runs, correction, prepare);
      if(!timed.empty())
        print_corrections(fs::path(f).filename().string(), timed);
    }
    for(std::size_t n : faces)
    {
      std::vector<Run> runs;
      for(int k = 0; k < repeat; ++k)
        runs.push_back(run_generated(n));
      print("generated lower intraoral", runs, {});
    }
  }
  catch(const DS::Error& e)
  {
    std::cerr << "benchmark_segment_teeth: " << e.what() << std::endl;
    return 2;
  }
  std::printf("floor: a plain read of the file into arrays (binary PLY; 0 for other formats and generated jaws) + one\n"
              "SimplicialLDLT analyse, factorise and solve of the plain cotangent Laplacian; whole: read, repair, mesh,\n"
              "method, labels and the two files of `segment_teeth SCAN -o OUT.ply --json OUT.json`; prep:\n"
              "Segmentation::prepare_corrections() (the factor that corrections modify); corr: median and worst of the\n"
              "corrections (gingiva seed, tooth seed, new tooth, removal, new tooth on the gingiva; each with update());\n"
              "seq: the method with "
              "CGAL::Sequential_tag, /seq: the method's time over it (%s).\n",
              threads().c_str());
  if(labels_differ)
  {
    std::cerr << "benchmark_segment_teeth: the parallel labels differ from the sequential ones\n";
    return 3;
  }
  return 0;
}
