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

#include <algorithm>
#include <array>
#include <charconv>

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
  /// further keys written at the top level (`write_teeth3ds_json()`; readers of the format ignore
  /// them), e.g. `segment_teeth`'s `"review"`; not read back
  nlohmann::json extra = nlohmann::json::object();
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

namespace internal {

// `[1,2,3]`
inline std::string json_int_array(const std::vector<int>& values)
{
  std::string out(values.size() * 12 + 2, ' ');
  char* at = &out[0];
  *at++ = '[';
  for(std::size_t i = 0; i < values.size(); ++i)
  {
    if(i > 0)
      *at++ = ',';
    at = std::to_chars(at, &out[0] + out.size(), values[i]).ptr;
  }
  *at++ = ']';
  out.resize(std::size_t(at - &out[0]));
  return out;
}

} // namespace internal

/*!
  \ingroup PkgDentalSegmentationIO
  \brief the text of a Teeth3DS label file: the four keys in alphabetical order, then those of
  `data.extra` (but the four), without spaces, and a newline. `write_teeth3ds_json()` writes it.
*/
inline std::string teeth3ds_json_text(const Teeth3DS_labels& data)
{
  // the text of what nlohmann::json would dump, written directly (a json value per label is
  // ten times as slow for a scan's 50k labels)
  std::string text = "{\"id_patient\":" + nlohmann::json(data.id_patient).dump() +
                     ",\"instances\":" + internal::json_int_array(data.instances) +
                     ",\"jaw\":" + nlohmann::json(data.jaw).dump() +
                     ",\"labels\":" + internal::json_int_array(data.labels);
  if(data.extra.is_object())
    for(auto it = data.extra.begin(); it != data.extra.end(); ++it)
      if(it.key() != "id_patient" && it.key() != "instances" && it.key() != "jaw" && it.key() != "labels")
        text += "," + nlohmann::json(it.key()).dump() + ":" + it.value().dump();
  text += "}\n";
  return text;
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief writes a Teeth3DS label file (`teeth3ds_json_text()`), whole or not at all.
  \throws Input_error when the file cannot be written.
*/
inline void write_teeth3ds_json(const std::string& filename, const Teeth3DS_labels& data)
{
  internal::write_whole_file(filename, teeth3ds_json_text(data));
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
  \brief the FDI number of each tooth label of a segmentation (index 0, the gingiva, is 0; so is
  a tooth added by a correction). `Segmentation`: `CGAL::Dental_segmentation::Segmentation` of any
  mesh (or a type with its `teeth()`).
*/
template <typename Segmentation>
std::vector<int> fdi_of_labels(const Segmentation& s)
{
  std::size_t size = 1;
  for(const auto& tooth : s.teeth())
    size = std::max(size, static_cast<std::size_t>(tooth.label) + 1);
  std::vector<int> fdi(size, 0);
  for(const auto& tooth : s.teeth())
    fdi[static_cast<std::size_t>(tooth.label)] = tooth.fdi;
  return fdi;
}

/*!
  \ingroup PkgDentalSegmentationIO
  \brief the Teeth3DS labels of a segmentation, as `segment_teeth --json` and the Python binding's
  `teeth3ds_json()` write them: per vertex of the scan as read (`number_of_points` points,
  `triangles`, and `face_labels`, the segmentation's label of each of those triangles), the FDI
  numbers of `fdi_of_labels()`, the jaw that step 2 chose, and in `extra["review"]` what the check
  against the arch model changed (`Tooth_review`: `split`, `merged`, `to_gingiva`, `new_teeth`
  and `changes`, in words).
*/
template <typename Segmentation>
Teeth3DS_labels teeth3ds_labels_of_segmentation(const Segmentation& s, std::size_t number_of_points,
                                                const std::vector<std::array<std::size_t, 3> >& triangles,
                                                const std::vector<int>& face_labels,
                                                const std::string& id_patient = std::string())
{
  Teeth3DS_labels out = teeth3ds_labels_from_face_labels(number_of_points, triangles, face_labels, fdi_of_labels(s),
                                                         id_patient, to_string(s.detection().arch.jaw));
  const auto& review = s.review();
  out.extra["review"] = {{"split", review.splits}, {"merged", review.merges}, {"to_gingiva", review.to_gingiva},
                         {"new_teeth", review.new_teeth}, {"changes", review.changes}};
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


/*!
  \ingroup PkgDentalSegmentationIO
  \brief A Teeth3DS scan: the mesh of its OBJ file with per-face labels from its JSON file.
*/
struct Teeth3DS_scan
{
  /// the OBJ file's soup; `face_labels` are dense tooth labels 1..K (0 = gingiva) made from the
  /// JSON's `instances` (or from its `labels` when it has no instances)
  Triangle_soup soup;
  Teeth3DS_labels labels;        ///< the JSON file's content
  /// `fdi_of_label[k]` is the FDI number of label `k` (the most frequent one on its vertices)
  std::vector<int> fdi_of_label;
};

/*!
  \ingroup PkgDentalSegmentationIO
  \brief reads a Teeth3DS scan: `obj_file` (its vertex order is the JSON's) and `json_file`.

  Faces take the label that at least two of their vertices have (see
  `face_labels_from_vertex_labels()`).

  \throws Input_error as `read_triangle_soup()` and `read_teeth3ds_json()`, and when the JSON
  does not have one label per vertex of the OBJ file.
*/
inline Teeth3DS_scan read_teeth3ds_scan(const std::string& obj_file, const std::string& json_file)
{
  Teeth3DS_scan scan;
  scan.soup = read_triangle_soup(obj_file);
  scan.labels = read_teeth3ds_json(json_file);
  if(scan.labels.labels.size() != scan.soup.points.size())
    throw Input_error(json_file + ": " + std::to_string(scan.labels.labels.size()) + " vertex labels, but " +
                      obj_file + " has " + std::to_string(scan.soup.points.size()) + " vertices");
  const std::vector<int>& ids = scan.labels.instances.empty() ? scan.labels.labels : scan.labels.instances;
  // dense labels 1..K in increasing id order
  std::map<int, int> dense;
  for(int id : ids)
    if(id != 0)
      dense.emplace(id, 0);
  int k = 0;
  for(auto& kv : dense)
    kv.second = ++k;
  std::vector<int> vertex_labels(ids.size(), 0);
  std::vector<std::map<int, std::size_t> > fdi_votes(dense.size() + 1);
  for(std::size_t v = 0; v < ids.size(); ++v)
    if(ids[v] != 0)
    {
      vertex_labels[v] = dense[ids[v]];
      ++fdi_votes[static_cast<std::size_t>(vertex_labels[v])][scan.labels.labels[v]];
    }
  scan.fdi_of_label.assign(dense.size() + 1, 0);
  for(std::size_t l = 1; l < fdi_votes.size(); ++l)
  {
    std::size_t best = 0;
    for(const auto& kv : fdi_votes[l])
      if(kv.second > best)
      {
        best = kv.second;
        scan.fdi_of_label[l] = kv.first;
      }
  }
  scan.soup.face_labels = face_labels_from_vertex_labels(scan.soup.triangles, vertex_labels);
  return scan;
}

} // namespace IO
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_IO_TEETH3DS_JSON_H
