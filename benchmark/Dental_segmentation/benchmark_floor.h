// The benchmarks' floor: a plain read of a binary PLY into arrays, and one Eigen SimplicialLDLT
// analyse + factorise + solve of the plain cotangent Laplacian plus the identity, on the same mesh.
#ifndef DENTAL_SEGMENTATION_BENCHMARK_FLOOR_H
#define DENTAL_SEGMENTATION_BENCHMARK_FLOOR_H

#include <CGAL/Dental_segmentation/Cotangent_weights.h>

#include <Eigen/SparseCholesky>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace benchmark_floor {

inline double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// a plain read of a little-endian binary PLY into arrays of points and triangles, no check and no
// repair: the file's bytes, the header parsed for the properties' sizes, the body decoded; false
// for another kind of file (then the floor has no read part)
inline bool plain_read(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if(!std::getline(in, line) || line.rfind("ply", 0) != 0)
    return false;
  struct Prop
  {
    std::size_t size = 0, count_size = 0; // count_size > 0: a list
    bool is_float = false;
  };
  auto size_of = [](const std::string& t) -> std::size_t {
    if(t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if(t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if(t == "double" || t == "float64") return 8;
    return 4;
  };
  std::vector<std::pair<std::size_t, std::vector<Prop> > > elements; // count, properties
  bool binary_le = false;
  while(std::getline(in, line) && line.rfind("end_header", 0) != 0)
  {
    std::istringstream w(line);
    std::string k;
    w >> k;
    if(k == "format")
    {
      std::string f;
      w >> f;
      binary_le = f == "binary_little_endian";
    }
    else if(k == "element")
    {
      std::string name;
      std::size_t n = 0;
      w >> name >> n;
      elements.push_back({n, {}});
    }
    else if(k == "property" && !elements.empty())
    {
      std::string t;
      w >> t;
      Prop p;
      if(t == "list")
      {
        std::string c, i;
        w >> c >> i;
        p.count_size = size_of(c);
        p.size = size_of(i);
      }
      else
      {
        p.size = size_of(t);
        p.is_float = t == "float" || t == "float32" || t == "double" || t == "float64";
      }
      elements.back().second.push_back(p);
    }
  }
  if(!binary_le || elements.size() < 2)
    return false;
  std::vector<char> body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::int64_t, 3> > triangles;
  std::size_t at = 0;
  for(std::size_t e = 0; e < elements.size() && e < 2; ++e)
    for(std::size_t j = 0; j < elements[e].first; ++j)
    {
      std::array<double, 3> p{{0, 0, 0}};
      std::array<std::int64_t, 3> t{{0, 0, 0}};
      std::size_t coordinate = 0;
      for(const Prop& q : elements[e].second)
      {
        if(at + q.size + q.count_size > body.size())
          return false;
        if(q.count_size > 0)
        {
          unsigned char n = 0;
          std::memcpy(&n, body.data() + at, 1);
          at += q.count_size;
          for(std::size_t k = 0; k < n; ++k, at += q.size)
          {
            std::int32_t v = 0;
            std::memcpy(&v, body.data() + at, std::min<std::size_t>(4, q.size));
            if(k < 3)
              t[k] = v;
          }
          continue;
        }
        if(q.is_float && coordinate < 3)
        {
          if(q.size == 4)
          {
            float f;
            std::memcpy(&f, body.data() + at, 4);
            p[coordinate++] = f;
          }
          else
            std::memcpy(&p[coordinate++], body.data() + at, 8);
        }
        at += q.size;
      }
      if(e == 0)
        points.push_back(p);
      else
        triangles.push_back(t);
    }
  return !points.empty() && !triangles.empty();
}

// the floor: SimplicialLDLT of (plain cotangent Laplacian + I), analyse + factorise + solve
template <typename Mesh>
inline double floor_time(const Mesh& m)
{
  const std::vector<double> w = CGAL::Dental_segmentation::Cotangent_weights().edge_weights(m, m.points());
  std::vector<Eigen::Triplet<double> > t;
  std::vector<double> d(m.number_of_vertices(), 1.);
  std::size_t k = 0;
  for(auto e : edges(m))
  {
    const int i = int(source(halfedge(e, m), m)), j = int(target(halfedge(e, m), m));
    t.emplace_back(i, j, -w[k]);
    t.emplace_back(j, i, -w[k]);
    d[std::size_t(i)] += w[k];
    d[std::size_t(j)] += w[k];
    ++k;
  }
  for(std::size_t i = 0; i < d.size(); ++i)
    t.emplace_back(int(i), int(i), d[i]);
  Eigen::SparseMatrix<double> A(int(d.size()), int(d.size()));
  A.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  const double t0 = now();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver;
  solver.compute(A);
  Eigen::VectorXd x = solver.solve(b);
  const double t1 = now();
  if(solver.info() != Eigen::Success || !std::isfinite(x[0]))
    std::cerr << "floor: factorisation failed\n";
  return t1 - t0;
}

} // namespace benchmark_floor

#endif
