// A user's program: generates a jaw and segments it, linking the installed compiled library
// (CGAL::Dental_segmentation_compiled), so that this translation unit compiles in seconds.
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>

#include <iostream>

namespace DS = CGAL::Dental_segmentation;

int main()
{
  DS::Synthetic_jaw_options options;
  options.number_of_faces = 20000;
  const DS::Synthetic_jaw jaw = DS::make_synthetic_jaw(options);
  DS::Segmentation<DS::Synthetic_jaw::Mesh> s(jaw.mesh);
  std::vector<int> labels(jaw.mesh.number_of_faces());
  s.face_labels(CGAL::make_property_map(labels));
  std::size_t same = 0;
  for(std::size_t f = 0; f < labels.size(); ++f)
    same += labels[f] == jaw.face_labels[f] ? 1 : 0;
  std::cout << s.teeth().size() << " teeth, " << double(same) / double(labels.size()) << " of the faces as generated\n";
  return s.teeth().size() == jaw.teeth.size() && same > 0.97 * double(labels.size()) ? 0 : 1;
}
