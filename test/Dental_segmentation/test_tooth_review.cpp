// The check of a segmentation against the arch model (Segmentation::review(),
// internal/tooth_review.h): no change on generated jaws, and on a generated jaw's result altered
// as the method fails on real scans, two teeth in one region are split at their interstice, two
// parts of one tooth are merged, a patch of gum labelled as a tooth goes back to the gingiva, and a
// crown left in the gingiva becomes a tooth (but not the ridge where a tooth is missing).
#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include <CGAL/Dental_segmentation/internal/tooth_review.h>
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <vector>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef DS::Gingiva_cut::Mesh Kept;

namespace {

// a segmentation without the review, and what the review reads of it: the kept faces' labels, and
// per tooth its FDI number, seeds and boundary points (the ends of the edges between its faces and
// others')
struct Reviewed_segmentation
{
  std::unique_ptr<DS::Segmentation<Mesh> > s;
  std::vector<int> labels; // by kept face
  std::vector<int> fdi;
  std::vector<std::vector<std::size_t> > seeds;

  explicit Reviewed_segmentation(const DS::Synthetic_jaw& g)
  {
    s.reset(new DS::Segmentation<Mesh>(g.mesh, DS::parameters::review_teeth(false)));
    const DS::Gingiva_cut& cut = s->gingiva_cut();
    for(auto f : cut.mesh.faces())
      labels.push_back(s->face_labels()[cut.input_face[std::size_t(f)]]);
    std::vector<std::size_t> kept_of(g.mesh.number_of_vertices(), std::size_t(-1));
    for(auto v : cut.mesh.vertices())
      if(cut.input_vertex[v] != DS::Gingiva_cut::no_input_vertex)
        kept_of[cut.input_vertex[v]] = std::size_t(v);
    for(const auto& t : s->teeth())
    {
      fdi.push_back(t.fdi);
      std::vector<std::size_t> v;
      for(const auto& p : t.seed_points)
        v.push_back(kept_of[std::size_t(s->nearest_vertex(p))]);
      seeds.push_back(v);
    }
  }

  std::vector<DS::internal::Review_action> review(std::vector<DS::internal::Region_measure>* m = nullptr,
                                                  const DS::internal::Tooth_review_options& o = {}) const
  {
    const Kept& km = s->gingiva_cut().mesh;
    const std::size_t K = fdi.size();
    std::vector<std::vector<std::vector<CGAL::Epick::Point_3> > > points(K);
    for(auto& p : points)
      p.resize(1);
    for(auto h : km.halfedges())
    {
      const int a = km.is_border(h) ? -1 : labels[std::size_t(km.face(h))];
      const int b = km.is_border(km.opposite(h)) ? -1 : labels[std::size_t(km.face(km.opposite(h)))];
      if(a > 0 && a != b)
      {
        points[std::size_t(a - 1)][0].push_back(km.point(km.source(h)));
        points[std::size_t(a - 1)][0].push_back(km.point(km.target(h)));
      }
    }
    std::vector<DS::internal::Reviewed_tooth> teeth(K);
    std::vector<const std::vector<std::vector<CGAL::Epick::Point_3> >*> loops;
    for(std::size_t t = 0; t < K; ++t)
    {
      teeth[t].fdi = fdi[t];
      teeth[t].seeds = &seeds[t];
      loops.push_back(&points[t]);
    }
    return DS::internal::review_teeth(km, labels, s->detection().frame, s->detection().arch, teeth, loops, o, m);
  }
  double arc(const CGAL::Epick::Point_3& p) const
  {
    return DS::internal::arc_position(s->detection().arch, s->detection().frame, p);
  }
};

// the first tooth from `from` on whose FDI position is `position` (fdi.size() when there is none)
std::size_t first_of_position(const std::vector<int>& fdi, int position, std::size_t from = 0)
{
  std::size_t t = from;
  while(t < fdi.size() && fdi[t] % 10 != position)
    ++t;
  return t;
}

DS::Synthetic_jaw review_jaw(DS::Jaw j, DS::Scan_style style, std::uint64_t seed)
{
  return test_helpers::posed_jaw(j, style, seed, {}, 0., 20000);
}

} // namespace

