// quick_start: the README's code example. Segments a scan (a generated upper jaw written to a file
// first, when no file is given), writes the labels on the file's own faces, and scores them when
// the file has labels of its own.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/evaluation.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include <iostream>
namespace DS = CGAL::Dental_segmentation;

int main(int argc, char** argv)
{
  std::string file = argc > 1 ? argv[1] : "upper.ply";
  if(argc <= 1) // no scan given: a generated one, with its true labels in the file
  {
    DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(DS::parameters::jaw(DS::Jaw::UPPER));
    DS::IO::write_labeled_PLY(file, DS::IO::triangle_soup_of_mesh(jaw.mesh), jaw.face_labels);
  }
  try
  {
    //! [segment a scan]
    DS::IO::Scan<CGAL::Surface_mesh<CGAL::Epick::Point_3> > scan; // the file's faces, a repaired mesh, maps
    DS::IO::read_scan(file, scan);                                   // PLY, STL, OBJ or OFF, in mm
    std::vector<int> labels(scan.mesh.number_of_faces());            // 0 = gingiva, 1..K = teeth
    auto s = DS::segment_teeth(scan.mesh, CGAL::make_property_map(labels));
    for(const DS::Segmented_tooth& t : s.teeth())
      std::cout << "tooth " << t.label << ": FDI " << t.fdi << ", " << t.area << " mm2, confidence " << t.confidence << "\n";
    const std::vector<int> on_file = scan.labels_on_input_faces(CGAL::make_property_map(labels));
    DS::IO::write_labeled_PLY("segmented.ply", scan.input, on_file);
    //! [segment a scan]
    if(scan.has_labels())
    {
      const DS::Segmentation_scores sc = DS::evaluate_segmentation(scan.input, scan.input.face_labels, on_file);
      std::cout << sc.found << " of " << sc.ground_truth_teeth << " teeth found, TSA " << sc.tsa_binary << "\n";
      return sc.tsa_binary >= 0.9 ? 0 : 1;
    }
  }
  catch(const DS::Error& e) // unreadable file, not a dental arch, ...
  {
    std::cerr << "quick_start: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
