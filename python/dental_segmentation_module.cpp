// The Python binding of Dental_segmentation (pybind11): numpy arrays in, numpy arrays out, the
// library's errors as Python exceptions, the GIL released while the method runs. The package
// `dental_segmentation` (python/dental_segmentation/__init__.py) wraps this module.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace py = pybind11;
namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Epick::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

std::string shape_of(const py::array& a)
{
  std::string s = "(";
  for(py::ssize_t k = 0; k < a.ndim(); ++k)
    s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// an n x 3 array of `T` from `object`, or an Input_error naming `what`
template <typename T>
py::array_t<T, py::array::c_style | py::array::forcecast> rows_of_three(const py::handle& object, const char* what, bool integers)
{
  py::array any = py::array::ensure(object);
  if(!any)
    throw DS::Input_error(std::string(what) + ": expected an array of numbers");
  const char kind = any.dtype().kind();
  if(integers ? (kind != 'i' && kind != 'u') : (kind != 'f' && kind != 'i' && kind != 'u'))
    throw DS::Input_error(std::string(what) + ": expected " + (integers ? "integers" : "numbers") +
                          ", got an array of dtype '" + std::string(py::str(any.dtype())) + "'");
  if(any.ndim() != 2 || any.shape(1) != 3)
    throw DS::Input_error(std::string(what) + ": expected an array of shape (n, 3), got " + shape_of(any));
  if(any.shape(0) == 0)
    throw DS::Input_error(std::string(what) + ": the array is empty");
  // forcecast: uint64 or long double arrays are cast too (the kind was checked above, and
  // indices are checked for range after)
  auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(any);
  if(!a)
    throw DS::Input_error(std::string(what) + ": cannot be read as an array of " + (integers ? "integers" : "numbers"));
  return a;
}

// vertices (n x 3) and faces (m x 3) as a triangle soup, checked
DS::IO::Triangle_soup soup_of_arrays(const py::handle& vertices, const py::handle& faces)
{
  const auto v = rows_of_three<double>(vertices, "vertices", false);
  const auto f = rows_of_three<long long>(faces, "faces", true);
  DS::IO::Triangle_soup soup;
  const auto pv = v.unchecked<2>();
  const std::size_t n = std::size_t(v.shape(0));
  soup.points.resize(n);
  for(std::size_t i = 0; i < n; ++i)
    for(py::ssize_t k = 0; k < 3; ++k)
    {
      const double c = pv(py::ssize_t(i), k);
      if(!std::isfinite(c))
        throw DS::Input_error("vertices: row " + std::to_string(i) + " has a coordinate that is not finite");
      soup.points[i][std::size_t(k)] = c;
    }
  const auto pf = f.unchecked<2>();
  soup.triangles.resize(std::size_t(f.shape(0)));
  for(std::size_t j = 0; j < soup.triangles.size(); ++j)
    for(py::ssize_t k = 0; k < 3; ++k)
    {
      const long long x = pf(py::ssize_t(j), k);
      if(x < 0 || std::size_t(x) >= n)
        throw DS::Input_error("faces: row " + std::to_string(j) + " refers to vertex " + std::to_string(x) +
                              " but there are " + std::to_string(n) + " vertices");
      soup.triangles[j][std::size_t(k)] = std::size_t(x);
    }
  return soup;
}

py::array_t<double> vertices_array(const DS::IO::Triangle_soup& soup)
{
  py::array_t<double> a({py::ssize_t(soup.points.size()), py::ssize_t(3)});
  auto m = a.mutable_unchecked<2>();
  for(std::size_t i = 0; i < soup.points.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k)
      m(py::ssize_t(i), py::ssize_t(k)) = soup.points[i][k];
  return a;
}

py::array_t<std::int64_t> faces_array(const DS::IO::Triangle_soup& soup)
{
  py::array_t<std::int64_t> a({py::ssize_t(soup.triangles.size()), py::ssize_t(3)});
  auto m = a.mutable_unchecked<2>();
  for(std::size_t j = 0; j < soup.triangles.size(); ++j)
    for(std::size_t k = 0; k < 3; ++k)
      m(py::ssize_t(j), py::ssize_t(k)) = std::int64_t(soup.triangles[j][k]);
  return a;
}

py::array_t<std::int32_t> int_array(const std::vector<int>& v)
{
  py::array_t<std::int32_t> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> points_array(const std::vector<Point>& p)
{
  py::array_t<double> a({py::ssize_t(p.size()), py::ssize_t(3)});
  auto m = a.mutable_unchecked<2>();
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    m(py::ssize_t(i), 0) = p[i].x();
    m(py::ssize_t(i), 1) = p[i].y();
    m(py::ssize_t(i), 2) = p[i].z();
  }
  return a;
}

Point point_of(const py::handle& object, const char* what)
{
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try
  {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  }
  catch(const py::error_already_set&)
  {
  }
  if(!a || a.size() != 3)
    throw DS::Parameter_error(std::string(what) + ": expected 3 coordinates");
  const double* d = a.data();
  if(!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2]))
    throw DS::Parameter_error(std::string(what) + ": a coordinate is not finite");
  return Point(d[0], d[1], d[2]);
}

