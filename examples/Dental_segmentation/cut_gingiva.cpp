// cut_gingiva: step 3 on a scan. Finds the occlusal frame, sweeps planes from the occlusal plane
// down, prints each plane (height, loops, admissible, curvature-variance energy, normalised), clips
// below the chosen one and writes the input with each face labelled kept (1) or cut away (0), and
// optionally the kept part with its 0.5 vertices.
//
//   cut_gingiva SCAN OUT.ply [--kept KEPT.ply] [--aligned] [--up X Y Z] [--step D] [--margin M]
//               [--depth D] [--verbose]
//
// Exit codes: 0 clipped, 1 bad command line, 2 unreadable scan or failure, 3 nothing clipped (the
// documented fallback: the scan's rim is the 0.5 set).
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/gingiva_cut.h>
#include <CGAL/Dental_segmentation/occlusal_frame.h>
#include "occlusal_frame_view.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

int main(int argc, char** argv)
{
  CLI::App app{"Cut the gingiva of a scan below the plane chosen by the sweep of Liao et al. 2015."};
  std::string in, out, kept_file;
  std::vector<double> up;
  const DS::internal::Gingiva_cut_options defaults;
  double step = defaults.step, margin = defaults.margin, depth = defaults.minimum_depth;
  bool verbose = false, aligned = false;
  app.add_option("input", in, "the scan (PLY, STL, OBJ, OFF), in mm")->required();
  app.add_option("output", out, "the input as a labelled PLY: 1 kept, 0 cut away")->required();
  app.add_option("--kept", kept_file, "the kept part as a labelled PLY: 1, and 2 on the 0.5 vertices' faces");
  app.add_flag("--aligned", aligned, "write the meshes in the occlusal frame (z up)");
  app.add_option("--up", up, "a hint for the occlusal direction")->expected(3);
  app.add_option("--step", step, "the distance between planes, mm")->check(CLI::PositiveNumber);
  app.add_option("--margin", margin, "how far below the chosen plane to cut, mm")->check(CLI::NonNegativeNumber);
  app.add_option("--depth", depth, "the cut is at least this far below the occlusal plane, mm")->check(CLI::NonNegativeNumber);
  app.add_flag("--verbose", verbose, "print what each stage found");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try
  {
    DS::IO::Scan<Mesh> scan;
    DS::IO::read_scan(in, scan);
    namespace P = DS::parameters;
    const DS::Occlusal_frame frame =
        up.size() == 3 ? DS::compute_occlusal_frame(scan.mesh, P::up_direction(CGAL::Epick::Vector_3(up[0], up[1], up[2])))
                       : DS::compute_occlusal_frame(scan.mesh);
    const DS::Gingiva_cut cut = DS::cut_gingiva(
        scan.mesh, frame, P::cut_step(step, P::cut_margin(margin, P::minimum_cut_depth(depth, P::verbose(verbose)))));
    std::printf("%9s %7s %6s %10s %10s %10s\n", "height_mm", "closed", "open", "admissible", "energy", "normalised");
    for(std::size_t i = 0; i < cut.planes.size(); ++i)
    {
      const auto& p = cut.planes[i];
      std::printf("%9.1f %7zu %6zu %10s %10.5f %10.3f%s\n", p.height, p.closed_loops, p.open_curves,
                  p.admissible ? "yes" : "no", p.energy, p.normalised_energy,
                  cut.clipped && i == cut.chosen_plane ? "   <- chosen" : "");
    }
    if(cut.clipped)
      std::printf("cut at %.1f mm (%s, %s scan): kept %zu of %zu faces; %zu cut and %zu rim vertices at 0.5; "
                  "%.0f ms sweep, %.0f ms curvature, %.0f ms clip\n",
                  cut.cut_height, cut.method.c_str(), cut.open_scan ? "open" : "closed", std::size_t(cut.mesh.number_of_faces()),
                  cut.number_of_input_faces, cut.cut_vertices.size(), cut.rim_vertices.size(), 1e3 * cut.time_sweep,
                  1e3 * cut.time_curvature, 1e3 * cut.time_clip);
    else
      std::printf("nothing clipped: %s\n", cut.message.c_str());
    // the input, kept or cut away
    const std::vector<int> on_input = cut.labels_on_input_faces(std::vector<int>(cut.mesh.number_of_faces(), 1));
    Mesh written = scan.mesh;
    if(aligned)
      move_to_occlusal_frame(written, frame);
    DS::IO::write_labeled_PLY(out, written, CGAL::make_property_map(on_input),
                              {"cut_gingiva: label 1 = kept above the cut, 0 = cut away"});
    std::cout << "wrote " << out << "\n";
    if(!kept_file.empty())
    {
      std::vector<int> labels(cut.mesh.number_of_faces(), 1);
      for(auto v : cut.constraint_vertices())
        for(auto f : CGAL::faces_around_target(cut.mesh.halfedge(v), cut.mesh))
          if(f != Mesh::null_face())
            labels[f] = 2;
      Mesh kept = cut.mesh;
      if(aligned)
        move_to_occlusal_frame(kept, frame);
      DS::IO::write_labeled_PLY(kept_file, kept, CGAL::make_property_map(labels),
                                {"cut_gingiva --kept: the kept part; label 2 = faces at the 0.5 vertices"});
      std::cout << "wrote " << kept_file << "\n";
    }
    return cut.clipped ? 0 : 3;
  }
  catch(const DS::Error& e)
  {
    std::cerr << "cut_gingiva: " << e.what() << std::endl;
    return 2;
  }
}
