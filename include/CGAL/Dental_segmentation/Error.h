// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_ERROR_H
#define CGAL_DENTAL_SEGMENTATION_ERROR_H

/// \file Error.h
/// The exception types thrown by the package.

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationRef
  \brief The base of every exception thrown by the package.

  Its message names the problem and, where there is one, the file.
*/
class Error : public std::runtime_error
{
public:
  /// builds an error with the message `what`.
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/*!
  \ingroup PkgDentalSegmentationIO
  \brief Thrown when a file cannot be opened, parsed, or holds no usable triangle mesh.
*/
class Input_error : public Error
{
public:
  /// builds an input error with the message `what`.
  explicit Input_error(const std::string& what) : Error(what) {}
};

/*!
  \ingroup PkgDentalSegmentationRef
  \brief Thrown when a parameter is outside its documented range.
*/
class Parameter_error : public Error
{
public:
  /// builds a parameter error with the message `what`.
  explicit Parameter_error(const std::string& what) : Error(what) {}
};

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_ERROR_H
