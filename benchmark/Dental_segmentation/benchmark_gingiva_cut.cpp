// benchmark_gingiva_cut: per-stage times of step 3 (occlusal frame, then the cut's sweep, its jet
// fits and its clip), on generated jaws of --faces faces (intraoral and plaster) or on scan files.
//
//   benchmark_gingiva_cut [--faces N] [--repeat R] [SCAN ...]
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/gingiva_cut.h>
#include <CGAL/Dental_segmentation/occlusal_frame.h>

#include <CGAL/Real_timer.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;

static void bench(const std::string& name, const Mesh& mesh, int repeat)
{
  double best[5] = {1e30, 1e30, 1e30, 1e30, 1e30};
  std::size_t planes = 0, kept = 0;
  const DS::Occlusal_frame frame = DS::compute_occlusal_frame(mesh);
  for(int r = 0; r < repeat; ++r)
  {
    CGAL::Real_timer timer;
    timer.start();
    const DS::Gingiva_cut cut = DS::cut_gingiva(mesh, frame);
    const double total = timer.time();
    const double copy = total - cut.time_sweep - cut.time_curvature - cut.time_clip;
    const double t[5] = {copy, cut.time_sweep, cut.time_curvature, cut.time_clip, total};
    for(int k = 0; k < 5; ++k)
      best[k] = std::min(best[k], t[k]);
    planes = cut.planes.size();
    kept = cut.mesh.number_of_faces();
  }
  std::printf("%-40s %8zu %6zu %8zu %8.1f %8.1f %9.1f %8.1f %8.1f\n", name.c_str(), std::size_t(mesh.number_of_faces()),
              planes, kept, 1e3 * best[0], 1e3 * best[1], 1e3 * best[2], 1e3 * best[3], 1e3 * best[4]);
}

int main(int argc, char** argv)
{
  CLI::App app{"Per-stage times (ms, best of --repeat) of the gingiva cut: copy, sweep, curvature, clip."};
  std::size_t faces = 100000;
  int repeat = 3;
  std::vector<std::string> scans;
  app.add_option("--faces", faces, "faces of the generated jaws (when no scan is given)")->check(CLI::Range(5000, 5000000));
  app.add_option("--repeat", repeat, "runs per mesh")->check(CLI::Range(1, 100));
  app.add_option("scans", scans, "scan files instead of generated jaws");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 1;
  }
  std::printf("%-40s %8s %6s %8s %8s %8s %9s %8s %8s\n", "mesh", "faces", "planes", "kept", "copy", "sweep",
              "curvature", "clip", "total");
  try
  {
    if(scans.empty())
      for(DS::Scan_style style : {DS::Scan_style::INTRAORAL, DS::Scan_style::PLASTER})
      {
        DS::Synthetic_jaw_options o;
        o.number_of_faces = faces;
        o.style = style;
        bench("generated lower jaw, " + DS::to_string(style), DS::make_synthetic_jaw(o).mesh, repeat);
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
    std::cerr << "benchmark_gingiva_cut: " << e.what() << std::endl;
    return 2;
  }
  return 0;
}
