// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_IO_TEETH3DS_JSON_H
#define CGAL_DENTAL_SEGMENTATION_IO_TEETH3DS_JSON_H

/// \file IO/teeth3ds_json.h
/// Reading and writing the per-vertex label files of Teeth3DS / 3DTeethSeg22 (needs nlohmann-json,
/// Debian `nlohmann-json3-dev`).

#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {
namespace IO {

/*!
  \ingroup PkgDentalSegmentationIO
  \brief The content of a Teeth3DS label file:
  `{"id_patient": ..., "jaw": "upper"|"lower", "labels": [...], "instances": [...]}`.

  `labels` and `instances` have one entry per vertex of the scan, in the vertex order of its OBJ
  file: `labels` the FDI number of the tooth (0 = gingiva), `instances` a tooth instance id (0 =
  gingiva).
*/
struct Teeth3DS_labels
{
  std::string id_patient;      ///< the patient's id
  std::string jaw;             ///< "upper" or "lower"
  std::vector<int> labels;     ///< per vertex: FDI number, 0 = gingiva
  std::vector<int> instances;  ///< per vertex: instance id, 0 = gingiva
};

/*!
  \ingroup PkgDentalSegmentationIO
  \brief reads a Teeth3DS label file.
  \throws Input_error when the file cannot be opened or parsed, when `labels` is missing, or when
  `instances` does not have the length of `labels`.
*/
inline Teeth3DS_labels read_teeth3ds_json(const std::string& filename)
{
  std::ifstream is(filename);
  if(!is)
    throw Input_error(filename + ": cannot open the file");
  nlohmann::json j;
  try
  {
    is >> j;
  }
  catch(const std::exception& e)
  {
    throw Input_error(filename + ": not valid JSON (" + e.what() + ")");
  }
  Teeth3DS_labels out;
  try
  {
    if(!j.is_object() || !j.contains("labels") || !j["labels"].is_array())
      throw Input_error(filename + ": no \"labels\" array (not a Teeth3DS label file)");
    if(j.contains("id_patient"))
      out.id_patient = j["id_patient"].is_string() ? j["id_patient"].get<std::string>() : j["id_patient"].dump();
    if(j.contains("jaw") && j["jaw"].is_string())
      out.jaw = j["jaw"].get<std::string>();
    out.labels = j["labels"].get<std::vector<int> >();
    if(j.contains("instances") && j["instances"].is_array())
      out.instances = j["instances"].get<std::vector<int> >();
  }
  catch(const Input_error&)
  {
    throw;
  }
  catch(const std::exception& e)
  {
    throw Input_error(filename + ": unexpected content (" + e.what() + ")");
  }
  if(!out.instances.empty() && out.instances.size() != out.labels.size())
    throw Input_error(filename + ": \"instances\" has " + std::to_string(out.instances.size()) +
                      " entries but \"labels\" has " + std::to_string(out.labels.size()));
  return out;
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief writes a Teeth3DS label file.
  \throws Input_error when the file cannot be written.
*/
inline void write_teeth3ds_json(const std::string& filename, const Teeth3DS_labels& data)
{
  nlohmann::json j;
  j["id_patient"] = data.id_patient;
  j["jaw"] = data.jaw;
  j["labels"] = data.labels;
  j["instances"] = data.instances;
  std::ofstream os(filename);
  if(!os)
    throw Input_error(filename + ": cannot open the file for writing");
  os << j.dump() << "\n";
  if(!os)
    throw Input_error(filename + ": writing failed");
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief per-vertex Teeth3DS labels from per-face labels.

  Each vertex takes the label of `vertex_labels_from_face_labels()`; `fdi_of_label[k]` is the FDI
  number of label `k` (index 0, the gingiva, is ignored). A label without an FDI number gets 0 in
  `labels` but keeps its instance.
*/
inline Teeth3DS_labels
teeth3ds_labels_from_face_labels(std::size_t number_of_points,
                                 const std::vector<std::array<std::size_t, 3> >& triangles,
                                 const std::vector<int>& face_labels, const std::vector<int>& fdi_of_label,
                                 const std::string& id_patient, const std::string& jaw)
{
  Teeth3DS_labels out;
  out.id_patient = id_patient;
  out.jaw = jaw;
  out.instances = vertex_labels_from_face_labels(number_of_points, triangles, face_labels);
  out.labels.resize(out.instances.size(), 0);
  for(std::size_t v = 0; v < out.instances.size(); ++v)
  {
    const int l = out.instances[v];
    out.labels[v] = (l > 0 && static_cast<std::size_t>(l) < fdi_of_label.size()) ? fdi_of_label[l] : 0;
  }
  return out;
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief per-face labels from per-vertex ones: the label of at least two of the face's three
  vertices, else the smallest non-zero one.
*/
inline std::vector<int> face_labels_from_vertex_labels(const std::vector<std::array<std::size_t, 3> >& triangles,
                                                       const std::vector<int>& vertex_labels)
{
  std::vector<int> out(triangles.size(), 0);
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    int l[3];
    for(int k = 0; k < 3; ++k)
    {
      if(triangles[f][k] >= vertex_labels.size())
        throw Parameter_error("face_labels_from_vertex_labels(): a face refers to a vertex without label");
      l[k] = vertex_labels[triangles[f][k]];
    }
    if(l[0] == l[1] || l[0] == l[2])
      out[f] = l[0];
    else if(l[1] == l[2])
      out[f] = l[1];
    else
    {
      int best = 0;
      for(int k = 0; k < 3; ++k)
        if(l[k] != 0 && (best == 0 || l[k] < best))
          best = l[k];
      out[f] = best;
    }
  }
  return out;
}

} // namespace IO
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_IO_TEETH3DS_JSON_H
