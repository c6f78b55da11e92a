// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_MESHES_CORE_IMPL_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_MESHES_CORE_IMPL_H

#include <CGAL/Dental_segmentation/internal/tooth_meshes_core.h>
#include <CGAL/Dental_segmentation/Error.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <iterator>

namespace CGAL {
namespace Dental_segmentation {
namespace internal {

CGAL_DENTAL_SEGMENTATION_DECL std::vector<Tooth_mesh>
tooth_meshes_core(const IO::Triangle_soup& soup, const std::vector<int>& labels, bool fair)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef Tooth_mesh::Mesh Mesh;
  if(labels.size() != soup.triangles.size())
    throw Parameter_error("extract_tooth_meshes(): one label per face is needed");
  int top = 0;
  for(int l : labels)
    top = (std::max)(top, l);
  std::vector<Tooth_mesh> teeth;
  for(int label = 1; label <= top; ++label)
  {
    // the tooth's faces as a soup of their own, made a valid oriented 2-manifold
    IO::Triangle_soup part;
    std::vector<std::size_t> index(soup.points.size(), std::size_t(-1));
    for(std::size_t f = 0; f < labels.size(); ++f)
    {
      if(labels[f] != label)
        continue;
      std::array<std::size_t, 3> t;
      for(int k = 0; k < 3; ++k)
      {
        const std::size_t v = soup.triangles[f][std::size_t(k)];
        if(index[v] == std::size_t(-1))
        {
          index[v] = part.points.size();
          part.points.push_back(soup.points[v]);
        }
        t[std::size_t(k)] = index[v];
      }
      part.triangles.push_back(t);
    }
    if(part.triangles.empty())
      continue;
    const IO::Repaired_soup repaired = IO::repair_triangle_soup(part);
    Tooth_mesh tooth;
    tooth.label = label;
    std::vector<CGAL::Epick::Point_3> points;
    std::vector<std::vector<std::size_t> > polygons;
    IO::internal::to_polygon_soup(repaired.points, repaired.triangles, points, polygons);
    if(polygons.empty())
      continue;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, tooth.mesh);
    const std::size_t all = tooth.mesh.number_of_faces();
    PMP::keep_largest_connected_components(tooth.mesh, 1);
    tooth.mesh.collect_garbage();
    tooth.scan_faces = tooth.mesh.number_of_faces();
    tooth.dropped_faces = all - tooth.scan_faces;
    // close every border cycle, the largest (the tooth's boundary) included
    std::vector<Mesh::Halfedge_index> cycles;
    PMP::extract_boundary_cycles(tooth.mesh, std::back_inserter(cycles));
    tooth.holes = cycles.size();
    for(Mesh::Halfedge_index h : cycles)
    {
      if(!tooth.mesh.is_border(h))
        continue; // already closed by an earlier patch (cannot happen for disjoint cycles)
      std::vector<Mesh::Face_index> patch;
      std::vector<Mesh::Vertex_index> inside;
      if(fair)
      {
        const bool faired = std::get<0>(
            PMP::triangulate_refine_and_fair_hole(tooth.mesh, h, std::back_inserter(patch), std::back_inserter(inside)));
        tooth.faired_holes += faired ? 1 : 0;
      }
      else
        PMP::triangulate_and_refine_hole(tooth.mesh, h, std::back_inserter(patch), std::back_inserter(inside));
    }
    tooth.closed = CGAL::is_closed(tooth.mesh);
    tooth.volume = tooth.closed ? std::abs(PMP::volume(tooth.mesh)) : 0.;
    teeth.push_back(std::move(tooth));
  }
  return teeth;
}

} // namespace internal

namespace IO {

CGAL_DENTAL_SEGMENTATION_DECL std::vector<std::string>
write_tooth_meshes(const std::string& folder, const std::vector<Tooth_mesh>& teeth, const std::vector<int>& fdi_of_label,
                   const std::string& comment)
{
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(folder, error);
  if(error)
    throw Error(folder + ": cannot create the folder (" + error.message() + ")");
  std::vector<std::string> files;
  for(const Tooth_mesh& t : teeth)
  {
    const int fdi = t.label > 0 && std::size_t(t.label) < fdi_of_label.size() ? fdi_of_label[std::size_t(t.label)] : 0;
    const std::string name = fdi > 0 ? "tooth_" + std::to_string(fdi) : "tooth_label" + std::to_string(t.label);
    const std::string file = (fs::path(folder) / (name + ".ply")).string();
    const std::string part = file + ".part";
    bool written = false;
    {
      std::ofstream out(part, std::ios::binary);
      CGAL::IO::set_binary_mode(out);
      written = out && CGAL::IO::write_PLY(out, t.mesh,
                                           comment + (comment.empty() ? "" : ": ") + "tooth " + std::to_string(t.label) +
                                               (fdi > 0 ? " (FDI " + std::to_string(fdi) + ")" : "")) &&
                out.flush();
    }
    if(!written)
    {
      fs::remove(part, error);
      throw Error(file + ": cannot write");
    }
    fs::rename(part, file, error);
    if(error)
    {
      const std::string why = error.message();
      fs::remove(part, error);
      throw Error(file + ": cannot write (" + why + ")");
    }
    files.push_back(file);
  }
  return files;
}

} // namespace IO
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_TOOTH_MESHES_CORE_IMPL_H
