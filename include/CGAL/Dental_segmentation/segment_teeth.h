// Copyright (c) 2026 The Dental_segmentation authors.
// All rights reserved.
//
// This file is part of the CGAL Dental_segmentation package.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : The Dental_segmentation authors

#ifndef CGAL_DENTAL_SEGMENTATION_SEGMENT_TEETH_H
#define CGAL_DENTAL_SEGMENTATION_SEGMENT_TEETH_H

/// \file segment_teeth.h
/// The package's entry point: `segment_teeth()` and the `Segmentation` it returns, which keeps the
/// field and its constraints for interactive correction.

#include <CGAL/Dental_segmentation/Concavity_aware_cotangent_weights.h>
#include <CGAL/Dental_segmentation/Error.h>
#include <CGAL/Dental_segmentation/Harmonic_field.h>
#include <CGAL/Dental_segmentation/gingiva_cut.h>
#include <CGAL/Dental_segmentation/named_parameters.h>
#include <CGAL/Dental_segmentation/tooth_seeds.h>
#include <CGAL/Dental_segmentation/internal/tooth_boundaries_core.h>
#include <CGAL/Dental_segmentation/internal/tooth_review.h>
#include <CGAL/Dental_segmentation/tooth_numbering.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/iterator.h>

#include <functional>
#include <cmath>
#include <queue>
#include <unordered_map>
#include <unordered_set>
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Dental_segmentation {

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief One tooth of a `Segmentation`.
*/
struct Segmented_tooth
{
  int label = 0;                 ///< its face label, 1..K in arch order, teeth added by corrections after them (0 is the gingiva)
  int fdi = 0;                   ///< its FDI number (11-48); for a tooth added by a correction the number its place along the arch implies (see `Segmentation::add_seed()`), else 0
  Tooth_class tooth_class = Tooth_class::MOLAR; ///< its class, from the numbering
  double value = 1;              ///< its constraint value in the field (0 or 1)
  std::vector<Epick::Point_3> seed_points; ///< the positions of its constrained vertices
  double area = 0;               ///< the area of its faces on the input mesh, mm²
  /// in [0, 1]: the weaker of the detection's confidence in its interstices and the stability of
  /// its region around the chosen level; 0 when it fell back to its seeds
  double confidence = 0;
  Tooth_boundary isoloops;       ///< the isoloop family it was chosen from, and the choice

  /// its boundary (`isoloops.loops`): closed polylines on the scan's surface, along mesh edges after
  /// the refinement, else the chosen isoloop(s)
  const std::vector<std::vector<Epick::Point_3> >& boundary() const { return isoloops.loops; }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// the default weights of the segmentation: gamma = 0.001 on edges whose normal difference
// exceeds 0.25 (measured on the real scans, see the user manual)
constexpr double segmentation_concavity_factor = 0.001;
constexpr double segmentation_concavity_threshold = 0.25;
// a segmentation whose teeth's median confidence is below this gets a warning
constexpr double segmentation_minimum_median_confidence = 0.15;
// mm: no dental arch is longer: 16 teeth of the upper table's widths (127 mm, internal/arch_model.h)
// at the largest tooth size the model tries (x1.17: 149 mm), plus the 6 mm by which the curve
// extends past its last feature points at each end. The arches of the 62 real scans and the three
// casts measure 92-144 mm; one found along long toothless ridges (a scan of the front teeth
// alone) 288 mm
constexpr double segmentation_maximum_arch_length = 161.;

template <typename WeightTraits, typename NamedParameters>
struct Segmentation_weights
{
  static WeightTraits get(const NamedParameters& np)
  {
    return parameters::choose_parameter(parameters::get_parameter(np, internal_np::weight_traits), WeightTraits());
  }
};
template <typename ConcavityTest, typename NamedParameters>
struct Segmentation_weights<Concavity_aware_cotangent_weights<ConcavityTest>, NamedParameters>
{
  typedef Concavity_aware_cotangent_weights<ConcavityTest> W;
  static W get(const NamedParameters& np)
  {
    if(!parameters::is_default_parameter<NamedParameters, internal_np::weight_traits_t>::value)
      return parameters::choose_parameter(parameters::get_parameter(np, internal_np::weight_traits), W());
    const double factor = parameters::choose_parameter(parameters::get_parameter(np, internal_np::concavity_factor),
                                                       segmentation_concavity_factor);
    const double threshold = parameters::choose_parameter(
        parameters::get_parameter(np, internal_np::concavity_threshold), segmentation_concavity_threshold);
    W w(factor, ConcavityTest(threshold));
    w.set_parallel(use_parallelism(np));
    return w;
  }
};

} // namespace internal
/// \endcond

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief What the check of the result against the arch model changed (`Segmentation::review()`):
  after the first field, a tooth region much wider than its position allows with a concave crease
  across it is split, two neighbouring regions with no crease between them that are together one
  tooth are merged, a region with no crown (most of its area below its neighbours' margins)
  goes back to the gingiva, and a crown left in the gingiva between two teeth (a stretch of the
  arch as wide as a tooth whose gum stands a crown's height above their margins) becomes a tooth;
  the field is then solved again.
*/
struct Tooth_review
{
  std::size_t splits = 0;      ///< regions split in two
  std::size_t merges = 0;      ///< pairs of regions merged into one
  std::size_t to_gingiva = 0;  ///< regions given back to the gingiva
  std::size_t new_teeth = 0;   ///< crowns left in the gingiva made teeth
  /// one line per change: the tooth, what was measured, what was done
  std::vector<std::string> changes;
  /// the number of changes
  std::size_t size() const { return splits + merges + to_gingiva + new_teeth; }
};

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief The segmentation of one scan into the gingiva and its teeth, with everything each stage
  found, and the harmonic field with its constraints for cheap corrections (with CHOLMOD, a
  factor that corrections change in place: `prepare_corrections()`).

  The constructor runs the whole method of Liao et al. 2015 (see `segment_teeth()`). A correction
  (`add_seed()`, `remove_seeds()`) changes the constraints; `update()` then solves the field
  again (factoring it again only when the set of constrained vertices changed) and extracts the
  boundaries again. The scan must outlive the object.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \tparam WeightTraits a model of `HarmonicFieldWeights`
  \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`, as for `Harmonic_field`, or
          `Cholmod_updatable_field_solver`; the default is `Default_segmentation_field_solver`
*/
template <typename TriangleMesh,
          typename WeightTraits = Concavity_aware_cotangent_weights<>,
          typename SolverTraits = Default_segmentation_field_solver>
class Segmentation
{
public:
  /// the scan's vertex descriptor
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// the scan's face descriptor
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// the mesh the field is solved on: the part of the scan kept by the gingiva cut
  typedef Gingiva_cut::Mesh Kept_mesh;
  /// the field
  typedef Harmonic_field<Kept_mesh, WeightTraits, SolverTraits> Field;

  /// seconds per stage of the last run (the constructor, or the last `update()`)
  struct Times
  {
    double detection = 0;  ///< steps 1 and 2 (`detect_teeth()`)
    double cut = 0;        ///< step 3 (`cut_gingiva()`)
    double factor = 0;     ///< step 4: building the Laplacian and factoring it
    double solve = 0;      ///< step 4: the solve
    double boundaries = 0; ///< step 5: isoloops and labels
    double review = 0;     ///< the check against the arch model (when it changed something, the field's factorisation, solve and boundaries again count in theirs)
    double total = 0;      ///< all of it
  };

  /*!
    segments `mesh`; see `segment_teeth()` for the named parameters.
    \throws Input_error when the mesh is not a usable triangle mesh or shows no dental arch (no
    tooth found)
    \throws Parameter_error when a parameter is out of its range
  */
  template <typename NamedParameters = parameters::Default_named_parameters>
  explicit Segmentation(const TriangleMesh& mesh, const NamedParameters& np = parameters::default_values())
    : m_mesh(mesh), m_state(new State)
  {
    m_state->verbose = parameters::choose_parameter(parameters::get_parameter(np, internal_np::verbose), false);
    m_state->progress = parameters::choose_parameter(
        parameters::get_parameter(np, internal_np::progress_callback),
        std::function<void(const std::string&, double)>());
    m_state->options.isoline_count =
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::isoline_count), 50);
    m_state->options.boundary_level =
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::boundary_level), 0.62);
    m_state->options.refinement_band =
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::refinement_band), 4.);
    m_state->options.refinement_curvature =
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::refinement_curvature), 0.8);
    m_state->options.refinement_field =
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::refinement_field_weight), 0.2);
    m_state->gingiva_distance =
        parameters::choose_parameter(parameters::get_parameter(np, internal_np::gingiva_distance), 14.);
    if(!(m_state->gingiva_distance >= 0.))
      throw Parameter_error("segment_teeth(): gingiva_distance must be >= 0 (0: none)");
    {
      const internal::Detection_options o = internal::detection_options(np);
      m_state->cap_radius = o.seed_radius;
      m_state->cap_depth = o.seed_depth;
      m_state->review_options = parameters::choose_parameter(parameters::get_parameter(np, internal_np::review_options),
                                                             internal::Tooth_review_options());
      m_state->review_options.width_measurement = o.arch_model.width_measurement;
      internal::check_review_options(m_state->review_options);
    }
    CGAL::Real_timer total, timer;
    total.start();
    timer.start();
    // steps 1-2 and the gingiva cut, which needs only the occlusal frame, at the same time when
    // parallel (each stage's time is then its own, and the two overlap); one after the other when
    // verbose, so that their messages do not interleave
    const bool parallel = internal::use_parallelism(np);
    m_state->options.parallel = parallel;
    const bool overlap = parallel && !m_state->verbose;
    // (the detection's errors come first, as in the sequential order)
    double cut_seconds = 0;
    std::exception_ptr cut_error;
    m_state->detection = internal::detect_teeth_and(mesh, np, overlap, [&](const Occlusal_frame& frame) {
      CGAL::Real_timer t;
      t.start();
      try
      {
        m_state->cut = cut_gingiva(mesh, frame, np);
        cut_seconds = t.time();
      }
      catch(...)
      {
        cut_error = std::current_exception();
      }
    });
    {
      const auto& d = m_state->detection;
      m_state->times.detection = d.time_prepare + d.time_frame + d.time_features + d.time_arch + d.time_seeds;
    }
    if(m_state->detection.teeth.empty())
      throw Input_error("segment_teeth(): no tooth found");
    if(cut_error)
      std::rethrow_exception(cut_error);
    report("detection", m_state->times.detection);
    m_state->times.cut = cut_seconds;
    report("gingiva cut", m_state->times.cut);
    timer.reset();
    // the input's vertex indices, and the kept vertex of each input vertex
    std::size_t n = 0;
    m_vertex_index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh);
    for(vertex_descriptor v : vertices(mesh))
    {
      put(m_vertex_index, v, n++);
      m_state->input_vertices.push_back(v);
    }
    m_state->kept_of_input.assign(n, no_vertex);
    for(auto v : m_state->cut.mesh.vertices())
      if(m_state->cut.input_vertex[v] != Gingiva_cut::no_input_vertex)
        m_state->kept_of_input[m_state->cut.input_vertex[v]] = std::size_t(v);
    for(const auto& t : m_state->detection.teeth)
    {
      Tooth_record r;
      r.fdi = t.fdi;
      r.tooth_class = t.tooth_class;
      r.value = t.value;
      r.detection_confidence = t.confidence;
      for(vertex_descriptor v : t.vertices)
      {
        const std::size_t k = m_state->kept_of_input[get(m_vertex_index, v)];
        if(k != no_vertex)
          r.seeds.push_back(k);
      }
      if(!r.seeds.empty())
        m_state->records.push_back(r);
      else if(m_state->verbose)
        std::cerr << "segment_teeth: tooth " << t.fdi << " left out: the gingiva cut removed all its seeds\n";
    }
    if(m_state->records.empty())
      throw Input_error("segment_teeth(): no tooth is left above the gingiva cut");
    alternate_values(m_state->records); // again, when a tooth was left out
    for(auto v : m_state->cut.constraint_vertices())
      m_state->gingiva_seeds.push_back(std::size_t(v));
    // the field's Laplacian (it counts in the factorisation's time) and the gingiva far from every
    // tooth's seeds need only the cut's mesh and the seeds. When the system will be factored, the
    // order in which the factor eliminates its unknowns (AMD's of the kept vertices that are not
    // constrained) needs only the mesh and the constraints too: the far gingiva first (on both
    // cores when parallel), then the order beside the Laplacian, instead of in the factorisation
    // (the same order). Otherwise the Laplacian beside the far gingiva (its errors first).
    timer.reset();
    const auto make_field = [&] {
      m_state->field.reset(
          new Field(m_state->cut.mesh, internal::Segmentation_weights<WeightTraits, NamedParameters>::get(np)));
    };
    std::vector<int> order;
    if(order_beside_the_field())
    {
      find_distant_gingiva(m_state->options.parallel);
      internal::parallel_invoke(overlap, make_field, [&] {
        order = fill_reducing_vertex_order(m_state->cut.mesh, constrained_vertices());
      });
    }
    else
      internal::parallel_invoke(overlap, make_field, [&] { find_distant_gingiva(); });
    m_state->field->set_parallel(m_state->options.parallel);
    m_state->field->set_elimination_order(std::move(order));
    apply_constraints();
    // when parallel, what the boundaries need of the mesh alone is prepared while the field is
    // factored (on one core: the other was idle), and counts in the factorisation's time; on a
    // large mesh it is prepared after the factor is freed (extract_tooth_boundaries() does it),
    // so that the two are never held at once (at 1.6M faces: 185 and 480 MB)
    if(m_state->options.parallel && m_state->cut.mesh.number_of_vertices() <= cache_with_factor_vertices)
      internal::parallel_invoke(
          true, [&] { m_state->field->precompute(); },
          [&] { internal::prepare_boundary_cache(m_state->cut.mesh, m_state->options, m_state->boundary_cache); });
    else
      m_state->field->precompute();
    m_state->times.factor = timer.time(); // with the Laplacian
    report("field factorisation", m_state->times.factor);
    solve_and_extract(true);
    leave_out_teeth_without_faces();
    // the result checked against the arch model: splits, merges, regions without a crown; then
    // the field is factored and solved again
    if(parameters::choose_parameter(parameters::get_parameter(np, internal_np::review_teeth), true))
    {
      timer.reset();
      const bool changed = review_against_model();
      m_state->times.review = timer.time();
      report("review", m_state->times.review);
      if(changed)
      {
        solve_again();
        leave_out_teeth_without_faces();
      }
    }
    check_plausibility();
    m_state->times.total = total.time();
  }

  /// \name Results
  /// @{

  /// what the check of the first result against the arch model changed (nothing when
  /// `review_teeth` is `false`)
  const Tooth_review& review() const { return m_state->review; }
  /// the teeth (`teeth()[i].label == i + 1`): the detected ones in arch order, then those added by
  /// `add_seed()` (a new tooth), in the order they were added
  const std::vector<Segmented_tooth>& teeth() const { return m_state->teeth; }
  /// the label of each face of the scan, in the order of `faces(mesh)` (0 = gingiva)
  const std::vector<int>& face_labels() const { return m_state->face_labels; }
  /// why the automatic result may be unreliable, in words (empty when nothing looks wrong): more
  /// teeth than an arch holds, teeth whose median confidence is low (a scan with few teeth, an
  /// arch with long toothless stretches, or no dental arch), or an arch longer than any dental
  /// arch (161 mm). Set by the constructor only.
  const std::vector<std::string>& warnings() const { return m_state->warnings; }
  /// writes the label of each face of the scan into `face_label_map` (writable, value `int`)
  template <typename FaceLabelMap>
  void face_labels(FaceLabelMap face_label_map) const
  {
    std::size_t i = 0;
    for(face_descriptor f : faces(m_mesh))
      put(face_label_map, f, m_state->face_labels[i++]);
  }
  /// steps 1 and 2: the occlusal frame, features, arch and seeds
  const Teeth_detection<TriangleMesh>& detection() const { return m_state->detection; }
  /// step 3: the gingiva cut, with the kept mesh
  const Gingiva_cut& gingiva_cut() const { return m_state->cut; }
  /// step 4: the field on the kept mesh's vertices (by index)
  const std::vector<double>& field() const { return m_state->phi; }
  /// the field at a vertex of the scan; NaN when the gingiva cut removed it
  double field_at(vertex_descriptor v) const
  {
    const std::size_t k = m_state->kept_of_input[get(m_vertex_index, v)];
    return k == no_vertex ? std::numeric_limits<double>::quiet_NaN() : m_state->phi[k];
  }
  /// the scan's vertex nearest to `p` (for seeds given as points), by the positions of its
  /// internal `vertex_point` property map
  vertex_descriptor nearest_vertex(const Epick::Point_3& p) const
  {
    vertex_descriptor nearest = m_state->input_vertices.front();
    double best = std::numeric_limits<double>::infinity();
    const auto vpm = get(CGAL::vertex_point, m_mesh);
    for(vertex_descriptor v : m_state->input_vertices)
    {
      const double d = CGAL::squared_distance(get(vpm, v), p);
      if(d < best)
      {
        best = d;
        nearest = v;
      }
    }
    return nearest;
  }
  /// the harmonic field object (its constraints and factorisation). The constructor frees the
  /// field's first factor once it has solved the field (`Harmonic_field::release_factorization()`:
  /// a third of the peak memory at 1.6M faces): a correction changes the set of constrained
  /// vertices, so it factors again or, with CHOLMOD, builds the factor it modifies in place
  /// (`prepare_corrections()`), and neither needs the first.
  const Field& harmonic_field() const { return *m_state->field; }
  /// the kept mesh cut exactly along each tooth's chosen isoline (edges split where the field
  /// reaches the level, faces split along it), written to `out`; returns the label of each face
  /// of `out`: tooth t's label where the face is in its isoloop region, else 0. These are the
  /// isoloops' own boundaries, before the refinement (teeth without a valid level get none)
  std::vector<int> cut_along_isoloops(Kept_mesh& out) const
  {
    const State& st = *m_state;
    std::vector<std::vector<std::size_t> > seeds;
    std::vector<double> values, levels;
    seeds_and_values(seeds, values);
    for(const Segmented_tooth& t : st.teeth)
      levels.push_back(t.isoloops.method == "isoloop" ? t.isoloops.level : 0.);
    return internal::cut_along_isoloops(st.cut.mesh, st.phi, seeds, values, levels, out);
  }
  /// seconds per stage of the last run
  const Times& times() const { return m_state->times; }
  /// of the last run (the construction or the last `update()`): how many teeth had their family of
  /// isoloops computed, and how many their boundary refined; the others kept theirs, as the
  /// correction did not reach them (see the manual's section on corrections)
  std::pair<std::size_t, std::size_t> recomputed_teeth() const
  {
    return {m_state->boundary_cache.computed_families, m_state->boundary_cache.computed_refinements};
  }
  /// @}

  /// \name Correction
  /// @{

  /*!
    constrains the scan's vertex `v` and its neighbours (one ring on the kept mesh) to belong to
    tooth `label` (1 to the number of teeth), to the gingiva (`label` 0, the value 0.5), or to a
    new tooth (`label` = the number of teeth + 1, valued opposite to the nearest tooth). A new
    tooth is numbered by its place along the arch among the teeth's seeds: beyond the outermost
    tooth at an end of the arch, the next position outwards in that tooth's quadrant (when that
    tooth's neighbour is the position before it and the number is free); between two teeth that
    leave one number free, that number; between two consecutively numbered teeth, the number of
    one of them, whose side's teeth then move one place outwards up to the first free place (a
    missing tooth's, or a third molar's: the side whose teeth's widths fit their new positions
    better, as the check against the model numbers its own new teeth); otherwise 0. A new
    tooth clicked where the gingiva's region is (a tooth the method missed) gets as seeds the crown
    top around `v` as well, as a detected tooth's: the vertices connected to `v` within
    `seed_radius` (2.5 mm, along the mesh) through vertices no lower than `seed_depth` (1.5 mm)
    below it in the occlusal frame, in the gingiva's region and not on a gingiva constraint (the
    cut loop, a gingiva seed). With the ring alone, the new region stays near the
    click. The scan's rim is held at 0.5 as the gum's edge, but the rim in a new tooth's crown
    cap becomes its seeds, and a new tooth clicked on the rim (`v` or a vertex of its ring on it)
    leaves the rim within the widest crown's width (11 mm) of `v` along the mesh free, so that
    a crown that the rim cuts (a plaster cast trimmed right behind its last molars) is taken
    whole: click where the rim crosses the crown's top. A new tooth also
    frees the gingiva taken as far from every tooth
    (`gingiva_distance`, found once at construction) within that distance of it, so that its
    whole crown can be its region (with CHOLMOD, more than 2000 changed constraints make the
    next `update()` factor again).
    The constrained vertices leave the other teeth's seeds; a tooth left without a seed is
    dropped at the next `update()` (as with `remove_seeds()`), and the teeth after it have their
    labels lowered by one then: until then, the labels of `add_seed()` and `remove_seeds()` are
    those of the last result, so that several corrections (a stroke, a file of seeds) can be
    given with them before one `update()`.
    Takes effect at `update()`.
    \throws Parameter_error when `label` is out of range or the gingiva cut removed `v`.
  */
  void add_seed(vertex_descriptor v, int label)
  {
    const std::size_t k = kept_vertex(v, "add_seed()");
    const int K = int(m_state->records.size());
    if(label < 0 || label > K + 1)
      throw Parameter_error("Segmentation::add_seed(): label " + std::to_string(label) + " is not in [0, " +
                            std::to_string(K + 1) + "]");
    std::vector<std::size_t> patch(1, k);
    for(auto u : CGAL::vertices_around_target(m_state->cut.mesh.halfedge(kept_index(k)), m_state->cut.mesh))
      patch.push_back(std::size_t(u));
    const bool new_tooth_label = label == K + 1;
    if(new_tooth_label)
      add_crown_cap(k, patch, true);
    // the patch leaves any other tooth's seeds
    std::sort(patch.begin(), patch.end());
    patch.erase(std::unique(patch.begin(), patch.end()), patch.end());
    for(auto& r : m_state->records)
      r.seeds.erase(std::remove_if(r.seeds.begin(), r.seeds.end(),
                                   [&](std::size_t s) { return std::binary_search(patch.begin(), patch.end(), s); }),
                    r.seeds.end());
    m_state->constraints_changed = true;
    if(label == 0)
      m_state->gingiva_seeds.insert(m_state->gingiva_seeds.end(), patch.begin(), patch.end());
    else
    {
      // a new tooth: the gingiva taken as far from every tooth is not, within gingiva_distance of
      // it (an existing tooth's seed leaves it, so that a seed on the palate does not free
      // thousands of vertices)
      if(new_tooth_label && distant_gingiva_near(k, patch))
      {
        Reached_distances d;
        grow_distances(patch, m_state->gingiva_distance, [](Kept_mesh::Vertex_index) { return true; }, d);
        auto& g = m_state->distant_gingiva;
        g.erase(std::remove_if(g.begin(), g.end(), [&](std::size_t s) { return d.d.count(s) > 0; }), g.end());
      }
      // a new tooth whose crown the scan's rim cuts (a plaster cast trimmed behind its last
      // molars, a scan ending on a crown): the rim is held at 0.5 as the gum's edge, but not on
      // the crown the user points at. The rim in its crown cap becomes its seeds (below), and,
      // clicked on the rim, the rim within a crown's width of the click is freed, so that the
      // region can reach the cut
      if(new_tooth_label)
      {
        free_rim_near(k, patch);
        m_state->records.push_back(new_tooth(k));
        number_the_new_tooth(m_state->cut.mesh.point(kept_index(k)));
      }
      auto& s = m_state->records[std::size_t(label - 1)].seeds;
      s.insert(s.end(), patch.begin(), patch.end());
    }
  }

  /// removes the tooth and gingiva constraints (the user's gingiva seeds and the gingiva far from
  /// every tooth, see `gingiva_distance`) of the kept vertices within `radius` mm of the scan's
  /// vertex `v` (the cut loop and rim stay at 0.5); a tooth left without seeds is dropped at the
  /// next `update()` (the teeth after it have their labels lowered by one then).
  /// Takes effect at `update()`.
  /// \throws Parameter_error when the gingiva cut removed `v` or `radius` is negative.
  void remove_seeds(vertex_descriptor v, double radius)
  {
    const std::size_t k = kept_vertex(v, "remove_seeds()");
    if(!(radius >= 0.))
      throw Parameter_error("Segmentation::remove_seeds(): the radius must be >= 0");
    const auto& km = m_state->cut.mesh;
    const Epick::Point_3 p = km.point(kept_index(k));
    auto near = [&](std::size_t s) {
      return CGAL::squared_distance(km.point(kept_index(s)), p) <=
             radius * radius;
    };
    m_state->constraints_changed = true;
    for(auto& r : m_state->records)
      r.seeds.erase(std::remove_if(r.seeds.begin(), r.seeds.end(), near), r.seeds.end());
    std::vector<char> cut_set(km.number_of_vertices(), 0);
    for(auto u : m_state->cut.constraint_vertices())
      cut_set[std::size_t(u)] = 1;
    m_state->gingiva_seeds.erase(std::remove_if(m_state->gingiva_seeds.begin(), m_state->gingiva_seeds.end(),
                                                [&](std::size_t s) { return !cut_set[s] && near(s); }),
                                 m_state->gingiva_seeds.end());
    auto& g = m_state->distant_gingiva;
    g.erase(std::remove_if(g.begin(), g.end(), near), g.end());
  }

  /*!
    numbers tooth `label` (1 to the number of teeth) `fdi`, a permanent tooth's FDI number (11-18,
    21-28, 31-38 or 41-48), as a user who reads the scan says it is. The other teeth are numbered
    again only as far as they must be for the numbers to stay distinct and in order along the arch
    (the teeth in the order of their seeds along it):
    - when `fdi` is of the other jaw than the teeth's numbers, the jaw was wrong: first every
      numbered tooth takes its position in the other jaw on the patient's other side (the detection
      finds the patient's left from the jaw, so with the jaw wrong the sides are swapped as well;
      on the same side when the tooth's own number and `fdi` are of one side);
    - then the teeth next to `label` along the arch that would stand at its new place or past it
      move on, one place beyond each other, as beads on a string, until a tooth is already in order
      (the arch model numbered a side one place off around a missed tooth: one correction numbers
      the whole side); a tooth elsewhere that has the number is left without one (0).
    Teeth without a number (0) are left out of the order and keep 0. Takes effect at once: `teeth()`
    shows the numbers (the field and the labels do not depend on them), and `update()` and
    `seeds()` keep them.
    \throws Parameter_error when `label` is out of range, `fdi` is not such a number, or the teeth
    moved would go past a third molar (nothing is changed then).
  */
  void set_fdi_number(int label, int fdi)
  {
    State& st = *m_state;
    auto& records = st.records;
    const int K = int(records.size());
    if(label < 1 || label > K)
      throw Parameter_error("Segmentation::set_fdi_number(): tooth " + std::to_string(label) + " is not one of the teeth 1 to " +
                            std::to_string(K));
    if(!is_fdi_number(fdi))
      throw Parameter_error("Segmentation::set_fdi_number(): " + std::to_string(fdi) +
                            " is not a permanent tooth's FDI number (11-18, 21-28, 31-38, 41-48)");
    const std::size_t target = std::size_t(label - 1);
    const auto upper = [](int f) { return f / 10 <= 2; };
    const Jaw jaw = upper(fdi) ? Jaw::UPPER : Jaw::LOWER;
    std::vector<int> number_of(records.size());
    for(std::size_t t = 0; t < records.size(); ++t)
      number_of[t] = is_fdi_number(records[t].fdi) ? records[t].fdi : 0;
    // the jaw of the teeth's numbers: the tooth's own, else most numbered teeth's
    int upper_votes = 0, numbered = 0;
    for(int f : number_of)
      if(f != 0)
      {
        ++numbered;
        upper_votes += upper(f) ? 1 : 0;
      }
    const bool numbers_upper = number_of[target] != 0 ? upper(number_of[target])
                                                      : numbered > 0 ? 2 * upper_votes > numbered : upper(fdi);
    const auto right = [](int f) { return f / 10 == 1 || f / 10 == 4; };
    if(numbers_upper != upper(fdi))
    {
      // the sides swap with the jaw, unless the tooth's own new number says they do not
      const bool swap = number_of[target] == 0 || right(number_of[target]) != right(fdi);
      for(int& f : number_of)
        if(f != 0)
          f = fdi_number(jaw, swap ? !right(f) : right(f), f % 10);
    }
    // the teeth in arch order, by their seeds' mean arc length (those without seeds stay out)
    std::vector<std::pair<double, std::size_t> > order;
    for(std::size_t t = 0; t < records.size(); ++t)
      if(!records[t].seeds.empty() && (number_of[t] != 0 || t == target))
        order.push_back({seed_extent(records[t]).mid, t});
    std::sort(order.begin(), order.end());
    std::size_t at = order.size();
    for(std::size_t i = 0; i < order.size(); ++i)
      if(order[i].second == target)
        at = i;
    std::vector<int> slot(records.size(), -1);
    for(std::size_t t = 0; t < records.size(); ++t)
      if(number_of[t] != 0 && upper(number_of[t]) == upper(fdi))
        slot[t] = internal::slot_of_fdi(number_of[t]);
    // whether the slots increase along the arch: the numbered teeth's steps, but the target's
    int steps = 0;
    for(std::size_t i = 0; i + 1 < order.size(); ++i)
    {
      const std::size_t a = order[i].second, b = order[i + 1].second;
      if(a != target && b != target && slot[a] >= 0 && slot[b] >= 0)
        steps += slot[b] > slot[a] ? 1 : slot[b] < slot[a] ? -1 : 0;
    }
    const int increasing = steps > 0 ? 1 : steps < 0 ? -1 : 0;
    slot[target] = internal::slot_of_fdi(fdi);
    if(at < order.size() && increasing != 0)
      for(int walk : {1, -1})
      {
        int previous = slot[target];
        const int d = walk * increasing; // the slot's change from one tooth to the next this way
        for(long i = long(at) + walk; i >= 0 && i < long(order.size()); i += walk)
        {
          const std::size_t t = order[std::size_t(i)].second;
          if(slot[t] < 0)
            continue;
          if((slot[t] - previous) * d > 0)
            break; // in order: so are the ones beyond
          slot[t] = previous + d;
          if(slot[t] < 0 || slot[t] > 15)
            throw Parameter_error("Segmentation::set_fdi_number(): tooth " + std::to_string(label) + " as " +
                                  std::to_string(fdi) + " leaves the teeth beyond it no place (past a third molar)");
          previous = slot[t];
        }
      }
    for(std::size_t t = 0; t < records.size(); ++t)
    {
      int f = slot[t] >= 0 ? internal::fdi_of_slot(slot[t], jaw) : number_of[t];
      if(t != target && f == fdi)
        f = 0;
      if(f != records[t].fdi)
      {
        number(records[t], f);
        if(t < st.teeth.size())
        {
          st.teeth[t].fdi = records[t].fdi;
          st.teeth[t].tooth_class = records[t].tooth_class;
        }
      }
    }
  }

  /*!
    merges tooth `other` into tooth `keep` (labels 1 to the number of teeth, as for `add_seed()`):
    `keep` takes `other`'s seeds, and `other`, left without seeds, is dropped at the next
    `update()`. Neighbouring teeth must have opposite values in the field (0 and 1), else the
    field does not separate them; the merged tooth now borders a tooth of its own value (the one
    beyond `other`), so the teeth are valued again from `keep` outwards: each, in the order of its
    distance from the teeth already valued (between the centroids of their seeds), takes the
    opposite of the value of its nearest valued tooth. On an arch this flips the values of the teeth
    beyond `other` and leaves the others as they were; their constraints are the same vertices,
    so the next `update()` changes no factor in place (with CHOLMOD's, once it is built; without
    CHOLMOD it factors again, as after any correction), and redoes every tooth whose value
    changed.
    Takes effect at `update()`.
    \throws Parameter_error when a label is out of range, or `keep == other`.
  */
  void merge_teeth(int keep, int other)
  {
    auto& records = m_state->records;
    const int K = int(records.size());
    if(keep < 1 || keep > K || other < 1 || other > K || keep == other)
      throw Parameter_error("Segmentation::merge_teeth(): teeth " + std::to_string(keep) + " and " +
                            std::to_string(other) + " are not two of the teeth 1 to " + std::to_string(K));
    Tooth_record& k = records[std::size_t(keep - 1)];
    Tooth_record& o = records[std::size_t(other - 1)];
    k.seeds.insert(k.seeds.end(), o.seeds.begin(), o.seeds.end());
    std::sort(k.seeds.begin(), k.seeds.end());
    k.seeds.erase(std::unique(k.seeds.begin(), k.seeds.end()), k.seeds.end());
    o.seeds.clear();
    m_state->constraints_changed = true;
    // the values again, outwards from `keep`
    const auto& km = m_state->cut.mesh;
    std::vector<Epick::Vector_3> centroid(records.size(), Epick::Vector_3(0, 0, 0));
    std::vector<char> valued(records.size(), 0);
    for(std::size_t t = 0; t < records.size(); ++t)
    {
      for(std::size_t s : records[t].seeds)
        centroid[t] = centroid[t] + (km.point(kept_index(s)) - CGAL::ORIGIN);
      if(!records[t].seeds.empty())
        centroid[t] = centroid[t] / double(records[t].seeds.size());
      else
        valued[t] = 1; // `other` and any tooth already left without seeds: dropped at update()
    }
    valued[std::size_t(keep - 1)] = 1;
    for(;;)
    {
      std::size_t next = records.size(), nearest = records.size();
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t t = 0; t < records.size(); ++t)
        if(!valued[t])
          for(std::size_t u = 0; u < records.size(); ++u)
            if(valued[u] && !records[u].seeds.empty())
            {
              const double d = (centroid[t] - centroid[u]).squared_length();
              if(d < best)
              {
                best = d;
                next = t;
                nearest = u;
              }
            }
      if(next == records.size())
        break;
      records[next].value = 1. - records[nearest].value;
      valued[next] = 1;
    }
  }

  /// solves the field for the current seeds (factoring again only when the set of constrained
  /// vertices changed, and with the default solver not even then; not at all when no correction
  /// was made since the last solve) and extracts the boundaries
  /// and labels again, for the teeth the change reaches: a tooth keeps its family of isoloops when
  /// the field is on the same side of every level at every vertex that family's flood explored
  /// and no seed there changed, and its refined boundary when the labels, seeds and level it
  /// read are the same and the field moved by less than 1e-4 where it read it, and by less than
  /// the margin of every face its band's flood tested to its threshold (so that the band is the
  /// same) (`recomputed_teeth()` says how many were computed). The labels are those of
  /// `update_all()` after the same corrections, up to a tie between two cuts whose costs differ by
  /// less than that move (measured: identical after 1229 corrections on 62 real scans).
  void update()
  {
    CGAL::Real_timer total, timer;
    total.start();
    timer.start();
    // with no correction since the last solve, which succeeded, the field is the same: it is not
    // solved again (the constructor freed its factor, so a solve would factor again)
    const bool solve = m_state->constraints_changed || !m_state->field_current;
    if(m_state->constraints_changed)
      apply_constraints();
    if(m_state->field->number_of_constraints() == 0)
      throw Error("Segmentation::update(): no constraint left");
    const std::size_t before = m_state->field->number_of_factorizations();
    m_state->times = Times();
    solve_and_extract(false, solve);
    if(m_state->field->number_of_factorizations() != before)
    {
      // the solve included a factorisation
      m_state->times.factor = m_state->times.solve;
      m_state->times.solve = 0;
    }
    m_state->times.total = total.time();
  }

  /// builds now what makes every later correction cheap (with the default solver and CHOLMOD, the
  /// factor that changes of the seeds modify in place; about as long as the first factorisation),
  /// instead of at the first correction: for an application that lets a user correct the result,
  /// while it shows it.
  void prepare_corrections() { m_state->field->prepare_updates(); }

  /// as `update()`, but every tooth's isoloops and refinement are computed again, as a fresh
  /// `Segmentation` with these seeds computes them.
  void update_all()
  {
    m_state->boundary_cache.forget_teeth();
    update();
  }

private:
  struct Tooth_record;

public:
  /*!
    The field's constraints as the corrections left them: each tooth's seeds, FDI number, class and
    value, and the gingiva's seeds (the user's, and the gum far from every tooth). Copyable, a few
    bytes per constrained vertex: an application keeps one after each correction and gives it back
    to `set_seeds()` to undo or redo.
  */
  class Seeds
  {
  public:
    /// the number of teeth (including any left without seeds, dropped at the next `update()`)
    std::size_t number_of_teeth() const { return m_records.size(); }

  private:
    friend class Segmentation;
    std::vector<Tooth_record> m_records;
    std::vector<std::size_t> m_gingiva, m_distant;
    std::size_t m_vertices = 0; // of the kept mesh, to check they are this segmentation's
  };

  /// the current constraints (the corrections given since the last `update()` included)
  Seeds seeds() const
  {
    Seeds out;
    out.m_records = m_state->records;
    out.m_gingiva = m_state->gingiva_seeds;
    out.m_distant = m_state->distant_gingiva;
    out.m_vertices = m_state->cut.mesh.number_of_vertices();
    return out;
  }

  /*!
    gives back constraints taken by `seeds()` from this segmentation: the teeth, their labels and
    values and the gingiva's seeds are those of then. Takes effect at `update()`, which gives the
    labels a fresh extraction gives with them (those they gave then, when the corrections since
    have not changed the scan), factoring again only as a correction would (with CHOLMOD, when more
    than 2000 vertices changed constraint): an undo that costs one correction.
    \throws Parameter_error when `s` is of another segmentation (another number of kept vertices).
  */
  void set_seeds(const Seeds& s)
  {
    if(s.m_vertices != m_state->cut.mesh.number_of_vertices())
      throw Parameter_error("Segmentation::set_seeds(): the seeds are of another segmentation");
    m_state->records = s.m_records;
    m_state->gingiva_seeds = s.m_gingiva;
    m_state->distant_gingiva = s.m_distant;
    m_state->constraints_changed = true;
  }
  /// @}

private:
  static constexpr std::size_t no_vertex = std::size_t(-1);
  // above this many vertices of the cut's mesh (about 500k faces), the boundaries' cache of the
  // mesh is prepared after the field's factor is freed, not while it is made
  static constexpr std::size_t cache_with_factor_vertices = 250000;

  static Kept_mesh::Vertex_index kept_index(std::size_t k)
  {
    return Kept_mesh::Vertex_index(static_cast<Kept_mesh::size_type>(k));
  }

  struct Tooth_record
  {
    std::vector<std::size_t> seeds; // kept vertices
    int fdi = 0;
    Tooth_class tooth_class = Tooth_class::MOLAR;
    double value = 1;
    double detection_confidence = 0;
  };
  struct State
  {
    Teeth_detection<TriangleMesh> detection;
    Gingiva_cut cut;
    std::vector<vertex_descriptor> input_vertices;
    std::vector<std::size_t> kept_of_input;
    std::unique_ptr<Field> field;
    std::vector<Tooth_record> records;
    std::vector<std::size_t> gingiva_seeds; // the 0.5 set and the user's gingiva seeds
    // the kept vertices farther than gingiva_distance from every tooth's seeds, also at 0.5
    std::vector<std::size_t> distant_gingiva;
    double gingiva_distance = 14.;
    // a new tooth's seed patch, as a detected tooth's: within cap_radius and down to cap_depth
    double cap_radius = 2.5, cap_depth = 1.5;
    std::vector<double> phi;
    std::vector<Segmented_tooth> teeth;
    std::vector<int> face_labels;
    std::vector<int> kept_labels; // by face of the kept mesh
    std::vector<std::string> warnings;
    Tooth_review review;
    internal::Tooth_review_options review_options; // its width measurement the arch model's
    internal::Boundary_options options;
    // what the last extraction of the boundaries read, so that a correction redoes only what it changes
    internal::Boundary_cache boundary_cache;
    std::vector<double> input_face_area; // by face of the scan, in the order of faces(mesh)
    Times times;
    bool constraints_changed = false; // by a correction, since the field's constraints were set
    bool field_current = false;       // phi is the solve of the field's constraints (none failed since)
    bool verbose = false;
    std::function<void(const std::string&, double)> progress;
  };

  // a tooth's FDI number and the class it gives (a molar's, the corrections' default, for 0: no number)
  static void number(Tooth_record& r, int fdi)
  {
    r.fdi = fdi;
    r.tooth_class = fdi == 0 ? Tooth_class::MOLAR : tooth_class_of_fdi(fdi);
  }

  // the constraint values 1, 0, 1, ... along the arch, from the first tooth's
  static void alternate_values(std::vector<Tooth_record>& records)
  {
    for(std::size_t t = 1; t < records.size(); ++t)
      records[t].value = 1. - records[t - 1].value;
  }

  // the warnings of warnings()
  void check_plausibility()
  {
    State& st = *m_state;
    st.warnings.clear();
    const std::size_t n = st.teeth.size();
    if(n > 16)
      st.warnings.push_back(std::to_string(n) + " teeth found, more than the 16 of a full arch: the scan may not be "
                            "one dental arch, or teeth were split");
    std::vector<double> confidence;
    for(const Segmented_tooth& t : st.teeth)
      confidence.push_back(t.confidence);
    std::sort(confidence.begin(), confidence.end());
    const double median = confidence.empty() ? 0. : confidence[confidence.size() / 2];
    if(median < internal::segmentation_minimum_median_confidence)
    {
      char text[64];
      std::snprintf(text, sizeof(text), "%.2f", median);
      st.warnings.push_back(std::string("the teeth's median confidence is ") + text +
                            ": the teeth and boundaries are unreliable (a scan with few teeth, long toothless "
                            "stretches, or no dental arch?)");
    }
    const double length = st.detection.arch.length();
    if(length > internal::segmentation_maximum_arch_length)
    {
      char text[160];
      std::snprintf(text, sizeof(text), "the dental arch found is %.0f mm long, longer than any arch (at most about %.0f mm)",
                    length, internal::segmentation_maximum_arch_length);
      st.warnings.push_back(std::string(text) + ": the teeth are unreliable (long toothless stretches, or more than "
                                                "one arch?)");
    }
    if(st.verbose)
      for(const std::string& w : st.warnings)
        std::cerr << "segment_teeth: warning: " << w << "\n";
  }

  void report(const std::string& stage, double seconds) const
  {
    if(m_state->verbose)
      std::cerr << "segment_teeth: " << stage << " " << seconds * 1000. << " ms" << std::endl;
    if(m_state->progress)
      m_state->progress(stage, seconds);
  }

  std::size_t kept_vertex(vertex_descriptor v, const char* what) const
  {
    const std::size_t k = m_state->kept_of_input[get(m_vertex_index, v)];
    if(k == no_vertex)
      throw Parameter_error(std::string("Segmentation::") + what + ": the vertex was cut away with the gingiva");
    return k;
  }

  Tooth_record new_tooth(std::size_t k) const
  {
    Tooth_record r;
    r.fdi = 0;
    r.tooth_class = Tooth_class::MOLAR;
    r.detection_confidence = 1; // the user's
    const auto& km = m_state->cut.mesh;
    const Epick::Point_3 p = km.point(kept_index(k));
    double best = std::numeric_limits<double>::infinity();
    r.value = 1;
    for(const auto& t : m_state->records)
      for(std::size_t s : t.seeds)
      {
        const double d = CGAL::squared_distance(km.point(kept_index(s)), p);
        if(d < best)
        {
          best = d;
          r.value = 1. - t.value;
        }
      }
    return r;
  }

  // a tooth's seeds along the arch: their least, greatest and mean arc length, mm (its seeds must
  // not be empty)
  struct Seed_extent
  {
    double lo, hi, mid;
  };
  Seed_extent seed_extent(const Tooth_record& r) const
  {
    const State& st = *m_state;
    Seed_extent e{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0.};
    for(std::size_t v : r.seeds)
    {
      const double a = internal::arc_position(st.detection.arch, st.detection.frame, st.cut.mesh.point(kept_index(v)));
      e.lo = (std::min)(e.lo, a);
      e.hi = (std::max)(e.hi, a);
      e.mid += a / double(r.seeds.size());
    }
    return e;
  }

  // the FDI number of the user's new tooth, the last record, clicked at p (internal/tooth_review.h
  // numbers the review's the same way):
  //  - beyond the outermost tooth at either end of the arch (a last molar that the method missed,
  //    or that the scan's rim cuts): the next position outwards in that tooth's quadrant, when its
  //    neighbour along the arch is the position before it there and no tooth has that number;
  //  - between two teeth that leave one position free between them: that position;
  //  - between two consecutively numbered teeth: one side's numbers are off by one, and the teeth
  //    of that side up to the first free place move one place outwards, the new tooth taking the
  //    neighbour's (`internal::number_new_tooth()`, the side whose widths fit better);
  //  - otherwise 0 (the number is the user's to say).
  // The teeth's order and extents are those of their seeds along the arch; their widths, for the
  // choice of a side, those of their regions in the last solve (the new tooth has none yet)
  void number_the_new_tooth(const Epick::Point_3& p)
  {
    State& st = *m_state;
    const Dental_arch& arch = st.detection.arch;
    const Occlusal_frame& frame = st.detection.frame;
    if(arch.curve.size() < 2 || st.records.empty())
      return;
    const std::size_t added = st.records.size() - 1;
    // each numbered tooth's seeds' extent along the arch
    struct Extent : Seed_extent
    {
      int fdi;
      std::size_t record;
    };
    std::vector<Extent> teeth;
    for(std::size_t t = 0; t < added; ++t)
    {
      const Tooth_record& r = st.records[t];
      if(is_fdi_number(r.fdi) && !r.seeds.empty())
        teeth.push_back({seed_extent(r), r.fdi, t});
    }
    if(teeth.size() < 2)
      return;
    std::sort(teeth.begin(), teeth.end(), [](const Extent& a, const Extent& b) { return a.mid < b.mid; });
    const double s = internal::arc_position(arch, frame, p);
    const auto taken = [&](int fdi) {
      return std::any_of(st.records.begin(), st.records.end(), [&](const Tooth_record& r) { return r.fdi == fdi; });
    };
    Tooth_record& r = st.records[added];
    // beyond an end of the arch
    if(s > teeth.back().hi || s < teeth.front().lo)
    {
      const bool last = s > teeth.back().hi;
      const Extent& end = last ? teeth.back() : teeth.front();
      const Extent& neighbour = last ? teeth[teeth.size() - 2] : teeth[1];
      if(end.fdi / 10 == neighbour.fdi / 10 && neighbour.fdi % 10 == end.fdi % 10 - 1 && end.fdi % 10 < 8 &&
         !taken(end.fdi + 1))
        number(r, end.fdi + 1);
      return;
    }
    // between two teeth: those whose seeds' middles are on either side of the click
    std::size_t after = 0;
    while(after < teeth.size() && teeth[after].mid < s)
      ++after;
    if(after == 0 || after == teeth.size())
      return; // (on the outermost tooth's seeds: not beyond it, and no tooth on its other side)
    const Extent &u = teeth[after - 1], &w = teeth[after];
    const int between = internal::gap_position(u.fdi, w.fdi);
    if(between != 0)
    {
      if(!taken(between))
        number(r, between);
      return;
    }
    // consecutive numbers: the teeth in arch order with the new one between the two, their regions'
    // extents along the arch from the last solve's boundaries
    std::vector<int> fdi;
    std::vector<double> begin, end;
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::size_t> record_of;
    for(std::size_t i = 0; i <= teeth.size(); ++i)
    {
      if(i == after)
      {
        fdi.push_back(0);
        begin.push_back(unknown);
        end.push_back(unknown);
        record_of.push_back(added);
      }
      if(i == teeth.size())
        break;
      const std::size_t t = teeth[i].record;
      double lo = unknown, hi = unknown;
      if(t < st.teeth.size())
        for(const auto& loop : st.teeth[t].isoloops.loops)
        {
          std::size_t hint = std::size_t(-1);
          for(const Epick::Point_3& q : loop)
          {
            const double a = internal::arc_position(arch, frame, q, &hint);
            lo = std::isnan(lo) ? a : (std::min)(lo, a);
            hi = std::isnan(hi) ? a : (std::max)(hi, a);
          }
        }
      fdi.push_back(teeth[i].fdi);
      begin.push_back(lo);
      end.push_back(hi);
      record_of.push_back(t);
    }
    // (in the jaw of the numbers, which set_fdi_number() may have put right since the detection)
    const Jaw jaw = u.fdi / 10 <= 2 ? Jaw::UPPER : Jaw::LOWER;
    if(!internal::number_new_tooth(fdi, after, begin, end, jaw, arch.tooth_scale, arch.anterior_crowding,
                                   st.review_options.width_measurement))
      return;
    for(std::size_t i = 0; i < fdi.size(); ++i)
      if(st.records[record_of[i]].fdi != fdi[i])
        number(st.records[record_of[i]], fdi[i]);
  }

  // distances from kept vertices, by vertex index: all of them (a vector) or the few reached (a map)
  struct All_distances
  {
    std::vector<double> d;
    explicit All_distances(std::size_t n) : d(n, std::numeric_limits<double>::infinity()) {}
    double get(std::size_t v) const { return d[v]; }
    void set(std::size_t v, double x) { d[v] = x; }
  };
  struct Reached_distances
  {
    std::unordered_map<std::size_t, double> d;
    double get(std::size_t v) const
    {
      const auto it = d.find(v);
      return it == d.end() ? std::numeric_limits<double>::infinity() : it->second;
    }
    void set(std::size_t v, double x) { d[v] = x; }
  };

  // the distance (mm, along the kept mesh's edges) from the nearest of `sources`, up to `limit`,
  // through the vertices `allowed` accepts, into `d` (the others keep infinity)
  template <typename Distances, typename Allowed>
  void grow_distances(const std::vector<std::size_t>& sources, double limit, const Allowed& allowed,
                      Distances& d) const
  {
    const Kept_mesh& km = m_state->cut.mesh;
    typedef std::pair<double, std::size_t> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
    for(std::size_t s : sources)
      if(d.get(s) > 0.)
      {
        d.set(s, 0.);
        queue.push(Entry(0., s));
      }
    while(!queue.empty())
    {
      const Entry e = queue.top();
      queue.pop();
      if(e.first > d.get(e.second))
        continue;
      const auto v = kept_index(e.second);
      if(km.halfedge(v) == Kept_mesh::null_halfedge())
        continue;
      for(auto u : CGAL::vertices_around_target(km.halfedge(v), km))
      {
        const double du = e.first + std::sqrt(CGAL::squared_distance(km.point(u), km.point(v)));
        if(du <= limit && du < d.get(std::size_t(u)) && allowed(u))
        {
          d.set(std::size_t(u), du);
          queue.push(Entry(du, std::size_t(u)));
        }
      }
    }
  }

  // adds to `patch` the crown top around the kept vertex k, as the seed patch of a detected tooth:
  // the vertices connected to k within cap_radius (along the mesh's edges) through vertices no
  // lower than cap_depth below it, in the occlusal frame, and in the gingiva's region, when most of
  // k's faces are there (so that it takes nothing of the teeth around a tooth the detection missed)
  void add_crown_cap(std::size_t k, std::vector<std::size_t>& patch, bool over_rim = false) const
  {
    const Kept_mesh& km = m_state->cut.mesh;
    const std::vector<int>& labels = m_state->kept_labels;
    // the label of most of k's faces (the lowest among equals)
    std::map<int, std::size_t> around;
    for(auto f : CGAL::faces_around_target(km.halfedge(kept_index(k)), km))
      if(f != Kept_mesh::null_face())
        ++around[labels[std::size_t(f)]];
    const auto most = std::max_element(around.begin(), around.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    if(most == around.end() || most->first != 0)
      return; // a tooth's region: the ring alone splits it
    // nor over the gingiva's constraints (the cut loop, the rim unless `over_rim`, the user's
    // gingiva seeds)
    std::unordered_set<std::size_t> gingiva(m_state->gingiva_seeds.begin(), m_state->gingiva_seeds.end());
    if(over_rim)
      for(auto u : m_state->cut.rim_vertices)
        gingiva.erase(std::size_t(u));
    const auto in_region = [&](Kept_mesh::Vertex_index u) {
      if(gingiva.count(std::size_t(u)))
        return false;
      for(auto f : CGAL::faces_around_target(km.halfedge(u), km))
        if(f != Kept_mesh::null_face() && labels[std::size_t(f)] != 0)
          return false;
      return true;
    };
    const std::vector<std::size_t> cap = crown_cap(k, in_region);
    patch.insert(patch.end(), cap.begin(), cap.end());
  }

  // the rim vertices (of the scan's border, not the cut's loop) of a new tooth's `patch` around
  // its click k leave the 0.5 set (they are its seeds). When the click is on the rim (k or a
  // vertex of its ring), so do the rim vertices within the widest crown's width (the lower first
  // molar's, 11 mm in the arch model's table) of k along the mesh, which are left free: a crown
  // that the rim cuts. Not otherwise: near a crown that the rim does not cut, the rim is the
  // gum's edge, and a free rim let the new region run along it (`027_L`'s last molar on the 62
  // real scans)
  void free_rim_near(std::size_t k, const std::vector<std::size_t>& patch)
  {
    const auto& rim = m_state->cut.rim_vertices;
    if(rim.empty())
      return;
    const Kept_mesh& km = m_state->cut.mesh;
    std::vector<char> is_rim(km.number_of_vertices(), 0), freed(km.number_of_vertices(), 0);
    for(auto u : rim)
      is_rim[std::size_t(u)] = 1;
    for(std::size_t s : patch)
      freed[s] = is_rim[s];
    bool on_rim = is_rim[k] != 0;
    for(auto u : CGAL::vertices_around_target(km.halfedge(kept_index(k)), km))
      on_rim = on_rim || is_rim[std::size_t(u)] != 0;
    if(on_rim)
    {
      const double reach = (std::max)(internal::typical_crown_width(Jaw::LOWER, 6), internal::typical_crown_width(Jaw::UPPER, 6));
      Reached_distances d;
      grow_distances(std::vector<std::size_t>(1, k), reach, [](Kept_mesh::Vertex_index) { return true; }, d);
      for(const auto& e : d.d)
        freed[e.first] = freed[e.first] || is_rim[e.first];
    }
    auto& g = m_state->gingiva_seeds;
    g.erase(std::remove_if(g.begin(), g.end(), [&](std::size_t s) { return freed[s] != 0; }), g.end());
  }

  // the crown cap around the kept vertex k, as a detected tooth's seed patch: the vertices
  // connected to k within cap_radius (along the mesh's edges) through vertices that `allowed`
  // accepts and that are no lower than cap_depth below k in the occlusal frame, k included
  template <typename Allowed>
  std::vector<std::size_t> crown_cap(std::size_t k, const Allowed& allowed) const
  {
    const Kept_mesh& km = m_state->cut.mesh;
    const Occlusal_frame& frame = m_state->detection.frame;
    const double floor = frame.height(km.point(kept_index(k))) - m_state->cap_depth;
    Reached_distances d;
    grow_distances(std::vector<std::size_t>(1, k), m_state->cap_radius,
                   [&](Kept_mesh::Vertex_index u) { return frame.height(km.point(u)) >= floor && allowed(u); }, d);
    std::vector<std::size_t> cap;
    for(const auto& e : d.d)
      cap.push_back(e.first);
    return cap;
  }

  // whether a vertex of the distant gingiva is within gingiva_distance (straight, so at least as
  // near as along the mesh) of the patch around the kept vertex k: when none is, a new tooth there
  // frees nothing, and the search along the mesh is skipped
  bool distant_gingiva_near(std::size_t k, const std::vector<std::size_t>& patch) const
  {
    const Kept_mesh& km = m_state->cut.mesh;
    const Epick::Point_3 c = km.point(kept_index(k));
    double reach = 0;
    for(std::size_t s : patch)
      reach = (std::max)(reach, CGAL::squared_distance(c, km.point(kept_index(s))));
    reach = std::sqrt(reach) + m_state->gingiva_distance;
    for(std::size_t s : m_state->distant_gingiva)
      if(CGAL::squared_distance(c, km.point(kept_index(s))) <= reach * reach)
        return true;
    return false;
  }

  // the check of the current result against the arch model (internal/tooth_review.h): applies
  // its changes to the teeth's seeds and values, and says whether there were any (the field is
  // then to be solved again)
  bool review_against_model()
  {
    State& st = *m_state;
    const Kept_mesh& km = st.cut.mesh;
    const Occlusal_frame& frame = st.detection.frame;
    const Dental_arch& arch = st.detection.arch;
    std::vector<internal::Reviewed_tooth> teeth;
    std::vector<const std::vector<std::vector<Epick::Point_3> >*> loops;
    for(std::size_t t = 0; t < st.records.size(); ++t)
    {
      internal::Reviewed_tooth r;
      r.fdi = st.records[t].fdi;
      r.seeds = &st.records[t].seeds;
      teeth.push_back(r);
      loops.push_back(&st.teeth[t].isoloops.loops);
    }
    std::vector<internal::Region_measure> measures;
    const std::vector<internal::Review_action> actions =
        internal::review_teeth(km, st.kept_labels, frame, arch, teeth, loops, st.review_options, &measures);
    if(actions.empty())
      return false;
    std::vector<std::pair<std::size_t, Tooth_record> > inserted; // before index, record
    for(const internal::Review_action& a : actions)
    {
      if(st.verbose)
        std::cerr << "segment_teeth: review: " << a.description << "\n";
      Tooth_record& r = st.records[a.tooth];
      if(a.kind == internal::Review_action::TO_GINGIVA)
      {
        st.gingiva_seeds.insert(st.gingiva_seeds.end(), r.seeds.begin(), r.seeds.end());
        r.seeds.clear();
        ++st.review.to_gingiva;
      }
      else if(a.kind == internal::Review_action::MERGE)
      {
        merge_teeth(int(a.tooth) + 1, int(a.other) + 1); // (values given again below)
        ++st.review.merges;
      }
      else if(a.kind == internal::Review_action::NEW_TOOTH)
      {
        // the crown cap around its top, in the gingiva's region (not on the gingiva's constraints:
        // the cut loop, the scan's rim, the gum far from the teeth)
        if(std::find(st.gingiva_seeds.begin(), st.gingiva_seeds.end(), a.crown_top) != st.gingiva_seeds.end() ||
           std::binary_search(st.distant_gingiva.begin(), st.distant_gingiva.end(), a.crown_top))
          continue;
        Tooth_record n;
        add_crown_cap(a.crown_top, n.seeds);
        if(n.seeds.empty())
          continue;
        std::sort(n.seeds.begin(), n.seeds.end());
        number(n, a.new_fdi);
        n.detection_confidence = (std::min)(st.records[a.tooth].detection_confidence, st.records[a.other].detection_confidence);
        // between the two in the records' (arch) order
        inserted.push_back({(std::max)(a.tooth, a.other), n});
        ++st.review.new_teeth;
      }
      else
      {
        // the new part's crown top: its highest vertex and the crown cap around it, within the part
        const auto in_part = [&](std::size_t v) { return std::binary_search(a.new_part.begin(), a.new_part.end(), v); };
        std::size_t top = no_vertex;
        double top_height = -std::numeric_limits<double>::infinity();
        for(std::size_t v : a.new_part)
          if(frame.height(km.point(kept_index(v))) > top_height)
          {
            top = v;
            top_height = frame.height(km.point(kept_index(v)));
          }
        std::vector<std::size_t> kept_seeds;
        for(std::size_t v : r.seeds)
          if(!in_part(v))
            kept_seeds.push_back(v);
        if(top == no_vertex || kept_seeds.empty())
          continue;
        Tooth_record n;
        number(n, a.new_fdi);
        n.detection_confidence = r.detection_confidence;
        n.seeds = crown_cap(top, [&](Kept_mesh::Vertex_index u) { return in_part(std::size_t(u)); });
        std::sort(n.seeds.begin(), n.seeds.end());
        r.seeds = kept_seeds;
        inserted.push_back({a.far_side > 0 ? a.tooth + 1 : a.tooth, n});
        ++st.review.splits;
      }
      st.review.changes.push_back(a.description);
    }
    // the new teeth in arch order, from the last place backwards
    std::sort(inserted.begin(), inserted.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    // each tooth's extent along the arch in the first field (none for the new ones)
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> begin(st.records.size(), unknown), end(st.records.size(), unknown);
    for(std::size_t t = 0; t < st.records.size() && t < measures.size(); ++t)
      if(measures[t].present)
      {
        begin[t] = measures[t].begin;
        end[t] = measures[t].end;
      }
    std::vector<char> is_new(st.records.size(), 0);
    for(auto& i : inserted)
    {
      st.records.insert(st.records.begin() + std::ptrdiff_t(i.first), i.second);
      begin.insert(begin.begin() + std::ptrdiff_t(i.first), unknown);
      end.insert(end.begin() + std::ptrdiff_t(i.first), unknown);
      is_new.insert(is_new.begin() + std::ptrdiff_t(i.first), 1);
    }
    // a new tooth without a number between two numbered ones: one side's numbers move (the teeth
    // left without seeds are no teeth, -1, but their regions covered the arch)
    {
      std::vector<int> fdi;
      for(const Tooth_record& r : st.records)
        fdi.push_back(r.seeds.empty() ? -1 : r.fdi);
      bool renumbered = false;
      for(std::size_t t = 0; t < st.records.size(); ++t)
        if(is_new[t] && fdi[t] == 0)
          renumbered = internal::number_new_tooth(fdi, t, begin, end, arch.jaw, arch.tooth_scale, arch.anterior_crowding,
                                                   st.review_options.width_measurement) || renumbered;
      if(renumbered)
        for(std::size_t t = 0; t < st.records.size(); ++t)
          if(fdi[t] >= 0 && st.records[t].fdi != fdi[t])
            number(st.records[t], fdi[t]);
    }
    drop_teeth_without_seeds();
    if(st.records.empty())
      throw Input_error("segment_teeth(): no tooth found (the check against the arch model left none)");
    alternate_values(st.records);
    st.boundary_cache.forget_teeth();
    return true;
  }

  // a detected tooth left without a face of its own (its seeds inside another tooth's region: one
  // tooth detected twice; or, after the check against the model, a seed patch of one vertex whose
  // neighbours went back to the gingiva) is left out, and the field is factored and solved again,
  // until every tooth has a face
  void leave_out_teeth_without_faces()
  {
    while(true)
    {
      std::vector<std::size_t> faces_of(m_state->records.size() + 1, 0);
      for(int l : m_state->face_labels)
        ++faces_of[std::size_t(l)];
      if(std::find(faces_of.begin() + 1, faces_of.end(), std::size_t(0)) == faces_of.end())
        return;
      std::vector<Tooth_record> kept;
      for(std::size_t t = 0; t < m_state->records.size(); ++t)
        if(faces_of[t + 1] > 0)
          kept.push_back(m_state->records[t]);
        else if(m_state->verbose)
          std::cerr << "segment_teeth: tooth " << m_state->records[t].fdi
                    << " left out: no face of its own (its seeds inside another tooth's region, or alone)\n";
      if(kept.empty())
        throw Input_error("segment_teeth(): no tooth found (no seed patch has a face of its own)");
      alternate_values(kept);
      m_state->records = std::move(kept);
      solve_again();
    }
  }

  // after the teeth changed at construction: the gum far from them again, and the field factored
  // (counted in the factorisation's time), solved and its boundaries extracted again
  void solve_again()
  {
    CGAL::Real_timer timer;
    timer.start();
    find_distant_gingiva(m_state->options.parallel);
    apply_constraints();
    m_state->field->precompute();
    m_state->times.factor += timer.time();
    solve_and_extract(true);
  }

  void drop_teeth_without_seeds()
  {
    m_state->records.erase(std::remove_if(m_state->records.begin(), m_state->records.end(),
                                          [](const Tooth_record& r) { return r.seeds.empty(); }),
                           m_state->records.end());
  }

  // whether the field's solver factors its system with a given elimination order (the package's
  // solvers, below the size from which the default one iterates)
  bool order_beside_the_field() const
  {
    typedef internal::Factoring_solver<SolverTraits> Factoring;
    if constexpr(internal::Is_field_solver<Factoring>::value)
      return m_state->cut.mesh.number_of_vertices() < Factoring::multigrid_from;
    else
      return false;
  }

  // f(kept vertex, value) for each constraint of the field: the 0.5 set (the cut's loop and rim,
  // the user's gingiva seeds, the gum far from the teeth) and each tooth's seeds at its value
  template <typename F>
  void for_each_constraint(const F& f) const
  {
    for(std::size_t s : m_state->gingiva_seeds)
      f(kept_index(s), 0.5);
    for(std::size_t s : m_state->distant_gingiva)
      f(kept_index(s), 0.5);
    for(const auto& r : m_state->records)
      for(std::size_t s : r.seeds)
        f(kept_index(s), r.value);
  }

  // the kept vertices that apply_constraints() constrains
  std::vector<Kept_mesh::Vertex_index> constrained_vertices() const
  {
    std::vector<Kept_mesh::Vertex_index> c;
    for_each_constraint([&](Kept_mesh::Vertex_index v, double) { c.push_back(v); });
    return c;
  }

  // the gingiva far from the teeth: the kept vertices farther than gingiva_distance from every
  // tooth's seeds (none when it is 0). When `parallel`, the distances from the first half of the
  // teeth and from the second are searched at the same time and the smaller kept: the same
  // numbers (each is the smallest sum along a path, and rounding keeps the order of sums)
  void find_distant_gingiva(bool parallel = false)
  {
    State& st = *m_state;
    st.distant_gingiva.clear();
    if(st.gingiva_distance == 0.)
      return;
    const auto everywhere = [](Kept_mesh::Vertex_index) { return true; };
    const auto seeds_of = [&](std::size_t first, std::size_t last) {
      std::vector<std::size_t> sources;
      for(std::size_t t = first; t < last; ++t)
        sources.insert(sources.end(), st.records[t].seeds.begin(), st.records[t].seeds.end());
      return sources;
    };
    const std::size_t n = st.cut.mesh.number_of_vertices(), half = st.records.size() / 2;
    All_distances d(n);
    if(parallel && half > 0)
    {
      All_distances other(n);
      internal::parallel_invoke(
          true, [&] { grow_distances(seeds_of(0, half), st.gingiva_distance, everywhere, d); },
          [&] { grow_distances(seeds_of(half, st.records.size()), st.gingiva_distance, everywhere, other); });
      for(std::size_t v = 0; v < n; ++v)
        d.d[v] = (std::min)(d.d[v], other.d[v]);
    }
    else
      grow_distances(seeds_of(0, st.records.size()), st.gingiva_distance, everywhere, d);
    for(std::size_t v = 0; v < d.d.size(); ++v)
      if(d.d[v] > st.gingiva_distance)
        st.distant_gingiva.push_back(v);
    if(st.verbose)
      std::cerr << "segment_teeth: " << st.distant_gingiva.size() << " of " << d.d.size()
                << " kept vertices farther than " << st.gingiva_distance << " mm from every tooth's seeds: at 0.5\n";
  }

  void apply_constraints()
  {
    drop_teeth_without_seeds();
    m_state->constraints_changed = false;
    Field& f = *m_state->field;
    f.clear_constraints();
    for_each_constraint([&](Kept_mesh::Vertex_index v, double value) { f.add_constraint(v, value); });
  }

  // each tooth's seeds (kept vertices) and constraint value, in arch order
  void seeds_and_values(std::vector<std::vector<std::size_t> >& seeds, std::vector<double>& values) const
  {
    for(const auto& r : m_state->records)
    {
      seeds.push_back(r.seeds);
      values.push_back(r.value);
    }
  }

  // with `release_factor`, the field's factor is freed once solved, before the boundaries (the
  // constructor's: corrections change the set of constrained vertices, so they factor again or
  // modify CHOLMOD's updatable factor; a third of the peak memory at 1.6M faces); without
  // `solve`, the field of the last solve is kept (no correction since)
  void solve_and_extract(bool release_factor = false, bool solve = true)
  {
    CGAL::Real_timer timer;
    timer.start();
    State& st = *m_state;
    if(solve)
    {
      st.field_current = false;
      st.phi.assign(st.cut.mesh.number_of_vertices(), 0.5);
      st.field->update(CGAL::make_property_map(st.phi));
      st.field_current = true;
    }
    if(release_factor)
      st.field->release_factorization();
    st.times.solve = timer.time();
    report("field solve", st.times.solve);
    timer.reset();
    std::vector<std::vector<std::size_t> > seeds;
    std::vector<double> values;
    seeds_and_values(seeds, values);
    std::vector<Tooth_boundary> boundaries;
    st.kept_labels = internal::extract_tooth_boundaries(st.cut.mesh, st.phi, seeds, values, st.options, boundaries,
                                                         &st.boundary_cache);
    const std::vector<int>& kept_labels = st.kept_labels;
    st.face_labels = st.cut.labels_on_input_faces(kept_labels);
    st.teeth.assign(st.records.size(), Segmented_tooth());
    std::vector<double> area(st.records.size() + 1, 0.);
    if(st.input_face_area.size() != st.face_labels.size())
    {
      st.input_face_area.clear();
      for(face_descriptor f : faces(m_mesh))
        st.input_face_area.push_back(CGAL::Polygon_mesh_processing::face_area(f, m_mesh));
    }
    for(std::size_t i = 0; i < st.face_labels.size(); ++i)
      if(st.face_labels[i] > 0)
        area[std::size_t(st.face_labels[i])] += st.input_face_area[i];
    for(std::size_t t = 0; t < st.records.size(); ++t)
    {
      Segmented_tooth& s = st.teeth[t];
      const Tooth_record& r = st.records[t];
      s.label = int(t) + 1;
      s.fdi = r.fdi;
      s.tooth_class = r.tooth_class;
      s.value = r.value;
      for(std::size_t v : r.seeds)
        s.seed_points.push_back(st.cut.mesh.point(kept_index(v)));
      s.isoloops = std::move(boundaries[t]);
      s.area = area[t + 1];
      s.confidence = s.isoloops.method == "isoloop" ? (std::min)(r.detection_confidence, s.isoloops.stability) : 0.;
    }
    st.times.boundaries = timer.time();
    report("boundaries", st.times.boundaries);
  }

  const TriangleMesh& m_mesh;
  typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::const_type m_vertex_index;
  std::unique_ptr<State> m_state;
};

/*!
  \ingroup PkgDentalSegmentationBoundaries
  \brief segments a scan of one dental arch into the gingiva and its teeth, and writes each face's
  label into `face_label_map` (0 = gingiva, 1..K = the teeth in arch order).

  The method is Liao et al. 2015: the occlusal frame and the teeth's seed patches
  (`detect_teeth()`), the gingiva cut (`cut_gingiva()`), one harmonic field on the kept part with
  the seeds alternately at 1 and 0 and the cut loop, the rim and the gum farther than
  `gingiva_distance` from every seed at 0.5 (`Harmonic_field`), and per tooth the
  isoloop around its seeds: the region above a level c (below 1 - c for teeth at 0) that holds its
  seeds and no other tooth's, at the valid level nearest to `boundary_level` among `isoline_count`
  levels in (0.5, 1). A tooth whose seeds share every region with another tooth's is its seed
  patch alone (confidence 0), and a tooth left without a face of its own (a seed patch of one
  vertex on a coarse mesh) takes the gingiva faces around its seeds (confidence 0); a detected tooth still without a face
  (its seeds inside another tooth's region; also after the check against the model) or whose
  seeds the gingiva cut removed is left out, the others' values alternate again and the field is
  solved again. Faces cut away with the
  gingiva are gingiva; an input face split by
  the cut takes the label of most of its kept area.

  \tparam TriangleMesh a model of `FaceListGraph` with triangle faces
  \tparam FaceLabelMap a writable property map from faces to `int`
  \param mesh the scan, in mm, in any pose; it must outlive the result
  \param face_label_map receives the labels
  \param np optional named parameters: all those of `detect_teeth()` and `cut_gingiva()`, and

  \cgalNamedParamsBegin
    \cgalParamNBegin{weight_traits}
      \cgalParamDescription{the edge weights of the field, a model of `HarmonicFieldWeights`}
      \cgalParamType{a model of `HarmonicFieldWeights`}
      \cgalParamDefault{`Concavity_aware_cotangent_weights<>` with the two parameters below}
    \cgalParamNEnd
    \cgalParamNBegin{concavity_factor}
      \cgalParamDescription{gamma on concave edges, for the default weights}
      \cgalParamType{`double`}
      \cgalParamDefault{0.001}
    \cgalParamNEnd
    \cgalParamNBegin{concavity_threshold}
      \cgalParamDescription{the normal-difference threshold of the default weights' concavity test}
      \cgalParamType{`double`}
      \cgalParamDefault{0.25}
    \cgalParamNEnd
    \cgalParamNBegin{solver_traits}
      \cgalParamDescription{an object whose type is the sparse solver (a model of
        `SparseLinearAlgebraWithFactorTraits_d`)}
      \cgalParamType{a model of `SparseLinearAlgebraWithFactorTraits_d`}
      \cgalParamDefault{`Default_field_solver`}
    \cgalParamNEnd
    \cgalParamNBegin{isoline_count}
      \cgalParamDescription{the number of levels sampled in (0.5, 1), 2 to 1000}
      \cgalParamType{`int`}
      \cgalParamDefault{50}
    \cgalParamNEnd
    \cgalParamNBegin{boundary_level}
      \cgalParamDescription{the level, in (0.5, 1), whose nearest valid level is chosen}
      \cgalParamType{`double`}
      \cgalParamDefault{0.62}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_band}
      \cgalParamDescription{how far, in mm, the refinement may move each tooth's boundary from its
        isoloop; 0 turns the refinement off (the boundary is then the isoloop)}
      \cgalParamType{`double`}
      \cgalParamDefault{4}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_curvature}
      \cgalParamDescription{the refinement's curvature scale, in 1/mm: cutting an edge costs its length
        times exp(-k / refinement_curvature), k its signed normal curvature (positive in a valley)}
      \cgalParamType{`double`}
      \cgalParamDefault{0.8}
    \cgalParamNEnd
    \cgalParamNBegin{refinement_field_weight}
      \cgalParamDescription{the weight of the term that keeps a refined boundary near its isoloop:
        per mm² of face and per 0.1 of field beyond the chosen level}
      \cgalParamType{`double`}
      \cgalParamDefault{0.2}
    \cgalParamNEnd
    \cgalParamNBegin{gingiva_distance}
      \cgalParamDescription{the kept vertices farther than this, in mm along the mesh's edges, from
        every tooth's seeds are constrained to the gingiva (0.5), as the cut loop and the rim are:
        no crown reaches that far from its seeds (a crown is at most about 11 mm from its cusps or
        incisal edge to its margin). It bounds the field on the palate and on gum that the cut
        kept, which otherwise takes the nearest tooth's value. 0: none}
      \cgalParamType{`double`}
      \cgalParamDefault{14}
    \cgalParamNEnd
    \cgalParamNBegin{review_teeth}
      \cgalParamDescription{whether the first result is checked against the arch model and the field
        solved again when the check changed something (`Segmentation::review()`): a region more than
        3 standard deviations wider than its position's typical width is split at the most concave
        cross-section that leaves two parts of a tooth's width each (within 2 SD of the kept
        tooth's position and of the next one on the other part's side) with a crown on the new part;
        two neighbouring regions with no concave crease between them (the mean curvature across
        their common boundary is not concave), each more than 2 SD narrower than its position and
        together within 2 SD of one of the two, are merged; a region more than half of whose area
        lies below the mean margin of its neighbouring teeth and whose highest point stands less
        than 1.5 mm above it (no crown) goes back to the gingiva; a stretch of the arch between two
        regions whose gum within 4 mm of the arch stands at least 1.5 mm and half the lower
        neighbour's height above the two teeth's margins (a crown left in the gingiva) becomes a
        tooth, with a crown-top seed patch and the FDI number between the neighbours' when one is
        free}
      \cgalParamType{`bool`}
      \cgalParamDefault{`true`}
    \cgalParamNEnd
    \cgalParamNBegin{up_direction}
      \cgalParamDescription{a hint: the direction from the gum towards the biting surfaces}
      \cgalParamType{`CGAL::Epick::Vector_3`}
      \cgalParamDefault{found from the scan}
    \cgalParamNEnd
    \cgalParamNBegin{jaw}
      \cgalParamDescription{a hint: `Jaw::UPPER` or `Jaw::LOWER`}
      \cgalParamType{`CGAL::Dental_segmentation::Jaw`}
      \cgalParamDefault{found from the scan}
    \cgalParamNEnd
    \cgalParamNBegin{concurrency_tag}
      \cgalParamDescription{whether the stages run in parallel: steps 1-2 beside the gingiva cut (one after the other with `verbose`), the cut's sweep, and the per-tooth isoloop families and loops: `CGAL::Sequential_tag`, `CGAL::Parallel_tag` (needs TBB) or
      `CGAL::Parallel_if_available_tag` (with TBB when the program links with it, through
      `CGAL::TBB_support`); the results are the same}
      \cgalParamType{a tag type}
      \cgalParamDefault{`CGAL::Parallel_if_available_tag`}
    \cgalParamNEnd
    \cgalParamNBegin{progress_callback}
      \cgalParamDescription{called after each stage with its name and its seconds}
      \cgalParamType{`std::function<void(const std::string&, double)>`}
      \cgalParamDefault{none}
    \cgalParamNEnd
    \cgalParamNBegin{verbose}
      \cgalParamDescription{print each stage's time and outcome on `std::cerr`}
      \cgalParamType{`bool`}
      \cgalParamDefault{false}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the `Segmentation`, with per tooth its label, FDI number, class, seeds, boundary,
  area and confidence, the stages' results and times, and the field with its constraints for
  corrections
  \throws Input_error when the mesh is not a usable triangle mesh or no tooth is found
  \throws Parameter_error when a parameter is out of its range
*/
template <typename TriangleMesh, typename FaceLabelMap, typename NamedParameters = parameters::Default_named_parameters>
Segmentation<TriangleMesh,
             typename CGAL::internal_np::Lookup_named_param_def<internal_np::weight_traits_t, NamedParameters,
                                                                Concavity_aware_cotangent_weights<> >::type,
             typename CGAL::internal_np::Lookup_named_param_def<internal_np::solver_traits_t, NamedParameters,
                                                                Default_field_solver>::type>
segment_teeth(const TriangleMesh& mesh, FaceLabelMap face_label_map,
              const NamedParameters& np = parameters::default_values())
{
  Segmentation<TriangleMesh,
               typename CGAL::internal_np::Lookup_named_param_def<internal_np::weight_traits_t, NamedParameters,
                                                                  Concavity_aware_cotangent_weights<> >::type,
               typename CGAL::internal_np::Lookup_named_param_def<internal_np::solver_traits_t, NamedParameters,
                                                                  Default_field_solver>::type>
      s(mesh, np);
  s.face_labels(face_label_map);
  return s;
}

} // namespace Dental_segmentation
} // namespace CGAL

#endif // CGAL_DENTAL_SEGMENTATION_SEGMENT_TEETH_H
