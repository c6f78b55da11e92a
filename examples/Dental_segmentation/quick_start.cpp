// quick_start: the README's code example. Generates an upper jaw with known labels, writes it,
// reads it back as a scan (repaired mesh + map to the file's faces) and scores the labels.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <iostream>
namespace DS = CGAL::Dental_segmentation;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : "upper.ply";
  DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(
      DS::parameters::jaw(DS::Jaw::UPPER, DS::parameters::number_of_faces(20000)));
  DS::IO::write_labeled_PLY(file, DS::IO::triangle_soup_of_mesh(jaw.mesh), jaw.face_labels);

  DS::IO::Scan<DS::Synthetic_jaw::Mesh> scan; // the file's soup, a repaired mesh, face maps
  DS::IO::read_scan(file, scan);
  DS::Segmentation_scores s = DS::evaluate_segmentation(scan.input, scan.input.face_labels, jaw.face_labels);
  std::cout << scan.mesh.number_of_faces() << " faces, " << s.found << " of " << s.ground_truth_teeth
            << " teeth found, TSA " << s.tsa_binary << std::endl;
  return s.tsa_binary == 1. ? 0 : 1;
}