// on generated jaws the result needs no change: the review changes nothing, and the labels are
// those without it
TEST(ToothReview, GeneratedJawsNeedNoChange)
{
  std::uint64_t seed = 520;
  for(DS::Jaw j : {DS::Jaw::LOWER, DS::Jaw::UPPER})
    for(DS::Scan_style style : {DS::Scan_style::INTRAORAL, DS::Scan_style::PLASTER})
    {
      const DS::Synthetic_jaw g = review_jaw(j, style, seed);
      const DS::Segmentation<Mesh> with(g.mesh);
      EXPECT_EQ(with.review().size(), 0u) << "seed " << seed << ": "
                                          << (with.review().changes.empty() ? "" : with.review().changes[0]);
      // without the review: the same labels, and the review's measures are those of the teeth
      // (each width within 3 SD of its position's)
      Reviewed_segmentation r(g);
      EXPECT_EQ(with.face_labels(), r.s->face_labels()) << "seed " << seed;
      std::vector<DS::internal::Region_measure> m;
      EXPECT_TRUE(r.review(&m).empty());
      ASSERT_EQ(m.size(), r.fdi.size());
      for(std::size_t t = 0; t < m.size(); ++t)
      {
        EXPECT_TRUE(m[t].present);
        EXPECT_LT(std::abs(m[t].deviation()), 3.) << "seed " << seed << ", tooth " << r.fdi[t];
      }
      ++seed;
    }
}

// two molars in one region (the first into the second molar's label): split where they meet,
// with the part without the kept tooth's seeds the new one
TEST(ToothReview, TwoTeethInOneRegionAreSplitAtTheirInterstice)
{
  const DS::Synthetic_jaw g = review_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 530);
  Reviewed_segmentation r(g);
  ASSERT_GE(r.fdi.size(), 12u);
  ASSERT_EQ(r.fdi[0] % 10, 7); // the arch begins at a second molar
  ASSERT_EQ(r.fdi[1] % 10, 6);
  // where the two meet along the arch: between the first's seeds and the second's
  std::vector<DS::internal::Region_measure> before;
  r.review(&before);
  const double interstice = 0.5 * (before[0].end + before[1].begin);
  ASSERT_LT(before[0].begin, before[1].begin); // the arch runs from the second molar on
  for(int& l : r.labels)
    l = l == 2 ? 1 : l > 2 ? l - 1 : l;
  r.seeds.erase(r.seeds.begin() + 1);
  const int merged_fdi = r.fdi[0];
  r.fdi.erase(r.fdi.begin() + 1);
  const std::vector<DS::internal::Review_action> actions = r.review();
  ASSERT_EQ(actions.size(), 1u) << (actions.empty() ? "" : actions[0].description);
  const DS::internal::Review_action& a = actions[0];
  EXPECT_EQ(a.kind, DS::internal::Review_action::SPLIT) << a.description;
  EXPECT_EQ(a.tooth, 0u);
  EXPECT_GT(a.deviation, 3.);
  EXPECT_GT(a.crease, 0.);
  EXPECT_NEAR(a.split_at, interstice, 1.5) << a.description;
  // the seeds are the second molar's, at the arch's beginning: the new part is beyond the split
  EXPECT_EQ(a.far_side, 1);
  EXPECT_NE(a.description.find(std::to_string(merged_fdi)), std::string::npos);
}

