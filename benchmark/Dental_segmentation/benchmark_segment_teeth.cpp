// benchmark_segment_teeth: per-stage and total times of segment_teeth, single-threaded, on
// generated jaws of --faces faces and on scan files, each as a ratio to the floor (reading the
// scan, or nothing for a generated jaw, plus one SimplicialLDLT factorisation of the cotangent
// Laplacian, see benchmark_floor.h), the time of a correction (a gingiva seed and update()) and
// the process's peak memory so far.
//
//   benchmark_segment_teeth [SCAN ...] [--faces 10000,100000]   (the scans first: --faces takes what follows)
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include "benchmark_floor.h"

#include <CLI/CLI.hpp>

#include <sys/resource.h>

#include <cstdio>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;

namespace {

double peak_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;
}

void bench(const std::string& name, const Mesh& mesh, double read_time)
{
  const double floor = read_time + benchmark_floor::floor_time(mesh);
  const double t0 = benchmark_floor::now();
  DS::Segmentation<Mesh> s(mesh);
  const double total = benchmark_floor::now() - t0;
  const auto t = s.times(); // a copy: update() below replaces them
  // a correction: the first seed of the middle tooth becomes gingiva
  double correction = 0;
  if(!s.teeth().empty())
  {
    const auto nearest = s.nearest_vertex(s.teeth()[s.teeth().size() / 2].seed_points.front());
    const double c0 = benchmark_floor::now();
    s.add_seed(nearest, 0);
    s.update();
    correction = benchmark_floor::now() - c0;
  }
  std::printf("%-36s %8zu %6zu %7.0f %7.0f %7.0f %7.0f %7.1f %7.0f %7.0f %6.2f %7.0f %7.0f\n", name.c_str(),
              std::size_t(mesh.number_of_faces()), s.teeth().size(), 1e3 * t.detection, 1e3 * t.cut, 1e3 * t.factor,
              1e3 * t.solve, 1e3 * t.boundaries, 1e3 * total, 1e3 * floor, total / floor, 1e3 * correction, peak_mb());
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"Per-stage times of segment_teeth, with the ratio to a read + SimplicialLDLT floor."};
  std::vector<std::size_t> faces{10000, 100000};
  std::vector<std::string> files;
  app.add_option("--faces", faces, "generated jaws of these face counts")->delimiter(',');
  app.add_option("scans", files, "scan files");
  CLI11_PARSE(app, argc, argv);
  std::printf("%-36s %8s %6s %7s %7s %7s %7s %7s %7s %7s %6s %7s %7s\n", "mesh", "faces", "teeth", "detect", "cut",
              "factor", "solve", "bounds", "total", "floor", "ratio", "correct", "peak_MB");
  std::printf("%-36s %8s %6s %7s %7s %7s %7s %7s %7s %7s %6s %7s %7s\n", "", "", "", "ms", "ms", "ms", "ms", "ms", "ms",
              "ms", "", "ms", "");
  try
  {
    for(std::size_t n : faces)
    {
      DS::Synthetic_jaw_options o;
      o.number_of_faces = n;
      o.seed = 1;
      const DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(o);
      bench("generated lower intraoral", jaw.mesh, 0.);
    }
    for(const std::string& f : files)
    {
      const double t0 = benchmark_floor::now();
      DS::IO::Scan<Mesh> scan;
      DS::IO::read_scan(f, scan);
      bench(f.substr(f.find_last_of('/') + 1), scan.mesh, benchmark_floor::now() - t0);
    }
  }
  catch(const DS::Error& e)
  {
    std::cerr << "benchmark_segment_teeth: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
