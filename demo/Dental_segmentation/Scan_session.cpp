// Copyright (c) 2026 The Dental_segmentation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The demo's one translation unit on the package: reading, segmenting, correcting, picking and
// saving, for CGAL::Surface_mesh<Epick::Point_3> (the compiled library's mesh).
#include "Scan_session.h"

#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/IO/teeth3ds_json.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include <CGAL/Dental_segmentation/tooth_meshes.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace Dental_segmentation_demo {

namespace DS = CGAL::Dental_segmentation;
typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef DS::Segmentation<Mesh> Segmentation;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
typedef Mesh::Property_map<Vertex, Point_3> Vertex_point_map;
typedef CGAL::Search_traits_adapter<Vertex, Vertex_point_map, CGAL::Search_traits_3<K> > Search_traits;
typedef CGAL::Orthogonal_k_neighbor_search<Search_traits> Neighbor_search;
typedef Neighbor_search::Tree Kd_tree;
typedef Neighbor_search::Distance Kd_distance;

namespace {

Point to_point(const Point_3& p) { return {p.x(), p.y(), p.z()}; }
Point_3 to_cgal(const Point& p) { return Point_3(p[0], p[1], p[2]); }

// the radius within which a new tooth's click frees the user's own gingiva seeds (the crown cap's
// radius, segment_teeth.h's seed_radius default)
constexpr double new_tooth_clearing_radius = 2.5;

// the FDI number of each label (index 0 unused), a new tooth's proposed one where it has none: what
// the saved files are named and labelled by
std::vector<int> fdi_of_labels(const std::vector<Tooth_info>& teeth)
{
  std::vector<int> fdi(teeth.size() + 1, 0);
  for(const Tooth_info& tooth : teeth)
    fdi[std::size_t(tooth.label)] = tooth.fdi > 0 ? tooth.fdi : tooth.proposed_fdi;
  return fdi;
}

} // namespace

const std::vector<std::string>& stages()
{
  static const std::vector<std::string> s{"read", "detection", "gingiva cut", "field factorisation", "field solve",
                                          "boundaries", "corrections ready"};
  return s;
}

std::array<float, 3> label_colour(int label)
{
  const std::array<unsigned char, 3> c = DS::IO::label_color(label);
  return {c[0] / 255.f, c[1] / 255.f, c[2] / 255.f};
}

std::string Correction::describe() const
{
  std::ostringstream o;
  const std::string where = points.size() > 1 ? " (stroke of " + std::to_string(points.size()) + " points)" : "";
  switch(kind)
  {
  case GINGIVA: o << "gingiva" << where; break;
  case TOOTH: o << "tooth " << label << where; break;
  case NEW_TOOTH: o << "new tooth" << where; break;
  case REMOVE_TOOTH: o << "remove tooth " << label; break;
  case MERGE: o << "merge tooth " << other << " into tooth " << label; break;
  case NUMBER: o << "number tooth " << label << " " << fdi; break;
  }
  return o.str();
}

struct Scan_session::Impl
{
  std::string file;
  std::unique_ptr<DS::IO::Scan<Mesh> > scan;
  std::unique_ptr<Segmentation> s;
  std::vector<float> positions, normals;
  std::vector<int> no_labels; // all 0, one per face: the labels before a segmentation
  std::vector<Tooth_info> teeth;
  bool consistent = true; // false when a correction changed the seeds but its update() failed
  // the seeds after 0, 1, ... corrections of the current line (undone ones included), and where
  // the result is on it
  std::vector<Segmentation::Seeds> checkpoints;
  std::size_t position = 0;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<Kd_tree> kd;
  Progress current_progress;
  Point_3 centre = Point_3(0, 0, 0);
  double radius = 1;

  const std::vector<int>& labels() const { return s ? s->face_labels() : no_labels; }

  void clear_result()
  {
    s.reset();
    no_labels.assign(scan ? std::size_t(scan->mesh.number_of_faces()) : 0, 0);
    teeth.clear();
  }

