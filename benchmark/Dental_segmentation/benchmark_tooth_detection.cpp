// benchmark_tooth_detection: per-stage times of steps 1 and 2 (prepare, occlusal frame,
// features, arch and spokes, seeds), on a generated jaw of --faces faces or on scan files.
//
//   benchmark_tooth_detection [--faces N] [--repeat R] [SCAN ...]
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;

static void bench(const std::string& name, const Mesh& mesh, int repeat)
{
  double best[6] = {1e30, 1e30, 1e30, 1e30, 1e30, 1e30};
  std::size_t teeth = 0;
  for(int r = 0; r < repeat; ++r)
  {
    const auto d = DS::detect_teeth(mesh);
    const double t[6] = {d.time_prepare, d.time_frame, d.time_features, d.time_arch, d.time_seeds,
                         d.time_prepare + d.time_frame + d.time_features + d.time_arch + d.time_seeds};
    for(int k = 0; k < 6; ++k)
      best[k] = std::min(best[k], t[k]);
    teeth = d.teeth.size();
  }
  std::printf("%-40s %8zu %5zu %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f\n", name.c_str(), std::size_t(mesh.number_of_faces()),
              teeth, 1e3 * best[0], 1e3 * best[1], 1e3 * best[2], 1e3 * best[3], 1e3 * best[4], 1e3 * best[5]);
}

int main(int argc, char** argv)
{
  CLI::App app{"Per-stage times (ms, best of --repeat) of steps 1 and 2: frame, features, arch, seeds."};
  std::size_t faces = 100000;
  int repeat = 3;
  std::vector<std::string> scans;
  app.add_option("--faces", faces, "faces of the generated jaw (when no scan is given)")->check(CLI::Range(5000, 5000000));
  app.add_option("--repeat", repeat, "runs per mesh")->check(CLI::Range(1, 100));
  app.add_option("scans", scans, "scan files instead of a generated jaw");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 1;
  }
  std::printf("%-40s %8s %5s %8s %8s %8s %8s %8s %8s\n", "mesh", "faces", "teeth", "prepare", "frame", "features",
              "arch", "seeds", "total");
  try
  {
    if(scans.empty())
    {
      DS::Synthetic_jaw_options o;
      o.number_of_faces = faces;
      bench("generated lower jaw", DS::make_synthetic_jaw(o).mesh, repeat);
    }
    for(const std::string& f : scans)
    {
      DS::IO::Scan<Mesh> scan;
      DS::IO::read_scan(f, scan);
      bench(f.substr(f.find_last_of('/') + 1), scan.mesh, repeat);
    }
  }
  catch(const DS::Error& e)
  {
    std::cerr << "benchmark_tooth_detection: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
