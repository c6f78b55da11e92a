// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Dental_segmentation_demo [SCAN] [--screenshot OUT.png] [--size WIDTHxHEIGHT]
//
// Opens SCAN (STL, OBJ, PLY, OFF; or from the File menu, or dropped on the window), segments it on
// a worker thread and shows the teeth; Shift + click or Shift + drag corrects them. With
// --screenshot, segments SCAN, saves the occlusal view as a PNG and exits: 0, or 2 when the file
// cannot be read, 3 when it cannot be segmented (with the library's message on stderr).
#include "Main_window.h"

#include <CGAL/Qt/init_ogl_context.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QImage>

#include <cstdio>

int main(int argc, char** argv)
{
  // the OpenGL 4.3 core context CGAL's viewers ask for (the viewer falls back to GLSL ES 1.0)
  CGAL::Qt::init_ogl_context(4, 3);
  QApplication app(argc, argv);
  QApplication::setApplicationName("Dental_segmentation_demo");
  QCommandLineParser parser;
  parser.setApplicationDescription("Look at a tooth segmentation and correct it with the mouse (CGAL Dental_segmentation).");
  parser.addHelpOption();
  parser.addPositionalArgument("scan", "a scan to open (STL, OBJ, PLY, OFF), in mm");
  QCommandLineOption screenshot("screenshot", "segment the scan, save the occlusal view as a PNG and exit", "OUT.png");
  QCommandLineOption size("size", "the window's size (default 1100x720)", "WIDTHxHEIGHT", "1100x720");
  parser.addOption(screenshot);
  parser.addOption(size);
  parser.process(app);
  const QStringList args = parser.positionalArguments();
  const QStringList wh = parser.value(size).split('x');
  Dental_segmentation_demo::Main_window window;
  if(wh.size() == 2 && wh[0].toInt() > 0 && wh[1].toInt() > 0)
    window.resize(wh[0].toInt(), wh[1].toInt());
  if(parser.isSet(screenshot))
  {
    if(args.size() != 1)
    {
      std::fprintf(stderr, "Dental_segmentation_demo: --screenshot needs one scan\n");
      return 1;
    }
    window.show();
    app.processEvents();
    const QString error = window.open_and_segment_now(args.front());
    if(!error.isEmpty())
    {
      std::fprintf(stderr, "Dental_segmentation_demo: %s\n", qPrintable(error));
      return window.session().has_scan() ? 3 : 2;
    }
    app.processEvents();
    const QImage image = window.viewer()->grabFramebuffer();
    if(image.isNull() || !image.save(parser.value(screenshot)))
    {
      std::fprintf(stderr, "Dental_segmentation_demo: %s: cannot write the screenshot\n", qPrintable(parser.value(screenshot)));
      return 2;
    }
    std::printf("%s\nwrote %s (%dx%d)\n", window.session().summary().c_str(), qPrintable(parser.value(screenshot)),
                image.width(), image.height());
    return 0;
  }
  window.show();
  if(args.size() >= 1)
    window.open_file(args.front());
  return app.exec();
}