  Vertex nearest_vertex(const Point& p) const
  {
    const Mesh& mesh = scan->mesh;
    Neighbor_search search(*kd, to_cgal(p), 1, 0, true, Kd_distance(mesh.points()));
    return search.begin()->first;
  }

  // the kept vertex nearest to each point, points on parts the gingiva cut removed left out
  std::vector<Vertex> kept_vertices(const Segmentation& seg, const std::vector<Point>& points) const
  {
    std::vector<Vertex> out;
    for(const Point& p : points)
    {
      const Vertex v = nearest_vertex(p);
      if(!std::isnan(seg.field_at(v)) && std::find(out.begin(), out.end(), v) == out.end())
        out.push_back(v);
    }
    if(out.empty() && !points.empty())
      throw std::runtime_error(
          "that spot is below the gingiva cut (the method left it out of the field): click on a crown or on the gum near it");
    return out;
  }

  std::vector<Vertex> seed_vertices(const Segmentation& seg, int label) const
  {
    std::vector<Point> points;
    for(const Point_3& p : seg.teeth()[std::size_t(label - 1)].seed_points)
      points.push_back(to_point(p));
    return kept_vertices(seg, points);
  }

  static void check_tooth(const Segmentation& seg, int label, const char* what)
  {
    if(label < 1 || label > int(seg.teeth().size()))
      throw std::runtime_error(std::string(what) + ": there is no tooth " + std::to_string(label) + " (the teeth are 1 to " +
                               std::to_string(seg.teeth().size()) + ")");
  }

  // the label, in `seg`'s result, of a face around `v`
  int label_at(const Segmentation& seg, Vertex v) const
  {
    const Mesh& mesh = scan->mesh;
    for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
      if(f != Mesh::null_face() && std::size_t(f) < seg.face_labels().size())
        return seg.face_labels()[std::size_t(f)];
    return 0;
  }

