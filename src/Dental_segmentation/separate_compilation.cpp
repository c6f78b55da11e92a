// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The heavy non-template parts of the header-only package, compiled once for this build tree's
// tests, examples and benchmarks (which define CGAL_DENTAL_SEGMENTATION_SEPARATE_COMPILATION and
// so see declarations only). A user of the installed package does not need this file. Here: the
// readers and writers and the tooth detection (steps 1 and 2); the generator, the gingiva cut, the
// boundaries and the tooth meshes are in the other separate_compilation_*.cpp files.
#define CGAL_DENTAL_SEGMENTATION_BUILDING_LIBRARY
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/internal/tooth_detection_core.h>
