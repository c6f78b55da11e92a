/*!
\ingroup PkgDentalSegmentationConcepts
\cgalConcept

Tells which edges of a triangle mesh are concave (lie in a valley of the surface), for
`CGAL::Dental_segmentation::Concavity_aware_cotangent_weights`.

\cgalHasModel `CGAL::Dental_segmentation::Normal_difference_concavity` (the default)
\cgalHasModel `CGAL::Dental_segmentation::Minimum_curvature_concavity`
*/
class EdgeConcavityTest
{
public:
  /// for every edge of `mesh`, in the order of `edges(mesh)`, whether it is concave.
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<bool> concave_edges(const TriangleMesh& mesh, const VertexPointMap& vpm) const;
};
