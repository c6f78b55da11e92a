# The Qt demo: look at a segmentation and correct it with the mouse, on CGAL's Qt5 viewer
# (CGAL::QGLViewer of libcgal-qt5-dev). Built when Qt5 (Widgets, OpenGL, Test) and CGAL_Qt5 are
# found: Debian qtbase5-dev libcgal-qt5-dev libqglviewer-dev-qt5.
find_package(CGAL QUIET COMPONENTS Qt5)
find_package(Qt5 QUIET COMPONENTS Widgets OpenGL Test)
if(NOT CGAL_Qt5_FOUND OR NOT Qt5Widgets_FOUND OR NOT Qt5OpenGL_FOUND OR NOT Qt5Test_FOUND)
  message(STATUS "Dental_segmentation: the demo is not built: it needs Qt5 and CGAL_Qt5 "
                 "(Debian: qtbase5-dev libcgal-qt5-dev libqglviewer-dev-qt5)")
  return()
endif()
message(STATUS "Dental_segmentation: the Qt demo is built (Qt ${Qt5Widgets_VERSION})")

# the one translation unit on the package (no Qt), with the examples' precompiled header
add_library(dental_segmentation_demo_session STATIC Scan_session.cpp)
target_link_libraries(dental_segmentation_demo_session PUBLIC dental_segmentation_compiled_tooth_meshes)
target_compile_options(dental_segmentation_demo_session PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
dental_segmentation_use_precompiled_headers(dental_segmentation_demo_session)

# the window and the viewer (Qt, CGAL's viewer; no package header)
add_library(dental_segmentation_demo_gui STATIC Viewer.cpp Main_window.cpp)
set_target_properties(dental_segmentation_demo_gui PROPERTIES AUTOMOC ON)
target_link_libraries(dental_segmentation_demo_gui PUBLIC dental_segmentation_demo_session CGAL::CGAL_Qt5
                                                          Qt5::Widgets Qt5::OpenGL)
target_compile_definitions(dental_segmentation_demo_gui PUBLIC QT_NO_KEYWORDS)
target_compile_options(dental_segmentation_demo_gui PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})

add_executable(Dental_segmentation_demo main.cpp)
target_link_libraries(Dental_segmentation_demo PRIVATE dental_segmentation_demo_gui)
target_compile_options(Dental_segmentation_demo PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})

if(DENTAL_SEGMENTATION_BUILD_TESTS)
  add_executable(test_dental_segmentation_demo test_demo.cpp)
  target_link_libraries(test_dental_segmentation_demo PRIVATE dental_segmentation_demo_gui Qt5::Test)
  target_compile_options(test_dental_segmentation_demo PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
  find_program(DENTAL_SEGMENTATION_XVFB_RUN xvfb-run)
  if(DENTAL_SEGMENTATION_XVFB_RUN)
    add_test(NAME demo_corrections_with_the_mouse
             COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:Dental_segmentation_demo>
                     -DTEST=$<TARGET_FILE:test_dental_segmentation_demo> -DTOOL=$<TARGET_FILE:make_synthetic_jaw>
                     -DEVAL=$<TARGET_FILE:evaluate_segmentation> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/demo_test
                     -DXVFB=${DENTAL_SEGMENTATION_XVFB_RUN} -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.cmake)
    # the clicks' times on the 100k-face real scan, when the real scans are there (printed)
    set(real_scan ${DENTAL_SEGMENTATION_EVAL_DIR}/tai_hsien_mesh_labeler/Example_01.ply)
    if(EXISTS ${real_scan})
      add_test(NAME demo_click_time_on_a_real_scan
               COMMAND ${DENTAL_SEGMENTATION_XVFB_RUN} -a -f ${CMAKE_CURRENT_BINARY_DIR}/demo_real_scan.xauthority
                       -s "-screen 0 1280x1024x24"
                       $<TARGET_FILE:test_dental_segmentation_demo> ${real_scan}
                       ${CMAKE_CURRENT_BINARY_DIR}/demo_real_scan --timing-only)
    else()
      message(STATUS "Dental_segmentation: the demo's real-scan timing is not run (no ${real_scan})")
    endif()
  else()
    message(STATUS "Dental_segmentation: the demo's test needs xvfb-run (Debian: xvfb xauth); not run")
  endif()
endif()