  // the correction's add_seed(), remove_seeds() or merge_teeth() calls on `seg`, then update().
  // Everything that can be wrong with the correction is checked before `seg` is changed; returns
  // with `seg` changed only when update() succeeded, else throws Broken (seg's seeds changed).
  struct Broken : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };
  void apply_to(Segmentation& seg, const Correction& c) const
  {
    std::vector<Vertex> vs;
    switch(c.kind)
    {
    case Correction::GINGIVA:
      vs = kept_vertices(seg, c.points);
      break;
    case Correction::TOOTH:
      check_tooth(seg, c.label, "tooth");
      vs = kept_vertices(seg, c.points);
      break;
    case Correction::NEW_TOOTH:
      vs = kept_vertices(seg, c.points);
      if(vs.empty())
        throw std::runtime_error("new tooth: no point given");
      break;
    case Correction::REMOVE_TOOTH:
      check_tooth(seg, c.label, "remove tooth");
      vs = seed_vertices(seg, c.label);
      break;
    case Correction::MERGE:
      check_tooth(seg, c.label, "merge");
      check_tooth(seg, c.other, "merge");
      if(c.label == c.other)
        throw std::runtime_error("merge: a tooth with itself");
      break;
    case Correction::NUMBER:
      check_tooth(seg, c.label, "number");
      if(!DS::is_fdi_number(c.fdi))
        throw std::runtime_error("number: " + std::to_string(c.fdi) + " is not an FDI number");
      break;
    }
    try
    {
      switch(c.kind)
      {
      case Correction::GINGIVA:
      case Correction::REMOVE_TOOTH:
        for(Vertex v : vs)
          seg.add_seed(v, 0);
        break;
      case Correction::TOOTH:
        for(Vertex v : vs)
          seg.add_seed(v, c.label);
        break;
      case Correction::NEW_TOOTH:
      {
        // a new tooth clicked on the gingiva's region overrides the constraints around the click
        // (the user's own gingiva seeds, as on a tooth removed by mistake and clicked again: they
        // would keep its crown top out of its seeds); one clicked on a tooth's region (to split it)
        // takes its ring and crown top only
        if(label_at(seg, vs.front()) == 0)
          seg.remove_seeds(vs.front(), new_tooth_clearing_radius);
        const int label = int(seg.teeth().size()) + 1;
        for(Vertex v : vs)
          seg.add_seed(v, label);
        break;
      }
      case Correction::MERGE:
        seg.merge_teeth(c.label, c.other);
        break;
      case Correction::NUMBER:
        // the teeth beyond it move on as far as they must; no constraint changes, so the
        // update() below only keeps the history's seeds in step
        seg.set_fdi_number(c.label, c.fdi);
        break;
      }
      seg.update();
    }
    catch(const Cancelled&)
    {
      throw;
    }
    catch(const std::exception& e)
    {
      throw Broken(e.what());
    }
  }

  void apply(const Correction& c)
  {
    if(!s)
      throw std::runtime_error("segment the scan first");
    try
    {
      apply_to(*s, c);
    }
    catch(const Broken&)
    {
      // the seeds changed, the result did not: the result no longer follows from the seeds
      consistent = false;
      throw;
    }
    // the corrections undone before are gone
    checkpoints.resize(position + 1);
    checkpoints.push_back(s->seeds());
    ++position;
    take_result();
  }

  // the result after `to` corrections of the current line, from the seeds kept then
  void go_to(std::size_t to)
  {
    if(!s || to >= checkpoints.size())
      throw std::runtime_error(to < position ? "nothing to undo" : "nothing to redo");
    try
    {
      s->set_seeds(checkpoints[to]);
      s->update();
    }
    catch(const std::exception& e)
    {
      consistent = false;
      throw Broken(e.what());
    }
    position = to;
    take_result();
  }

  void take_result()
  {
    const Mesh& mesh = scan->mesh;
    const std::vector<int>& labels = s->face_labels();
    teeth.clear();
    const Vector_3 up = s->detection().frame.up;
    const std::size_t K = s->teeth().size();
    std::vector<double> top(K + 1, -std::numeric_limits<double>::infinity());
    std::vector<Vector_3> sum(K + 1, Vector_3(0, 0, 0));
    std::vector<std::size_t> count(K + 1, 0);
    std::size_t i = 0;
    for(auto f : mesh.faces())
    {
      const int l = labels[i++];
      if(l <= 0 || std::size_t(l) > K)
        continue;
      for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      {
        const Vector_3 p = mesh.point(v) - CGAL::ORIGIN;
        top[std::size_t(l)] = std::max(top[std::size_t(l)], p * up);
        sum[std::size_t(l)] = sum[std::size_t(l)] + p;
      }
      count[std::size_t(l)] += 1;
    }
    for(const DS::Segmented_tooth& t : s->teeth())
    {
      Tooth_info info;
      info.label = t.label;
      info.fdi = t.fdi;
      info.tooth_class = DS::to_string(t.tooth_class);
      info.area = t.area;
      info.confidence = t.confidence;
      info.from_seeds = t.isoloops.method != "isoloop";
      const std::size_t l = std::size_t(t.label);
      Vector_3 c = count[l] > 0 ? sum[l] / double(3 * count[l]) : Vector_3(0, 0, 0);
      if(count[l] == 0 && !t.seed_points.empty())
      {
        c = t.seed_points.front() - CGAL::ORIGIN;
        top[l] = c * up;
      }
      // on the region's centre, raised to its top and 1.5 mm above
      c = c + (top[l] - c * up + 1.5) * up;
      info.anchor = {c.x(), c.y(), c.z()};
      teeth.push_back(info);
    }
    propose_fdi_numbers();
  }

  // a tooth added by a correction that the library left at 0 (it numbers one between two teeth
  // that leave one number free along the arch's seeds, see Segmentation::add_seed()): the FDI
  // number of the gap between its two nearest numbered teeth by distance, when they are of one jaw
  // and leave exactly one number free between them
  void propose_fdi_numbers()
  {
    // position along the arch: the patient's right positive (quadrants 1, 4), left negative
    auto position = [](int fdi) { const int q = fdi / 10, d = fdi % 10; return (q == 1 || q == 4) ? d : -d; };
    auto upper = [](int fdi) { return fdi / 10 == 1 || fdi / 10 == 2; };
    auto number = [](int position, bool up) {
      return DS::fdi_number(up ? DS::Jaw::UPPER : DS::Jaw::LOWER, position > 0, std::abs(position));
    };
    for(Tooth_info& t : teeth)
    {
      if(t.fdi > 0)
        continue;
      const Tooth_info* nearest[2] = {nullptr, nullptr};
      double d[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      for(const Tooth_info& o : teeth)
      {
        if(o.fdi <= 0)
          continue;
        const double e = CGAL::squared_distance(to_cgal(t.anchor), to_cgal(o.anchor));
        if(e < d[0])
        {
          d[1] = d[0];
          nearest[1] = nearest[0];
          d[0] = e;
          nearest[0] = &o;
        }
        else if(e < d[1])
        {
          d[1] = e;
          nearest[1] = &o;
        }
      }
      if(nearest[1] == nullptr || upper(nearest[0]->fdi) != upper(nearest[1]->fdi))
        continue;
      const bool up = upper(nearest[0]->fdi);
      const int a = std::min(position(nearest[0]->fdi), position(nearest[1]->fdi)),
                b = std::max(position(nearest[0]->fdi), position(nearest[1]->fdi));
      std::vector<int> free;
      for(int p = a + 1; p < b; ++p)
        if(p != 0 && std::none_of(teeth.begin(), teeth.end(), [&](const Tooth_info& o) {
             return o.fdi == number(p, up) || (&o != &t && o.proposed_fdi == number(p, up));
           }))
          free.push_back(number(p, up));
      if(free.size() == 1)
      {
        t.proposed_fdi = free.front();
        // its class from that number (the library calls an added tooth a molar)
        t.tooth_class = DS::to_string(DS::tooth_class_of_fdi(t.proposed_fdi));
      }
    }
  }

  // a new segmentation of the scan, with a progress callback that can stop it; the current
  // result is not touched. The segmentation keeps its callback for its update()s: it reports to
  // the progress of the call at hand (none for a correction)
  std::unique_ptr<Segmentation> new_segmentation(const Progress& progress)
  {
    if(!scan)
      throw std::runtime_error("no scan is open");
    current_progress = progress;
    const std::function<void(const std::string&, double)> report = [this](const std::string& stage, double seconds) {
      if(current_progress && !current_progress(stage, seconds))
        throw Cancelled();
    };
    struct Reset
    {
      Progress& p;
      ~Reset() { p = Progress(); }
    } reset{current_progress};
    std::unique_ptr<Segmentation> fresh;
    try
    {
      fresh.reset(new Segmentation(scan->mesh, DS::parameters::progress_callback(report)));
      CGAL::Real_timer t;
      t.start();
      // the factor that corrections modify in place, built now rather than at the first click
      fresh->prepare_corrections();
      report("corrections ready", t.time());
    }
    catch(const Cancelled&)
    {
      throw;
    }
    catch(const DS::Error& e)
    {
      throw std::runtime_error(e.what());
    }
    catch(const std::bad_alloc&)
    {
      throw std::runtime_error(file + ": out of memory");
    }
    return fresh;
  }

  void segment(const Progress& progress)
  {
    std::unique_ptr<Segmentation> fresh = new_segmentation(progress);
    s = std::move(fresh);
    consistent = true;
    checkpoints.assign(1, s->seeds());
    position = 0;
    take_result();
  }

  void replay(const std::vector<Correction>& corrections, const Progress& progress)
  {
    std::unique_ptr<Segmentation> fresh = new_segmentation(progress);
    std::vector<Segmentation::Seeds> kept{fresh->seeds()};
    for(const Correction& c : corrections)
    {
      CGAL::Real_timer timer;
      timer.start();
      apply_to(*fresh, c);
      kept.push_back(fresh->seeds());
      if(progress && !progress("correction", timer.time()))
        throw Cancelled();
    }
    s = std::move(fresh);
    consistent = true;
    checkpoints = std::move(kept);
    position = checkpoints.size() - 1;
    take_result();
  }
};

