// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The jaw generator (PMP isotropic remeshing and self-intersection tests), in a translation unit
// of its own; see separate_compilation.cpp. Only this part's definitions are included here.
#define CGAL_DENTAL_SEGMENTATION_BUILDING_LIBRARY
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