// one premolar's region cut in two along the arch (as two seed groups on one crown give): the two
// parts have no concave crease between them and are together one tooth: merged
TEST(ToothReview, TwoPartsOfOneToothAreMerged)
{
  const DS::Synthetic_jaw g = review_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 531);
  Reviewed_segmentation r(g);
  ASSERT_GE(r.fdi.size(), 12u);
  const Kept& km = r.s->gingiva_cut().mesh;
  // the second tooth after the molars: a premolar
  const std::size_t t = first_of_position(r.fdi, 5);
  ASSERT_LT(t, r.fdi.size());
  std::vector<DS::internal::Region_measure> before;
  r.review(&before);
  const double middle = 0.5 * (before[t].begin + before[t].end);
  // the part beyond the middle becomes a tooth of its own, after t
  const int label = int(t) + 1;
  for(auto f : km.faces())
  {
    int& l = r.labels[std::size_t(f)];
    if(l > label)
      ++l;
    else if(l == label)
    {
      const auto h = km.halfedge(f);
      const double s = r.arc(CGAL::centroid(km.point(km.source(h)), km.point(km.target(h)), km.point(km.target(km.next(h)))));
      if((s > middle) == (before[t].begin < before[t].end))
        l = label + 1;
    }
  }
  std::vector<std::size_t> one, other;
  for(std::size_t v : r.seeds[t])
    (r.arc(km.point(Kept::Vertex_index(Kept::size_type(v)))) > middle ? other : one).push_back(v);
  ASSERT_FALSE(one.empty());
  if(other.empty()) // (a seed for the part's place along the arch)
    for(auto f : km.faces())
      if(r.labels[std::size_t(f)] == label + 1)
      {
        other.push_back(std::size_t(km.source(km.halfedge(f))));
        break;
      }
  r.seeds[t] = one;
  r.seeds.insert(r.seeds.begin() + std::ptrdiff_t(t) + 1, other);
  r.fdi.insert(r.fdi.begin() + std::ptrdiff_t(t) + 1, r.fdi[t] + (r.fdi[t] % 10 < 8 ? 1 : -1));
  const std::vector<DS::internal::Review_action> actions = r.review();
  ASSERT_EQ(actions.size(), 1u) << (actions.empty() ? "" : actions[0].description);
  EXPECT_EQ(actions[0].kind, DS::internal::Review_action::MERGE) << actions[0].description;
  const std::set<std::size_t> pair{actions[0].tooth, actions[0].other};
  EXPECT_EQ(pair, (std::set<std::size_t>{t, t + 1}));
  EXPECT_LE(actions[0].crease, 0.);
  EXPECT_LE(std::abs(actions[0].deviation), 2.);
}

// a patch of gum beside a tooth, labelled as a tooth of its own: most of it lies below the
// neighbouring teeth's margins and nothing of it rises above them: back to the gingiva
TEST(ToothReview, GumLabelledAsAToothGoesBackToTheGingiva)
{
  const DS::Synthetic_jaw g = review_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 532);
  Reviewed_segmentation r(g);
  const std::size_t K = r.fdi.size();
  ASSERT_GE(K, 12u);
  const Kept& km = r.s->gingiva_cut().mesh;
  const DS::Occlusal_frame& frame = r.s->detection().frame;
  // the gingiva's faces along the arch between the 4th and 5th teeth's extents, below their margins
  std::vector<DS::internal::Region_measure> m;
  r.review(&m);
  const double lo = (std::min)(m[3].begin, m[4].begin) + 1, hi = (std::max)(m[3].end, m[4].end) - 1;
  const double floor = 0.5 * (m[3].margin + m[4].margin) - 0.5;
  std::vector<std::size_t> patch_vertices;
  std::size_t faces = 0;
  for(auto f : km.faces())
  {
    if(r.labels[std::size_t(f)] != 0)
      continue;
    const auto h = km.halfedge(f);
    const CGAL::Epick::Point_3 c = CGAL::centroid(km.point(km.source(h)), km.point(km.target(h)), km.point(km.target(km.next(h))));
    const double s = r.arc(c), z = frame.height(c);
    if(s > lo && s < hi && z < floor && z > floor - 3.)
    {
      r.labels[std::size_t(f)] = int(K) + 1;
      patch_vertices.push_back(std::size_t(km.source(h)));
      ++faces;
    }
  }
  ASSERT_GE(faces, 20u);
  r.fdi.push_back(0);
  r.seeds.push_back(patch_vertices);
  const std::vector<DS::internal::Review_action> actions = r.review();
  ASSERT_EQ(actions.size(), 1u) << (actions.empty() ? "" : actions[0].description);
  EXPECT_EQ(actions[0].kind, DS::internal::Review_action::TO_GINGIVA) << actions[0].description;
  EXPECT_EQ(actions[0].tooth, K);
  EXPECT_GT(actions[0].below, 0.5);
}