// the named parameters that the binding passes on, with the library's defaults
struct Options
{
  double refinement_band = 4.;
  double gingiva_distance = 14.;
  double seed_radius = DS::internal::Detection_options().seed_radius;
  double seed_depth = DS::internal::Detection_options().seed_depth;
  std::size_t threads = 0;
  bool review = true; // the result checked against the arch model
};

Options options_of(const py::kwargs& kwargs)
{
  Options o;
  for(const auto& item : kwargs)
  {
    const std::string name = py::str(item.first);
    double* term = name == "refinement_band" ? &o.refinement_band
                   : name == "gingiva_distance" ? &o.gingiva_distance
                   : name == "seed_radius" ? &o.seed_radius
                   : name == "seed_depth" ? &o.seed_depth : nullptr;
    if(name == "review")
    {
      if(!py::isinstance<py::bool_>(item.second))
        throw DS::Parameter_error("review: expected True or False");
      o.review = py::cast<bool>(item.second);
      continue;
    }
    if(name == "threads")
    {
      long long t = 0;
      try
      {
        t = py::cast<long long>(item.second);
      }
      catch(const py::cast_error&)
      {
        throw DS::Parameter_error("threads: expected an integer");
      }
      if(t < 0)
        throw DS::Parameter_error("threads: expected 0 (all of the machine's) or more");
      o.threads = std::size_t(t);
      continue;
    }
    if(!term)
      throw DS::Parameter_error("unknown named parameter '" + name +
                                "' (known: refinement_band, gingiva_distance, seed_radius, seed_depth, threads, review)");
    try
    {
      *term = py::cast<double>(item.second);
    }
    catch(const py::cast_error&)
    {
      throw DS::Parameter_error(name + ": expected a number");
    }
  }
  return o;
}

// a segmented scan: the mesh made of the arrays (repaired), and the segmentation, kept for
// corrections
class Py_segmentation
{
public:
  Py_segmentation(DS::IO::Triangle_soup soup, const std::string& jaw, const py::object& up, const Options& o)
  {
    m_scan.input = std::move(soup);
    const bool has_up = !up.is_none();
    const Point up_point = has_up ? point_of(up, "up") : Point(0, 0, 0);
    if(!jaw.empty() && jaw != "upper" && jaw != "lower")
      throw DS::Parameter_error("jaw: expected 'upper', 'lower' or None, got '" + jaw + "'");
    py::gil_scoped_release release;
    const DS::internal::Thread_limit limit{o.threads};
    CGAL::Real_timer timer;
    timer.start();
    const DS::IO::Repaired_soup repaired = DS::IO::repair_triangle_soup(m_scan.input);
    if(repaired.triangles.empty())
      throw DS::Input_error("no valid triangle is left after the repair (all faces are degenerate)");
    DS::IO::build_scan_mesh(repaired, m_scan);
    m_times["repair"] = timer.time();
    if(!m_scan.report.unchanged())
      m_repair_warning = "the mesh was repaired (" + m_scan.report.summary() + "); every face keeps a label";
    namespace P = DS::parameters;
    const std::function<void(const std::string&, double)> progress = [this](const std::string& stage, double s) {
      m_times[stage] = s;
    };
    const auto np = P::review_teeth(o.review, P::gingiva_distance(o.gingiva_distance, P::refinement_band(o.refinement_band, P::progress_callback(progress,
                                        P::seed_radius(o.seed_radius, P::seed_depth(o.seed_depth))))));
    const CGAL::Epick::Vector_3 up_vector = up_point - CGAL::ORIGIN;
    const DS::Jaw j = jaw == "upper" ? DS::Jaw::UPPER : DS::Jaw::LOWER;
    if(!jaw.empty() && has_up)
      m_s.reset(new DS::Segmentation<Mesh>(m_scan.mesh, P::jaw(j, P::up_direction(up_vector, np))));
    else if(!jaw.empty())
      m_s.reset(new DS::Segmentation<Mesh>(m_scan.mesh, P::jaw(j, np)));
    else if(has_up)
      m_s.reset(new DS::Segmentation<Mesh>(m_scan.mesh, P::up_direction(up_vector, np)));
    else
      m_s.reset(new DS::Segmentation<Mesh>(m_scan.mesh, np));
    m_threads = o.threads;
  }

