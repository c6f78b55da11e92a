// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "Viewer.h"

#include <QMatrix4x4>
#include <QMouseEvent>
#include <QPainter>

#include <cmath>
#include <QElapsedTimer>

namespace Dental_segmentation_demo {

namespace {

// GLSL 1.50 for the 4.x contexts CGAL's viewer asks for, else GLSL ES 1.00 / GLSL 1.10 (the
// "highp" qualifiers are defined away on desktop OpenGL by Qt)
const char* lit_vertex_150 =
    "#version 150\n"
    "in vec3 position; in vec3 normal; in vec3 colour;\n"
    "uniform mat4 mvp; uniform mat3 normal_matrix;\n"
    "out vec3 v_normal; out vec3 v_colour;\n"
    "void main() { gl_Position = mvp * vec4(position, 1.0); v_normal = normal_matrix * normal; v_colour = colour; }\n";
const char* lit_fragment_150 =
    "#version 150\n"
    "in vec3 v_normal; in vec3 v_colour; out vec4 out_colour;\n"
    "void main() {\n"
    "  float d = abs(normalize(v_normal).z);\n"
    "  out_colour = vec4(v_colour * (0.35 + 0.65 * d) + vec3(0.12) * pow(d, 24.0), 1.0);\n"
    "}\n";
const char* lit_vertex_120 =
    "attribute highp vec3 position; attribute highp vec3 normal; attribute highp vec3 colour;\n"
    "uniform highp mat4 mvp; uniform highp mat3 normal_matrix;\n"
    "varying highp vec3 v_normal; varying highp vec3 v_colour;\n"
    "void main() { gl_Position = mvp * vec4(position, 1.0); v_normal = normal_matrix * normal; v_colour = colour; }\n";
const char* lit_fragment_120 =
    "varying highp vec3 v_normal; varying highp vec3 v_colour;\n"
    "void main() {\n"
    "  highp float d = abs(normalize(v_normal).z);\n"
    "  gl_FragColor = vec4(v_colour * (0.35 + 0.65 * d) + vec3(0.12) * pow(d, 24.0), 1.0);\n"
    "}\n";
const char* flat_vertex_150 =
    "#version 150\n"
    "in vec3 position; in vec3 colour; uniform mat4 mvp; uniform float point_size; out vec3 v_colour;\n"
    "void main() { gl_Position = mvp * vec4(position, 1.0); gl_PointSize = point_size; v_colour = colour; }\n";
const char* flat_fragment_150 =
    "#version 150\n"
    "in vec3 v_colour; out vec4 out_colour; void main() { out_colour = vec4(v_colour, 1.0); }\n";
const char* flat_vertex_120 =
    "attribute highp vec3 position; attribute highp vec3 colour; uniform highp mat4 mvp; uniform highp float point_size;\n"
    "varying highp vec3 v_colour;\n"
    "void main() { gl_Position = mvp * vec4(position, 1.0); gl_PointSize = point_size; v_colour = colour; }\n";
const char* flat_fragment_120 =
    "varying highp vec3 v_colour; void main() { gl_FragColor = vec4(v_colour, 1.0); }\n";

QMatrix4x4 matrix_of(const GLfloat m[16])
{
  // OpenGL's column-major array; QMatrix4x4 reads row-major
  return QMatrix4x4(m).transposed();
}

} // namespace

Viewer::Viewer(QWidget* parent)
  : CGAL::QGLViewer(parent), m_positions(QOpenGLBuffer::VertexBuffer), m_normals(QOpenGLBuffer::VertexBuffer),
    m_colours(QOpenGLBuffer::VertexBuffer), m_boundaries(QOpenGLBuffer::VertexBuffer),
    m_isoloops(QOpenGLBuffer::VertexBuffer), m_seeds(QOpenGLBuffer::VertexBuffer),
    m_seed_colours(QOpenGLBuffer::VertexBuffer)
{
  setObjectName("viewer");
  setMinimumSize(320, 240);
}

Viewer::~Viewer()
{
  makeCurrent();
  for(QOpenGLBuffer* b : {&m_positions, &m_normals, &m_colours, &m_boundaries, &m_isoloops, &m_seeds, &m_seed_colours})
    b->destroy();
  m_vao.destroy();
  // with the context current, as OpenGL objects are
  delete m_lit;
  delete m_flat;
  doneCurrent();
}

void Viewer::compile_programs()
{
  m_lit = new QOpenGLShaderProgram;
  m_flat = new QOpenGLShaderProgram;
  const bool modern = isOpenGL_4_3();
  m_lit->addShaderFromSourceCode(QOpenGLShader::Vertex, modern ? lit_vertex_150 : lit_vertex_120);
  m_lit->addShaderFromSourceCode(QOpenGLShader::Fragment, modern ? lit_fragment_150 : lit_fragment_120);
  m_lit->bindAttributeLocation("position", 0);
  m_lit->bindAttributeLocation("normal", 1);
  m_lit->bindAttributeLocation("colour", 2);
  if(!m_lit->link())
    qWarning("Dental_segmentation_demo: the shading program does not link: %s", qPrintable(m_lit->log()));
  m_flat->addShaderFromSourceCode(QOpenGLShader::Vertex, modern ? flat_vertex_150 : flat_vertex_120);
  m_flat->addShaderFromSourceCode(QOpenGLShader::Fragment, modern ? flat_fragment_150 : flat_fragment_120);
  m_flat->bindAttributeLocation("position", 0);
  m_flat->bindAttributeLocation("colour", 2);
  if(!m_flat->link())
    qWarning("Dental_segmentation_demo: the line program does not link: %s", qPrintable(m_flat->log()));
}

void Viewer::init()
{
  compile_programs();
  m_vao.create();
  for(QOpenGLBuffer* b : {&m_positions, &m_normals, &m_colours, &m_boundaries, &m_isoloops, &m_seeds, &m_seed_colours})
  {
    b->create();
    b->setUsagePattern(QOpenGLBuffer::DynamicDraw);
  }
  setBackgroundColor(QColor(38, 41, 48));
  m_ready = true;
}

void Viewer::upload(QOpenGLBuffer& buffer, const std::vector<float>& data)
{
  buffer.bind();
  buffer.allocate(data.data(), int(data.size() * sizeof(float)));
  buffer.release();
}

void Viewer::set_mesh(const std::vector<float>& positions, const std::vector<float>& normals,
                      const std::array<double, 3>& centre, double radius)
{
  m_pending_positions = positions;
  m_pending_normals = normals;
  m_dirty_mesh = true;
  m_pending_colours.assign(positions.size(), 0.8f);
  m_dirty_colours = true;
  m_pending_boundaries.clear();
  m_pending_isoloops.clear();
  m_pending_seeds.clear();
  m_pending_seed_colours.clear();
  m_dirty_boundaries = m_dirty_isoloops = m_dirty_seeds = true;
  m_labels.clear();
  setSceneCenter(CGAL::qglviewer::Vec(centre[0], centre[1], centre[2]));
  setSceneRadius(radius);
  showEntireScene();
  update();
}

void Viewer::set_colours(const std::vector<float>& colours)
{
  m_pending_colours = colours;
  m_dirty_colours = true;
  update();
}

void Viewer::set_boundaries(const std::vector<float>& segments)
{
  m_pending_boundaries = segments;
  m_dirty_boundaries = true;
  update();
}

void Viewer::set_isoloops(const std::vector<float>& segments)
{
  m_pending_isoloops = segments;
  m_dirty_isoloops = true;
  update();
}

void Viewer::set_seeds(const std::vector<float>& points, const std::vector<float>& colours)
{
  m_pending_seeds = points;
  m_pending_seed_colours = colours;
  m_dirty_seeds = true;
  update();
}

void Viewer::set_labels(const std::vector<Scene_label>& labels)
{
  m_labels = labels;
  update();
}

void Viewer::show_occlusal(const std::array<double, 3>& up, const std::array<double, 3>& front)
{
  camera()->setViewDirection(CGAL::qglviewer::Vec(-up[0], -up[1], -up[2]));
  camera()->setUpVector(CGAL::qglviewer::Vec(front[0], front[1], front[2]));
  showEntireScene();
  update();
}

void Viewer::ray(const QPoint& pixel, std::array<double, 3>& origin, std::array<double, 3>& direction) const
{
  CGAL::qglviewer::Vec o, d;
  camera()->convertClickToLine(pixel, o, d);
  origin = {o.x, o.y, o.z};
  direction = {d.x, d.y, d.z};
}

QPointF Viewer::project(const std::array<double, 3>& p) const
{
  const CGAL::qglviewer::Vec s = camera()->projectedCoordinatesOf(CGAL::qglviewer::Vec(p[0], p[1], p[2]));
  return QPointF(s.x, s.y);
}

void Viewer::draw()
{
  frame_complete = false;
  if(!m_ready)
    return;

  QElapsedTimer timer;
  timer.start();
  if(m_dirty_mesh)
  {
    upload(m_positions, m_pending_positions);
    upload(m_normals, m_pending_normals);
    m_vertices = int(m_pending_positions.size() / 3);
    m_dirty_mesh = false;
  }
  if(m_dirty_colours)
  {
    upload(m_colours, m_pending_colours);
    m_dirty_colours = false;
  }
  if(m_dirty_boundaries)
  {
    upload(m_boundaries, m_pending_boundaries);
    m_boundary_vertices = int(m_pending_boundaries.size() / 3);
    m_dirty_boundaries = false;
  }
  if(m_dirty_isoloops)
  {
    upload(m_isoloops, m_pending_isoloops);
    m_isoloop_vertices = int(m_pending_isoloops.size() / 3);
    m_dirty_isoloops = false;
  }
  if(m_dirty_seeds)
  {
    upload(m_seeds, m_pending_seeds);
    upload(m_seed_colours, m_pending_seed_colours);
    m_seed_count = int(m_pending_seeds.size() / 3);
    m_dirty_seeds = false;
  }
  if(m_vertices == 0 || m_pending_colours.size() != std::size_t(3 * m_vertices))
    return;
  GLfloat mvp_data[16], mv_data[16];
  camera()->getModelViewProjectionMatrix(mvp_data);
  camera()->getModelViewMatrix(mv_data);
  const QMatrix4x4 mvp = matrix_of(mvp_data), mv = matrix_of(mv_data);
  glEnable(GL_DEPTH_TEST);
  m_vao.bind();
  // the faces, pushed back a little so that the lines on them are seen
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.f, 1.f);
  m_lit->bind();
  m_lit->setUniformValue("mvp", mvp);
  m_lit->setUniformValue("normal_matrix", mv.normalMatrix());
  auto attribute = [](QOpenGLShaderProgram* program, QOpenGLBuffer& buffer, int location) {
    buffer.bind();
    program->enableAttributeArray(location);
    program->setAttributeBuffer(location, GL_FLOAT, 0, 3);
    buffer.release();
  };
  attribute(m_lit, m_positions, 0);
  attribute(m_lit, m_normals, 1);
  attribute(m_lit, m_colours, 2);
  glDrawArrays(GL_TRIANGLES, 0, m_vertices);
  m_lit->disableAttributeArray(1);
  m_lit->release();
  glDisable(GL_POLYGON_OFFSET_FILL);
  m_flat->bind();
  m_flat->setUniformValue("mvp", mvp);
  m_flat->setUniformValue("point_size", 5.f);
  auto draw_lines = [&](QOpenGLBuffer& buffer, int count, const QVector3D& colour) {
    if(count == 0)
      return;
    attribute(m_flat, buffer, 0);
    m_flat->disableAttributeArray(2);
    m_flat->setAttributeValue(2, colour);
    glDrawArrays(GL_LINES, 0, count);
  };
  if(show_isoloops)
    draw_lines(m_isoloops, m_isoloop_vertices, QVector3D(1.f, 0.84f, 0.f));
  if(show_boundaries)
    draw_lines(m_boundaries, m_boundary_vertices, QVector3D(0.05f, 0.05f, 0.05f));
  if(show_seeds && m_seed_count > 0)
  {
    attribute(m_flat, m_seeds, 0);
    attribute(m_flat, m_seed_colours, 2);
    glDrawArrays(GL_POINTS, 0, m_seed_count);
  }
  m_flat->disableAttributeArray(0);
  m_flat->disableAttributeArray(2);
  m_flat->release();
  m_vao.release();
  frame_complete = true;
  if(measure_drawing)
  {
    // waits for the frame, so that its time is the drawing's, not only the calls'
    glFinish();
    last_draw_ms = 1e-6 * double(timer.nsecsElapsed());
  }
}

