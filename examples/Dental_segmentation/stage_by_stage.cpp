// stage_by_stage: the method one step at a time, as the user manual's "Using the package" section
// shows it: steps 1 and 2 by their four functions, the gingiva cut, the harmonic field solved on
// the kept part with the detected seeds, then segment_teeth() and a correction (a tooth's seeds
// removed, then given back as a new tooth). On a generated lower jaw, or on the scan given.
//
//   stage_by_stage [SCAN.(ply|stl|obj|off)]
//
// Exit codes: 0 every step gave a plausible result, 1 one did not, 2 the scan could not be read
// or is not a dental arch.
#include <CGAL/Dental_segmentation/Concavity_aware_cotangent_weights.h>
#include <CGAL/Dental_segmentation/Harmonic_field.h>
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/dental_arch.h>
#include <CGAL/Dental_segmentation/gingiva_cut.h>
#include <CGAL/Dental_segmentation/occlusal_frame.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include <CGAL/Dental_segmentation/tooth_features.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

int check(bool ok, const char* what)
{
  std::printf("  %-64s %s\n", what, ok ? "yes" : "NO");
  return ok ? 0 : 1;
}

int run(const Mesh& mesh)
{
  int failures = 0;
  //! [steps 1 and 2]
  const DS::Occlusal_frame frame = DS::compute_occlusal_frame(mesh);               // up, occlusal plane
  const auto features = DS::detect_tooth_features(mesh, frame);                    // cusp tips, incisal edges
  const DS::Dental_arch arch = DS::fit_dental_arch(mesh, frame, features);         // curve, spokes, interstices
  const auto seeds = DS::compute_tooth_seeds(mesh, frame, features, arch);         // one patch per tooth
  for(const auto& t : seeds)
    std::printf("tooth %zu: FDI %d, %s, %zu seed vertices, value %.0f\n", t.order, t.fdi,
                DS::to_string(t.tooth_class).c_str(), t.vertices.size(), t.value);
  //! [steps 1 and 2]
  std::printf("steps 1 and 2: %zu feature points, arch %.0f mm, %zu interstices, %s jaw, %zu teeth\n",
              features.size(), arch.length(), arch.interstices.size(), DS::to_string(arch.jaw).c_str(), seeds.size());
  failures += check(seeds.size() >= 10 && seeds.size() <= 16, "10 to 16 teeth");

  //! [step 3]
  const DS::Gingiva_cut cut = DS::cut_gingiva(mesh, frame);  // cut.mesh: the part kept above the plane
  //! [step 3]
  std::printf("step 3: %s, plane %.1f mm below the occlusal plane, %zu of %zu faces kept\n", cut.method.c_str(),
              -cut.cut_height, std::size_t(cut.mesh.number_of_faces()), std::size_t(mesh.number_of_faces()));
  failures += check(cut.mesh.number_of_faces() > 0 && cut.mesh.number_of_faces() < mesh.number_of_faces(),
                    "the cut keeps a part of the scan");

  //! [step 4]
  typedef DS::Gingiva_cut::Mesh Kept;
  std::vector<Kept::Vertex_index> kept(mesh.number_of_vertices(), Kept::null_vertex());  // scan -> kept
  for(std::size_t k = 0; k < cut.input_vertex.size(); ++k)
    if(cut.input_vertex[k] != DS::Gingiva_cut::no_input_vertex)
      kept[cut.input_vertex[k]] = Kept::Vertex_index(static_cast<Kept::size_type>(k));
  const auto weights = DS::make_concavity_aware_cotangent_weights(); // gamma 0.01 on concave edges
  DS::Harmonic_field<Kept, DS::Concavity_aware_cotangent_weights<> > field(cut.mesh, weights);
  for(const auto& t : seeds)
    for(auto v : t.vertices)
      if(kept[v] != Kept::null_vertex())
        field.add_constraint(kept[v], t.value);          // odd teeth 1, even teeth 0
  for(auto v : cut.cut_vertices)
    field.add_constraint(v, 0.5);                        // the cut loop
  for(auto v : cut.rim_vertices)
    field.add_constraint(v, 0.5);                        // an open scan's rim
  std::vector<double> phi(cut.mesh.number_of_vertices(), 0.5);
  field.update(CGAL::make_property_map(phi));            // factor, then solve
  //! [step 4]
  const auto range = std::minmax_element(phi.begin(), phi.end());
  std::printf("step 4: %zu constraints, field in [%.3f, %.3f]\n", field.number_of_constraints(), *range.first,
              *range.second);
  failures += check(*range.first >= -1e-9 && *range.second <= 1 + 1e-9, "the field keeps the maximum principle");

  //! [the whole method and a correction]
  std::vector<int> labels(mesh.number_of_faces(), 0);
  auto s = DS::segment_teeth(mesh, CGAL::make_property_map(labels)); // steps 1 to 5
  const std::size_t K = s.teeth().size();
  const DS::Segmented_tooth third = s.teeth()[2];
  // a correction: take the third tooth's seeds away (it merges into the gingiva) ...
  const Mesh::Vertex_index tip = s.nearest_vertex(third.seed_points.front());
  s.remove_seeds(tip, 6.);
  s.update();                                   // solves again (factors again: the seeds changed)
  const std::size_t without = s.teeth().size();
  // ... and give it back as a new tooth (label K: one past the teeth left)
  s.add_seed(tip, int(s.teeth().size()) + 1);
  s.update();                                   // numbered: its neighbours leave its number free
  //! [the whole method and a correction]
  std::size_t back = 0, before = 0;
  const std::vector<int>& now = s.face_labels();
  for(std::size_t f = 0; f < labels.size(); ++f)
    if(labels[f] == third.label)
    {
      ++before;
      back += now[f] == int(s.teeth().size()) ? 1 : 0;
    }
  std::printf("segment_teeth: %zu teeth; without the third tooth's seeds %zu; given back %zu teeth, %zu of its "
              "%zu faces\n", K, without, s.teeth().size(), back, before);
  failures += check(without + 1 == K && s.teeth().size() == K, "the correction drops the tooth and adds it back");
  failures += check(before > 0 && double(back) >= 0.9 * double(before), "the tooth given back has 90 % of its faces");
  failures += check(s.teeth().back().fdi == third.fdi, "the tooth given back has its number");
  return failures == 0 ? 0 : 1;
}

int main(int argc, char** argv)
{
  try
  {
    if(argc > 1)
    {
      DS::IO::Scan<Mesh> scan;
      DS::IO::read_scan(argv[1], scan);
      return run(scan.mesh);
    }
    return run(DS::make_synthetic_jaw(DS::parameters::number_of_faces(40000)).mesh);
  }
  catch(const DS::Error& e)
  {
    std::cerr << "stage_by_stage: " << e.what() << std::endl;
    return 2;
  }
}