// a crown the segmentation left in the gingiva (a tooth without a seed group): between its two
// neighbours a stretch of the arch no region covers, whose gum stands a crown's height above their
// margins: a new tooth, with the number between theirs, its seeds from the crown's top
TEST(ToothReview, CrownLeftInTheGingivaBecomesATooth)
{
  const DS::Synthetic_jaw g = review_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 533);
  Reviewed_segmentation r(g);
  ASSERT_GE(r.fdi.size(), 12u);
  const Kept& km = r.s->gingiva_cut().mesh;
  // a first premolar with a neighbour on both sides
  const std::size_t t = first_of_position(r.fdi, 4, 1);
  ASSERT_LT(t + 1, r.fdi.size());
  const int missed = r.fdi[t];
  std::set<std::size_t> crown; // its vertices
  for(auto f : km.faces())
  {
    int& l = r.labels[std::size_t(f)];
    if(l == int(t) + 1)
    {
      l = 0;
      for(auto v : CGAL::vertices_around_face(km.halfedge(f), km))
        crown.insert(std::size_t(v));
    }
    else if(l > int(t) + 1)
      --l;
  }
  r.fdi.erase(r.fdi.begin() + std::ptrdiff_t(t));
  r.seeds.erase(r.seeds.begin() + std::ptrdiff_t(t));
  const std::vector<DS::internal::Review_action> actions = r.review();
  ASSERT_EQ(actions.size(), 1u) << (actions.empty() ? "" : actions[0].description);
  const DS::internal::Review_action& a = actions[0];
  EXPECT_EQ(a.kind, DS::internal::Review_action::NEW_TOOTH) << a.description;
  EXPECT_EQ(a.tooth, t - 1);
  EXPECT_EQ(a.other, t);
  EXPECT_EQ(a.new_fdi, missed) << a.description;
  EXPECT_TRUE(crown.count(a.crown_top)) << a.description;
  EXPECT_GT(a.crown_height, 1.5);
  // the FDI number between two teeth's
  EXPECT_EQ(DS::internal::gap_position(35, 33), 34);
  EXPECT_EQ(DS::internal::gap_position(11, 22), 21);
  EXPECT_EQ(DS::internal::gap_position(22, 11), 21);
  EXPECT_EQ(DS::internal::gap_position(12, 21), 11);
  EXPECT_EQ(DS::internal::gap_position(11, 21), 0);
  EXPECT_EQ(DS::internal::gap_position(36, 33), 0);
  EXPECT_EQ(DS::internal::gap_position(46, 48), 47);
  EXPECT_EQ(DS::internal::gap_position(31, 42), 41);
  EXPECT_EQ(DS::internal::gap_position(12, 31), 0); // not of one jaw
  EXPECT_EQ(DS::internal::gap_position(11, 41), 0);
  EXPECT_EQ(DS::internal::gap_position(0, 12), 0);
  EXPECT_EQ(DS::internal::gap_position(19, 17), 0);
}