Scan_session::Scan_session() : m(new Impl) {}
Scan_session::~Scan_session() = default;

void Scan_session::open(const std::string& file, const Progress& progress)
{
  std::unique_ptr<DS::IO::Scan<Mesh> > scan(new DS::IO::Scan<Mesh>);
  try
  {
    DS::IO::read_scan(file, *scan);
  }
  catch(const DS::Error& e)
  {
    throw std::runtime_error(e.what());
  }
  catch(const std::bad_alloc&)
  {
    throw std::runtime_error(file + ": out of memory");
  }
  const Mesh& mesh = scan->mesh;
  if(mesh.number_of_faces() == 0)
    throw std::runtime_error(file + ": no faces");
  std::unique_ptr<Impl> n(new Impl);
  n->file = file;
  n->positions.reserve(9 * mesh.number_of_faces());
  n->normals.reserve(9 * mesh.number_of_faces());
  CGAL::Bbox_3 box;
  for(auto f : mesh.faces())
  {
    Point_3 p[3];
    int k = 0;
    for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if(k < 3)
        p[k++] = mesh.point(v);
    Vector_3 normal = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
    const double l = std::sqrt(normal.squared_length());
    normal = l > 0 ? normal / l : Vector_3(0, 0, 1);
    for(int j = 0; j < 3; ++j)
    {
      box += p[j].bbox();
      n->positions.insert(n->positions.end(), {float(p[j].x()), float(p[j].y()), float(p[j].z())});
      n->normals.insert(n->normals.end(), {float(normal.x()), float(normal.y()), float(normal.z())});
    }
  }
  n->centre = Point_3((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2, (box.zmin() + box.zmax()) / 2);
  n->radius = std::max(1e-9, 0.5 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                             CGAL::square(box.zmax() - box.zmin())));
  n->scan = std::move(scan);
  n->tree.reset(new Tree(faces(n->scan->mesh).first, faces(n->scan->mesh).second, n->scan->mesh));
  const Mesh& kept = n->scan->mesh;
  n->kd.reset(new Kd_tree(kept.vertices().begin(), kept.vertices().end(), Kd_tree::Splitter(),
                          Search_traits(kept.points())));
  n->kd->build();
  n->clear_result();
  m = std::move(n);
  if(progress && !progress("read", m->scan->times.read + m->scan->times.repair + m->scan->times.mesh))
    throw Cancelled();
}

