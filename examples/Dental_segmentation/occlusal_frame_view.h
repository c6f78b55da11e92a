// Helpers of the example executables: a mesh moved into the occlusal frame (z up, the occlusal
// direction), for files that are easy to view and compare.
#ifndef DENTAL_SEGMENTATION_EXAMPLES_OCCLUSAL_FRAME_VIEW_H
#define DENTAL_SEGMENTATION_EXAMPLES_OCCLUSAL_FRAME_VIEW_H

#include <CGAL/Dental_segmentation/dental_arch.h>
#include <CGAL/Dental_segmentation/occlusal_frame.h>

#include <CGAL/boost/graph/iterator.h>

// moves the points of `mesh` to the frame with origin `o` and orthonormal axes x, y, z
template <typename Mesh>
void move_to_frame(Mesh& mesh, const CGAL::Epick::Point_3& o, const CGAL::Epick::Vector_3& x,
                   const CGAL::Epick::Vector_3& y, const CGAL::Epick::Vector_3& z)
{
  for(auto v : vertices(mesh))
  {
    const auto p = mesh.point(v) - o;
    mesh.point(v) = CGAL::Epick::Point_3(p * x, p * y, p * z);
  }
}

// z up, x along the frame's first axis, the origin on the occlusal plane
template <typename Mesh>
void move_to_occlusal_frame(Mesh& mesh, const CGAL::Dental_segmentation::Occlusal_frame& f)
{
  move_to_frame(mesh, f.origin, f.first_axis, CGAL::cross_product(f.up, f.first_axis), f.up);
}

// z up, y anterior, the origin on the arch's midline
template <typename Mesh>
void move_to_arch_frame(Mesh& mesh, const CGAL::Dental_segmentation::Occlusal_frame& f,
                        const CGAL::Dental_segmentation::Dental_arch& arch)
{
  move_to_frame(mesh, arch.midline_point, CGAL::cross_product(arch.anterior, f.up), arch.anterior, f.up);
}

#endif
