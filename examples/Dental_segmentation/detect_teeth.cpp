// detect_teeth: steps 1 and 2 on a scan (occlusal frame, tooth feature points, the arch and its
// spokes, one seed patch per tooth with its FDI number). Prints what it found and writes the
// scan with each seed patch as a labelled region (label = the tooth's order along the arch + 1,
// feature points' faces 99), which any PLY viewer shows in colour.
//
//   detect_teeth IN.(ply|stl|obj|off) [OUT.ply] [--jaw upper|lower] [--up X Y Z] [--aligned] [--verbose]
//
// --profile FILE writes the arch's depth graph as CSV (arc length mm, height of the best spoke's
// highest point above the occlusal plane mm, that spoke's angle, 1 at interstices).
// --aligned writes OUT.ply in the occlusal frame: z up (the occlusal direction), y anterior,
// x = y cross z, origin on the occlusal plane at the midline (a rigid motion: nothing is mirrored).
//
// Exit codes: 0 success, 1 bad command line, 2 file error, 3 no dental arch found.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>
#include "occlusal_frame_view.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

template <typename NP>
int run(const DS::IO::Scan<Mesh>& scan, const std::string& out, bool aligned, const std::string& profile, const NP& np)
{
  const Mesh& mesh = scan.mesh;
  const auto d = DS::detect_teeth(mesh, np);
  const auto& f = d.frame;
  std::printf("occlusal direction (%.3f %.3f %.3f): %s, sign %s (%.2f), %s\n", f.up.x(), f.up.y(), f.up.z(),
              f.up_source.c_str(), f.sign_source.c_str(), f.sign_confidence,
              f.refined_from_features ? "refined from the cusp tips" : "not refined (tips do not span a plane)");
  std::printf("%zu feature points; arch %.1f mm, %zu interstices; %s jaw (%s, confidence %.2f)%s\n",
              d.features.size(), d.arch.length(), d.arch.interstices.size(), DS::to_string(d.arch.jaw).c_str(),
              d.arch.jaw_source.c_str(), d.arch.jaw_confidence, d.arch.symmetric ? "" : "; a partial arch");
  std::printf("%5s %4s %-9s %6s %8s %6s %6s %5s %5s\n", "order", "FDI", "class", "value", "arch_mm", "width",
              "seeds", "conf", "num");
  for(const auto& t : d.teeth)
    std::printf("%5zu %4d %-9s %6.0f %8.1f %6.1f %6zu %5.2f %5.2f\n", t.order, t.fdi,
                DS::to_string(t.tooth_class).c_str(), t.value, t.arch_position, t.arch_end - t.arch_begin,
                t.vertices.size(), t.confidence, t.numbering_confidence);
  std::printf("times: prepare %.0f ms, frame %.0f ms, features %.0f ms, arch %.0f ms, seeds %.0f ms\n",
              1e3 * d.time_prepare, 1e3 * d.time_frame, 1e3 * d.time_features, 1e3 * d.time_arch, 1e3 * d.time_seeds);
  if(!profile.empty())
  {
    std::ofstream os(profile);
    os << "arch_mm,depth_mm,spoke_angle_deg,interstice\n";
    for(std::size_t k = 0; k < d.arch.depth_profile.size(); ++k)
    {
      const double s = d.arch.spacing * double(k);
      bool gap = false;
      for(const auto& i : d.arch.interstices)
        gap = gap || std::abs(i.arch_position - s) < 0.5 * d.arch.spacing;
      os << s << "," << d.arch.depth_profile[k] << "," << d.arch.spoke_angle[k] << "," << (gap ? 1 : 0) << "\n";
    }
    if(!os)
      throw DS::Input_error(profile + ": cannot write");
  }
  if(out.empty())
    return 0;
  std::vector<int> vertex_label(mesh.number_of_vertices(), 0);
  for(const auto& t : d.teeth)
    for(auto v : t.vertices)
      vertex_label[v] = int(t.order) + 1;
  std::vector<int> face_label(mesh.number_of_faces(), 0);
  for(auto fd : faces(mesh))
  {
    int l = -1;
    for(auto v : CGAL::vertices_around_face(halfedge(fd, mesh), mesh))
      l = (l < 0 || l == vertex_label[v]) ? vertex_label[v] : 0;
    face_label[fd] = std::max(l, 0);
  }
  for(const auto& p : d.features)
    for(auto fd : CGAL::faces_around_target(halfedge(p.vertex, mesh), mesh))
      if(fd != Mesh::null_face())
        face_label[fd] = 99;
  Mesh written = mesh;
  if(aligned)
    move_to_arch_frame(written, f, d.arch);
  DS::IO::write_labeled_PLY(out, written, CGAL::make_property_map(face_label),
                            {"seed patches of detect_teeth: label = order along the arch + 1, 99 = feature points"});
  std::cout << "wrote " << out << "\n";
  return 0;
}

int main(int argc, char** argv)
{
  CLI::App app{"Find the occlusal frame, tooth feature points, dental arch and one seed patch per tooth of a scan."};
  std::string in, out, jaw, profile;
  std::vector<double> up;
  bool verbose = false, aligned = false;
  app.add_option("input", in, "the scan (PLY, STL, OBJ, OFF), in mm")->required();
  app.add_option("output", out, "write the seed patches as a labelled PLY");
  app.add_option("--jaw", jaw, "the jaw, when known")->check(CLI::IsMember({"upper", "lower"}));
  app.add_option("--up", up, "a hint for the occlusal direction")->expected(3);
  app.add_flag("--verbose", verbose, "print what each stage found");
  app.add_option("--profile", profile, "write the arch's depth graph as CSV");
  app.add_flag("--aligned", aligned, "write OUT.ply in the occlusal frame (z up, y anterior)");
  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? 0 : 1;
  }
  DS::IO::Scan<Mesh> scan;
  try
  {
    DS::IO::read_scan(in, scan);
  }
  catch(const DS::Error& e)
  {
    std::cerr << "detect_teeth: " << e.what() << std::endl;
    return 2;
  }
  try
  {
    auto np = DS::parameters::verbose(verbose);
    const CGAL::Epick::Vector_3 hint = up.size() == 3 ? CGAL::Epick::Vector_3(up[0], up[1], up[2])
                                                       : CGAL::Epick::Vector_3(0, 0, 0);
    const DS::Jaw j = jaw == "upper" ? DS::Jaw::UPPER : DS::Jaw::LOWER;
    if(!jaw.empty() && up.size() == 3)
      return run(scan, out, aligned, profile, DS::parameters::up_direction(hint, DS::parameters::jaw(j, np)));
    if(!jaw.empty())
      return run(scan, out, aligned, profile, DS::parameters::jaw(j, np));
    if(up.size() == 3)
      return run(scan, out, aligned, profile, DS::parameters::up_direction(hint, np));
    return run(scan, out, aligned, profile, np);
  }
  catch(const DS::Input_error& e)
  {
    std::cerr << "detect_teeth: " << e.what() << std::endl;
    return 3;
  }
  catch(const DS::Error& e)
  {
    std::cerr << "detect_teeth: " << e.what() << std::endl;
    return e.what() == std::string() ? 3 : 1;
  }
  catch(const std::exception& e)
  {
    std::cerr << "detect_teeth: internal error: " << e.what() << std::endl;
    return 3;
  }
}