void Viewer::paintGL()
{
  CGAL::QGLViewer::paintGL();
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  if(show_numbers && !m_labels.empty())
  {
    QFont font = painter.font();
    font.setBold(true);
    font.setPointSizeF(std::max(8., font.pointSizeF()));
    painter.setFont(font);
    const QFontMetrics metrics(font);
    for(const Scene_label& l : m_labels)
    {
      const CGAL::qglviewer::Vec s = camera()->projectedCoordinatesOf(CGAL::qglviewer::Vec(l.position[0], l.position[1], l.position[2]));
      if(s.z <= 0 || s.z >= 1)
        continue;
      QRectF box = metrics.boundingRect(l.text);
      box.adjust(-3, -1, 3, 1);
      box.moveCenter(QPointF(s.x, s.y));
      painter.setPen(Qt::NoPen);
      painter.setBrush(l.warn ? QColor(200, 30, 30, 220) : QColor(255, 255, 255, 200));
      painter.drawRoundedRect(box, 3, 3);
      painter.setPen(l.warn ? Qt::white : Qt::black);
      painter.drawText(box, Qt::AlignCenter, l.text);
    }
  }
  if((m_stroking || m_stroking_shown) && m_stroke.size() > 1)
  {
    painter.setPen(QPen(QColor(255, 255, 0), 2));
    painter.drawPolyline(m_stroke.data(), m_stroke.size());
  }
  painter.end();
  if(!m_stroking && m_stroking_shown)
  {
    m_stroking_shown = false;
    m_stroke.clear();
  }
  Q_EMIT drawn();
}

