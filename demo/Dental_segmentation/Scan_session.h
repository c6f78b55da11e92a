// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The demo's model: one scan, its segmentation and its corrections, with no Qt and no CGAL in
// this header, so that the Qt translation units compile in seconds; Scan_session.cpp is the one
// translation unit that includes the package (and links its compiled library).
#ifndef DENTAL_SEGMENTATION_DEMO_SCAN_SESSION_H
#define DENTAL_SEGMENTATION_DEMO_SCAN_SESSION_H

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace Dental_segmentation_demo {

typedef std::array<double, 3> Point;

/// thrown by `Scan_session::segment()` and `replay()` when their progress callback asked to stop
struct Cancelled : std::runtime_error
{
  Cancelled() : std::runtime_error("cancelled") {}
};

/// one tooth as the demo lists and draws it
struct Tooth_info
{
  int label = 0;             // 1..K: in arch order, but for teeth added by corrections (after them)
  int fdi = 0;               // 0 for a tooth added by a correction that the library could not number
  /// for a tooth added by a correction: the FDI number of the gap it fills, when its two nearest
  /// numbered teeth are of the same jaw and leave exactly one free number between them; else 0
  int proposed_fdi = 0;
  std::string tooth_class;   // "molar", "premolar", "canine", "incisor"
  double area = 0;           // mm²
  double confidence = 0;     // in [0, 1]
  bool from_seeds = false;   // no valid isoloop: the tooth is its seed patch
  Point anchor{};            // where its number is drawn: the top of its region, a little above
};

/// one correction, as the user gave it (points on the surface, labels of the result it was given on)
struct Correction
{
  enum Kind { GINGIVA, TOOTH, NEW_TOOTH, REMOVE_TOOTH, MERGE, NUMBER };
  Kind kind = GINGIVA;
  int label = 0;              // TOOTH, REMOVE_TOOTH, NUMBER: the tooth; MERGE: the tooth that stays
  int other = 0;              // MERGE: the tooth merged into `label`
  int fdi = 0;                // NUMBER: the tooth's FDI number (Segmentation::set_fdi_number())
  std::vector<Point> points;  // a click (one point) or a stroke (several); unused by REMOVE_TOOTH, MERGE
  std::string describe() const;
};

/// what a ray from the eye hit
struct Pick
{
  bool hit = false;
  Point point{};
  int label = -1; // the label of the face hit (0: gingiva)
};

/// the stages the progress callback reports, in order (`segment()`: all; `replay()`: all, then
/// one "correction" per correction)
const std::vector<std::string>& stages();

/// the package's display colour of a label (RGB in [0, 1]): the labelled PLY files' colours
std::array<float, 3> label_colour(int label);

class Scan_session
{
public:
  /// called after each stage with its name and seconds; returns false to cancel
  typedef std::function<bool(const std::string& stage, double seconds)> Progress;

  Scan_session();
  ~Scan_session();
  Scan_session(const Scan_session&) = delete;
  Scan_session& operator=(const Scan_session&) = delete;

  /// reads a scan (STL, OBJ, PLY, OFF), replacing the current one; throws std::runtime_error with
  /// the library's message (the current scan is kept then)
  void open(const std::string& file, const Progress& progress = Progress());
  /// segments the scan (throws std::runtime_error with the library's message, or Cancelled; the
  /// current result is kept then)
  void segment(const Progress& progress = Progress());
  /// segments again and applies `corrections` in order, each followed by `update()`, as they were
  /// first applied: the result is the one they gave (to restore a result whose update() failed).
  /// On a cancel or an error the current result is kept.
  void replay(const std::vector<Correction>& corrections, const Progress& progress = Progress());
  /// applies one correction and updates the labels; returns the seconds the library took.
  /// Throws std::runtime_error when it cannot be applied: when the correction is wrong (a tooth
  /// that is not there, a spot below the gingiva cut), nothing changed; when the library's
  /// update() failed, the seeds changed but not the result, and `consistent()` is false until a
  /// `segment()` or `replay()`.
  double apply(const Correction& c);
  bool consistent() const;
  /// the result before the last correction applied, and after the next one undone, from the
  /// library's seeds kept after each (`Segmentation::seeds()`, `set_seeds()`): one update() each.
  /// Return the seconds; throw std::runtime_error when there is nothing to undo or redo, or when
  /// the update() failed (then `consistent()` is false)
  double undo();
  double redo();
  bool can_redo() const;

  bool has_scan() const;
  bool segmented() const;
  const std::string& file() const;
  /// one line: faces, what the repair did, and the result's teeth and jaw
  std::string summary() const;
  std::vector<std::string> warnings() const;

  // ---- what the viewer draws: the repaired mesh's faces, three corners each ----
  std::size_t number_of_faces() const;
  const std::vector<float>& corner_positions() const; // 9 per face
  const std::vector<float>& corner_normals() const;   // 9 per face (the face's normal)
  /// labels of the mesh's faces (all 0 before the segmentation)
  const std::vector<int>& face_labels() const;
  /// RGB in [0, 1] per corner: the field, blue (0), white (0.5), red (1); grey where cut away
  std::vector<float> field_colours() const;
  /// each tooth's boundary (after the refinement) and chosen isoloop, closed polylines
  std::vector<std::vector<Point> > boundaries() const;
  std::vector<std::vector<Point> > isoloops() const;
  /// the constrained vertices of the teeth, with their tooth's label
  std::vector<std::pair<Point, int> > seeds() const;
  const std::vector<Tooth_info>& teeth() const;
  /// the teeth next to tooth `label` along the arch: its nearest tooth, and the nearest on the
  /// other side of it (by the teeth's anchors; labels are not in arch order after a new tooth)
  std::vector<int> neighbours(int label) const;
  /// the scan's bounding sphere and occlusal frame (up: towards the crowns)
  Point centre() const;
  double radius() const;
  Point up() const;
  Point first_axis() const;

  /// the first face the ray hits
  Pick pick(const Point& origin, const Point& direction) const;

  // ---- saving ----
  /// labelled PLY of the file's own faces (0 = gingiva, 1..K = teeth); Teeth3DS JSON (a tooth
  /// added by a correction with its proposed FDI number, else 0 with its instance); one closed
  /// mesh per tooth in `dir` (returns how many). Throw std::runtime_error.
  void save_labeled_ply(const std::string& file) const;
  void save_teeth3ds_json(const std::string& file) const;
  std::size_t save_tooth_meshes(const std::string& dir) const;
  /// the labels on the file's faces, and the file's own labels (empty when it has none)
  std::vector<int> labels_on_file_faces() const;
  std::vector<int> file_labels() const;

private:
  struct Impl;
  std::unique_ptr<Impl> m;
};

} // namespace Dental_segmentation_demo

#endif
