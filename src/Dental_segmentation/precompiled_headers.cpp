// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Empty on purpose: the translation unit of the build-tree target that owns the precompiled
// header the examples, benchmarks and fuzzer reuse (see DENTAL_SEGMENTATION_PRECOMPILED_HEADERS
// in the top CMakeLists.txt). The headers are listed there.
