// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The demo's window: the viewer, the list of teeth, the menus and the worker thread that reads,
// segments and corrects while the window stays responsive.
#ifndef DENTAL_SEGMENTATION_DEMO_MAIN_WINDOW_H
#define DENTAL_SEGMENTATION_DEMO_MAIN_WINDOW_H

#include "Scan_session.h"
#include "Viewer.h"

#include <QElapsedTimer>
#include <QMainWindow>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QThread;

namespace Dental_segmentation_demo {

class Main_window : public QMainWindow
{
  Q_OBJECT
public:
  explicit Main_window(QWidget* parent = nullptr);
  ~Main_window() override;

  /// opens and segments a scan on the worker thread (the window shows its progress)
  void open_file(const QString& file);
  /// the same, on this thread, for --screenshot; returns the error message, empty on success
  QString open_and_segment_now(const QString& file);
  /// the corrections: each becomes an undoable step, applied on the worker thread
  void correct(const Correction& c);
  void undo();
  void redo();
  /// writes BASE.ply, BASE.json and BASE_teeth/ (the labelled PLY, the Teeth3DS labels, the tooth
  /// meshes), on this thread (File / Save does it on the worker); returns the error, empty on success
  QString save_all(const QString& base);

  bool busy() const { return m_busy; }
  Scan_session& session() { return *m_session; }
  Viewer* viewer() { return m_viewer; }
  std::size_t history_size() const { return m_history.size(); }
  const std::vector<Correction>& history() const { return m_history; }
  std::size_t applied_corrections() const { return m_applied; }
  /// the last correction: from the choice in the menu to the first frame drawn with its labels,
  /// and the library's share of it (milliseconds; negative before the first)
  double last_correction_ms() const { return m_last_correction_ms; }
  double last_update_ms() const { return m_last_update_ms; }
  /// of which drawing the frame (OpenGL, waited for)
  double last_draw_ms() const { return m_last_draw_ms; }
  /// a tooth's colour on the scan and in the list (by FDI number; RGB in [0, 1])
  static std::array<float, 3> tooth_colour(const Tooth_info& t);
  /// the tooth selected in the list and lit on the scan (0: none)
  int highlighted() const { return m_highlight; }
  /// the list of teeth
  QTableWidget* teeth_table() { return m_table; }
  /// the last error shown in a dialog
  const QString& last_error() const { return m_last_error; }
  /// the correction menu for a pick (also what Shift + click opens)
  QMenu* correction_menu(const Pick& pick, const std::vector<Point>& stroke);

public Q_SLOTS:
  void show_occlusal_view();

Q_SIGNALS:
  /// a job (open, segment, correct, undo, redo) ended; `ok` false on an error or a cancel
  void job_finished(bool ok);

protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

private:
  typedef std::function<void(const Scan_session::Progress&)> Work;
  void run(const QString& what, int steps, Work work, std::function<void()> done);
  void show_error(const QString& title, const QString& message);
  void refresh(bool new_mesh);
  void refresh_colours();
  void fill_table();
  void update_actions();
  void stroke(const QVector<QPoint>& pixels);
  void save_dialog();
  void toggle_help();

  std::unique_ptr<Scan_session> m_session;
  Viewer* m_viewer = nullptr;
  QTableWidget* m_table = nullptr;
  QProgressBar* m_progress = nullptr;
  QPushButton* m_cancel = nullptr;
  QLabel* m_status = nullptr;
  QLabel* m_help = nullptr;
  QAction *m_undo = nullptr, *m_redo = nullptr, *m_save = nullptr, *m_field = nullptr, *m_isoloops = nullptr,
          *m_seeds = nullptr, *m_boundaries = nullptr, *m_numbers = nullptr;
  QThread* m_thread = nullptr;
  std::atomic<bool> m_cancelled{false};
  bool m_busy = false;
  unsigned m_job = 0;
  std::vector<Correction> m_history; // every correction given, undone ones after m_applied
  std::size_t m_applied = 0;
  QElapsedTimer m_click;
  bool m_timing = false;
  double m_last_correction_ms = -1, m_last_update_ms = -1, m_last_draw_ms = -1;
  bool m_table_dirty = false;
  int m_highlight = 0; // the tooth selected in the list, lit on the scan (0: none)
  bool m_colours_pending = false; // asked for while the worker had the session
  QString m_last_error;
  std::string m_shown_file; // the scan the viewer shows
};

} // namespace Dental_segmentation_demo

#endif
