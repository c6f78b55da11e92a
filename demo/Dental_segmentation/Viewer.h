// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The demo's 3D view, on CGAL's QGLViewer: the scan shaded with each tooth's colour (or the
// field), the boundaries, isoloops and seeds as lines and points, each tooth's FDI number, and
// Shift + click / Shift + drag to pick the spot or stroke a correction is made on.
#ifndef DENTAL_SEGMENTATION_DEMO_VIEWER_H
#define DENTAL_SEGMENTATION_DEMO_VIEWER_H

#include <QOpenGLWidget>
#include <QtGlobal>

#include <CGAL/Qt/qglviewer.h>

#include <QOpenGLBuffer>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QPoint>
#include <QString>
#include <QVector>

#include <array>
#include <vector>

namespace Dental_segmentation_demo {

/// a text drawn at a point of the scene
struct Scene_label
{
  std::array<double, 3> position;
  QString text;
  bool warn = false; // drawn in red (a low confidence)
};

class Viewer : public CGAL::QGLViewer
{
  Q_OBJECT
public:
  explicit Viewer(QWidget* parent = nullptr);
  ~Viewer() override;

  /// the mesh, three corners per face (positions and normals: 9 floats per face)
  void set_mesh(const std::vector<float>& positions, const std::vector<float>& normals,
                const std::array<double, 3>& centre, double radius);
  /// RGB per corner (9 floats per face)
  void set_colours(const std::vector<float>& colours);
  /// line segments (pairs of points) of the boundaries and of the isoloops; the seeds
  void set_boundaries(const std::vector<float>& segments);
  void set_isoloops(const std::vector<float>& segments);
  void set_seeds(const std::vector<float>& points, const std::vector<float>& colours);
  void set_labels(const std::vector<Scene_label>& labels);
  /// the view from above the crowns (`up` towards them), the front teeth at the top of the view
  void show_occlusal(const std::array<double, 3>& up, const std::array<double, 3>& front);

  /// when set, each frame waits for the drawing to end and `last_draw_ms` is its time
  bool measure_drawing = false;
  double last_draw_ms = 0;
  /// the last frame drew the scan with its colours (not an empty or a half-loaded view)
  bool frame_complete = false;
  bool show_boundaries = true, show_isoloops = false, show_seeds = false, show_numbers = true;

  /// the ray from the eye through a pixel of the widget
  void ray(const QPoint& pixel, std::array<double, 3>& origin, std::array<double, 3>& direction) const;
  /// a scene point's position on the widget (x, y in pixels; z in [0, 1], > 1 when behind the eye)
  QPointF project(const std::array<double, 3>& p) const;

Q_SIGNALS:
  /// Shift + click (one point) or Shift + drag (the stroke's points), in widget pixels
  void stroke_finished(const QVector<QPoint>& pixels);
  /// a frame was drawn
  void drawn();

protected:
  void init() override;
  void draw() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  QString helpString() const override;

private:
  void upload(QOpenGLBuffer& buffer, const std::vector<float>& data);
  void compile_programs();

  QOpenGLShaderProgram *m_lit = nullptr, *m_flat = nullptr; // made and deleted with the context current
  QOpenGLVertexArrayObject m_vao;
  QOpenGLBuffer m_positions, m_normals, m_colours, m_boundaries, m_isoloops, m_seeds, m_seed_colours;
  std::vector<float> m_pending_positions, m_pending_normals, m_pending_colours, m_pending_boundaries,
      m_pending_isoloops, m_pending_seeds, m_pending_seed_colours;
  bool m_dirty_mesh = false, m_dirty_colours = false, m_dirty_boundaries = false, m_dirty_isoloops = false,
       m_dirty_seeds = false;
  int m_vertices = 0, m_boundary_vertices = 0, m_isoloop_vertices = 0, m_seed_count = 0;
  bool m_ready = false;
  std::vector<Scene_label> m_labels;
  QVector<QPoint> m_stroke;
  bool m_stroking = false;
  bool m_stroking_shown = false; // a finished stroke, drawn until the next frame
};

} // namespace Dental_segmentation_demo

#endif