// a new tooth between two consecutively numbered teeth: the side whose numbers move is the one
// whose free place is not a missing tooth's stretch (and whose widths fit)
TEST(ToothReview, NewToothBetweenConsecutiveNumbers)
{
  namespace I = DS::internal;
  // a lower arch in order 47 ... 41, 31 ... 37, each tooth as wide as the table says, 35 missing
  // (its stretch empty), and a new tooth found between 44 and 43
  const std::vector<int> arch{47, 46, 45, 44, 0, 43, 42, 41, 31, 32, 33, 34, -1, 36, 37};
  auto extents = [&](bool covered, std::vector<double>& b, std::vector<double>& e) {
    b.clear();
    e.clear();
    double s = 0;
    for(int fdi : arch)
    {
      // the new tooth's extent is unknown; the missing 35's stretch is 7 mm, covered by a region
      // that is no tooth (given back to the gingiva) or by nothing
      const double w = fdi > 0 ? I::expected_crown_width(DS::Jaw::LOWER, fdi % 10, 1., 1., 0.7).mean : fdi == 0 ? 5. : 7.;
      const bool known = fdi > 0 || (fdi < 0 && covered);
      b.push_back(known ? s : std::numeric_limits<double>::quiet_NaN());
      e.push_back(known ? s + w : std::numeric_limits<double>::quiet_NaN());
      s += w;
    }
  };
  std::vector<double> b, e;
  // an empty stretch is the missing 35's: the right side moves out, 47 becomes 48
  extents(false, b, e);
  std::vector<int> fdi = arch;
  ASSERT_TRUE(I::number_new_tooth(fdi, 4, b, e, DS::Jaw::LOWER, 1., 1., 0.7));
  EXPECT_EQ(fdi, (std::vector<int>{48, 47, 46, 45, 44, 43, 42, 41, 31, 32, 33, 34, -1, 36, 37}));
  // a covered stretch is no missing tooth's: the left side moves into 35's place
  extents(true, b, e);
  fdi = arch;
  ASSERT_TRUE(I::number_new_tooth(fdi, 4, b, e, DS::Jaw::LOWER, 1., 1., 0.7));
  EXPECT_EQ(fdi, (std::vector<int>{47, 46, 45, 44, 43, 42, 41, 31, 32, 33, 34, 35, -1, 36, 37}));
  // neighbours not consecutive, or not numbered: nothing
  fdi = {46, 0, 44};
  EXPECT_FALSE(I::number_new_tooth(fdi, 1, {0, 0, 0}, {1, 1, 1}, DS::Jaw::LOWER, 1., 1., 0.7));
  EXPECT_EQ(fdi, (std::vector<int>{46, 0, 44}));
  // the places along the arch
  EXPECT_EQ(I::slot_of_fdi(18), 0);
  EXPECT_EQ(I::slot_of_fdi(11), 7);
  EXPECT_EQ(I::slot_of_fdi(21), 8);
  EXPECT_EQ(I::slot_of_fdi(38), 15);
  for(int slot = 0; slot < 16; ++slot)
    EXPECT_EQ(I::slot_of_fdi(I::fdi_of_slot(slot, DS::Jaw::UPPER)), slot);
}

// where a tooth is missing the gum between its neighbours is a ridge, not a crown: no new tooth
TEST(ToothReview, MissingToothIsNoCrown)
{
  std::uint64_t seed = 534;
  for(DS::Jaw j : {DS::Jaw::LOWER, DS::Jaw::UPPER})
    for(DS::Scan_style style : {DS::Scan_style::INTRAORAL, DS::Scan_style::PLASTER})
    {
      const int first = j == DS::Jaw::LOWER ? 30 : 10;
      const DS::Synthetic_jaw g = test_helpers::posed_jaw(j, style, seed, {first + 5, first + 12}, 0., 20000);
      Reviewed_segmentation r(g);
      for(const auto& a : r.review())
        EXPECT_NE(a.kind, DS::internal::Review_action::NEW_TOOTH) << "seed " << seed << ": " << a.description;
      // the gaps are seen: with no height asked of a crown, both are new teeth, each with the
      // missing tooth's number
      DS::internal::Tooth_review_options any;
      any.minimum_crown_height = any.crown_share = -1e9;
      std::set<int> numbers;
      for(const auto& a : r.review(nullptr, any))
        if(a.kind == DS::internal::Review_action::NEW_TOOTH)
          numbers.insert(a.new_fdi);
      EXPECT_EQ(numbers, (std::set<int>{first + 5, first + 12})) << "seed " << seed;
      ++seed;
    }
}

// the review's changes, counted in the result and written by segment_teeth --json (the Teeth3DS
// file's extra keys, which its reader ignores)
TEST(ToothReview, ExtraKeysOfTheTeeth3dsFile)
{
  DS::IO::Teeth3DS_labels j;
  j.jaw = "lower";
  j.labels = {0, 31, 31};
  j.instances = {0, 1, 1};
  j.extra["review"] = {{"split", 1}, {"merged", 0}, {"to_gingiva", 2}};
  const std::string file = ::testing::TempDir() + "review.json";
  DS::IO::write_teeth3ds_json(file, j);
  const DS::IO::Teeth3DS_labels back = DS::IO::read_teeth3ds_json(file);
  EXPECT_EQ(back.labels, j.labels);
  EXPECT_EQ(back.instances, j.instances);
  std::ifstream in(file);
  const nlohmann::json all = nlohmann::json::parse(in);
  EXPECT_EQ(all["review"]["to_gingiva"], 2);
  EXPECT_EQ(all["jaw"], "lower");
}