void Scan_session::segment(const Progress& progress) { m->segment(progress); }

void Scan_session::replay(const std::vector<Correction>& corrections, const Progress& progress)
{
  m->replay(corrections, progress);
}

bool Scan_session::consistent() const { return m->consistent; }

double Scan_session::undo()
{
  CGAL::Real_timer t;
  t.start();
  if(m->position == 0)
    throw std::runtime_error("nothing to undo");
  m->go_to(m->position - 1);
  return t.time();
}

double Scan_session::redo()
{
  CGAL::Real_timer t;
  t.start();
  m->go_to(m->position + 1);
  return t.time();
}

bool Scan_session::can_redo() const { return m->s && m->position + 1 < m->checkpoints.size(); }

std::vector<int> Scan_session::neighbours(int label) const
{
  // the nearest tooth, and the nearest on the other side of this one (by the teeth's anchors)
  std::vector<int> out;
  const std::vector<Tooth_info>& teeth = m->teeth;
  if(label < 1 || std::size_t(label) > teeth.size())
    return out;
  const Point_3 a = to_cgal(teeth[std::size_t(label - 1)].anchor);
  auto nearest = [&](const std::function<bool(const Tooth_info&)>& allowed) {
    int best = 0;
    double d = std::numeric_limits<double>::infinity();
    for(const Tooth_info& t : teeth)
      if(t.label != label && allowed(t) && CGAL::squared_distance(a, to_cgal(t.anchor)) < d)
      {
        d = CGAL::squared_distance(a, to_cgal(t.anchor));
        best = t.label;
      }
    return best;
  };
  const int first = nearest([](const Tooth_info&) { return true; });
  if(first == 0)
    return out;
  out.push_back(first);
  const Vector_3 towards = to_cgal(teeth[std::size_t(first - 1)].anchor) - a;
  const int second = nearest([&](const Tooth_info& t) { return (to_cgal(t.anchor) - a) * towards < 0; });
  if(second != 0)
    out.push_back(second);
  return out;
}

