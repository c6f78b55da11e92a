// Teeth3DS JSON label files: round trip, conversion between per-face and per-vertex labels, errors.
#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>

#include "test_helpers.h"

namespace DS = CGAL::Dental_segmentation;

TEST(Teeth3DSJson, RoundTrip)
{
  DS::IO::Teeth3DS_labels in;
  in.id_patient = "P01";
  in.jaw = "lower";
  in.labels = {0, 31, 31, 41};
  in.instances = {0, 1, 1, 2};
  const std::string path = test_helpers::temp_path("roundtrip.json");
  DS::IO::write_teeth3ds_json(path, in);
  const DS::IO::Teeth3DS_labels out = DS::IO::read_teeth3ds_json(path);
  EXPECT_EQ(out.id_patient, "P01");
  EXPECT_EQ(out.jaw, "lower");
  EXPECT_EQ(out.labels, in.labels);
  EXPECT_EQ(out.instances, in.instances);
}

TEST(Teeth3DSJson, FaceAndVertexLabelsOfAGeneratedJaw)
{
  const auto& jaw = test_helpers::small_jaw();
  const auto soup = DS::IO::triangle_soup_of_mesh(jaw.mesh);
  const std::vector<int> fdi = test_helpers::fdi_of_labels(jaw);
  const auto v = DS::IO::teeth3ds_labels_from_face_labels(soup.points.size(), soup.triangles, jaw.face_labels,
                                                          fdi, "synthetic", "lower");
  ASSERT_EQ(v.labels.size(), soup.points.size());
  // every FDI number of the jaw appears on some vertex, and only those
  std::set<int> seen(v.labels.begin(), v.labels.end());
  seen.erase(0);
  std::set<int> expected;
  for(const auto& t : jaw.teeth)
    expected.insert(t.fdi);
  EXPECT_EQ(seen, expected);
  // back to faces: nearly all faces get their label again (only faces across a boundary may not)
  const auto back = DS::IO::face_labels_from_vertex_labels(soup.triangles, v.instances);
  std::size_t same = 0;
  for(std::size_t f = 0; f < back.size(); ++f)
    same += back[f] == jaw.face_labels[f] ? 1 : 0;
  EXPECT_GT(double(same) / back.size(), 0.97);
}

TEST(Teeth3DSJson, Errors)
{
  EXPECT_THROW(DS::IO::read_teeth3ds_json(test_helpers::temp_path("does_not_exist.json")), DS::Input_error);
  EXPECT_THROW(DS::IO::read_teeth3ds_json(test_helpers::write_text("bad.json", "{\"labels\": [1, 2")),
               DS::Input_error);
  EXPECT_THROW(DS::IO::read_teeth3ds_json(test_helpers::write_text("nolabels.json", "{\"jaw\": \"upper\"}")),
               DS::Input_error);
  EXPECT_THROW(DS::IO::read_teeth3ds_json(
                   test_helpers::write_text("mismatch.json", "{\"labels\": [0, 11], \"instances\": [0]}")),
               DS::Input_error);
}

TEST(Teeth3DSJson, ReadScanFromOBJAndJSON)
{
  const auto& jaw = test_helpers::small_jaw();
  const auto soup = DS::IO::triangle_soup_of_mesh(jaw.mesh);
  const std::vector<int> fdi = test_helpers::fdi_of_labels(jaw);
  auto v = DS::IO::teeth3ds_labels_from_face_labels(soup.points.size(), soup.triangles, jaw.face_labels, fdi,
                                                    "synthetic", "lower");
  for(int& i : v.instances) // instance ids need not be dense nor ordered
    i = i == 0 ? 0 : 1000 - i;
  const std::string obj = test_helpers::temp_path("scan.obj"), json = test_helpers::temp_path("scan.json");
  {
    std::ofstream os(obj);
    os.precision(17);
    for(const auto& p : soup.points)
      os << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for(const auto& t : soup.triangles)
      os << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  DS::IO::write_teeth3ds_json(json, v);
  const auto scan = DS::IO::read_teeth3ds_scan(obj, json);
  ASSERT_EQ(scan.soup.triangles.size(), soup.triangles.size());
  ASSERT_EQ(scan.fdi_of_label.size(), jaw.teeth.size() + 1);
  // ids 1000-k in increasing order: label l is tooth 15-l
  std::size_t same = 0;
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
  {
    const int l = scan.soup.face_labels[f];
    const int expected = jaw.face_labels[f] == 0 ? 0 : int(jaw.teeth.size()) + 1 - jaw.face_labels[f];
    same += l == expected ? 1 : 0;
  }
  EXPECT_GT(double(same) / soup.triangles.size(), 0.97);
  for(std::size_t l = 1; l < scan.fdi_of_label.size(); ++l)
    EXPECT_EQ(scan.fdi_of_label[l], jaw.teeth[jaw.teeth.size() - l].fdi);
  // a JSON for another mesh
  DS::IO::Teeth3DS_labels wrong = v;
  wrong.labels.pop_back();
  wrong.instances.pop_back();
  DS::IO::write_teeth3ds_json(json, wrong);
  EXPECT_THROW(DS::IO::read_teeth3ds_scan(obj, json), DS::Input_error);
}

// what a segmentation writes, on a stand-in with the members teeth3ds_labels_of_segmentation()
// reads (the real one is in test_python's comparison with segment_teeth --json)
namespace {
struct Fake_tooth
{
  int label, fdi;
};
struct Fake_review
{
  std::size_t splits = 1, merges = 0, to_gingiva = 2, new_teeth = 0;
  std::vector<std::string> changes{"tooth 3 split", "tooth 5 to the gingiva"};
};
struct Fake_segmentation
{
  struct
  {
    struct
    {
      DS::Jaw jaw = DS::Jaw::UPPER;
    } arch;
  } d;
  std::vector<Fake_tooth> t{{1, 17}, {2, 16}, {3, 0}};
  Fake_review r;
  const std::vector<Fake_tooth>& teeth() const { return t; }
  const Fake_review& review() const { return r; }
  const decltype(d)& detection() const { return d; }
};
} // namespace

TEST(Teeth3DSJson, OfASegmentationWithItsReview)
{
  const Fake_segmentation s;
  EXPECT_EQ(DS::IO::fdi_of_labels(s), (std::vector<int>{0, 17, 16, 0}));
  // two triangles over four points: labels 1 and 3 (a tooth added by a correction: FDI 0)
  const std::vector<std::array<std::size_t, 3> > triangles{{0, 1, 2}, {1, 3, 2}};
  const auto l = DS::IO::teeth3ds_labels_of_segmentation(s, 4, triangles, {1, 3}, "P7");
  EXPECT_EQ(l.jaw, "upper");
  EXPECT_EQ(l.id_patient, "P7");
  const std::string text = DS::IO::teeth3ds_json_text(l);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["review"]["split"], 1);
  EXPECT_EQ(j["review"]["to_gingiva"], 2);
  EXPECT_EQ(j["review"]["changes"].size(), 2u);
  EXPECT_EQ(j["labels"].get<std::vector<int> >(), l.labels);
  EXPECT_EQ(j["instances"].get<std::vector<int> >(), l.instances);
  for(std::size_t v = 0; v < 4; ++v)
    EXPECT_EQ(l.labels[v], l.instances[v] == 1 ? 17 : 0) << v;
  EXPECT_EQ(text.back(), '\n');
  // the file is the text
  const std::string path = test_helpers::temp_path("segmentation.json");
  DS::IO::write_teeth3ds_json(path, l);
  std::ifstream is(path, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(is), {}), text);
}
