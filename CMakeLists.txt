# CGAL Dental_segmentation: automatic tooth segmentation of dental meshes (Liao et al. 2015).
cmake_minimum_required(VERSION 3.16)
project(CGAL_Dental_segmentation VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(DENTAL_SEGMENTATION_CCACHE ccache)
if(DENTAL_SEGMENTATION_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache caches the compiles that use a precompiled header (below) only with this sloppiness
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros
                                  "${DENTAL_SEGMENTATION_CCACHE}")
endif()

set(DENTAL_SEGMENTATION_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(DENTAL_SEGMENTATION_TOP_LEVEL ON)
endif()

option(DENTAL_SEGMENTATION_BUILD_EXAMPLES   "Build the example executables" ${DENTAL_SEGMENTATION_TOP_LEVEL})
option(DENTAL_SEGMENTATION_BUILD_TESTS      "Build the test suite" ${DENTAL_SEGMENTATION_TOP_LEVEL})
option(DENTAL_SEGMENTATION_BUILD_BENCHMARKS "Build the benchmarks" ${DENTAL_SEGMENTATION_TOP_LEVEL})
option(DENTAL_SEGMENTATION_SANITIZE
       "Build the tests, examples and benchmarks with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DENTAL_SEGMENTATION_SANITIZE)
  # every finding is fatal, so that a test fails on it
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(DENTAL_SEGMENTATION_EVAL_DIR "${PROJECT_SOURCE_DIR}/../shared/data/eval" CACHE PATH
    "Folder of real labelled scans used by data-driven tests (skipped when absent)")

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 QUIET) # CGAL's FindEigen3 module
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Dental_segmentation needs Eigen 3.3 or later (Debian: libeigen3-dev).")
endif()

# ---------------------------------------------------------------------------------------------
# The package: header-only INTERFACE target.
add_library(CGAL_Dental_segmentation INTERFACE)
add_library(CGAL::Dental_segmentation ALIAS CGAL_Dental_segmentation)
target_include_directories(CGAL_Dental_segmentation INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_Dental_segmentation INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(CGAL_Dental_segmentation INTERFACE cxx_std_17)
set_target_properties(CGAL_Dental_segmentation PROPERTIES EXPORT_NAME Dental_segmentation)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_Dental_segmentation EXPORT CGAL_Dental_segmentationTargets)
set(DENTAL_SEGMENTATION_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/CGAL_Dental_segmentation)
install(EXPORT CGAL_Dental_segmentationTargets NAMESPACE CGAL:: DESTINATION ${DENTAL_SEGMENTATION_CMAKE_DIR})

# ---------------------------------------------------------------------------------------------
# Inside this build tree only: the heavy, non-template parts of the package compiled once for
# CGAL::Surface_mesh<Epick::Point_3>, so that tests, examples and benchmarks do not each pay
# the compile time of the CGAL headers they rely on (see src/Dental_segmentation/).
# Installed too (DENTAL_SEGMENTATION_BUILD_LIBRARY): users' programs on Surface_mesh link it as
# CGAL::Dental_segmentation_compiled and compile in seconds instead of minutes.
option(DENTAL_SEGMENTATION_BUILD_LIBRARY
       "Build and install the compiled library for CGAL::Surface_mesh<Epick::Point_3>" ${DENTAL_SEGMENTATION_TOP_LEVEL})
if(DENTAL_SEGMENTATION_BUILD_LIBRARY OR DENTAL_SEGMENTATION_BUILD_EXAMPLES OR DENTAL_SEGMENTATION_BUILD_TESTS
   OR DENTAL_SEGMENTATION_BUILD_BENCHMARKS)
  set(DENTAL_SEGMENTATION_WARNINGS -Wall -Wextra)
  # four translation units of 30 to 100 s each (-O3; twice that under the sanitizers), so that
  # two cores share them evenly
  add_library(dental_segmentation_compiled STATIC
    src/Dental_segmentation/separate_compilation.cpp
    src/Dental_segmentation/separate_compilation_synthetic_jaw.cpp
    src/Dental_segmentation/separate_compilation_gingiva_cut.cpp
    src/Dental_segmentation/separate_compilation_boundaries.cpp)
  find_package(Threads REQUIRED)
  # what compiling against that library needs, without a build-order dependency on it: a
  # translation unit linked with it (the fuzzer's, the precompiled header) may then compile while
  # the library does
  add_library(dental_segmentation_compiled_interface INTERFACE)
  target_link_libraries(dental_segmentation_compiled_interface INTERFACE CGAL::Dental_segmentation Threads::Threads)
  target_compile_definitions(dental_segmentation_compiled_interface INTERFACE
                             CGAL_DENTAL_SEGMENTATION_SEPARATE_COMPILATION)
  target_link_libraries(dental_segmentation_compiled PUBLIC dental_segmentation_compiled_interface)
  # position-independent, so that shared libraries link it (the Python module)
  set_target_properties(dental_segmentation_compiled PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(dental_segmentation_compiled PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
  # the closed tooth meshes (PMP hole filling and fairing) apart: only the segment_teeth example
  # and the test suite use them, and the sanitizer pass, which builds the fuzzer alone, does not
  # compile them
  add_library(dental_segmentation_compiled_tooth_meshes STATIC
    src/Dental_segmentation/separate_compilation_tooth_meshes.cpp)
  target_link_libraries(dental_segmentation_compiled_tooth_meshes PUBLIC dental_segmentation_compiled)
  target_compile_options(dental_segmentation_compiled_tooth_meshes PRIVATE ${DENTAL_SEGMENTATION_WARNINGS})
  # optional: SuiteSparse CHOLMOD as a second solver of the harmonic field
  option(DENTAL_SEGMENTATION_WITH_CHOLMOD "Build the CHOLMOD field solver when CHOLMOD is found" ON)
  if(DENTAL_SEGMENTATION_WITH_CHOLMOD)
    find_path(DENTAL_SEGMENTATION_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
    find_library(DENTAL_SEGMENTATION_CHOLMOD_LIBRARY cholmod)
    if(DENTAL_SEGMENTATION_CHOLMOD_INCLUDE_DIR AND DENTAL_SEGMENTATION_CHOLMOD_LIBRARY)
      message(STATUS "Dental_segmentation: CHOLMOD found (${DENTAL_SEGMENTATION_CHOLMOD_LIBRARY})")
      target_compile_definitions(dental_segmentation_compiled_interface INTERFACE CGAL_DENTAL_SEGMENTATION_USE_CHOLMOD)
      target_include_directories(dental_segmentation_compiled_interface SYSTEM INTERFACE
                                 ${DENTAL_SEGMENTATION_CHOLMOD_INCLUDE_DIR})
      target_link_libraries(dental_segmentation_compiled PUBLIC ${DENTAL_SEGMENTATION_CHOLMOD_LIBRARY})
    else()
      message(STATUS "Dental_segmentation: CHOLMOD not found (Debian: libsuitesparse-dev); building without it")
    endif()
  endif()
  # optional: TBB for the parallel stages (CGAL::Parallel_if_available_tag); without it, or with
  # the option off, they run in order, with the same results
  option(DENTAL_SEGMENTATION_WITH_TBB "Run the parallel stages with TBB when TBB is found" ON)
  if(DENTAL_SEGMENTATION_WITH_TBB)
    find_package(TBB QUIET)
    include(CGAL_TBB_support)
    if(TARGET CGAL::TBB_support)
      message(STATUS "Dental_segmentation: TBB found (${TBB_VERSION}); the parallel stages use it")
      target_link_libraries(dental_segmentation_compiled_interface INTERFACE CGAL::TBB_support)
    else()
      message(STATUS "Dental_segmentation: TBB not found (Debian: libtbb-dev); the parallel stages run in order")
    endif()
  endif()
  set(DENTAL_SEGMENTATION_LINKED_TBB OFF)
  if(TARGET CGAL::TBB_support)
    set(DENTAL_SEGMENTATION_LINKED_TBB ON)
  endif()
  if(DENTAL_SEGMENTATION_BUILD_LIBRARY)
    set_target_properties(dental_segmentation_compiled PROPERTIES EXPORT_NAME Dental_segmentation_compiled)
    set_target_properties(dental_segmentation_compiled_interface PROPERTIES EXPORT_NAME Dental_segmentation_compiled_interface)
    set_target_properties(dental_segmentation_compiled_tooth_meshes PROPERTIES EXPORT_NAME Dental_segmentation_tooth_meshes
                                                                               POSITION_INDEPENDENT_CODE ON)
    add_library(CGAL::Dental_segmentation_compiled ALIAS dental_segmentation_compiled)
    add_library(CGAL::Dental_segmentation_tooth_meshes ALIAS dental_segmentation_compiled_tooth_meshes)
    install(TARGETS dental_segmentation_compiled dental_segmentation_compiled_interface
                    dental_segmentation_compiled_tooth_meshes
            EXPORT CGAL_Dental_segmentationTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
  find_package(nlohmann_json 3.4 QUIET)
  find_package(CLI11 QUIET)
  # One precompiled header for the examples, the benchmarks and the fuzzer: the CGAL, Eigen and
  # package headers they all include take about 16 s of each one's compile to parse (a third to
  # a half of it); parsed once here. Each target still includes what it uses, so the examples
  # build as they are without it (OFF: no precompiled header).
  option(DENTAL_SEGMENTATION_PRECOMPILED_HEADERS
         "Compile the examples, benchmarks and fuzzer with one precompiled header" ON)
  if(DENTAL_SEGMENTATION_PRECOMPILED_HEADERS AND (DENTAL_SEGMENTATION_BUILD_EXAMPLES OR DENTAL_SEGMENTATION_BUILD_TESTS
                                                  OR DENTAL_SEGMENTATION_BUILD_BENCHMARKS))
    add_library(dental_segmentation_pch OBJECT src/Dental_segmentation/precompiled_headers.cpp)
    target_link_libraries(dental_segmentation_pch PRIVATE dental_segmentation_compiled_interface)
    target_compile_options(dental_segmentation_pch PRIVATE ${DENTAL_SEGMENTATION_WARNINGS} -Winvalid-pch)
    target_precompile_headers(dental_segmentation_pch PRIVATE
      <CGAL/Exact_predicates_inexact_constructions_kernel.h>
      <CGAL/Surface_mesh.h>
      <CGAL/Dental_segmentation/IO/labeled_mesh.h>
      <CGAL/Dental_segmentation/Synthetic_jaw.h>
      <CGAL/Dental_segmentation/evaluation.h>
      <CGAL/Dental_segmentation/segment_teeth.h>)
  endif()
  # the target reuses that header (a no-op when it is off); its compile options must be the
  # header's: the package's definitions and DENTAL_SEGMENTATION_WARNINGS
  function(dental_segmentation_use_precompiled_headers target)
    if(TARGET dental_segmentation_pch)
      target_precompile_headers(${target} REUSE_FROM dental_segmentation_pch)
      target_compile_options(${target} PRIVATE -Winvalid-pch)
    endif()
  endfunction()
endif()

# the package configuration file (after the compiled library: it says whether that links TBB)
if(NOT DEFINED DENTAL_SEGMENTATION_LINKED_TBB)
  set(DENTAL_SEGMENTATION_LINKED_TBB OFF)
endif()
configure_package_config_file(cmake/CGAL_Dental_segmentationConfig.cmake.in
  ${PROJECT_BINARY_DIR}/CGAL_Dental_segmentationConfig.cmake
  INSTALL_DESTINATION ${DENTAL_SEGMENTATION_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/CGAL_Dental_segmentationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/CGAL_Dental_segmentationConfig.cmake
              ${PROJECT_BINARY_DIR}/CGAL_Dental_segmentationConfigVersion.cmake
        DESTINATION ${DENTAL_SEGMENTATION_CMAKE_DIR})

if(DENTAL_SEGMENTATION_BUILD_EXAMPLES)
  add_subdirectory(examples/Dental_segmentation)
endif()
if(DENTAL_SEGMENTATION_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Dental_segmentation)
endif()
if(DENTAL_SEGMENTATION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Dental_segmentation)
endif()
# the Qt demo (on when Qt5 and CGAL_Qt5 are found), on the compiled library
option(DENTAL_SEGMENTATION_BUILD_DEMO "Build the Qt demo when Qt5 and CGAL_Qt5 are found" ${DENTAL_SEGMENTATION_TOP_LEVEL})
if(DENTAL_SEGMENTATION_BUILD_DEMO AND TARGET dental_segmentation_compiled)
  add_subdirectory(demo/Dental_segmentation)
endif()
# the Python binding (on when pybind11 and the Python headers are found), on the compiled library
option(DENTAL_SEGMENTATION_BUILD_PYTHON "Build the Python binding when pybind11 is found" ${DENTAL_SEGMENTATION_TOP_LEVEL})
if(DENTAL_SEGMENTATION_BUILD_PYTHON AND TARGET dental_segmentation_compiled AND TARGET segment_teeth)
  add_subdirectory(python)
endif()
