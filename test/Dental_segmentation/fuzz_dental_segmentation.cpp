// A deterministic mutation fuzzer for the readers and for segment_teeth, built with the project's
// own compiler (no libFuzzer needed). Usage:
//
//   fuzz_dental_segmentation readers|segment [--cases N] [--seconds S] [--seed K] [--case I]
//                            [--timeout S] [--work DIR] [--verbose]
//
// `readers`: a seed corpus made here (generated jaws and a tetrahedron, written as binary and ASCII
// PLY, binary and ASCII STL, OBJ and OFF) is mutated byte-wise (bit flips, special bytes and
// integers, deleted, inserted and repeated runs, truncation, splices, numbers replaced in text,
// the PLY format line swapped, a wrong extension) and each case is read with IO::read_scan().
// `segment`: small generated jaws are mutated geometrically (noise, holes, flipped, duplicated and
// collapsed faces, debris, crops, rescaling, both jaws in one soup, non-finite points) and each
// case is repaired and segmented with segment_teeth().
//
// A case passes when it returns normally or throws a Dental_segmentation::Error. Anything else is a
// finding: another exception, a violated invariant of the result (labels out of range, a tooth
// without a face), a crash (the signal handler names the case and the input file kept on disk) or
// a case that runs longer than --timeout seconds. Case I of seed K is always the same input, so
// `--case I` replays one. The exit code is the number of findings (capped at 100), 0 when none.
#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Dental_segmentation/Synthetic_jaw.h>
#include <CGAL/Dental_segmentation/segment_teeth.h>
#include "generated_jaw.h"

#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace DS = CGAL::Dental_segmentation;
typedef DS::Synthetic_jaw::Mesh Mesh;
typedef std::mt19937_64 Rng;

namespace {

// ---- crash and hang reports ----------------------------------------------------------------

char g_report[512] = "";

void on_signal(int sig)
{
  const char* what = sig == SIGALRM ? "HANG (timeout)" : "CRASH (signal)";
  char line[700];
  const int n = std::snprintf(line, sizeof(line), "\nFINDING: %s %d %s\n", what, sig, g_report);
  if(n > 0)
    (void)!write(2, line, static_cast<std::size_t>(n));
  std::signal(sig, SIG_DFL);
  std::raise(sig == SIGALRM ? SIGABRT : sig);
}

void install_handlers()
{
  for(int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM})
    std::signal(sig, on_signal);
}

std::size_t pick(Rng& rng, std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }
double uniform(Rng& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
bool chance(Rng& rng, double p) { return uniform(rng, 0., 1.) < p; }

// ---- the seed corpus -----------------------------------------------------------------------

struct Seed_file
{
  std::string extension;
  std::string bytes;
};

std::string read_bytes(const std::string& path)
{
  std::ifstream is(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes)
{
  std::ofstream os(path, std::ios::binary);
  os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

DS::IO::Triangle_soup tetrahedron()
{
  DS::IO::Triangle_soup s;
  s.points = {{{0, 0, 0}}, {{10, 0, 0}}, {{0, 10, 0}}, {{0, 0, 10}}};
  s.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{0, 3, 2}}};
  s.face_labels = {0, 1, 2, 0};
  return s;
}

std::vector<Seed_file> make_corpus(const std::string& work)
{
  std::vector<DS::IO::Triangle_soup> soups;
  soups.push_back(tetrahedron());
  soups.push_back(DS::IO::triangle_soup_of_mesh(test_helpers::posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 1, {}, 0., 1000).mesh));
  std::vector<Seed_file> corpus;
  for(std::size_t s = 0; s < soups.size(); ++s)
  {
    const DS::IO::Triangle_soup& soup = soups[s];
    std::vector<CGAL::Epick::Point_3> points;
    std::vector<std::vector<std::size_t> > polygons;
    DS::IO::internal::to_polygon_soup(soup.points, soup.triangles, points, polygons);
    const std::string base = work + "/seed" + std::to_string(s);
    DS::IO::write_labeled_PLY(base + ".ply", soup, soup.face_labels.empty() ? std::vector<int>(soup.triangles.size(), 0)
                                                                              : soup.face_labels);
    corpus.push_back({"ply", read_bytes(base + ".ply")});
    for(bool binary : {false, true})
    {
      CGAL::IO::write_polygon_soup(base + "_a.ply", points, polygons, CGAL::parameters::use_binary_mode(binary));
      corpus.push_back({"ply", read_bytes(base + "_a.ply")});
      CGAL::IO::write_polygon_soup(base + ".stl", points, polygons, CGAL::parameters::use_binary_mode(binary));
      corpus.push_back({"stl", read_bytes(base + ".stl")});
    }
    CGAL::IO::write_polygon_soup(base + ".obj", points, polygons);
    corpus.push_back({"obj", read_bytes(base + ".obj")});
    CGAL::IO::write_polygon_soup(base + ".off", points, polygons);
    corpus.push_back({"off", read_bytes(base + ".off")});
  }
  // a binary STL whose 80-byte header starts with "solid", as many exporters write
  std::string stl = corpus[3].bytes; // seed0 binary STL
  for(auto& c : corpus)
    if(c.extension == "stl" && c.bytes.compare(0, 5, "solid") != 0)
    {
      stl = c.bytes;
      stl.replace(0, 5, "solid");
      break;
    }
  corpus.push_back({"stl", stl});
  return corpus;
}

