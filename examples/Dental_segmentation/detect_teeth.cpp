// detect_teeth: steps 1 and 2 on a scan (occlusal frame, tooth feature points, the arch and its
// spokes, one seed patch per tooth with its FDI number). Prints what it found and writes the
// scan with each seed patch as a labelled region (label = the tooth's order along the arch + 1,
// feature points' faces 99), which any PLY viewer shows in colour.
//
//   detect_teeth IN.(ply|stl|obj|off) [OUT.ply] [--jaw upper|lower] [--up X Y Z] [--aligned] [--verbose]
//                [--profile FILE.csv] [--arch-view FILE.ply]
//
// --profile FILE writes the arch's depth graph as CSV (arc length mm, height of the best spoke's
// highest point above the occlusal plane mm, that spoke's angle, 1 at interstices).
// --aligned writes OUT.ply in the occlusal frame: z up (the occlusal direction), y anterior,
// x = y cross z, origin on the occlusal plane at the midline (a rigid motion: nothing is mirrored).
// --arch-view FILE writes a picture of steps 1 and 2 as one PLY: the scan (grey) with the seed
// patches in their labels' colours, the feature points as black balls (white: in no tooth's group),
// the arch curve (blue), a spoke every 1 mm at its best rotation (thin grey) and the spokes of
// the interstices (red), 2 mm above the occlusal plane; in the occlusal frame with --aligned.
//
// Exit codes: 0 success, 1 bad command line, 2 file error, 3 no dental arch found.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>
#include "figure_overlay.h"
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

// the scan with the seeds, features, arch and spokes drawn in (see --arch-view)
template <typename Detection>
void write_arch_view(const std::string& file, const Mesh& mesh, const Detection& d, bool aligned)
{
  Figure_overlay view(mesh);
  for(const auto& t : d.teeth)
  {
    const auto c = DS::IO::label_color(int(t.order) + 1);
    for(auto v : t.vertices)
      view.set_colour(v, CGAL::IO::Color(c[0], c[1], c[2]));
  }
  const auto& arch = d.arch;
  const auto& up = d.frame.up;
  const double lift = 2.;
  std::vector<CGAL::Epick::Point_3> curve;
  for(const auto& p : arch.curve)
    curve.push_back(p + lift * up);
  view.add_polyline(curve, 0.2, CGAL::IO::Color(30, 60, 220), false);
  const std::size_t n = arch.curve.size();
  if(n > 1)
  {
    auto tangent = [&](std::size_t k) {
      const auto d = arch.curve[std::min(k + 1, n - 1)] - arch.curve[k > 0 ? k - 1 : 0];
      return d / std::sqrt(std::max(d.squared_length(), 1e-24));
    };
    auto bin_of = [&](const DS::Interstice& i) {
      return std::min(n - 1, std::size_t(std::lround(i.arch_position / arch.spacing)));
    };
    // the spokes' normal side, as the first interstice gives it (direction = cos a N + sin a T)
    double side = 1;
    if(!arch.interstices.empty())
    {
      const DS::Interstice& i = arch.interstices.front();
      const auto t = tangent(bin_of(i));
      side = (i.direction - std::sin(i.spoke_angle * CGAL_PI / 180.) * t) * CGAL::cross_product(up, t) < 0 ? -1 : 1;
    }
    const double half = 7.;
    auto spoke = [&](std::size_t k, double degrees, double r, CGAL::IO::Color c) {
      const double a = degrees * CGAL_PI / 180.;
      const auto t = tangent(k);
      const auto dir = std::cos(a) * side * CGAL::cross_product(up, t) + std::sin(a) * t;
      view.add_tube(curve[k] - half * dir, curve[k] + half * dir, r, c);
    };
    const std::size_t every = std::max<std::size_t>(1, std::size_t(std::lround(1. / arch.spacing)));
    for(std::size_t k = 0; k < n; k += every)
      if(k < arch.spoke_angle.size() && !std::isnan(arch.depth_profile[k]))
        spoke(k, arch.spoke_angle[k], 0.04, CGAL::IO::Color(90, 90, 90));
    for(const auto& i : arch.interstices)
      spoke(bin_of(i), i.spoke_angle, 0.15, CGAL::IO::Color(220, 30, 30));
  }
  std::vector<bool> grouped(mesh.number_of_vertices(), false);
  for(const auto& t : d.teeth)
    for(const auto& p : t.features)
      grouped[p.vertex] = true;
  for(const auto& p : d.features)
    view.add_ball(mesh.point(p.vertex), 0.45, grouped[p.vertex] ? CGAL::IO::Color(0, 0, 0) : CGAL::IO::Color(255, 255, 255));
  if(aligned)
    move_to_arch_frame(view.mesh(), d.frame, arch);
  std::ofstream os(file, std::ios::binary);
  CGAL::IO::set_binary_mode(os);
  if(!os || !CGAL::IO::write_PLY(os, view.mesh(), "detect_teeth --arch-view: seeds, feature points, arch and spokes"))
    throw DS::Input_error(file + ": cannot write");
}

template <typename NP>
int run(const DS::IO::Scan<Mesh>& scan, const std::string& out, bool aligned, const std::string& profile,
        const std::string& arch_view, const NP& np)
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
  if(!arch_view.empty())
  {
    write_arch_view(arch_view, mesh, d, aligned);
    std::cout << "wrote " << arch_view << "\n";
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
  std::string in, out, jaw, profile, arch_view;
  std::vector<double> up;
  bool verbose = false, aligned = false;
  app.add_option("input", in, "the scan (PLY, STL, OBJ, OFF), in mm")->required();
  app.add_option("output", out, "write the seed patches as a labelled PLY");
  app.add_option("--jaw", jaw, "the jaw, when known")->check(CLI::IsMember({"upper", "lower"}));
  app.add_option("--up", up, "a hint for the occlusal direction")->expected(3);
  app.add_flag("--verbose", verbose, "print what each stage found");
  app.add_option("--profile", profile, "write the arch's depth graph as CSV");
  app.add_flag("--aligned", aligned, "write OUT.ply in the occlusal frame (z up, y anterior)");
  app.add_option("--arch-view", arch_view, "write the scan with the seeds, feature points, arch and spokes drawn in (PLY)");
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
      return run(scan, out, aligned, profile, arch_view, DS::parameters::up_direction(hint, DS::parameters::jaw(j, np)));
    if(!jaw.empty())
      return run(scan, out, aligned, profile, arch_view, DS::parameters::jaw(j, np));
    if(up.size() == 3)
      return run(scan, out, aligned, profile, arch_view, DS::parameters::up_direction(hint, np));
    return run(scan, out, aligned, profile, arch_view, np);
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