double Scan_session::apply(const Correction& c)
{
  CGAL::Real_timer t;
  t.start();
  try
  {
    m->apply(c);
  }
  catch(const DS::Error& e)
  {
    throw std::runtime_error(e.what());
  }
  return t.time();
}

bool Scan_session::has_scan() const { return bool(m->scan); }
bool Scan_session::segmented() const { return bool(m->s); }
const std::string& Scan_session::file() const { return m->file; }

std::string Scan_session::summary() const
{
  if(!m->scan)
    return "no scan";
  std::ostringstream o;
  o << std::filesystem::path(m->file).filename().string() << ": " << m->scan->input.triangles.size() << " faces";
  if(!m->scan->report.unchanged())
    o << " (repaired: " << m->scan->report.summary() << ")";
  if(m->s)
    o << "; " << m->s->teeth().size() << " teeth, " << DS::to_string(m->s->detection().arch.jaw) << " jaw";
  return o.str();
}

std::vector<std::string> Scan_session::warnings() const
{
  return m->s ? m->s->warnings() : std::vector<std::string>();
}

std::size_t Scan_session::number_of_faces() const { return m->scan ? m->scan->mesh.number_of_faces() : 0; }
const std::vector<float>& Scan_session::corner_positions() const { return m->positions; }
const std::vector<float>& Scan_session::corner_normals() const { return m->normals; }
const std::vector<int>& Scan_session::face_labels() const { return m->labels(); }
const std::vector<Tooth_info>& Scan_session::teeth() const { return m->teeth; }

std::vector<float> Scan_session::field_colours() const
{
  std::vector<float> out;
  if(!m->scan)
    return out;
  const Mesh& mesh = m->scan->mesh;
  out.reserve(9 * mesh.number_of_faces());
  for(auto f : mesh.faces())
    for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      const double x = m->s ? m->s->field_at(v) : std::numeric_limits<double>::quiet_NaN();
      if(std::isnan(x))
      {
        out.insert(out.end(), {0.55f, 0.55f, 0.55f});
        continue;
      }
      const double r = x > 0.5 ? 1. : 2. * x, b = x < 0.5 ? 1. : 2. * (1. - x), g = std::min(r, b);
      out.insert(out.end(), {float(r), float(g), float(b)});
    }
  return out;
}

std::vector<std::vector<Point> > Scan_session::boundaries() const
{
  std::vector<std::vector<Point> > out;
  if(m->s)
    for(const DS::Segmented_tooth& t : m->s->teeth())
      for(const auto& loop : t.boundary())
      {
        out.emplace_back();
        for(const Point_3& p : loop)
          out.back().push_back(to_point(p));
      }
  return out;
}

std::vector<std::vector<Point> > Scan_session::isoloops() const
{
  std::vector<std::vector<Point> > out;
  if(m->s)
    for(const DS::Segmented_tooth& t : m->s->teeth())
      for(const auto& loop : t.isoloops.level_loops)
      {
        out.emplace_back();
        for(const Point_3& p : loop)
          out.back().push_back(to_point(p));
      }
  return out;
}