// ---- byte mutations (readers) --------------------------------------------------------------

const unsigned char special_bytes[] = {0, 0xff, 0x7f, 0x80, '\n', '\r', ' ', '-', '0', '9', 'e', '.', '#', '/'};
const std::int32_t special_ints[] = {0, -1, 1, 3, 4, 0x7fffffff, std::numeric_limits<std::int32_t>::min(), 1000000000, 65535};
const char* special_numbers[] = {"-1", "0", "4294967295", "99999999999999999999", "1e308", "-1e308", "nan", "inf",
                                 "-0", "3.5", "2", "4", "1e-320", "0x10", "++1", ""};

std::string mutate_bytes(std::string s, Rng& rng, const std::vector<Seed_file>& corpus)
{
  const int steps = 1 + static_cast<int>(pick(rng, 4));
  for(int k = 0; k < steps; ++k)
  {
    const std::size_t n = s.size();
    switch(pick(rng, 11))
    {
    case 0: // flip one bit
      if(n)
        s[pick(rng, n)] ^= static_cast<char>(1u << pick(rng, 8));
      break;
    case 1: // a special byte
      if(n)
        s[pick(rng, n)] = static_cast<char>(special_bytes[pick(rng, sizeof(special_bytes))]);
      break;
    case 2: // a special 32-bit integer
      if(n >= 4)
      {
        const std::int32_t v = special_ints[pick(rng, sizeof(special_ints) / sizeof(special_ints[0]))];
        std::memcpy(&s[pick(rng, n - 3)], &v, 4);
      }
      break;
    case 3: // delete a run
      if(n)
      {
        const std::size_t at = pick(rng, n);
        s.erase(at, 1 + pick(rng, std::min<std::size_t>(64, n - at)));
      }
      break;
    case 4: // insert random bytes
    {
      std::string run(1 + pick(rng, 16), '\0');
      for(char& c : run)
        c = static_cast<char>(pick(rng, 256));
      s.insert(pick(rng, n + 1), run);
      break;
    }
    case 5: // repeat a run
      if(n)
      {
        const std::size_t at = pick(rng, n);
        const std::string run = s.substr(at, 1 + pick(rng, 200));
        s.insert(pick(rng, n + 1), run);
      }
      break;
    case 6: // truncate
      s.resize(pick(rng, n + 1));
      break;
    case 7: // splice with another seed
    {
      const std::string& other = corpus[pick(rng, corpus.size())].bytes;
      s = s.substr(0, pick(rng, n + 1)) + other.substr(pick(rng, other.size() + 1));
      break;
    }
    case 8: // replace a number of the text
    {
      std::vector<std::size_t> starts;
      for(std::size_t i = 0; i + 1 < n && starts.size() < 100000; ++i)
        if((i == 0 || s[i - 1] == ' ' || s[i - 1] == '\n') && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-'))
          starts.push_back(i);
      if(!starts.empty())
      {
        const std::size_t at = starts[pick(rng, starts.size())];
        std::size_t end = at;
        while(end < n && s[end] != ' ' && s[end] != '\n' && s[end] != '\r')
          ++end;
        s.replace(at, end - at, special_numbers[pick(rng, sizeof(special_numbers) / sizeof(special_numbers[0]))]);
      }
      break;
    }
    case 9: // the PLY format line swapped: ASCII/binary mismatch
    {
      const char* formats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
      for(const char* f : formats)
      {
        const std::size_t at = s.find(std::string("format ") + f);
        if(at != std::string::npos)
        {
          s.replace(at + 7, std::strlen(f), formats[pick(rng, 3)]);
          break;
        }
      }
      break;
    }
    default: // a PLY header count or type changed
    {
      const char* words[] = {"element vertex ", "element face ", "property float", "property list uchar int",
                             "property int label"};
      const char* repl[] = {"element vertex 4000000000", "element face 99999999", "property double",
                            "property list int int", "property float label", "property list uchar float",
                            "element face -3", "property char"};
      const std::size_t at = s.find(words[pick(rng, 5)]);
      if(at != std::string::npos)
      {
        const std::size_t end = s.find('\n', at);
        s.replace(at, (end == std::string::npos ? n : end) - at, repl[pick(rng, 8)]);
      }
      break;
    }
    }
  }
  return s;
}

// ---- geometric mutations (segment) ---------------------------------------------------------

DS::IO::Triangle_soup mutate_soup(std::vector<DS::IO::Triangle_soup> bases, Rng& rng, std::string& what)
{
  DS::IO::Triangle_soup s = bases[pick(rng, bases.size())];
  s.face_labels.clear();
  const int steps = 1 + static_cast<int>(pick(rng, 3));
  for(int k = 0; k < steps; ++k)
  {
    const std::size_t np = s.points.size(), nf = s.triangles.size();
    if(np == 0 || nf == 0)
      break;
    const std::size_t op = pick(rng, 13);
    what += std::to_string(op) + " ";
    switch(op)
    {
    case 0: // noise on some points
    {
      const double sigma = std::pow(10., uniform(rng, -2., 1.));
      std::normal_distribution<double> g(0., sigma);
      const double share = uniform(rng, 0., 1.);
      for(auto& p : s.points)
        if(chance(rng, share))
          for(double& c : p)
            c += g(rng);
      break;
    }
    case 1: // a hole: the faces within a ball around a random point
    {
      const auto c = s.points[pick(rng, np)];
      const double r = uniform(rng, 1., 15.);
      std::vector<std::array<std::size_t, 3> > kept;
      for(const auto& t : s.triangles)
      {
        const auto& p = s.points[t[0]];
        const double d2 = (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]);
        if(d2 > r * r)
          kept.push_back(t);
      }
      s.triangles = kept;
      break;
    }
    case 2: // random faces deleted
    {
      const double share = uniform(rng, 0., 0.5);
      std::vector<std::array<std::size_t, 3> > kept;
      for(const auto& t : s.triangles)
        if(!chance(rng, share))
          kept.push_back(t);
      s.triangles = kept;
      break;
    }
    case 3: // faces flipped
    {
      const double share = uniform(rng, 0., 1.);
      for(auto& t : s.triangles)
        if(chance(rng, share))
          std::swap(t[1], t[2]);
      break;
    }
    case 4: // faces duplicated
      for(std::size_t i = 0, m = 1 + pick(rng, nf); i < m; ++i)
        s.triangles.push_back(s.triangles[pick(rng, nf)]);
      break;
    case 5: // faces collapsed onto a point or made needles
      for(std::size_t i = 0, m = 1 + pick(rng, nf / 4 + 1); i < m; ++i)
      {
        const auto& t = s.triangles[pick(rng, nf)];
        const double w = chance(rng, 0.5) ? 0. : 1e-9;
        for(int c = 0; c < 3; ++c)
          s.points[t[2]][c] = s.points[t[0]][c] + w * (s.points[t[2]][c] - s.points[t[0]][c]);
      }
      break;
    case 6: // random triangles (debris, spikes)
      for(std::size_t i = 0, m = 1 + pick(rng, 50); i < m; ++i)
      {
        std::array<std::size_t, 3> t;
        for(auto& v : t)
        {
          auto p = s.points[pick(rng, np)];
          for(double& c : p)
            c += uniform(rng, -20., 20.);
          s.points.push_back(p);
          v = s.points.size() - 1;
        }
        s.triangles.push_back(t);
      }
      break;
    case 7: // a crop: the faces on one side of a random plane (front teeth only, one side, a single tooth)
    {
      std::normal_distribution<double> g(0., 1.);
      const std::array<double, 3> n{{g(rng), g(rng), g(rng)}};
      const auto& o = s.points[pick(rng, np)];
      std::vector<std::array<std::size_t, 3> > kept;
      for(const auto& t : s.triangles)
      {
        const auto& p = s.points[t[0]];
        if((p[0] - o[0]) * n[0] + (p[1] - o[1]) * n[1] + (p[2] - o[2]) * n[2] > 0)
          kept.push_back(t);
      }
      s.triangles = kept;
      break;
    }
    case 8: // rescaled
    {
      const double factors[] = {0.001, 0.01, 0.2, 0.5, 2., 5., 100., 1000.};
      const double f = factors[pick(rng, 8)];
      for(auto& p : s.points)
        for(double& c : p)
          c *= f;
      break;
    }
    case 9: // another jaw in the same soup
    {
      const DS::IO::Triangle_soup& o = bases[pick(rng, bases.size())];
      const double shift = uniform(rng, 0., 40.);
      for(const auto& t : o.triangles)
        s.triangles.push_back({{t[0] + np, t[1] + np, t[2] + np}});
      for(auto p : o.points)
      {
        p[2] += shift;
        s.points.push_back(p);
      }
      break;
    }
    case 10: // one non-finite or huge coordinate
    {
      const double values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               1e300, -1e12, 1e6};
      s.points[pick(rng, np)][pick(rng, 3)] = values[pick(rng, 5)];
      break;
    }
    case 11: // faces of the whole soup in a random order
      std::shuffle(s.triangles.begin(), s.triangles.end(), rng);
      break;
    default: // everything flattened onto a plane, or onto a line
    {
      const int axis = static_cast<int>(pick(rng, 3));
      const bool line = chance(rng, 0.3);
      for(auto& p : s.points)
      {
        p[axis] = 0.;
        if(line)
          p[(axis + 1) % 3] = 0.;
      }
      break;
    }
    }
  }
  return s;
}

