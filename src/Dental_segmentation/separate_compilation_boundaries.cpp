// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 (isoloops and labels on the kept mesh), in a translation unit of its own; see
// separate_compilation.cpp. Only this part's definitions are included here.
#include <CGAL/Dental_segmentation/internal/tooth_boundaries_core.h>
#include <CGAL/Dental_segmentation/internal/tooth_boundaries_core_impl.h>
