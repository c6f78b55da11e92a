// A user's program: scores a labelling of a two-triangle mesh with the header-only package.
#include <CGAL/Dental_segmentation/evaluation.h>
#include <iostream>

int main()
{
  CGAL::Dental_segmentation::IO::Triangle_soup soup;
  soup.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}};
  soup.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  const auto s = CGAL::Dental_segmentation::evaluate_segmentation(soup, {1, 0}, {1, 0});
  std::cout << "TSA " << s.tsa_binary << ", found " << s.found << std::endl;
  return (s.tsa_binary == 1. && s.found == 1) ? 0 : 1;
}