// ---- the driver ----------------------------------------------------------------------------

struct Options
{
  std::string target;
  std::size_t cases = 1000;
  double seconds = 0.;
  std::uint64_t seed = 1;
  long long only_case = -1;
  unsigned timeout = 60;
  std::string work;
  bool verbose = false;
};

int usage(const char* argv0)
{
  std::cerr << "usage: " << argv0
            << " readers|segment [--cases N] [--seconds S] [--seed K] [--case I] [--timeout S] [--work DIR] [--verbose]\n";
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  if(argc < 2)
    return usage(argv[0]);
  o.target = argv[1];
  if(o.target != "readers" && o.target != "segment")
    return usage(argv[0]);
  try
  {
    for(int i = 2; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc)
          throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if(a == "--cases")
        o.cases = std::stoul(value());
      else if(a == "--seconds")
        o.seconds = std::stod(value());
      else if(a == "--seed")
        o.seed = std::stoull(value());
      else if(a == "--case")
        o.only_case = std::stoll(value());
      else if(a == "--timeout")
        o.timeout = static_cast<unsigned>(std::stoul(value()));
      else if(a == "--work")
        o.work = value();
      else if(a == "--verbose")
        o.verbose = true;
      else
        return usage(argv[0]);
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "error: " << e.what() << "\n";
    return usage(argv[0]);
  }
  if(o.work.empty())
  {
    const char* tmp = std::getenv("TMPDIR");
    o.work = std::string(tmp ? tmp : "/tmp") + "/fuzz_dental_segmentation_" + o.target + "_" + std::to_string(getpid());
  }
  if(std::system(("mkdir -p '" + o.work + "'").c_str()) != 0)
  {
    std::cerr << "error: cannot make the folder " << o.work << "\n";
    return 2;
  }
  install_handlers();

  std::vector<Seed_file> corpus;
  std::vector<DS::IO::Triangle_soup> bases;
  if(o.target == "readers")
    corpus = make_corpus(o.work);
  else
  {
    bases.push_back(DS::IO::triangle_soup_of_mesh(test_helpers::posed_jaw(DS::Jaw::UPPER, DS::Scan_style::INTRAORAL, 11, {}, 0., 2500).mesh));
    bases.push_back(DS::IO::triangle_soup_of_mesh(test_helpers::posed_jaw(DS::Jaw::LOWER, DS::Scan_style::INTRAORAL, 12, {}, 0., 2500).mesh));
    bases.push_back(DS::IO::triangle_soup_of_mesh(test_helpers::posed_jaw(DS::Jaw::LOWER, DS::Scan_style::PLASTER, 13, {}, 0., 2500).mesh));
  }

  const auto start = std::chrono::steady_clock::now();
  std::size_t run = 0, errors = 0, ok = 0, findings = 0;
  const std::size_t first = o.only_case >= 0 ? static_cast<std::size_t>(o.only_case) : 0;
  const std::size_t last = o.only_case >= 0 ? first + 1 : o.cases;
  for(std::size_t c = first; c < last; ++c)
  {
    if(o.seconds > 0. && o.only_case < 0 &&
       std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > o.seconds)
      break;
    Rng rng(o.seed * 0x9E3779B97F4A7C15ull + c); // case c of seed K is always the same input
    std::string path, what;
    DS::IO::Triangle_soup soup;
    if(o.target == "readers")
    {
      const Seed_file& seed = corpus[pick(rng, corpus.size())];
      const std::string bytes = chance(rng, 0.03) ? seed.bytes : mutate_bytes(seed.bytes, rng, corpus);
      const char* extensions[] = {"ply", "stl", "obj", "off", "PLY", "txt"};
      const std::string ext = chance(rng, 0.05) ? extensions[pick(rng, 6)] : seed.extension;
      path = o.work + "/case." + ext;
      write_bytes(path, bytes);
      what = seed.extension + " -> ." + ext + ", " + std::to_string(bytes.size()) + " bytes";
    }
    else
    {
      soup = mutate_soup(bases, rng, what);
      path = o.work + "/case.ply";
      try
      {
        DS::IO::write_labeled_PLY(path, soup, std::vector<int>(soup.triangles.size(), 0));
      }
      catch(const DS::Error&)
      {
      }
      what = "mutations " + what + "(" + std::to_string(soup.triangles.size()) + " faces)";
    }
    std::snprintf(g_report, sizeof(g_report), "target %s seed %llu case %zu (%s); input kept at %s",
                  o.target.c_str(), static_cast<unsigned long long>(o.seed), c, what.c_str(), path.c_str());
    alarm(o.timeout);
    ++run;
    std::string finding;
    try
    {
      if(o.target == "readers")
      {
        DS::IO::Scan<Mesh> scan;
        DS::IO::read_scan(path, scan);
        if(scan.mesh_face.size() != scan.input.triangles.size())
          finding = "the face map does not cover the file's faces";
      }
      else
      {
        const DS::IO::Repaired_soup repaired = DS::IO::repair_triangle_soup(soup);
        if(repaired.triangles.empty())
          throw DS::Input_error("no face left");
        DS::IO::Scan<Mesh> scan;
        scan.input = soup;
        DS::IO::build_scan_mesh(repaired, scan);
        std::vector<int> labels(scan.mesh.number_of_faces(), -1);
        const auto seg = DS::segment_teeth(scan.mesh, CGAL::make_property_map(labels));
        std::vector<std::size_t> faces_of(seg.teeth().size() + 1, 0);
        for(int l : labels)
        {
          if(l < 0 || l > static_cast<int>(seg.teeth().size()))
          {
            finding = "label " + std::to_string(l) + " out of range";
            break;
          }
          ++faces_of[static_cast<std::size_t>(l)];
        }
        for(std::size_t t = 1; finding.empty() && t < faces_of.size(); ++t)
          if(faces_of[t] == 0)
            finding = "tooth " + std::to_string(t) + " (FDI " + std::to_string(seg.teeth()[t - 1].fdi) + ", " +
                      std::to_string(seg.teeth()[t - 1].seed_points.size()) + " seed points, area " +
                      std::to_string(seg.teeth()[t - 1].area) + ", " + seg.teeth()[t - 1].isoloops.method + ") has no face";
        if(o.verbose)
          std::cerr << "case " << c << ": " << seg.teeth().size() << " teeth\n";
      }
      ++ok;
    }
    catch(const DS::Error& e)
    {
      ++errors;
      if(o.verbose)
        std::cerr << "case " << c << ": error: " << e.what() << "\n";
    }
    catch(const std::exception& e)
    {
      finding = std::string("unexpected exception: ") + e.what();
    }
    catch(...)
    {
      finding = "unexpected exception of unknown type";
    }
    alarm(0);
    if(!finding.empty())
    {
      ++findings;
      const std::string kept = o.work + "/finding_" + std::to_string(c) + path.substr(path.find_last_of('.'));
      write_bytes(kept, read_bytes(path));
      std::cerr << "FINDING: " << finding << "; " << g_report << " (copied to " << kept << ")\n";
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << o.target << ": " << run << " cases in " << seconds << " s (seed " << o.seed << "): " << ok
            << " read/segmented, " << errors << " clear errors, " << findings << " findings\n";
  return static_cast<int>(std::min<std::size_t>(findings, 100));
}