std::vector<std::pair<Point, int> > Scan_session::seeds() const
{
  std::vector<std::pair<Point, int> > out;
  if(m->s)
    for(const DS::Segmented_tooth& t : m->s->teeth())
      for(const Point_3& p : t.seed_points)
        out.emplace_back(to_point(p), t.label);
  return out;
}

Point Scan_session::centre() const { return to_point(m->centre); }
double Scan_session::radius() const { return m->radius; }
Point Scan_session::up() const
{
  if(!m->s)
    return {0, 0, 1};
  const Vector_3 u = m->s->detection().frame.up;
  return {u.x(), u.y(), u.z()};
}
Point Scan_session::first_axis() const
{
  if(!m->s)
    return {1, 0, 0};
  const Vector_3 u = m->s->detection().frame.first_axis;
  return {u.x(), u.y(), u.z()};
}

Pick Scan_session::pick(const Point& origin, const Point& direction) const
{
  Pick out;
  if(!m->tree)
    return out;
  const K::Ray_3 ray(to_cgal(origin), Vector_3(direction[0], direction[1], direction[2]));
  const auto hit = m->tree->first_intersection(ray);
  if(!hit)
    return out;
  const Point_3* p = boost::get<Point_3>(&hit->first);
  if(p == nullptr)
  {
    const K::Segment_3* s = boost::get<K::Segment_3>(&hit->first);
    if(s == nullptr)
      return out;
    p = &s->source();
  }
  out.hit = true;
  out.point = to_point(*p);
  const std::size_t f = std::size_t(hit->second);
  const std::vector<int>& labels = m->labels();
  out.label = f < labels.size() ? labels[f] : 0;
  return out;
}

std::vector<int> Scan_session::labels_on_file_faces() const
{
  if(!m->scan)
    return {};
  return m->scan->labels_on_input_faces(CGAL::make_property_map(m->labels()));
}

std::vector<int> Scan_session::file_labels() const { return m->scan ? m->scan->input.face_labels : std::vector<int>(); }

void Scan_session::save_labeled_ply(const std::string& file) const
{
  if(!m->s)
    throw std::runtime_error("nothing to save: the scan is not segmented");
  try
  {
    DS::IO::write_labeled_PLY(file, m->scan->input, labels_on_file_faces(),
                              {"Dental_segmentation_demo: label 0 = gingiva, 1..K = teeth in arch order"});
  }
  catch(const DS::Error& e)
  {
    throw std::runtime_error(e.what());
  }
}

void Scan_session::save_teeth3ds_json(const std::string& file) const
{
  if(!m->s)
    throw std::runtime_error("nothing to save: the scan is not segmented");
  try
  {
    DS::IO::write_teeth3ds_json(file, DS::IO::teeth3ds_labels_from_face_labels(
                                          m->scan->input.points.size(), m->scan->input.triangles,
                                          labels_on_file_faces(), fdi_of_labels(m->teeth), "", DS::to_string(m->s->detection().arch.jaw)));
  }
  catch(const DS::Error& e)
  {
    throw std::runtime_error(e.what());
  }
}

std::size_t Scan_session::save_tooth_meshes(const std::string& dir) const
{
  if(!m->s)
    throw std::runtime_error("nothing to save: the scan is not segmented");
  const std::vector<DS::Tooth_mesh> teeth = DS::extract_tooth_meshes(m->scan->mesh, CGAL::make_property_map(m->labels()));
  try
  {
    DS::IO::write_tooth_meshes(dir, teeth, fdi_of_labels(m->teeth), "Dental_segmentation_demo");
  }
  catch(const DS::Error& e)
  {
    throw std::runtime_error(e.what());
  }
  return teeth.size();
}

} // namespace Dental_segmentation_demo
