// harmonic_field_with_own_seeds: solves Liao et al.'s field on a generated jaw with seeds of your
// own (here: the generator's feature points, odd teeth 1, even teeth 0, the scan boundary 0.5),
// then changes the seed values and updates without re-factoring. Writes the field as vertex
// colours (blue 0, white 0.5, red 1) to a PLY file.
//
//   harmonic_field_with_own_seeds [OUT.ply] [--plain]   (--plain: cotangent weights, no concavity factor)
#include <CGAL/Dental_segmentation/Cotangent_weights.h>
#include <CGAL/Dental_segmentation/Harmonic_field.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;

template <typename Weights>
int run(const DS::Synthetic_jaw& jaw, const Weights& weights, const std::string& out)
{
  const Mesh& m = jaw.mesh;
  DS::Harmonic_field<Mesh, Weights> field(m, weights);
  // seeds: vertices within 1 mm of a tooth's feature points; the scan's boundary at 0.5
  for(auto v : vertices(m))
  {
    if(is_border(v, m))
      field.add_constraint(v, 0.5);
    for(const auto& t : jaw.teeth)
      for(const auto& p : t.feature_points)
        if(CGAL::squared_distance(m.point(v), p) < 1.0)
          field.add_constraint(v, t.label % 2);
  }
  std::vector<double> storage(m.number_of_vertices(), 0.);
  auto values = CGAL::make_property_map(storage); // indexed by Surface_mesh vertex index
  auto t0 = std::chrono::steady_clock::now();
  field.update(values); // precompute (factor) + solve
  auto t1 = std::chrono::steady_clock::now();
  std::cout << field.number_of_constraints() << " seeds, factor + solve "
            << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms";
  // swap the values of odd and even teeth: same seeds, new values, no new factorisation
  for(auto v : vertices(m))
    for(const auto& t : jaw.teeth)
      for(const auto& p : t.feature_points)
        if(CGAL::squared_distance(m.point(v), p) < 1.0)
          field.add_constraint(v, 1 - t.label % 2);
  t0 = std::chrono::steady_clock::now();
  field.update(values);
  t1 = std::chrono::steady_clock::now();
  std::cout << ", update " << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms, "
            << field.number_of_factorizations() << " factorisation(s)" << std::endl;

  std::ofstream os(out);
  if(!os)
  {
    std::cerr << "harmonic_field_with_own_seeds: " << out << ": cannot write" << std::endl;
    return 2;
  }
  os << "ply\nformat ascii 1.0\nelement vertex " << m.number_of_vertices()
     << "\nproperty double x\nproperty double y\nproperty double z\nproperty float field\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face "
     << m.number_of_faces() << "\nproperty list uchar int vertex_indices\nend_header\n";
  os.precision(10);
  for(auto v : vertices(m))
  {
    const double f = std::min(1., std::max(0., values[v]));
    const int r = int(255 * std::min(1., 2 * f)), b = int(255 * std::min(1., 2 * (1 - f)));
    const int g = int(255 * (1 - std::abs(2 * f - 1)));
    os << m.point(v) << " " << values[v] << " " << r << " " << g << " " << b << "\n";
  }
  for(auto f : faces(m))
  {
    os << "3";
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
      os << " " << std::size_t(v);
    os << "\n";
  }
  std::cout << "wrote " << out << std::endl;
  return 0;
}

int main(int argc, char** argv)
{
  std::string out = "harmonic_field.ply";
  bool plain = false;
  for(int i = 1; i < argc; ++i)
    if(std::strcmp(argv[i], "--plain") == 0)
      plain = true;
    else
      out = argv[i];
  try
  {
    const DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(DS::parameters::number_of_faces(60000));
    return plain ? run(jaw, DS::Cotangent_weights(), out) : run(jaw, DS::make_concavity_aware_cotangent_weights(), out);
  }
  catch(const DS::Error& e)
  {
    std::cerr << "harmonic_field_with_own_seeds: " << e.what() << std::endl;
    return 1;
  }
}