  // every member but the constructor locks m_lock: update() runs without the GIL, so another
  // Python thread may call the same object meanwhile
  std::vector<int> labels() const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    return labels_unlocked();
  }
  py::array_t<std::int32_t> face_labels() const { return int_array(labels()); }
  std::vector<DS::Segmented_tooth> teeth() const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    return m_s->teeth();
  }
  std::string jaw() const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    return DS::to_string(m_s->detection().arch.jaw);
  }
  std::vector<std::string> warnings() const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    std::vector<std::string> w;
    if(!m_repair_warning.empty())
      w.push_back(m_repair_warning);
    for(const std::string& x : m_s->warnings())
      w.push_back(x);
    return w;
  }
  // what the check against the arch model changed
  py::dict review() const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    const DS::Tooth_review& r = m_s->review();
    py::dict d;
    d["split"] = r.splits;
    d["merged"] = r.merges;
    d["to_gingiva"] = r.to_gingiva;
    d["new_teeth"] = r.new_teeth;
    d["changes"] = r.changes;
    return d;
  }
  std::map<std::string, double> times() const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    std::map<std::string, double> t = m_times;
    t["total"] = m_s->times().total;
    return t;
  }
  // one point, or a stroke (k x 3): each its nearest vertex, one correction
  void add_seed(const py::handle& points, int label)
  {
    py::array_t<double, py::array::c_style | py::array::forcecast> a;
    try
    {
      a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
    }
    catch(const py::error_already_set&)
    {
    }
    if(!a || a.size() == 0 || a.size() % 3 != 0 || a.ndim() > 2 || (a.ndim() == 2 && a.shape(1) != 3))
      throw DS::Parameter_error("add_seed(): expected a point (3 coordinates) or a stroke of points (k x 3)");
    const double* d = a.data();
    std::vector<Point> ps;
    for(py::ssize_t i = 0; i < a.size(); i += 3)
    {
      if(!std::isfinite(d[i]) || !std::isfinite(d[i + 1]) || !std::isfinite(d[i + 2]))
        throw DS::Parameter_error("add_seed(): a coordinate is not finite");
      ps.emplace_back(d[i], d[i + 1], d[i + 2]);
    }
    std::lock_guard<std::mutex> lock(m_lock);
    for(const Point& p : ps)
      m_s->add_seed(m_s->nearest_vertex(p), label);
  }
  void remove_seeds(const py::handle& point, double radius)
  {
    const Point p = point_of(point, "remove_seeds(): point");
    std::lock_guard<std::mutex> lock(m_lock);
    m_s->remove_seeds(m_s->nearest_vertex(p), radius);
  }
  DS::Segmentation<Mesh>::Seeds seeds() const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    return m_s->seeds();
  }
  void set_seeds(const DS::Segmentation<Mesh>::Seeds& seeds)
  {
    std::lock_guard<std::mutex> lock(m_lock);
    m_s->set_seeds(seeds);
  }
  void set_fdi_number(int label, int fdi)
  {
    std::lock_guard<std::mutex> lock(m_lock);
    m_s->set_fdi_number(label, fdi);
  }
  void merge_teeth(int keep, int other)
  {
    std::lock_guard<std::mutex> lock(m_lock);
    m_s->merge_teeth(keep, other);
  }
  void update()
  {
    py::gil_scoped_release release; // released after the lock (destroyed before it)
    std::lock_guard<std::mutex> lock(m_lock);
    const DS::internal::Thread_limit limit{m_threads};
    CGAL::Real_timer timer;
    timer.start();
    m_s->update();
    m_times["update"] = timer.time();
  }
  // the Teeth3DS labels as JSON text, also written to `path` (whole or not at all) unless empty
  // (under one lock: the labels, numbers and review of the same result)
  std::string teeth3ds_json(const std::string& id_patient, const std::string& path) const
  {
    std::lock_guard<std::mutex> lock(m_lock);
    const std::string text = DS::IO::teeth3ds_json_text(DS::IO::teeth3ds_labels_of_segmentation(
        *m_s, m_scan.input.points.size(), m_scan.input.triangles, labels_unlocked(), id_patient));
    if(!path.empty())
      DS::IO::internal::write_whole_file(path, text);
    return text;
  }
  void write_labeled_ply(const std::string& path) const
  {
    DS::IO::write_labeled_PLY(path, m_scan.input, labels(),
                              {"segment_teeth: label 0 = gingiva, 1..K = teeth in arch order"});
  }
  std::size_t number_of_faces() const { return m_scan.input.triangles.size(); }

