// Helpers of the example executables: curves and points drawn into a copy of a scan as thin tubes
// and small balls with their own vertex colours, so that one PLY file shows them over the surface
// in any viewer (f3d included, which shows one file at a time). Used by detect_teeth --arch-view
// and segment_teeth --isolines / --isoloops.
#ifndef DENTAL_SEGMENTATION_EXAMPLES_FIGURE_OVERLAY_H
#define DENTAL_SEGMENTATION_EXAMPLES_FIGURE_OVERLAY_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <vector>

typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Overlay_mesh;

// a copy of a surface mesh with a vertex colour, to which tubes and balls are added
class Figure_overlay
{
public:
  typedef CGAL::Epick::Point_3 Point;
  typedef CGAL::Epick::Vector_3 Vector;

  explicit Figure_overlay(const Overlay_mesh& surface, CGAL::IO::Color surface_colour = CGAL::IO::Color(200, 200, 200))
    : m_mesh(surface)
  {
    m_colour = m_mesh.add_property_map<Overlay_mesh::Vertex_index, CGAL::IO::Color>("v:color", surface_colour).first;
  }

  Overlay_mesh& mesh() { return m_mesh; }
  void set_colour(Overlay_mesh::Vertex_index v, CGAL::IO::Color c) { m_colour[v] = c; }

  // a hexagonal prism of radius r from p to q
  void add_tube(const Point& p, const Point& q, double r, CGAL::IO::Color c)
  {
    const Vector d = q - p;
    const double l = std::sqrt(d.squared_length());
    if(!(l > 1e-12))
      return;
    const Vector a = d / l;
    const Vector h = std::abs(a.x()) < 0.9 ? Vector(1, 0, 0) : Vector(0, 1, 0);
    Vector u = CGAL::cross_product(a, h);
    u = u / std::sqrt(u.squared_length());
    const Vector w = CGAL::cross_product(a, u);
    std::array<Overlay_mesh::Vertex_index, 12> v;
    for(int k = 0; k < 6; ++k)
    {
      const double t = k * CGAL_PI / 3.;
      const Vector o = r * (std::cos(t) * u + std::sin(t) * w);
      v[k] = vertex(p + o, c);
      v[k + 6] = vertex(q + o, c);
    }
    for(int k = 0; k < 6; ++k)
    {
      const int n = (k + 1) % 6;
      m_mesh.add_face(v[k], v[n], v[n + 6]);
      m_mesh.add_face(v[k], v[n + 6], v[k + 6]);
    }
  }

  // tubes along a polyline, closed or not
  void add_polyline(const std::vector<Point>& points, double r, CGAL::IO::Color c, bool closed)
  {
    for(std::size_t i = 0; i + 1 < points.size(); ++i)
      add_tube(points[i], points[i + 1], r, c);
    if(closed && points.size() > 2)
      add_tube(points.back(), points.front(), r, c);
  }

  // an octahedron subdivided once and pushed onto the sphere of radius r around p
  void add_ball(const Point& p, double r, CGAL::IO::Color c)
  {
    const std::array<Vector, 6> axis = {{Vector(1, 0, 0), Vector(-1, 0, 0), Vector(0, 1, 0), Vector(0, -1, 0),
                                         Vector(0, 0, 1), Vector(0, 0, -1)}};
    const int octants[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    auto on_sphere = [&](const Vector& d) { return vertex(p + r * d / std::sqrt(d.squared_length()), c); };
    for(const auto& o : octants)
    {
      const Vector a = axis[o[0]], b = axis[o[1]], e = axis[o[2]];
      const auto va = on_sphere(a), vb = on_sphere(b), ve = on_sphere(e);
      const auto ab = on_sphere(a + b), be = on_sphere(b + e), ea = on_sphere(e + a);
      m_mesh.add_face(va, ab, ea);
      m_mesh.add_face(ab, vb, be);
      m_mesh.add_face(ea, be, ve);
      m_mesh.add_face(ab, be, ea);
    }
  }

  // the level lines {field = level} of a piecewise linear field on a triangle mesh (one value per
  // vertex, by index), as one tube per crossed triangle, lifted by `lift` along each face's normal
  template <typename Mesh>
  void add_level_lines(const Mesh& surface, const std::vector<double>& field, const std::vector<double>& levels,
                       double r, CGAL::IO::Color c, double lift)
  {
    for(auto f : faces(surface))
    {
      std::array<Point, 3> p;
      std::array<double, 3> x;
      int k = 0;
      for(auto v : CGAL::vertices_around_face(halfedge(f, surface), surface))
      {
        p[k] = surface.point(v);
        x[k] = field[std::size_t(v)];
        ++k;
      }
      Vector n = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
      const double nl = std::sqrt(n.squared_length());
      if(!(nl > 0))
        continue;
      n = n * (lift / nl);
      for(double level : levels)
      {
        std::vector<Point> ends;
        for(int i = 0; i < 3; ++i)
        {
          const int j = (i + 1) % 3;
          if((x[i] < level) != (x[j] < level))
            ends.push_back(p[i] + ((level - x[i]) / (x[j] - x[i])) * (p[j] - p[i]));
        }
        if(ends.size() == 2)
          add_tube(ends[0] + n, ends[1] + n, r, c);
      }
    }
  }

  // the edges between faces of different labels (one label per face, by index), as tubes
  template <typename Mesh>
  void add_label_boundaries(const Mesh& surface, const std::vector<int>& face_label, double r, CGAL::IO::Color c,
                            double lift)
  {
    for(auto e : edges(surface))
    {
      const auto h = halfedge(e, surface);
      const auto f = face(h, surface), g = face(opposite(h, surface), surface);
      if(f == Mesh::null_face() || g == Mesh::null_face() || face_label[std::size_t(f)] == face_label[std::size_t(g)])
        continue;
      const Point& a = surface.point(source(h, surface));
      const Point& b = surface.point(target(h, surface));
      const Point o = surface.point(target(next(h, surface), surface));
      const Point q = surface.point(target(next(opposite(h, surface), surface), surface));
      Vector n = CGAL::cross_product(b - a, o - a) + CGAL::cross_product(a - b, q - b);
      const double nl = std::sqrt(n.squared_length());
      n = nl > 0 ? n * (lift / nl) : Vector(0, 0, 0);
      add_tube(a + n, b + n, r, c);
    }
  }

private:
  Overlay_mesh::Vertex_index vertex(const Point& p, CGAL::IO::Color c)
  {
    const auto v = m_mesh.add_vertex(p);
    m_colour[v] = c;
    return v;
  }

  Overlay_mesh m_mesh;
  Overlay_mesh::Property_map<Overlay_mesh::Vertex_index, CGAL::IO::Color> m_colour;
};

#endif
