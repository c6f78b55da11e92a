// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_TOOTH_NUMBERING_H
#define CGAL_DENTAL_SEGMENTATION_TOOTH_NUMBERING_H

/// \file tooth_numbering.h
/// The dental vocabulary shared by all stages: jaws, tooth classes and FDI numbers.

#include <CGAL/Dental_segmentation/Error.h>

#include <string>

namespace CGAL {
namespace Dental_segmentation {

/// \ingroup PkgDentalSegmentationRef
/// Which jaw a scan shows.
enum class Jaw
{
  LOWER, ///< the mandibular arch (FDI quadrants 3 and 4); teeth point up
  UPPER  ///< the maxillary arch (FDI quadrants 1 and 2); teeth point down
};

/// \ingroup PkgDentalSegmentationRef
/// The class of a tooth.
enum class Tooth_class
{
  INCISOR,  ///< central and lateral incisors: an incisal edge
  CANINE,   ///< one cusp
  PREMOLAR, ///< two cusps
  MOLAR     ///< four or five cusps
};

/// \ingroup PkgDentalSegmentationRef
/// whether `fdi` is the FDI number of a permanent tooth: 11-18, 21-28, 31-38 or 41-48 (0, which
/// the package uses for a tooth without a number, is not).
inline bool is_fdi_number(int fdi)
{
  return fdi >= 11 && fdi <= 48 && fdi % 10 >= 1 && fdi % 10 <= 8;
}

/// \ingroup PkgDentalSegmentationRef
/// the FDI number of the tooth at `position` (1 = central incisor .. 8 = third molar) of `jaw`,
/// on the patient's right side when `right` is true.
/// \throws Parameter_error when `position` is not in 1..8.
inline int fdi_number(Jaw jaw, bool right, int position)
{
  if(position < 1 || position > 8)
    throw Parameter_error("fdi_number(): the position must be 1 (central incisor) to 8 (third molar), not " +
                          std::to_string(position));
  const int quadrant = jaw == Jaw::UPPER ? (right ? 1 : 2) : (right ? 4 : 3);
  return 10 * quadrant + position;
}

/// \ingroup PkgDentalSegmentationRef
/// the class of the tooth with FDI number `fdi` (its last digit: 1-2 incisor, 3 canine, 4-5
/// premolar, 6-8 molar).
/// \throws Parameter_error when `fdi` is not the FDI number of a permanent tooth
/// (`is_fdi_number()`), such as the 0 of a tooth without a number: its class is unknown.
inline Tooth_class tooth_class_of_fdi(int fdi)
{
  if(!is_fdi_number(fdi))
    throw Parameter_error("tooth_class_of_fdi(): " + std::to_string(fdi) +
                          " is not the FDI number of a permanent tooth (11-18, 21-28, 31-38, 41-48)");
  const int p = fdi % 10;
  return p <= 2 ? Tooth_class::INCISOR : p == 3 ? Tooth_class::CANINE
                                                : p <= 5 ? Tooth_class::PREMOLAR : Tooth_class::MOLAR;
}

/// \ingroup PkgDentalSegmentationRef
/// the lower-case name of a tooth class ("incisor", "canine", "premolar", "molar").
inline std::string to_string(Tooth_class c)
{
  return c == Tooth_class::INCISOR ? "incisor" : c == Tooth_class::CANINE ? "canine"
                                               : c == Tooth_class::PREMOLAR ? "premolar" : "molar";
}

/// \ingroup PkgDentalSegmentationRef
/// "lower" or "upper".
inline std::string to_string(Jaw j) { return j == Jaw::UPPER ? "upper" : "lower"; }

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_TOOTH_NUMBERING_H
