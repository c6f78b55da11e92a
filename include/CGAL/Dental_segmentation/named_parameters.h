// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_NAMED_PARAMETERS_H
#define CGAL_DENTAL_SEGMENTATION_NAMED_PARAMETERS_H

/// \file named_parameters.h
/// The package's own named parameters, usable together with CGAL's.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Dental_segmentation {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
#define CGAL_DENTAL_SEGMENTATION_ADD_TAG(NAME) enum NAME##_t { NAME };
CGAL_DENTAL_SEGMENTATION_ADD_TAG(jaw)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(scan_style)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(number_of_faces)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(missing_teeth)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(third_molars)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(palate)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(crowding)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(noise_amplitude)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(brackets)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(random_seed)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(rigid_transformation)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(merge_duplicate_points)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(verbose)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(concavity_threshold)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(concavity_factor)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(unconstrained_value)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(constraint_weight)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(constraint_form)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(up_direction)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(feature_radius)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(feature_depth)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(feature_sharpness)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(feature_rim_margin)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(seed_depth)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(seed_radius)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(seed_saddle_depth)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(spoke_half_length)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(arch_smoothing)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(spoke_spacing)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(spoke_rotations)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(spoke_angle_step)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(spoke_width_weight)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(interstice_prominence)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(missing_tooth_cost)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(crown_width_tolerance)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(arch_model_options)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(cut_step)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(cut_energy_threshold)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(cut_margin)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(minimum_cut_depth)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(curvature_rings)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(minimum_loop_length)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(isoline_count)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(boundary_level)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(refinement_band)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(refinement_curvature)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(refinement_field_weight)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(gingiva_distance)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(review_teeth)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(review_options)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(fair_holes)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(weight_traits)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(solver_traits)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(progress_callback)
CGAL_DENTAL_SEGMENTATION_ADD_TAG(concurrency_tag)
#undef CGAL_DENTAL_SEGMENTATION_ADD_TAG
} // namespace internal_np
/// \endcond

/*!
  \ingroup PkgDentalSegmentationNamedParameters
  \brief The named parameters of the package.

  Each function `name(value)` starts a new pack; `name(value, pack)` adds to an existing pack, so
  that the package's parameters chain with each other and with \cgal's own:
  \code
  namespace DS = CGAL::Dental_segmentation;
  auto np = DS::parameters::jaw(DS::Jaw::UPPER,
            DS::parameters::number_of_faces(20000)).vertex_point_map(vpm);
  \endcode
  A pack is a `CGAL::Named_function_parameters` and can be passed on to \cgal functions unchanged:
  \cgal ignores the tags it does not know.
*/
namespace parameters {

/// \cond SKIP_IN_MANUAL
#define CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(NAME)                                             \
  template <typename T>                                                                          \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)                 \
  {                                                                                              \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);                     \
  }                                                                                              \
  template <typename T, typename T2, typename Tag2, typename Base2>                             \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t,                                      \
                                  CGAL::Named_function_parameters<T2, Tag2, Base2> >             \
  NAME(const T& value, const CGAL::Named_function_parameters<T2, Tag2, Base2>& pack)             \
  {                                                                                              \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t,                             \
                                           CGAL::Named_function_parameters<T2, Tag2, Base2> >(   \
        value, pack);                                                                            \
  }
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(jaw)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(scan_style)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(number_of_faces)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(missing_teeth)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(third_molars)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(palate)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(crowding)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(noise_amplitude)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(brackets)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(random_seed)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(rigid_transformation)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(merge_duplicate_points)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(verbose)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(concavity_threshold)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(concavity_factor)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(unconstrained_value)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(constraint_weight)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(constraint_form)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(up_direction)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(feature_radius)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(feature_depth)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(feature_sharpness)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(feature_rim_margin)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(seed_depth)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(seed_radius)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(seed_saddle_depth)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(spoke_half_length)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(arch_smoothing)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(spoke_spacing)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(spoke_rotations)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(spoke_angle_step)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(spoke_width_weight)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(interstice_prominence)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(missing_tooth_cost)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(crown_width_tolerance)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(arch_model_options)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(cut_step)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(cut_energy_threshold)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(cut_margin)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(minimum_cut_depth)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(curvature_rings)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(minimum_loop_length)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(isoline_count)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(boundary_level)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(refinement_band)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(refinement_curvature)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(refinement_field_weight)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(gingiva_distance)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(review_teeth)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(review_options)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(fair_holes)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(weight_traits)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(solver_traits)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(progress_callback)
CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER(concurrency_tag)
#undef CGAL_DENTAL_SEGMENTATION_ADD_PARAMETER
/// \endcond

/// \cond SKIP_IN_MANUAL
using CGAL::parameters::Default_named_parameters;
using CGAL::parameters::default_values;
using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;
/// \endcond

} // namespace parameters
} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_NAMED_PARAMETERS_H