void Viewer::mousePressEvent(QMouseEvent* e)
{
  if(e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier))
  {
    m_stroking = true;
    m_stroking_shown = false;
    m_stroke.clear();
    m_stroke.push_back(e->pos());
    e->accept();
    return;
  }
  CGAL::QGLViewer::mousePressEvent(e);
}

void Viewer::mouseMoveEvent(QMouseEvent* e)
{
  if(m_stroking)
  {
    const QPoint d = e->pos() - m_stroke.back();
    if(d.manhattanLength() >= 4)
    {
      m_stroke.push_back(e->pos());
      update();
    }
    e->accept();
    return;
  }
  CGAL::QGLViewer::mouseMoveEvent(e);
}

void Viewer::mouseReleaseEvent(QMouseEvent* e)
{
  if(m_stroking && e->button() == Qt::LeftButton)
  {
    m_stroking = false;
    if(m_stroke.back() != e->pos())
      m_stroke.push_back(e->pos());
    const QVector<QPoint> stroke = m_stroke;
    // the stroke's line stays until the next frame (the correction's, or the one after its menu
    // closes): a frame now would delay the correction's by as long as it takes to draw
    m_stroking_shown = stroke.size() > 1;
    Q_EMIT stroke_finished(stroke);
    e->accept();
    return;
  }
  CGAL::QGLViewer::mouseReleaseEvent(e);
}

QString Viewer::helpString() const
{
  return tr("<h2>Dental_segmentation demo</h2>"
            "<p>Shift + click on the scan, or Shift + drag a short stroke: a menu says what the spot is "
            "(gingiva, a tooth, a new tooth) or removes or merges a tooth.</p>"
            "<p>Left drag: rotate; right drag: move; wheel: zoom; O: occlusal view.</p>");
}

} // namespace Dental_segmentation_demo
