// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One closed mesh per tooth (PMP hole filling and fairing), in a translation unit of its own; see
// separate_compilation.cpp. Only this part's definitions are included here.
#include <CGAL/Dental_segmentation/internal/tooth_meshes_core.h>
#include <CGAL/Dental_segmentation/internal/tooth_meshes_core_impl.h>
