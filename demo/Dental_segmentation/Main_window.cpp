// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "Main_window.h"

#include <CGAL/Dental_segmentation/tooth_numbering.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSignalBlocker>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QUrl>

#include <cmath>

namespace Dental_segmentation_demo {

namespace {

// a tooth whose confidence is below this stands out (red) in the list and on the scan: the
// library's own limit for a whole result's median (segment_teeth.h), used here per tooth
constexpr double low_confidence = 0.15;

std::vector<float> segments_of(const std::vector<std::vector<Point> >& loops)
{
  std::vector<float> out;
  for(const auto& loop : loops)
    for(std::size_t i = 0; i < loop.size(); ++i)
    {
      const Point& a = loop[i];
      const Point& b = loop[(i + 1) % loop.size()];
      out.insert(out.end(), {float(a[0]), float(a[1]), float(a[2]), float(b[0]), float(b[1]), float(b[2])});
    }
  return out;
}

QString tooth_name(const Tooth_info& t)
{
  if(t.fdi > 0)
    return QString("tooth %1 (FDI %2)").arg(t.label).arg(t.fdi);
  if(t.proposed_fdi > 0)
    return QString("tooth %1 (added, FDI %2?)").arg(t.label).arg(t.proposed_fdi);
  return QString("tooth %1 (added)").arg(t.label);
}

const char* help_text =
    "<h3>Dental_segmentation demo</h3>"
    "<table cellspacing='4'>"
    "<tr><td><b>Shift + click</b></td><td>a correction at that spot: gingiva, tooth NN, new tooth, remove, merge</td></tr>"
    "<tr><td><b>Shift + drag</b></td><td>the same along a short stroke (one correction)</td></tr>"
    "<tr><td><b>left / right drag, wheel</b></td><td>rotate / move / zoom</td></tr>"
    "<tr><td><b>Ctrl+Z, Ctrl+Shift+Z</b></td><td>undo, redo (no limit)</td></tr>"
    "<tr><td><b>F, I, S, B, N</b></td><td>the field, the isoloops, the seeds, the boundaries, the FDI numbers</td></tr>"
    "<tr><td><b>O</b></td><td>the occlusal view</td></tr>"
    "<tr><td><b>Ctrl+O, Ctrl+S, Ctrl+R</b></td><td>open a scan, save the results, segment again</td></tr>"
    "<tr><td><b>Esc</b></td><td>cancel the segmentation</td></tr>"
    "<tr><td><b>F1, H</b></td><td>this help</td></tr>"
    "</table>";

} // namespace

Main_window::Main_window(QWidget* parent) : QMainWindow(parent), m_session(new Scan_session)
{
  setObjectName("main_window");
  setWindowTitle("Dental_segmentation demo");
  setAcceptDrops(true);
  m_viewer = new Viewer(this);
  setCentralWidget(m_viewer);
  connect(m_viewer, &Viewer::stroke_finished, this, &Main_window::stroke);
  connect(m_viewer, &Viewer::drawn, this, [this]() {
    if(m_table_dirty)
      QTimer::singleShot(0, this, [this]() {
        if(m_table_dirty)
          fill_table();
      });
    if(!m_timing || !m_viewer->frame_complete || m_applied == 0)
      return;
    m_timing = false;
    m_viewer->measure_drawing = false;
    m_last_correction_ms = 1e-6 * double(m_click.nsecsElapsed());
    m_last_draw_ms = m_viewer->last_draw_ms;
    m_status->setText(QString("%1: %2 ms from the click to the labels drawn (the library %3 ms, the drawing %4 ms)")
                          .arg(QString::fromStdString(m_history[m_applied - 1].describe()))
                          .arg(m_last_correction_ms, 0, 'f', 1)
                          .arg(m_last_update_ms, 0, 'f', 1)
                          .arg(m_last_draw_ms, 0, 'f', 1));
  });

  m_help = new QLabel(m_viewer);
  m_help->setObjectName("help_overlay");
  m_help->setText(help_text);
  m_help->setStyleSheet("QLabel { background: rgba(20, 20, 20, 210); color: white; padding: 12px; border-radius: 6px; }");
  m_help->setWordWrap(true);
  m_help->hide();

  m_table = new QTableWidget(0, 5, this);
  m_table->setObjectName("teeth_table");
  m_table->setHorizontalHeaderLabels({"label", "FDI", "class", "area mm²", "confidence"});
  m_table->verticalHeader()->hide();
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setContextMenuPolicy(Qt::CustomContextMenu);
  m_table->setMinimumWidth(400);
  connect(m_table, &QTableWidget::customContextMenuRequested, this, [this](const QPoint& p) {
    const int row = m_table->rowAt(p.y());
    if(m_busy || row < 0 || std::size_t(row) >= m_session->teeth().size())
      return;
    Pick pick;
    pick.hit = true;
    pick.label = m_session->teeth()[std::size_t(row)].label;
    pick.point = m_session->teeth()[std::size_t(row)].anchor;
    correction_menu(pick, {})->popup(m_table->viewport()->mapToGlobal(p));
  });
  // a tooth selected in the list is lit on the scan
  connect(m_table, &QTableWidget::itemSelectionChanged, this, [this]() {
    const QList<QTableWidgetItem*> items = m_table->selectedItems();
    const int row = items.isEmpty() ? -1 : items.front()->row();
    const int label = row >= 0 && !m_busy && std::size_t(row) < m_session->teeth().size()
                          ? m_session->teeth()[std::size_t(row)].label
                          : 0;
    if(label != m_highlight)
    {
      m_highlight = label;
      refresh_colours();
    }
  });
  QDockWidget* dock = new QDockWidget("Teeth", this);
  dock->setObjectName("teeth_dock");
  dock->setWidget(m_table);
  addDockWidget(Qt::RightDockWidgetArea, dock);

  m_status = new QLabel(this);
  m_status->setObjectName("status");
  statusBar()->addWidget(m_status, 1);
  m_progress = new QProgressBar(this);
  m_progress->setObjectName("progress");
  m_progress->setMaximumWidth(220);
  m_progress->hide();
  statusBar()->addPermanentWidget(m_progress);
  m_cancel = new QPushButton("Cancel", this);
  m_cancel->setObjectName("cancel");
  m_cancel->hide();
  connect(m_cancel, &QPushButton::clicked, this, [this]() { m_cancelled = true; });
  statusBar()->addPermanentWidget(m_cancel);

  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("&Open...", this, [this]() {
    const QString f = QFileDialog::getOpenFileName(this, "Open a scan", QString(), "Scans (*.ply *.stl *.obj *.off);;All files (*)");
    if(!f.isEmpty())
      open_file(f);
  }, QKeySequence::Open);
  m_save = file->addAction("&Save labels, Teeth3DS JSON and tooth meshes...", this, &Main_window::save_dialog, QKeySequence::Save);
  file->addAction("Save a &screenshot...", this, [this]() {
    const QString f = QFileDialog::getSaveFileName(this, "Save a screenshot", "screenshot.png", "PNG (*.png)");
    if(!f.isEmpty() && !m_viewer->grabFramebuffer().save(f))
      show_error("Screenshot", f + ": cannot write");
  });
  QAction* again = file->addAction("Segment a&gain", this, [this]() {
    if(m_busy || !m_session->has_scan())
      return;
    run("segmenting", int(stages().size()) - 1, [this](const Scan_session::Progress& p) { m_session->segment(p); },
        [this]() {
          m_history.clear();
          m_applied = 0;
          refresh(false);
        });
  }, QKeySequence("Ctrl+R"));
  again->setObjectName("segment_again");
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu("&Edit");
  m_undo = edit->addAction("&Undo", this, &Main_window::undo, QKeySequence::Undo);
  m_redo = edit->addAction("&Redo", this, &Main_window::redo);
  m_redo->setShortcuts({QKeySequence::Redo, QKeySequence("Ctrl+Y")});
  edit->addAction("Cancel", this, [this]() { m_cancelled = true; }, QKeySequence(Qt::Key_Escape));

  QMenu* view = menuBar()->addMenu("&View");
  auto toggle = [&](const QString& name, const QString& key, bool on, std::function<void(bool)> f) {
    QAction* a = view->addAction(name);
    a->setObjectName("toggle_" + key.toLower());
    a->setCheckable(true);
    a->setChecked(on);
    a->setShortcut(QKeySequence(key));
    a->setShortcutContext(Qt::WindowShortcut);
    connect(a, &QAction::toggled, this, f);
    addAction(a);
    return a;
  };
  m_field = toggle("the harmonic &field", "F", false, [this](bool) { refresh_colours(); });
  m_isoloops = toggle("the chosen &isoloops", "I", false, [this](bool on) { m_viewer->show_isoloops = on; m_viewer->update(); });
  m_seeds = toggle("the &seeds", "S", false, [this](bool on) { m_viewer->show_seeds = on; m_viewer->update(); });
  m_boundaries = toggle("the &boundaries", "B", true, [this](bool on) { m_viewer->show_boundaries = on; m_viewer->update(); });
  m_numbers = toggle("the FDI &numbers", "N", true, [this](bool on) { m_viewer->show_numbers = on; m_viewer->update(); });
  view->addSeparator();
  QAction* occlusal = view->addAction("&Occlusal view", this, &Main_window::show_occlusal_view, QKeySequence("O"));
  addAction(occlusal);
  QMenu* help = menuBar()->addMenu("&Help");
  QAction* h = help->addAction("&Keys and mouse", this, &Main_window::toggle_help);
  h->setObjectName("help");
  h->setShortcuts({QKeySequence::HelpContents, QKeySequence("H")});
  addAction(h);

  m_status->setText("Open a scan (Ctrl+O, or drop a file here)");
  resize(1100, 720);
  update_actions();
}

Main_window::~Main_window()
{
  if(m_thread)
  {
    m_cancelled = true;
    m_thread->wait();
    delete m_thread;
  }
}

void Main_window::run(const QString& what, int steps, Work work, std::function<void()> done)
{
  m_busy = true;
  m_cancelled = false;
  m_last_error.clear();
  m_timing = false;
  update_actions();
  m_progress->setRange(0, std::max(1, steps));
  m_progress->setValue(0);
  m_progress->setFormat(what + " %p%");
  // the progress bar and its button after 200 ms only: a correction ends before, and redrawing
  // the window for them (and for the status line) would delay its labels
  const unsigned job = ++m_job;
  QTimer::singleShot(200, this, [this, job, what]() {
    if(m_busy && m_job == job)
    {
      m_progress->show();
      m_cancel->show();
      m_status->setText(what + "...");
    }
  });
  const Scan_session::Progress progress = [this, job](const std::string& stage, double seconds) {
    const QString text = QString("%1: %2 ms").arg(QString::fromStdString(stage)).arg(1e3 * seconds, 0, 'f', 0);
    QMetaObject::invokeMethod(this, [this, text, job]() {
      if(m_job != job)
        return;
      m_progress->setValue(std::min(m_progress->maximum(), m_progress->value() + 1));
      if(m_progress->isVisible())
        m_status->setText(text);
    }, Qt::QueuedConnection);
    return !m_cancelled.load();
  };
  m_thread = QThread::create([this, what, work, done, progress]() {
    QString error;
    bool cancelled = false;
    try
    {
      work(progress);
    }
    catch(const Cancelled&)
    {
      cancelled = true;
    }
    catch(const std::exception& e)
    {
      error = QString::fromStdString(e.what());
    }
    catch(...)
    {
      error = "unexpected error";
    }
    QMetaObject::invokeMethod(this, [this, what, done, error, cancelled]() {
      m_thread->wait();
      delete m_thread;
      m_thread = nullptr;
      m_busy = false;
      m_progress->hide();
      m_cancel->hide();
      const bool ok = error.isEmpty() && !cancelled;
      const bool broken = !ok && m_session->segmented() && !m_session->consistent();
      if(ok)
        done();
      else
      {
        // a scan read but not segmented (its segmentation cancelled or failed): no corrections
        const bool unsegmented = !m_session->segmented();
        if(unsegmented)
        {
          m_history.clear();
          m_applied = 0;
          refresh(m_shown_file != m_session->file());
        }
        if(cancelled)
          m_status->setText(what + (unsegmented ? ": cancelled; the scan is not segmented (Ctrl+R segments it)" : ": cancelled"));
        else
        {
          m_status->setText(what + ": failed");
          show_error(what, error);
        }
      }
      update_actions();
      if(!m_busy)
      {
        // what waited for the session while the job had it
        if(m_colours_pending)
          refresh_colours();
        if(m_table_dirty)
          fill_table();
      }
      if(broken && !m_busy)
      {
        // the library's update() failed after the seeds changed: the result they give, again
        const std::vector<Correction> keep(m_history.begin(), m_history.begin() + std::ptrdiff_t(m_applied));
        run("restoring the result", int(stages().size()) - 1 + int(keep.size()),
            [this, keep](const Scan_session::Progress& p) { m_session->replay(keep, p); }, [this]() { refresh(false); });
      }
      Q_EMIT job_finished(ok);
    }, Qt::QueuedConnection);
  });
  m_thread->start();
}

void Main_window::show_error(const QString& title, const QString& message)
{
  m_last_error = message;
  // not modal to the application, so that the window (and a test driving it) goes on
  QMessageBox* box = new QMessageBox(QMessageBox::Warning, "Dental_segmentation: " + title, message, QMessageBox::Ok, this);
  box->setObjectName("error_dialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void Main_window::open_file(const QString& file)
{
  if(m_busy)
  {
    m_status->setText("busy: cancel (Esc) first");
    return;
  }
  const std::string name = file.toStdString();
  // two jobs: the scan is shown (the session read on this thread) between the reading and the
  // segmentation, with no thread waiting for the other
  run("opening " + QFileInfo(file).fileName(), 1, [this, name](const Scan_session::Progress& p) { m_session->open(name, p); },
      [this, file]() {
        m_history.clear();
        m_applied = 0;
        refresh(true);
        run("segmenting " + QFileInfo(file).fileName(), int(stages().size()) - 1,
            [this](const Scan_session::Progress& p) { m_session->segment(p); },
            [this]() {
              refresh(false);
              show_occlusal_view();
              QString text = QString::fromStdString(m_session->summary());
              for(const std::string& w : m_session->warnings())
                text += "; warning: " + QString::fromStdString(w);
              m_status->setText(text);
            });
      });
}

QString Main_window::open_and_segment_now(const QString& file)
{
  try
  {
    m_session->open(file.toStdString());
    m_history.clear();
    m_applied = 0;
    refresh(true);
    m_session->segment();
  }
  catch(const std::exception& e)
  {
    refresh(false);
    return QString::fromStdString(e.what());
  }
  refresh(false);
  show_occlusal_view();
  m_status->setText(QString::fromStdString(m_session->summary()));
  return QString();
}

void Main_window::correct(const Correction& c)
{
  if(m_busy || !m_session->segmented())
    return;
  m_click.start();
  m_last_correction_ms = m_last_update_ms = m_last_draw_ms = -1;
  auto seconds = std::make_shared<double>(0.);
  run(QString::fromStdString(c.describe()), 1,
      [this, c, seconds](const Scan_session::Progress&) { *seconds = m_session->apply(c); },
      [this, c, seconds]() {
        // the redo list goes only once the correction is made
        m_history.resize(m_applied);
        m_history.push_back(c);
        ++m_applied;
        m_last_update_ms = 1e3 * *seconds;
        m_timing = true;
        m_viewer->measure_drawing = true;
        refresh(false);
      });
}

void Main_window::undo()
{
  if(m_busy || m_applied == 0 || !m_session->segmented())
    return;
  // the seeds kept before the last correction, given back: one update()
  auto seconds = std::make_shared<double>(0.);
  run("undo", 1, [this, seconds](const Scan_session::Progress&) { *seconds = m_session->undo(); },
      [this, seconds]() {
        --m_applied;
        refresh(false);
        m_status->setText(QString("undone in %1 ms: %2 correction(s) left, %3 to redo")
                              .arg(1e3 * *seconds, 0, 'f', 0)
                              .arg(m_applied)
                              .arg(m_history.size() - m_applied));
      });
}

void Main_window::redo()
{
  if(m_busy || m_applied >= m_history.size() || !m_session->segmented())
    return;
  const Correction c = m_history[m_applied];
  auto seconds = std::make_shared<double>(0.);
  run("redo " + QString::fromStdString(c.describe()), 1,
      [this, c, seconds](const Scan_session::Progress&) {
        // the seeds kept after it, else (after a restoring replay) the correction again
        *seconds = m_session->can_redo() ? m_session->redo() : m_session->apply(c);
      },
      [this, seconds]() {
        ++m_applied;
        refresh(false);
        m_status->setText(QString("redone in %1 ms: %2 correction(s), %3 to redo")
                              .arg(1e3 * *seconds, 0, 'f', 0)
                              .arg(m_applied)
                              .arg(m_history.size() - m_applied));
      });
}

namespace {

// the three outputs of a segmented scan; the number of tooth meshes written
std::size_t save_outputs(const Scan_session& session, const QString& base)
{
  session.save_labeled_ply((base + ".ply").toStdString());
  session.save_teeth3ds_json((base + ".json").toStdString());
  return session.save_tooth_meshes((base + "_teeth").toStdString());
}

QString saved_message(const QString& base, std::size_t teeth)
{
  return QString("wrote %1.ply, %1.json and %2 tooth meshes in %1_teeth/").arg(base).arg(teeth);
}

} // namespace

QString Main_window::save_all(const QString& base)
{
  try
  {
    m_status->setText(saved_message(base, save_outputs(*m_session, base)));
  }
  catch(const std::exception& e)
  {
    return QString::fromStdString(e.what());
  }
  return QString();
}

void Main_window::save_dialog()
{
  if(m_busy || !m_session->segmented())
    return;
  QString f = QFileDialog::getSaveFileName(this, "Save the labels (PLY), the Teeth3DS JSON and the tooth meshes",
                                           QFileInfo(QString::fromStdString(m_session->file())).completeBaseName() + "_segmented.ply",
                                           "Labelled PLY (*.ply)");
  if(f.isEmpty())
    return;
  if(f.endsWith(".ply", Qt::CaseInsensitive))
    f.chop(4);
  // on the worker: closing the tooth meshes (hole filling, fairing) takes a second or two at 100k faces
  auto n = std::make_shared<std::size_t>(0);
  run("saving " + QFileInfo(f).fileName(), 1, [this, f, n](const Scan_session::Progress&) { *n = save_outputs(*m_session, f); },
      [this, f, n]() { m_status->setText(saved_message(f, *n)); });
}

std::array<float, 3> Main_window::tooth_colour(const Tooth_info& t)
{
  // by FDI number, so that a correction that renumbers the teeth does not recolour them: the
  // patient's left side (quadrants 2, 3) 1..8, the right side (1, 4) 9..16 of the palette, so
  // that neighbours differ; a tooth added by a correction after them
  const int fdi = t.fdi > 0 ? t.fdi : t.proposed_fdi;
  const int q = fdi / 10, d = fdi % 10;
  if(fdi > 0 && d >= 1 && d <= 8)
    return label_colour((q == 1 || q == 4 ? 8 : 0) + d);
  return label_colour(16 + t.label);
}

void Main_window::refresh_colours()
{
  if(m_busy)
  {
    // the worker has the session: after the job
    m_colours_pending = true;
    return;
  }
  m_colours_pending = false;
  if(!m_session->has_scan())
    return;
  if(m_field->isChecked() && m_session->segmented())
  {
    m_viewer->set_colours(m_session->field_colours());
    return;
  }
  std::vector<std::array<float, 3> > colour(1, label_colour(0));
  for(const Tooth_info& t : m_session->teeth())
  {
    std::array<float, 3> c = tooth_colour(t);
    if(t.label == m_highlight)
      for(float& x : c)
        x = 0.45f * x + 0.55f; // towards white
    colour.push_back(c);
  }
  const std::vector<int>& labels = m_session->face_labels();
  std::vector<float> corners(9 * labels.size());
  float* c = corners.data();
  for(int l : labels)
  {
    const std::array<float, 3>& x = colour[l >= 0 && std::size_t(l) < colour.size() ? std::size_t(l) : 0];
    for(int j = 0; j < 3; ++j, c += 3)
      std::copy(x.begin(), x.end(), c);
  }
  m_viewer->set_colours(corners);
}

void Main_window::refresh(bool new_mesh)
{
  const Scan_session& s = *m_session;
  if(new_mesh)
  {
    m_viewer->set_mesh(s.corner_positions(), s.corner_normals(), s.centre(), s.radius());
    m_shown_file = s.file();
  }
  refresh_colours();
  m_viewer->set_boundaries(segments_of(s.boundaries()));
  m_viewer->set_isoloops(segments_of(s.isoloops()));
  std::vector<float> points, colours;
  for(const auto& p : s.seeds())
  {
    points.insert(points.end(), {float(p.first[0]), float(p.first[1]), float(p.first[2])});
    colours.insert(colours.end(), {1.f, 1.f, 1.f});
  }
  m_viewer->set_seeds(points, colours);
  std::vector<Scene_label> labels;
  for(const Tooth_info& t : s.teeth())
    labels.push_back({t.anchor,
                      t.fdi > 0 ? QString::number(t.fdi)
                                : t.proposed_fdi > 0 ? QString("%1?").arg(t.proposed_fdi) : QString("+%1").arg(t.label),
                      t.confidence < low_confidence});
  m_viewer->set_labels(labels);
  // the list after the frame: it is not what the user waits for
  m_table_dirty = true;
  QTimer::singleShot(100, this, [this]() {
    if(m_table_dirty)
      fill_table();
  });
  setWindowTitle(s.has_scan() ? QString("Dental_segmentation demo - %1").arg(QString::fromStdString(s.summary()))
                              : QString("Dental_segmentation demo"));
  update_actions();
}

void Main_window::fill_table()
{
  if(m_busy)
    return; // after the job (still dirty)
  m_table_dirty = false;
  const std::vector<Tooth_info>& teeth = m_session->teeth();
  m_table->setUpdatesEnabled(false);
  {
    // refilling the list clears its selection, and the lit tooth with it
    const QSignalBlocker block(m_table);
    m_table->clearSelection();
  }
  if(m_highlight != 0)
  {
    m_highlight = 0;
    refresh_colours();
  }
  m_table->setRowCount(int(teeth.size()));
  for(std::size_t i = 0; i < teeth.size(); ++i)
  {
    const Tooth_info& t = teeth[i];
    const QStringList cells{QString::number(t.label),
                            t.fdi > 0 ? QString::number(t.fdi)
                                      : t.proposed_fdi > 0 ? QString("%1 (proposed)").arg(t.proposed_fdi) : QString("-"),
                            QString::fromStdString(t.tooth_class), QString::number(t.area, 'f', 1),
                            QString::number(t.confidence, 'f', 2) + (t.from_seeds ? " (seeds)" : "")};
    const std::array<float, 3> c = tooth_colour(t);
    for(int j = 0; j < cells.size(); ++j)
    {
      QTableWidgetItem* item = new QTableWidgetItem(cells[j]);
      if(j == 0)
        item->setBackground(QColor::fromRgbF(c[0], c[1], c[2]));
      if(t.confidence < low_confidence)
      {
        item->setForeground(QColor(180, 0, 0));
        QFont f = item->font();
        f.setBold(true);
        item->setFont(f);
        item->setToolTip("low confidence: check this tooth's region");
      }
      m_table->setItem(int(i), j, item);
    }
  }
  m_table->resizeColumnsToContents();
  m_table->setUpdatesEnabled(true);
}

void Main_window::update_actions()
{
  const bool idle = !m_busy;
  m_undo->setEnabled(idle && m_applied > 0);
  m_redo->setEnabled(idle && m_applied < m_history.size());
  m_save->setEnabled(idle && m_session->segmented());
}

QMenu* Main_window::correction_menu(const Pick& pick, const std::vector<Point>& stroke)
{
  QMenu* menu = new QMenu(this);
  menu->setObjectName("correction_menu");
  menu->setAttribute(Qt::WA_DeleteOnClose);
  const std::vector<Tooth_info>& teeth = m_session->teeth();
  std::vector<Point> points = stroke;
  if(points.empty())
    points.push_back(pick.point);
  auto add = [&](QMenu* m, const QString& text, const QString& name, Correction c) {
    QAction* a = m->addAction(text);
    a->setObjectName(name);
    connect(a, &QAction::triggered, this, [this, c]() { correct(c); });
  };
  Correction c;
  c.points = points;
  c.kind = Correction::GINGIVA;
  add(menu, "gingiva", "gingiva", c);
  const Tooth_info* here = nullptr;
  if(pick.label > 0 && std::size_t(pick.label) <= teeth.size())
  {
    here = &teeth[std::size_t(pick.label - 1)];
    c.kind = Correction::TOOTH;
    c.label = here->label;
    add(menu, tooth_name(*here), QString("tooth_%1").arg(here->label), c);
  }
  QMenu* other = menu->addMenu("another tooth");
  other->setObjectName("another_tooth");
  for(const Tooth_info& t : teeth)
  {
    c.kind = Correction::TOOTH;
    c.label = t.label;
    add(other, tooth_name(t), QString("tooth_%1").arg(t.label), c);
  }
  c.kind = Correction::NEW_TOOTH;
  c.label = int(teeth.size()) + 1;
  add(menu, "new tooth", "new_tooth", c);
  if(here != nullptr)
  {
    menu->addSeparator();
    Correction r;
    r.kind = Correction::REMOVE_TOOTH;
    r.label = here->label;
    add(menu, "remove " + tooth_name(*here), "remove_tooth", r);
    for(int n : m_session->neighbours(here->label))
      {
        Correction mg;
        mg.kind = Correction::MERGE;
        mg.label = n;
        mg.other = here->label;
        add(menu, "merge it into " + tooth_name(teeth[std::size_t(n - 1)]), QString("merge_into_%1").arg(n), mg);
      }
    // its number (the teeth beyond it follow as far as they must): the 16 of its jaw in the
    // patient's order, right to left, and those of the other jaw (the jaw was wrong)
    int upper_votes = 0, numbered = 0;
    for(const Tooth_info& t : teeth)
      if(t.fdi > 0)
      {
        ++numbered;
        upper_votes += t.fdi / 10 <= 2 ? 1 : 0;
      }
    const bool upper = here->fdi > 0 ? here->fdi / 10 <= 2 : 2 * upper_votes > numbered;
    QMenu* number = menu->addMenu("number it");
    number->setObjectName("number_it");
    QMenu* other_jaw = nullptr;
    for(int jaw = 0; jaw < 2; ++jaw)
    {
      const bool up = jaw == 0 ? upper : !upper;
      QMenu* into = number;
      if(jaw == 1)
      {
        number->addSeparator();
        other_jaw = number->addMenu(up ? "upper jaw" : "lower jaw");
        other_jaw->setObjectName("number_other_jaw");
        into = other_jaw;
      }
      for(int k = 0; k < 16; ++k)
      {
        const int fdi = CGAL::Dental_segmentation::fdi_number(up ? CGAL::Dental_segmentation::Jaw::UPPER : CGAL::Dental_segmentation::Jaw::LOWER, k < 8, k < 8 ? 8 - k : k - 7);
        Correction nb;
        nb.kind = Correction::NUMBER;
        nb.label = here->label;
        nb.fdi = fdi;
        add(into, QString::number(fdi) + (fdi == here->fdi ? " (now)" : ""), QString("number_%1").arg(fdi), nb);
      }
    }
  }
  return menu;
}

void Main_window::stroke(const QVector<QPoint>& pixels)
{
  if(m_busy)
  {
    m_status->setText("busy: wait for the segmentation, or cancel it (Esc)");
    return;
  }
  if(!m_session->segmented())
  {
    m_status->setText("no segmentation to correct: open a scan (Ctrl+O)");
    return;
  }
  std::vector<Point> points;
  Pick first;
  for(const QPoint& p : pixels)
  {
    Point o, d;
    m_viewer->ray(p, o, d);
    const Pick pick = m_session->pick(o, d);
    if(!pick.hit)
      continue;
    if(!first.hit)
      first = pick;
    points.push_back(pick.point);
  }
  if(!first.hit)
  {
    m_status->setText("no surface there");
    return;
  }
  QMenu* menu = correction_menu(first, points);
  // closed without a choice: a frame without the stroke
  connect(menu, &QMenu::aboutToHide, this, [this]() {
    QTimer::singleShot(0, this, [this]() {
      if(!m_busy)
        m_viewer->update();
    });
  });
  menu->popup(m_viewer->mapToGlobal(pixels.back()));
}

void Main_window::show_occlusal_view()
{
  if(m_busy || !m_session->has_scan())
    return;
  const Point up = m_session->up();
  // the front: from the teeth's centre towards the incisors', in the occlusal plane
  double all[3] = {0, 0, 0}, front[3] = {0, 0, 0};
  int n_all = 0, n_front = 0;
  for(const Tooth_info& t : m_session->teeth())
  {
    for(int j = 0; j < 3; ++j)
      all[j] += t.anchor[j];
    ++n_all;
    if(t.fdi % 10 == 1 || t.fdi % 10 == 2)
    {
      for(int j = 0; j < 3; ++j)
        front[j] += t.anchor[j];
      ++n_front;
    }
  }
  Point f = m_session->first_axis();
  if(n_front > 0 && n_all > n_front)
  {
    for(int j = 0; j < 3; ++j)
      f[j] = front[j] / n_front - all[j] / n_all;
  }
  const double d = f[0] * up[0] + f[1] * up[1] + f[2] * up[2];
  for(int j = 0; j < 3; ++j)
    f[j] -= d * up[j];
  const double l = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  if(l < 1e-9)
    f = m_session->first_axis();
  m_viewer->show_occlusal(up, f);
}

void Main_window::toggle_help()
{
  m_help->setVisible(!m_help->isVisible());
  m_help->setFixedWidth(std::max(200, std::min(620, m_viewer->width() - 32)));
  m_help->adjustSize();
  m_help->move(16, 16);
  m_help->raise();
}

void Main_window::dragEnterEvent(QDragEnterEvent* e)
{
  if(e->mimeData()->hasUrls())
    e->acceptProposedAction();
}

void Main_window::dropEvent(QDropEvent* e)
{
  const QList<QUrl> urls = e->mimeData()->urls();
  if(!urls.isEmpty() && urls.front().isLocalFile())
    open_file(urls.front().toLocalFile());
}

void Main_window::resizeEvent(QResizeEvent* e)
{
  QMainWindow::resizeEvent(e);
  if(m_help->isVisible())
  {
    m_help->setFixedWidth(std::max(200, std::min(620, m_viewer->width() - 32)));
    m_help->adjustSize();
  }
  m_help->move(16, 16);
}

} // namespace Dental_segmentation_demo
