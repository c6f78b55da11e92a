// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The gingiva cut (PMP::clip and jet fitting, the slowest headers to compile), in a translation
// unit of its own so that changes elsewhere do not recompile it. See separate_compilation.cpp;
// here only this part's definitions are included (the tooth detection's are compiled there).
#include <CGAL/Dental_segmentation/internal/gingiva_cut_core.h>
#include <CGAL/Dental_segmentation/internal/gingiva_cut_core_impl.h>
