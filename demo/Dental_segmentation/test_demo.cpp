// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The demo driven with the mouse through QTest (run under xvfb-run by ctest):
//
//   test_dental_segmentation_demo JAW.ply OUT_DIR [BAD_FILE...]
//   test_dental_segmentation_demo SCAN OUT_DIR --timing-only
//
// opens a generated jaw and waits for its segmentation; Shift + clicks a tooth's crown and removes
// it from the menu; Shift + clicks the same spot and chooses "new tooth": the tooth's region must
// be back (IoU >= 0.9 with the generator's label); undo brings the removal back, redo the tooth;
// saves the files at each step and reads them back; takes screenshots (OUT_DIR/demo_*.png) and
// checks they show the scan and its teeth' colours; then opens each bad file: an error dialog with
// the library's message, never a crash, and the window still segments the jaw afterwards.
// Prints the time from the menu choice to the redrawn labels (not asserted).
#include "Main_window.h"

#include <CGAL/Qt/init_ogl_context.h>

#include <QAction>
#include <QApplication>
#include <QColor>
#include <QDir>
#include <QEventLoop>
#include <QTimer>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QUrl>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QTableWidget>
#include <QTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <string>

using namespace Dental_segmentation_demo;

namespace {

int failures = 0;

#define CHECK(condition, ...)                                                                                \
  do                                                                                                         \
  {                                                                                                          \
    if(!(condition))                                                                                         \
    {                                                                                                        \
      ++failures;                                                                                            \
      std::printf("FAILED line %d: %s: ", __LINE__, #condition);                                             \
      std::printf(__VA_ARGS__);                                                                              \
      std::printf("\n");                                                                                     \
    }                                                                                                        \
  } while(false)

// waits (the event loop running) until `done`, at most `seconds`
bool wait_for(const std::function<bool()>& done, double seconds)
{
  QElapsedTimer t;
  t.start();
  while(!done())
  {
    if(t.elapsed() > 1000 * seconds)
      return false;
    // an event loop, as the application's (QTest::qWait sleeps between its passes, which would
    // count in the times measured)
    QEventLoop loop;
    QTimer::singleShot(5, &loop, &QEventLoop::quit);
    loop.exec();
  }
  return true;
}

bool wait_idle(Main_window& w, double seconds = 300)
{
  QTest::qWait(20);
  return wait_for([&]() { return !w.busy(); }, seconds);
}

// the popup menu a Shift + click or a stroke opened, waited for (null after 10 s)
QMenu* wait_for_menu()
{
  QMenu* menu = nullptr;
  wait_for([&]() { return (menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())) != nullptr; }, 10);
  return menu;
}

// Shift + click at a pixel of the viewer, then the action `name` of the menu that opens
bool click_and_choose(Main_window& w, const QPoint& pixel, const QString& name)
{
  QTest::mouseClick(w.viewer(), Qt::LeftButton, Qt::ShiftModifier, pixel);
  QMenu* menu = wait_for_menu();
  if(menu == nullptr)
  {
    std::printf("no menu opened at (%d, %d)\n", pixel.x(), pixel.y());
    return false;
  }
  QAction* action = menu->findChild<QAction*>(name);
  QStringList names;
  for(QAction* a : menu->findChildren<QAction*>())
    names << a->objectName();
  if(action == nullptr)
  {
    std::printf("the menu has no '%s' (it has: %s)\n", qPrintable(name), qPrintable(names.join(", ")));
    menu->close();
    return false;
  }
  menu->close();
  action->trigger();
  return true;
}

// IoU of {labels == a} and {reference == b}
double iou(const std::vector<int>& labels, int a, const std::vector<int>& reference, int b)
{
  std::size_t both = 0, either = 0;
  for(std::size_t i = 0; i < labels.size(); ++i)
  {
    const bool x = labels[i] == a, y = reference[i] == b;
    both += x && y;
    either += x || y;
  }
  return either == 0 ? 0. : double(both) / double(either);
}

// the most frequent reference label on the faces labelled `a`
int majority(const std::vector<int>& labels, int a, const std::vector<int>& reference)
{
  std::map<int, std::size_t> count;
  for(std::size_t i = 0; i < labels.size(); ++i)
    if(labels[i] == a)
      ++count[reference[i]];
  int best = -1;
  std::size_t most = 0;
  for(const auto& c : count)
    if(c.second > most)
    {
      most = c.second;
      best = c.first;
    }
  return best;
}

// share of pixels unlike the background, and the tooth colours seen (hue bins of saturated pixels
// matching a tooth's palette colour, each on at least 0.05 % of the image)
void look_at(const QImage& image, const std::vector<Tooth_info>& teeth, double& scan_share, std::size_t& colours)
{
  const QColor background = image.pixelColor(2, image.height() - 3);
  std::size_t scan = 0;
  std::map<int, std::size_t> hue_pixels;
  std::set<int> tooth_hues;
  for(const Tooth_info& t : teeth)
  {
    const std::array<float, 3> c = Main_window::tooth_colour(t);
    const QColor q = QColor::fromRgbF(c[0], c[1], c[2]);
    if(q.hsvSaturationF() > 0.35)
      tooth_hues.insert(q.hsvHue() / 8);
  }
  for(int y = 0; y < image.height(); ++y)
    for(int x = 0; x < image.width(); ++x)
    {
      const QColor p = image.pixelColor(x, y);
      if(std::abs(p.red() - background.red()) + std::abs(p.green() - background.green()) +
             std::abs(p.blue() - background.blue()) > 30)
        ++scan;
      if(p.hsvSaturationF() > 0.35 && p.valueF() > 0.2)
        ++hue_pixels[p.hsvHue() / 8];
    }
  scan_share = double(scan) / double(image.width() * image.height());
  colours = 0;
  for(int h : tooth_hues)
    if(hue_pixels[h] > std::size_t(0.0005 * image.width() * image.height()))
      ++colours;
}

} // namespace