private:
  DS::IO::Scan<Mesh> m_scan;
  std::unique_ptr<DS::Segmentation<Mesh> > m_s;
  std::map<std::string, double> m_times;
  std::string m_repair_warning;
  std::size_t m_threads = 0;
  // the labels on the scan's faces as given (the caller holds m_lock)
  std::vector<int> labels_unlocked() const
  {
    return m_scan.labels_on_input_faces(CGAL::make_property_map(m_s->face_labels()));
  }
  mutable std::mutex m_lock;
};

} // namespace

PYBIND11_MODULE(_dental_segmentation, m)
{
  m.doc() = "Automatic tooth segmentation of dental scans (CGAL Dental_segmentation, Liao et al. 2015).";
  // the most derived last: pybind11 tries the translators newest first
  static py::exception<DS::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<DS::Input_error> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<DS::Parameter_error> parameter_error(m, "ParameterError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if(p)
        std::rethrow_exception(p);
    }
    catch(const DS::Parameter_error& e)
    {
      parameter_error(e.what());
    }
    catch(const DS::Input_error& e)
    {
      input_error(e.what());
    }
    catch(const DS::Error& e)
    {
      error(e.what());
    }
  });

  py::class_<DS::Segmented_tooth>(m, "Tooth", "One tooth of a segmentation.")
      .def_readonly("label", &DS::Segmented_tooth::label, "its face label, 1..K in arch order (0 is the gingiva)")
      .def_readonly("fdi", &DS::Segmented_tooth::fdi, "its FDI number (11-48); for a tooth added by a correction the number its place along the arch implies (beyond the outermost tooth the next position; between two teeth the free one, or a neighbour's, that side's numbers moving outwards), else 0")
      .def_property_readonly("tooth_class", [](const DS::Segmented_tooth& t) { return DS::to_string(t.tooth_class); },
                             "incisor, canine, premolar or molar")
      .def_readonly("area", &DS::Segmented_tooth::area, "the area of its faces, mm2")
      .def_readonly("confidence", &DS::Segmented_tooth::confidence,
                    "in [0, 1]: the weaker of the detection's confidence and the region's stability")
      .def_property_readonly("seed_points", [](const DS::Segmented_tooth& t) { return points_array(t.seed_points); },
                             "the positions of its constrained vertices (k x 3)")
      .def_property_readonly(
          "boundaries",
          [](const DS::Segmented_tooth& t) {
            py::list l;
            for(const auto& loop : t.boundary())
              l.append(points_array(loop));
            return l;
          },
          "its boundary: closed polylines on the surface, each a k x 3 array")
      .def("__repr__", [](const DS::Segmented_tooth& t) {
        return "<Tooth label " + std::to_string(t.label) + ", FDI " + std::to_string(t.fdi) + ", " +
               DS::to_string(t.tooth_class) + ", " + std::to_string(int(std::lround(t.area))) + " mm2, confidence " +
               std::to_string(t.confidence).substr(0, 4) + ">";
      });

  py::class_<DS::Segmentation<Mesh>::Seeds>(m, "Seeds",
                                            "A segmentation's constraints (seeds of the teeth and the gingiva), "
                                            "from Segmentation.seeds(), for Segmentation.set_seeds() (undo, redo).")
      .def_property_readonly("number_of_teeth", &DS::Segmentation<Mesh>::Seeds::number_of_teeth);
  py::class_<Py_segmentation>(m, "Segmentation",
                              "A segmented scan; corrections with add_seed() / remove_seeds(), then update().")
      .def_property_readonly("face_labels", &Py_segmentation::face_labels,
                             "per face (the rows of `faces`): 0 = gingiva, 1..K = teeth in arch order (int32)")
      .def_property_readonly("teeth", &Py_segmentation::teeth, "the teeth (Tooth), by label")
      .def_property_readonly("jaw", &Py_segmentation::jaw, "'upper' or 'lower'")
      .def_property_readonly("warnings", &Py_segmentation::warnings, "what the user should know (a repaired mesh, a low confidence)")
      .def_property_readonly("times", &Py_segmentation::times, "seconds per stage (repair, detection, ..., update)")
      .def_property_readonly("review", &Py_segmentation::review,
                             "what the check of the first result against the arch model changed: a dict of the counts "
                             "'split', 'merged', 'to_gingiva', 'new_teeth' and 'changes' (one line each)")
      .def_property_readonly("number_of_faces", &Py_segmentation::number_of_faces)
      .def("add_seed", &Py_segmentation::add_seed, py::arg("point"), py::arg("label"),
           "constrains the vertex nearest to `point` (3 coordinates, or a stroke: k x 3) to tooth `label` (1..K), "
           "the gingiva (0) or a new tooth (K + 1); call update() after the corrections (until then, labels are those "
           "of the last result; a tooth left without seeds is dropped at update())")
      .def("remove_seeds", &Py_segmentation::remove_seeds, py::arg("point"), py::arg("radius"),
           "removes the constraints within `radius` mm of the vertex nearest to `point` (a tooth left without seeds "
           "is dropped at update())")
      .def("seeds", &Py_segmentation::seeds,
           "the current constraints (a copy), to give back to set_seeds() later: undo and redo")
      .def("set_seeds", &Py_segmentation::set_seeds, py::arg("seeds"),
           "gives back constraints taken by seeds() from this segmentation; call update() (the labels of then)")
      .def("merge_teeth", &Py_segmentation::merge_teeth, py::arg("keep"), py::arg("other"),
           "merges tooth `other` into tooth `keep` (labels 1..K); the teeth beyond `other` take the opposite field "
           "value, so that neighbours still differ; call update() (`other` is dropped then)")
      .def("set_fdi_number", &Py_segmentation::set_fdi_number, py::arg("label"), py::arg("fdi"),
           "numbers tooth `label` (1..K) `fdi` (11-48), as the user says it is; the teeth next to it along the arch move "
           "on as far as they must to stay distinct and in order (an FDI number of the other jaw first moves every "
           "tooth to the other jaw, the patient's sides swapped); at once, no update() needed")
      .def("update", &Py_segmentation::update, "recomputes the labels after corrections (the GIL is released)")
      .def("_teeth3ds_json", &Py_segmentation::teeth3ds_json, py::arg("id_patient") = "", py::arg("path") = "")
      .def("write_labeled_ply", &Py_segmentation::write_labeled_ply, py::arg("path"),
           "writes the scan with its labels as a binary PLY (written whole or not at all)");

  m.def(
      "segment_teeth",
      [](const py::object& vertices, const py::object& faces, const py::object& jaw, const py::object& up,
         const py::kwargs& kwargs) {
        DS::IO::Triangle_soup soup = soup_of_arrays(vertices, faces);
        const Options o = options_of(kwargs);
        if(!jaw.is_none() && !py::isinstance<py::str>(jaw))
          throw DS::Parameter_error("jaw: expected 'upper', 'lower' or None");
        return new Py_segmentation(std::move(soup), jaw.is_none() ? "" : py::cast<std::string>(jaw), up, o);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("jaw") = py::none(), py::arg("up") = py::none(),
      "segments a scan given as vertices (n x 3, mm) and triangles (m x 3 vertex indices): the gingiva and one "
      "region per tooth with its FDI number.\n\njaw: 'upper', 'lower' or None (found); up: the occlusal direction or "
      "None (found); named parameters: refinement_band, gingiva_distance, seed_radius, seed_depth (mm), threads, "
      "review (True: the first result checked against the arch model, Segmentation.review).\n"
      "Raises InputError on bad arrays or a scan that shows no dental arch, ParameterError on a bad option.");

  m.def(
      "read_scan",
      [](const std::string& path) {
        DS::IO::Triangle_soup soup;
        {
          py::gil_scoped_release release;
          soup = DS::IO::read_triangle_soup(path);
        }
        py::object labels = py::none();
        if(!soup.face_labels.empty())
          labels = int_array(soup.face_labels);
        return py::make_tuple(vertices_array(soup), faces_array(soup), labels);
      },
      py::arg("path"),
      "reads a scan (PLY, STL, OBJ, OFF): (vertices n x 3 float64, faces m x 3 int64, per-face labels int32 or None). "
      "Faces that are not triangles are split into triangles.");

  m.def(
      "write_labeled_ply",
      [](const std::string& path, const py::object& vertices, const py::object& faces, const py::object& labels) {
        const DS::IO::Triangle_soup soup = soup_of_arrays(vertices, faces);
        const auto l = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(labels);
        if(!l || l.ndim() != 1 || std::size_t(l.shape(0)) != soup.triangles.size())
          throw DS::Input_error("labels: expected one integer per face (" + std::to_string(soup.triangles.size()) + ")");
        std::vector<int> v(l.data(), l.data() + l.shape(0));
        py::gil_scoped_release release;
        DS::IO::write_labeled_PLY(path, soup, v, {"dental_segmentation (Python)"});
      },
      py::arg("path"), py::arg("vertices"), py::arg("faces"), py::arg("labels"),
      "writes a binary PLY with per-face labels and per-vertex labels and colours (whole or not at all)");

  m.def(
      "make_synthetic_jaw",
      [](std::size_t faces, const std::string& jaw, const std::string& style, const std::vector<int>& missing,
         std::uint64_t seed, double crowding, double noise) {
        DS::Synthetic_jaw_options o;
        if(jaw != "upper" && jaw != "lower")
          throw DS::Parameter_error("jaw: expected 'upper' or 'lower'");
        if(style != "intraoral" && style != "plaster")
          throw DS::Parameter_error("style: expected 'intraoral' or 'plaster'");
        o.jaw = jaw == "upper" ? DS::Jaw::UPPER : DS::Jaw::LOWER;
        o.style = style == "plaster" ? DS::Scan_style::PLASTER : DS::Scan_style::INTRAORAL;
        o.number_of_faces = faces;
        o.missing_teeth = missing;
        o.seed = seed;
        o.crowding = crowding;
        o.noise_amplitude = noise;
        DS::Synthetic_jaw g;
        {
          py::gil_scoped_release release;
          g = DS::make_synthetic_jaw(o);
        }
        const DS::IO::Triangle_soup soup = DS::IO::triangle_soup_of_mesh(g.mesh);
        std::vector<int> fdi;
        for(const auto& t : g.teeth)
          fdi.push_back(t.fdi);
        return py::make_tuple(vertices_array(soup), faces_array(soup), int_array(g.face_labels), fdi);
      },
      py::arg("faces") = 20000, py::arg("jaw") = "lower", py::arg("style") = "intraoral",
      py::arg("missing") = std::vector<int>(), py::arg("seed") = 1, py::arg("crowding") = 0., py::arg("noise") = 0.,
      "a procedural dental arch with known labels: (vertices, faces, per-face labels, FDI number of each label 1..K)");
}
