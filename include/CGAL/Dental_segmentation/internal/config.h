// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_INTERNAL_CONFIG_H
#define CGAL_DENTAL_SEGMENTATION_INTERNAL_CONFIG_H

// The package is header-only. A build may instead compile the heavy non-template parts once
// (src/Dental_segmentation/separate_compilation.cpp) and define
// CGAL_DENTAL_SEGMENTATION_SEPARATE_COMPILATION in every translation unit that links them:
// those translation units then see declarations only.
#if defined(CGAL_DENTAL_SEGMENTATION_SEPARATE_COMPILATION) && \
    !defined(CGAL_DENTAL_SEGMENTATION_BUILDING_LIBRARY)
#  define CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION 0
#else
#  define CGAL_DENTAL_SEGMENTATION_INCLUDE_IMPLEMENTATION 1
#endif

#if defined(CGAL_DENTAL_SEGMENTATION_SEPARATE_COMPILATION)
#  define CGAL_DENTAL_SEGMENTATION_DECL
#else
#  define CGAL_DENTAL_SEGMENTATION_DECL inline
#endif

#endif // CGAL_DENTAL_SEGMENTATION_INTERNAL_CONFIG_H