int main(int argc, char** argv)
{
  CGAL::Qt::init_ogl_context(4, 3);
  QApplication app(argc, argv);
  if(argc < 3)
  {
    std::printf("usage: %s JAW.ply OUT_DIR [BAD_FILE...]\n", argv[0]);
    return 2;
  }
  const QString jaw = argv[1], out = argv[2];
  QDir().mkpath(out);
  Main_window w;
  w.resize(1000, 720);
  w.show();
  CHECK(QTest::qWaitForWindowExposed(&w), "the window is not shown");

  // open and segment, on the worker thread; the window answers meanwhile
  QElapsedTimer timer;
  timer.start();
  w.open_file(jaw);
  CHECK(w.busy(), "the segmentation does not run on the worker thread");
  std::size_t events_while_busy = 0;
  while(w.busy() && timer.elapsed() < 300000)
  {
    QTest::qWait(5);
    ++events_while_busy;
  }
  CHECK(!w.busy(), "the segmentation did not end");
  std::printf("opened and segmented %s in %.2f s (the event loop ran %zu times meanwhile)\n", qPrintable(jaw),
              1e-3 * double(timer.elapsed()), events_while_busy);
  CHECK(events_while_busy >= 10, "the window did not answer while it segmented (%zu passes of its event loop)",
        events_while_busy);
  Scan_session& s = w.session();
  CHECK(s.segmented(), "not segmented: %s", qPrintable(w.last_error()));
  if(!s.segmented())
    return 1;
  const std::vector<int> truth = s.file_labels();
  CHECK(!truth.empty(), "the generated jaw has no labels");
  const std::vector<Tooth_info> teeth0 = s.teeth();
  const std::vector<int> labels0 = s.labels_on_file_faces();
  std::printf("%s\n", s.summary().c_str());
  CHECK(teeth0.size() >= 12, "%zu teeth", teeth0.size());
  QTest::qWait(100);
  const QImage shot = w.viewer()->grabFramebuffer();
  shot.save(out + "/demo_segmented.png");
  double share = 0;
  std::size_t colours = 0;
  look_at(shot, teeth0, share, colours);
  std::printf("screenshot %dx%d: %.0f %% of it the scan, %zu tooth colours seen\n", shot.width(), shot.height(),
              100 * share, colours);
  CHECK(share > 0.15, "the screenshot shows little of the scan (%.3f)", share);
  CHECK(colours >= 8, "only %zu tooth colours in the screenshot", colours);
  w.grab().save(out + "/demo_window.png");
  CHECK(w.save_all(out + "/before").isEmpty(), "save after the segmentation");

  // the time from the menu choice to the redrawn labels, over clicks on each tooth's crown ("tooth
  // NN": more seeds for it; one update() each), printed, not asserted
  auto time_clicks = [&]() {
    std::vector<double> total, library, drawing;
    const std::vector<Tooth_info> teeth = s.teeth();
    for(const Tooth_info& t : teeth)
    {
      const QPointF p = w.viewer()->project(t.anchor);
      if(!click_and_choose(w, QPoint(int(std::lround(p.x())), int(std::lround(p.y()))), QString("tooth_%1").arg(t.label)))
        continue;
      CHECK(wait_idle(w) && wait_for([&]() { return w.last_correction_ms() >= 0; }, 10), "tooth %d's click", t.label);
      total.push_back(w.last_correction_ms());
      library.push_back(w.last_update_ms());
      drawing.push_back(w.last_draw_ms());
    }
    CHECK(total.size() == teeth.size(), "%zu of %zu clicks made a correction", total.size(), teeth.size());
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0. : v[v.size() / 2];
    };
    std::printf("%zu clicks on %zu faces, from the menu to the labels drawn: median %.1f ms, worst %.1f ms "
                "(the library: median %.1f ms; the drawing: median %.1f ms)\n",
                total.size(), s.number_of_faces(), median(total), total.empty() ? 0. : *std::max_element(total.begin(), total.end()),
                median(library), median(drawing));
  };
  if(argc == 4 && std::string(argv[3]) == "--timing-only")
  {
    // a real scan (no generator's labels to check against): the clicks' times only
    time_clicks();
    std::printf("%s\n", failures == 0 ? "all checks passed" : "SOME CHECKS FAILED");
    return failures == 0 ? 0 : 1;
  }

  // the tooth: a premolar or canine in the middle of the list, clicked at its number's pixel
  // (straight above its region's centre in the occlusal view)
  const Tooth_info tooth = teeth0[teeth0.size() / 2 - 2];
  const int truth_label = majority(labels0, tooth.label, truth);
  const QPointF at = w.viewer()->project(tooth.anchor);
  const QPoint pixel(int(std::lround(at.x())), int(std::lround(at.y())));
  std::printf("tooth %d (FDI %d, the generator's label %d, IoU %.3f) at pixel (%d, %d)\n", tooth.label, tooth.fdi,
              truth_label, iou(labels0, tooth.label, truth, truth_label), pixel.x(), pixel.y());
  CHECK(iou(labels0, tooth.label, truth, truth_label) >= 0.9, "the tooth is not found before the corrections");

  // remove it
  CHECK(click_and_choose(w, pixel, "remove_tooth"), "remove");
  CHECK(wait_idle(w), "the removal did not end");
  wait_for([&]() { return w.last_correction_ms() >= 0; }, 10);
  const std::vector<int> removed = s.labels_on_file_faces();
  CHECK(s.teeth().size() == teeth0.size() - 1, "%zu teeth after the removal", s.teeth().size());
  std::size_t left = 0, gone = 0;
  for(std::size_t i = 0; i < truth.size(); ++i)
    if(truth[i] == truth_label)
    {
      ++gone;
      left += removed[i] == 0;
    }
  std::printf("removed: %zu of the tooth's %zu faces are gingiva; %.1f ms from the menu to the labels drawn (library %.1f ms, drawing %.1f ms)\n",
              left, gone, w.last_correction_ms(), w.last_update_ms(), w.last_draw_ms());
  CHECK(left > 0.8 * gone, "the removed tooth's region is not gingiva (%zu of %zu)", left, gone);
  QTest::qWait(50);
  w.viewer()->grabFramebuffer().save(out + "/demo_removed.png");

  // the same spot, "new tooth": the tooth is back
  CHECK(click_and_choose(w, pixel, "new_tooth"), "new tooth");
  CHECK(wait_idle(w), "the new tooth did not end");
  wait_for([&]() { return w.last_correction_ms() >= 0; }, 10);
  QTest::qWait(50);
  const std::vector<int> added = s.labels_on_file_faces();
  const std::vector<Tooth_info> teeth_added = s.teeth();
  auto same_teeth = [&](const std::vector<Tooth_info>& a, const std::vector<Tooth_info>& b) {
    if(a.size() != b.size())
      return false;
    for(std::size_t i = 0; i < a.size(); ++i)
      if(a[i].fdi != b[i].fdi || a[i].proposed_fdi != b[i].proposed_fdi || a[i].area != b[i].area ||
         a[i].confidence != b[i].confidence)
      {
        std::printf("tooth %zu: area %.3f / %.3f, confidence %.3f / %.3f\n", i + 1, a[i].area, b[i].area, a[i].confidence,
                    b[i].confidence);
        return false;
      }
    return true;
  };
  CHECK(s.teeth().size() == teeth0.size(), "%zu teeth after the new tooth", s.teeth().size());
  const int new_label = int(s.teeth().size());
  const double back = iou(added, new_label, truth, truth_label);
  std::printf("new tooth %d: IoU %.3f with the generator's tooth; %.1f ms from the menu to the labels drawn (library %.1f ms, drawing %.1f ms)\n",
              new_label, back, w.last_correction_ms(), w.last_update_ms(), w.last_draw_ms());
  CHECK(back >= 0.9, "the new tooth's IoU is %.3f", back);
  // numbered by the library (its neighbours leave its number free), so no number is proposed
  CHECK(s.teeth().back().fdi == tooth.fdi && s.teeth().back().proposed_fdi == 0,
        "the new tooth is FDI %d (proposed %d), it was %d", s.teeth().back().fdi, s.teeth().back().proposed_fdi, tooth.fdi);
  w.viewer()->grabFramebuffer().save(out + "/demo_new_tooth.png");

  // undo: the removal is back; redo: the tooth
  QElapsedTimer undo_timer;
  undo_timer.start();
  w.undo();
  CHECK(wait_idle(w), "undo did not end");
  std::printf("undo (the seeds kept before the new tooth given back, one update()): %.0f ms\n",
              double(undo_timer.elapsed()));
  CHECK(s.labels_on_file_faces() == removed, "undo does not give the labels after the removal");
  CHECK(w.applied_corrections() == 1 && w.history_size() == 2, "history %zu of %zu", w.applied_corrections(), w.history_size());
  const QString removed_base = out + "/removed";
  CHECK(w.save_all(removed_base).isEmpty(), "save after undo");
  w.redo();
  CHECK(wait_idle(w), "redo did not end");
  CHECK(s.labels_on_file_faces() == added, "redo does not give the labels of the new tooth");
  CHECK(same_teeth(s.teeth(), teeth_added), "redo does not give the teeth of the new tooth");
  const QString restored_base = out + "/restored";
  CHECK(w.save_all(restored_base).isEmpty(), "save after redo");
  // two undos and two redos: the same again
  w.undo();
  CHECK(wait_idle(w), "undo");
  w.undo();
  CHECK(wait_idle(w), "undo");
  CHECK(s.labels_on_file_faces() == labels0, "two undos do not give the first labels");
  w.redo();
  CHECK(wait_idle(w), "redo");
  w.redo();
  CHECK(wait_idle(w), "redo");
  CHECK(s.labels_on_file_faces() == added, "two redos do not give the labels of the new tooth");

  // the saved files hold what the demo shows
  for(const auto& saved : {std::make_pair(removed_base, removed), std::make_pair(restored_base, added)})
  {
    Scan_session back_in;
    try
    {
      back_in.open((saved.first + ".ply").toStdString());
      CHECK(back_in.file_labels() == saved.second, "%s.ply holds other labels", qPrintable(saved.first));
    }
    catch(const std::exception& e)
    {
      CHECK(false, "%s.ply: %s", qPrintable(saved.first), e.what());
    }
    CHECK(QFileInfo(saved.first + ".json").size() > 0, "no JSON");
    CHECK(QDir(saved.first + "_teeth").entryList({"*.ply"}).size() >= int(teeth0.size()) - 1, "tooth meshes");
  }

  // the overlays, as the manual shows them, through the View menu's actions
  auto action = [&](const char* name) {
    QAction* a = w.findChild<QAction*>(name);
    CHECK(a != nullptr, "no action %s", name);
    return a;
  };
  if(QAction* seeds = action("toggle_s"))
    seeds->trigger();
  if(QAction* isoloops = action("toggle_i"))
    isoloops->trigger();
  CHECK(w.viewer()->show_seeds && w.viewer()->show_isoloops, "the seeds and isoloops toggles");
  QTest::qWait(50);
  w.viewer()->grabFramebuffer().save(out + "/demo_seeds_isoloops.png");
  for(const char* name : {"toggle_s", "toggle_i"})
    if(QAction* a = action(name))
      a->trigger();
  // the field: blue (0), white (0.5) and red (1) teeth
  if(QAction* field = action("toggle_f"))
  {
    field->trigger();
    QTest::qWait(50);
    const QImage f = w.viewer()->grabFramebuffer();
    f.save(out + "/demo_field.png");
    std::size_t red = 0, blue = 0;
    for(int y = 0; y < f.height(); ++y)
      for(int x = 0; x < f.width(); ++x)
      {
        const QColor p = f.pixelColor(x, y);
        red += p.red() > 2 * p.blue() + 40 && p.red() > 2 * p.green();
        blue += p.blue() > 2 * p.red() + 40 && p.blue() > 2 * p.green();
      }
    std::printf("the field: %zu red and %zu blue pixels\n", red, blue);
    CHECK(red > 2000 && blue > 2000, "the field's picture has %zu red and %zu blue pixels", red, blue);
    field->trigger();
  }
  // a tooth selected in the list is lit on the scan (brighter), and unlit when the selection goes
  {
    QTest::qWait(150); // the list is filled after the frame
    const QImage plain = w.viewer()->grabFramebuffer();
    w.teeth_table()->setCurrentCell(2, 0);
    CHECK(w.highlighted() == s.teeth()[2].label, "selecting row 3 lights tooth %d", w.highlighted());
    QTest::qWait(50);
    const QImage lit = w.viewer()->grabFramebuffer();
    std::size_t changed = 0;
    for(int y = 0; y < lit.height(); ++y)
      for(int x = 0; x < lit.width(); ++x)
        changed += lit.pixel(x, y) != plain.pixel(x, y);
    std::printf("tooth %d lit from the list: %zu pixels changed\n", w.highlighted(), changed);
    CHECK(changed > 500, "lighting a tooth changed %zu pixels", changed);
    lit.save(out + "/demo_selected.png");
    w.teeth_table()->clearSelection();
    CHECK(w.highlighted() == 0, "the light stays after the selection went");
  }

  // the help overlay, on the window's picture
  if(QAction* help = action("help"))
  {
    help->trigger();
    QTest::qWait(50);
    const QLabel* overlay = w.findChild<QLabel*>("help_overlay");
    CHECK(overlay != nullptr && overlay->isVisible(), "no help overlay");
    w.grab().save(out + "/demo_help.png");
    help->trigger();
    CHECK(overlay == nullptr || !overlay->isVisible(), "the help overlay stays");
  }

  // a stroke: Shift + drag across the new tooth's crown, "tooth NN" (its own): one correction of
  // several points
  {
    const std::size_t before = w.history_size();
    const QPoint a = pixel + QPoint(0, 0), b = pixel + QPoint(12, 6);
    QTest::mousePress(w.viewer(), Qt::LeftButton, Qt::ShiftModifier, a);
    for(int k = 1; k <= 4; ++k)
    {
      QMouseEvent move(QEvent::MouseMove, a + (b - a) * k / 4, Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
      QApplication::sendEvent(w.viewer(), &move);
    }
    QTest::mouseRelease(w.viewer(), Qt::LeftButton, Qt::ShiftModifier, b);
    QMenu* menu = wait_for_menu();
    CHECK(menu != nullptr, "no menu after a stroke");
    if(menu)
    {
      QAction* tooth_action = menu->findChild<QAction*>(QString("tooth_%1").arg(new_label));
      CHECK(tooth_action != nullptr, "the stroke's menu has no tooth %d", new_label);
      menu->close();
      if(tooth_action)
      {
        tooth_action->trigger();
        CHECK(wait_idle(w), "stroke");
        CHECK(w.history_size() == before + 1, "a stroke is not one correction");
        CHECK(w.history().back().points.size() >= 3, "the stroke gave %zu point(s)", w.history().back().points.size());
      }
    }
  }

  time_clicks();

  // merge the second tooth into the first (the two last molars of one side): one region, the
  // union of the two; undo: the two again
  {
    const std::vector<int> before = s.labels_on_file_faces();
    const std::size_t count = s.teeth().size();
    const Tooth_info second = s.teeth()[1];
    const int a = majority(before, 1, truth), b = majority(before, 2, truth);
    const QPointF p = w.viewer()->project(second.anchor);
    CHECK(click_and_choose(w, QPoint(int(std::lround(p.x())), int(std::lround(p.y()))), "merge_into_1"), "merge");
    CHECK(wait_idle(w), "merge");
    const std::vector<int> merged = s.labels_on_file_faces();
    CHECK(s.teeth().size() == count - 1, "%zu teeth after the merge, %zu before", s.teeth().size(), count);
    std::vector<int> union_truth = truth;
    for(int& l : union_truth)
      l = l == b ? a : l;
    const double m = iou(merged, 1, union_truth, a);

    std::printf("merged teeth 1 and 2: IoU %.3f with the union of the generator's two\n", m);
    CHECK(m >= 0.9, "the merged region's IoU with the two teeth is %.3f", m);
    w.undo();
    CHECK(wait_idle(w), "undo the merge");
    CHECK(s.labels_on_file_faces() == before, "undo does not bring the two teeth back");
  }

  // "number it": the third tooth one place towards the midline; the teeth beyond it follow, no
  // label changes; undo: the numbers of before
  {
    const std::vector<int> before = s.labels_on_file_faces();
    std::vector<int> numbers;
    for(const Tooth_info& t : s.teeth())
      numbers.push_back(t.fdi);
    const Tooth_info third = s.teeth()[2];
    const int wanted = third.fdi - 1;
    const QPointF p = w.viewer()->project(third.anchor);
    CHECK(click_and_choose(w, QPoint(int(std::lround(p.x())), int(std::lround(p.y()))), QString("number_%1").arg(wanted)),
          "number it");
    CHECK(wait_idle(w), "number it");
    std::vector<int> after;
    for(const Tooth_info& t : s.teeth())
      after.push_back(t.fdi);
    std::printf("tooth 3 numbered %d (was %d): the numbers now", wanted, third.fdi);
    for(int f : after)
      std::printf(" %d", f);
    std::printf("\n");
    CHECK(s.teeth()[2].fdi == wanted, "tooth 3 is %d after numbering it %d", s.teeth()[2].fdi, wanted);
    std::vector<int> distinct;
    for(int f : after)
      if(f > 0)
        distinct.push_back(f);
    std::sort(distinct.begin(), distinct.end());
    CHECK(std::adjacent_find(distinct.begin(), distinct.end()) == distinct.end(), "two teeth have one number");
    CHECK(s.labels_on_file_faces() == before, "numbering a tooth changed the labels");
    w.undo();
    CHECK(wait_idle(w), "undo the number");
    std::vector<int> undone;
    for(const Tooth_info& t : s.teeth())
      undone.push_back(t.fdi);
    CHECK(undone == numbers, "undo does not bring the numbers back");
  }

  // the new tooth (the last label, out of arch order): its menu offers to merge it into its
  // neighbours along the arch, the teeth numbered 33 and 31 (not labels 13 and 15)
  {
    const Tooth_info added_tooth = s.teeth().back();
    int n33 = 0, n31 = 0;
    for(const Tooth_info& t : s.teeth())
    {
      n33 = t.fdi == tooth.fdi + 1 ? t.label : n33;
      n31 = t.fdi == tooth.fdi - 1 ? t.label : n31;
    }
    const QPointF p = w.viewer()->project(added_tooth.anchor);
    QTest::mouseClick(w.viewer(), Qt::LeftButton, Qt::ShiftModifier, QPoint(int(std::lround(p.x())), int(std::lround(p.y()))));
    QMenu* menu = wait_for_menu();
    CHECK(menu != nullptr, "no menu on the new tooth");
    if(menu)
    {
      QStringList merges;
      for(QAction* a : menu->findChildren<QAction*>())
        if(a->objectName().startsWith("merge_into_"))
          merges << a->objectName();
      merges.sort();
      QStringList expected{QString("merge_into_%1").arg(n33), QString("merge_into_%1").arg(n31)};
      expected.sort();
      std::printf("the new tooth %d's merges: %s\n", added_tooth.label, qPrintable(merges.join(", ")));
      CHECK(merges == expected, "the new tooth's merges are %s, not %s", qPrintable(merges.join(", ")),
            qPrintable(expected.join(", ")));
      menu->close();
    }
  }

  // "Segment again" cancelled (Esc) while it runs: the result and the history as they were
  {
    const std::vector<int> labels = s.labels_on_file_faces();
    const std::size_t applied = w.applied_corrections(), size = w.history_size();
    QApplication::setActiveWindow(&w);
    QAction* again = w.findChild<QAction*>("segment_again");
    CHECK(again != nullptr, "no Segment again");
    if(again)
      again->trigger();
    CHECK(w.busy(), "Segment again did not start");
    QTest::keyClick(&w, Qt::Key_Escape);
    CHECK(wait_idle(w), "the cancelled segmentation");
    CHECK(s.segmented() && s.labels_on_file_faces() == labels, "a cancelled Segment again changed the labels");
    CHECK(w.applied_corrections() == applied && w.history_size() == size,
          "a cancelled Segment again changed the history (%zu of %zu)", w.applied_corrections(), w.history_size());
    // and undo, redo go on from there
    w.undo();
    CHECK(wait_idle(w), "undo after the cancel");
    CHECK(w.applied_corrections() == applied - 1, "undo after the cancel");
    w.redo();
    CHECK(wait_idle(w), "redo after the cancel");
    CHECK(s.labels_on_file_faces() == labels, "undo and redo after the cancel do not give the labels back");
  }

  // a segmentation cancelled (Esc) while it runs: nothing left half done, then segmented again
  {
    // (the session is not read while the worker has it)
    QApplication::setActiveWindow(&w); // Esc is a shortcut of the active window (no window manager here)
    w.open_file(jaw);
    QTest::keyClick(&w, Qt::Key_Escape);
    CHECK(wait_idle(w), "the cancel");
    const bool cancelled = !s.segmented();
    std::printf("cancelled: %s\n", cancelled ? "yes (not segmented, no correction to undo)" : "no (it had ended)");
    CHECK(cancelled, "Esc did not cancel the segmentation");
    CHECK(w.history_size() == 0 && s.teeth().empty(), "a cancelled segmentation left teeth or corrections");
  }

  // a window closed while it segments: it stops its worker at the next stage and waits for it
  // (a watchdog ends the test if that hangs)
  {
    std::atomic<bool> gone{false};
    std::thread watchdog([&]() {
      for(int k = 0; k < 600 && !gone; ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if(!gone)
      {
        std::printf("FAILED: a window closed while it segmented did not close within 60 s\n");
        std::fflush(stdout);
        std::_Exit(3);
      }
    });
    Main_window* other = new Main_window;
    other->show();
    other->open_file(jaw);
    QTest::qWait(300);
    const bool was_busy = other->busy();
    QElapsedTimer t;
    t.start();
    other->close();
    delete other;
    gone = true;
    watchdog.join();
    std::printf("a window closed while it %s: gone in %.0f ms\n", was_busy ? "segmented" : "was idle", double(t.elapsed()));
  }

  // bad files: a dialog with the library's message, no crash; then the jaw again
  for(int i = 3; i < argc; ++i)
  {
    w.open_file(argv[i]);
    CHECK(wait_idle(w), "%s: did not end", argv[i]);
    QMessageBox* box = nullptr;
    wait_for([&]() { return (box = w.findChild<QMessageBox*>("error_dialog")) != nullptr; }, 5);
    CHECK(box != nullptr, "%s: no error dialog", argv[i]);
    std::printf("%s: \"%s\"\n", argv[i], qPrintable(w.last_error()));
    CHECK(!w.last_error().isEmpty(), "%s: no message", argv[i]);
    if(box)
    {
      box->close();
      QTest::qWait(10);
    }
    // Shift + click on whatever is shown: no crash
    QTest::mouseClick(w.viewer(), Qt::LeftButton, Qt::ShiftModifier, pixel);
    if(QMenu* m = qobject_cast<QMenu*>(QApplication::activePopupWidget()))
      m->close();
  }
  if(argc > 3)
  {
    // dropped on the window
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(jaw)});
    const QPoint centre(w.width() / 2, w.height() / 2);
    QDragEnterEvent enter(centre, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    CHECK(enter.isAccepted(), "the window does not accept a dragged file");
    QDropEvent drop(QPointF(centre), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &drop);
    CHECK(w.busy(), "a dropped file is not opened");
    CHECK(wait_idle(w), "the jaw again");
    CHECK(s.segmented() && s.labels_on_file_faces() == labels0, "the jaw after the bad files gives other labels");
  }
  std::printf("%s\n", failures == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failures == 0 ? 0 : 1;
}
