/*!
\ingroup PkgDentalSegmentationConcepts
\cgalConcept

The weights w_ij > 0 of the edges of a triangle mesh, from which `Harmonic_field` assembles its
Laplacian (L_ii = sum of the weights around i, L_ij = -w_ij).

\cgalHasModel `CGAL::Dental_segmentation::Uniform_weights`
\cgalHasModel `CGAL::Dental_segmentation::Cotangent_weights`
\cgalHasModel `CGAL::Dental_segmentation::Concavity_aware_cotangent_weights`
*/
class HarmonicFieldWeights
{
public:
  /// the weight of every edge of `mesh`, in the order of `edges(mesh)`; each positive and finite.
  /// `TriangleMesh` is a model of `FaceListGraph`, `VertexPointMap` a readable vertex point map.
  template <typename TriangleMesh, typename VertexPointMap>
  std::vector<double> edge_weights(const TriangleMesh& mesh, const VertexPointMap& vpm) const;
};
