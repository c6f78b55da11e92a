// batch.h: the batch mode of segment_teeth (POSIX): many scans, N at a time, each in its own
// process, so that one scan that fails, runs out of memory or crashes is one error row and never
// the end of the batch.
//
// - the inputs: files, and folders searched recursively for .ply, .stl, .obj and .off files
//   (case-insensitive; the output folder is skipped when it lies inside an input folder);
// - per scan, under its path relative to its folder (a file given on its own: its name) in the
//   output folder: NAME.ply (labelled), NAME.json (Teeth3DS), with --teeth NAME_teeth/, and last
//   NAME.result.json (what the summary says of it). Each is written to NAME.*.part.* and renamed, so
//   a killed run leaves no half-written file under an output's name; a scan whose outputs and
//   result are all there is skipped (--force: segmented again), the others are redone, their
//   stale .part files removed first;
// - OUT_DIR/summary.csv and summary.json: a row per scan (file, status, error, teeth, jaw, FDI
//   numbers, warnings, seconds), status ok, failed, skipped (done by an earlier run) or
//   interrupted;
// - on a terminal, one progress line (count, rate, time left), unless --quiet;
// - SIGINT / SIGTERM: the running scans are stopped, their .part files removed, the summary
//   written (rc 128 + signal). A scan's process dies with the batch's (PR_SET_PDEATHSIG), so a
//   killed batch leaves no scan running.
#ifndef DENTAL_SEGMENTATION_EXAMPLES_BATCH_H
#define DENTAL_SEGMENTATION_EXAMPLES_BATCH_H

#include <CGAL/Dental_segmentation/IO/labeled_mesh.h>
#include <CGAL/Real_timer.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

// one scan's outcome: code 0 and what was found, or an exit code (that of segment_teeth on the
// scan alone) and the message
struct Batch_result
{
  int code = 0;
  std::string error;
  std::size_t faces = 0;
  std::size_t teeth = 0;
  std::string jaw;
  std::vector<int> fdi;
  std::vector<std::string> warnings;
  double seconds = 0;
};

inline nlohmann::json to_json(const Batch_result& r)
{
  return nlohmann::json{{"code", r.code},   {"error", r.error},       {"faces", r.faces},
                        {"teeth", r.teeth}, {"jaw", r.jaw},           {"fdi", r.fdi},
                        {"warnings", r.warnings}, {"seconds", r.seconds}};
}

// JSON text that never throws: bytes of a file name that are not UTF-8 become U+FFFD
inline std::string dump(const nlohmann::json& j, int indent = -1)
{
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

inline Batch_result batch_result_from_json(const nlohmann::json& j)
{
  Batch_result r;
  r.code = j.at("code").get<int>();
  r.error = j.at("error").get<std::string>();
  r.faces = j.at("faces").get<std::size_t>();
  r.teeth = j.at("teeth").get<std::size_t>();
  r.jaw = j.at("jaw").get<std::string>();
  r.fdi = j.at("fdi").get<std::vector<int> >();
  r.warnings = j.at("warnings").get<std::vector<std::string> >();
  r.seconds = j.at("seconds").get<double>();
  return r;
}

// one scan of the batch: its input and the names of its outputs (empty teeth_dir: none)
struct Batch_job
{
  std::string input, ply, json, teeth_dir, record;
  std::string error; // why it cannot be run at all (a missing input, outputs shared with another)
  std::vector<std::string> outputs() const
  {
    std::vector<std::string> o{ply, json, record};
    if(!teeth_dir.empty())
      o.push_back(teeth_dir);
    return o;
  }
};

struct Batch_options
{
  std::vector<std::string> inputs;
  std::string output_dir;
  std::size_t jobs = 1;
  std::size_t threads_per_scan = 1;
  bool force = false, teeth = false, quiet = false;
};

namespace batch_internal {

inline volatile std::sig_atomic_t stop_signal = 0;
inline void on_stop(int sig) { stop_signal = sig; }

inline bool is_scan_file(const std::filesystem::path& p)
{
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".ply" || ext == ".stl" || ext == ".obj" || ext == ".off";
}

// whether `p` is `dir` or inside it (both made absolute and normal)
inline bool is_inside(const std::filesystem::path& p, const std::filesystem::path& dir)
{
  std::error_code e, f;
  const std::filesystem::path a = std::filesystem::weakly_canonical(p, e), b = std::filesystem::weakly_canonical(dir, f);
  if(e || f)
    return false;
  auto i = a.begin(), j = b.begin();
  for(; j != b.end() && !j->empty(); ++i, ++j)
    if(i == a.end() || *i != *j)
      return false;
  return true;
}

// the files and folders NAME.part* of the job's outputs (written by a run that was stopped); the
// outputs share one folder, listed once
inline void remove_parts(const Batch_job& job)
{
  std::error_code e;
  std::vector<std::string> prefixes;
  for(const std::string& o : job.outputs())
    prefixes.push_back(std::filesystem::path(o).filename().string() + ".part");
  const std::filesystem::path folder = std::filesystem::path(job.ply).parent_path();
  std::vector<std::filesystem::path> stale;
  for(std::filesystem::directory_iterator it(folder.empty() ? "." : folder, e), end; !e && it != end; it.increment(e))
  {
    const std::string name = it->path().filename().string();
    for(const std::string& prefix : prefixes)
      if(name.rfind(prefix, 0) == 0)
      {
        stale.push_back(it->path());
        break;
      }
  }
  for(const auto& x : stale)
    std::filesystem::remove_all(x, e);
}

inline bool is_complete(const Batch_job& job)
{
  std::error_code e;
  for(const std::string& o : job.outputs())
    if(!std::filesystem::exists(o, e))
      return false;
  return true;
}

// the jobs, in the order of the inputs, each folder's files sorted by relative path
inline std::vector<Batch_job> list_jobs(const Batch_options& b)
{
  namespace fs = std::filesystem;
  std::vector<Batch_job> jobs;
  auto add = [&](const fs::path& file, const fs::path& relative) {
    Batch_job job;
    job.input = file.string();
    const fs::path base = fs::path(b.output_dir) / relative.parent_path() / relative.stem();
    job.ply = base.string() + ".ply";
    job.json = base.string() + ".json";
    job.record = base.string() + ".result.json";
    if(b.teeth)
      job.teeth_dir = base.string() + "_teeth";
    jobs.push_back(job);
  };
  for(const std::string& in : b.inputs)
  {
    std::error_code e;
    if(fs::is_directory(in, e))
    {
      std::vector<fs::path> files;
      fs::recursive_directory_iterator it(in, fs::directory_options::skip_permission_denied, e), end;
      if(e)
      {
        Batch_job job;
        job.input = in;
        job.error = in + ": cannot read the folder (" + e.message() + ")";
        jobs.push_back(job);
        continue;
      }
      for(; it != end; it.increment(e))
      {
        if(e)
          break;
        if(it->is_directory(e) && is_inside(it->path(), b.output_dir))
        {
          it.disable_recursion_pending();
          continue;
        }
        if(it->is_regular_file(e) && is_scan_file(it->path()))
          files.push_back(it->path().lexically_relative(in)); // not fs::relative: it follows symbolic links
      }
      std::sort(files.begin(), files.end(),
                [](const fs::path& x, const fs::path& y) { return x.generic_string() < y.generic_string(); });
      for(const fs::path& f : files)
        add(fs::path(in) / f, f);
    }
    else
    {
      add(fs::path(in), fs::path(in).filename());
      if(!fs::exists(in, e))
        jobs.back().error = in + ": no such file or folder";
    }
  }
  // two inputs that would write the same outputs (a.ply and a.stl, or the same file twice), or
  // a scan whose outputs would be the summary's
  // (x.result.ply's JSON is x's record), a scan whose labelled PLY would replace it (-o the
  // input's folder), or a scan whose outputs would be the summary's
  std::map<std::string, std::size_t> owner;
  const std::set<std::string> summary{(fs::path(b.output_dir) / "summary.json").lexically_normal().string(),
                                      (fs::path(b.output_dir) / "summary.csv").lexically_normal().string()};
  for(std::size_t i = 0; i < jobs.size(); ++i)
  {
    if(!jobs[i].error.empty())
      continue;
    std::error_code e1, e2;
    if(fs::weakly_canonical(jobs[i].ply, e1) == fs::weakly_canonical(jobs[i].input, e2) && !e1 && !e2)
    {
      jobs[i].error = jobs[i].input + ": its labelled copy " + jobs[i].ply + " would replace it; choose another output folder";
      continue;
    }
    for(const std::string& o : jobs[i].outputs())
    {
      const std::string key = fs::path(o).lexically_normal().string();
      auto it = owner.emplace(key, i).first;
      if(it->second != i)
        jobs[i].error = jobs[i].input + ": its output " + o + " would be one of " + jobs[it->second].input +
                        "'s; rename one of them";
      else if(summary.count(key))
        jobs[i].error = jobs[i].input + ": its output " + o + " would be the batch's summary; rename the scan";
      if(!jobs[i].error.empty())
        break;
    }
  }
  return jobs;
}

inline std::string csv_field(const std::string& s)
{
  if(s.find_first_of(",\"\n\r") == std::string::npos)
    return s;
  std::string q = "\"";
  for(char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

struct Row
{
  std::string status = "interrupted"; // ok, failed, skipped, interrupted
  Batch_result result;
};

// writes OUT_DIR/summary.json and summary.csv; returns the number of rows of each status
inline std::map<std::string, std::size_t> write_summary(const Batch_options& b, const std::vector<Batch_job>& jobs,
                                                        const std::vector<Row>& rows, double seconds)
{
  namespace fs = std::filesystem;
  std::map<std::string, std::size_t> count;
  nlohmann::json list = nlohmann::json::array();
  std::string csv = "file,status,error,teeth,jaw,fdi,warnings,seconds\n";
  for(std::size_t i = 0; i < jobs.size(); ++i)
  {
    const Batch_result& r = rows[i].result;
    ++count[rows[i].status];
    const bool segmented = rows[i].status == "ok" || rows[i].status == "skipped";
    nlohmann::json j = to_json(r);
    j["file"] = jobs[i].input;
    j["status"] = rows[i].status;
    j["outputs"] = segmented ? nlohmann::json(jobs[i].outputs()) : nlohmann::json::array();
    list.push_back(j);
    std::string fdi, warnings;
    for(int n : r.fdi)
      fdi += (fdi.empty() ? "" : " ") + std::to_string(n);
    for(const std::string& w : r.warnings)
      warnings += (warnings.empty() ? "" : "; ") + w;
    char time[32];
    std::snprintf(time, sizeof(time), "%.3f", r.seconds);
    csv += csv_field(jobs[i].input) + "," + rows[i].status + "," + csv_field(r.error) + "," +
           (segmented ? std::to_string(r.teeth) : std::string()) + "," +
           r.jaw + "," + fdi + "," + csv_field(warnings) + "," + time + "\n";
  }
  const nlohmann::json j{{"output_dir", b.output_dir},
                         {"jobs", b.jobs},
                         {"scans", jobs.size()},
                         {"ok", count["ok"]},
                         {"skipped", count["skipped"]},
                         {"failed", count["failed"]},
                         {"interrupted", count["interrupted"]},
                         {"seconds", seconds},
                         {"rows", list}};
  CGAL::Dental_segmentation::IO::internal::write_whole_file((fs::path(b.output_dir) / "summary.json").string(),
                                                            dump(j, 1) + "\n");
  CGAL::Dental_segmentation::IO::internal::write_whole_file((fs::path(b.output_dir) / "summary.csv").string(), csv);
  return count;
}

struct Child
{
  pid_t pid;
  int fd;
  std::size_t job;
  std::string data;
};

// the scan `job` in a new process, which writes its outputs and its result record and sends its
// Batch_result (JSON) through a pipe
inline Child launch(const Batch_job& job, std::size_t index, const std::function<Batch_result(const Batch_job&)>& segment)
{
  int p[2];
  if(pipe(p) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::fflush(nullptr);
  const pid_t parent = getpid();
  // SIGINT and SIGTERM wait until the child has its own (default) handlers
  sigset_t stop_signals, before;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  sigprocmask(SIG_BLOCK, &stop_signals, &before);
  const pid_t pid = fork();
  if(pid != 0)
    sigprocmask(SIG_SETMASK, &before, nullptr);
  if(pid < 0)
  {
    close(p[0]);
    close(p[1]);
    throw std::runtime_error(std::string("cannot start a process: ") + std::strerror(errno));
  }
  if(pid == 0)
  {
    // never returns: whatever happens, the child ends here
    try
    {
    close(p[0]);
    // dies with the batch, and is stopped by SIGINT / SIGTERM as a plain process is
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if(getppid() != parent)
      _exit(1);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    sigprocmask(SIG_SETMASK, &before, nullptr);
    Batch_result r;
    try
    {
      std::filesystem::create_directories(std::filesystem::path(job.ply).parent_path());
      r = segment(job);
      if(r.code == 0)
      {
        nlohmann::json record = to_json(r);
        record["file"] = job.input;
        CGAL::Dental_segmentation::IO::internal::write_whole_file(job.record, dump(record, 1) + "\n");
      }
    }
    catch(const std::exception& e)
    {
      r.code = 2;
      r.error = job.input + ": " + e.what();
    }
    const std::string s = dump(to_json(r));
    for(std::size_t at = 0; at < s.size();)
    {
      const ssize_t n = write(p[1], s.data() + at, s.size() - at);
      if(n <= 0 && errno != EINTR)
        break;
      at += n > 0 ? std::size_t(n) : 0;
    }
    close(p[1]);
    }
    catch(...)
    {
      _exit(3); // the parent reports the scan's process as ended before it reported
    }
    _exit(0);
  }
  close(p[1]);
  fcntl(p[0], F_SETFL, fcntl(p[0], F_GETFL) | O_NONBLOCK);
  return Child{pid, p[0], index, std::string()};
}

inline std::string duration(double s)
{
  char b[32];
  if(s < 60)
    std::snprintf(b, sizeof(b), "%.0f s", s);
  else if(s < 3600)
    std::snprintf(b, sizeof(b), "%d min %02d s", int(s) / 60, int(s) % 60);
  else
    std::snprintf(b, sizeof(b), "%d h %02d min", int(s) / 3600, (int(s) % 3600) / 60);
  return b;
}

} // namespace batch_internal

// runs the batch; `segment` segments one scan into its outputs (in a process of its own).
// Returns 0 when every scan is segmented or skipped, 6 when some failed, 128 + the signal when
// interrupted, 2 when the output folder cannot be made.
inline int run_batch(const Batch_options& b, const std::function<Batch_result(const Batch_job&)>& segment)
{
  namespace fs = std::filesystem;
  using namespace batch_internal;
  CGAL::Real_timer wall;
  wall.start();
  std::error_code e;
  fs::create_directories(b.output_dir, e);
  if(!fs::is_directory(b.output_dir, e))
  {
    std::fprintf(stderr, "segment_teeth: %s: cannot create the output folder\n", b.output_dir.c_str());
    return 2;
  }
  const std::vector<Batch_job> jobs = list_jobs(b);
  std::vector<Row> rows(jobs.size());
  std::vector<std::size_t> todo;
  for(std::size_t i = 0; i < jobs.size(); ++i)
  {
    if(!jobs[i].error.empty())
    {
      rows[i].status = "failed";
      rows[i].result.code = 2;
      rows[i].result.error = jobs[i].error;
      continue;
    }
    if(!b.force && is_complete(jobs[i]))
    {
      try
      {
        std::ifstream in(jobs[i].record);
        rows[i].result = batch_result_from_json(nlohmann::json::parse(in));
        rows[i].status = "skipped";
        continue;
      }
      catch(const std::exception&)
      {
        // an unreadable record: the scan is segmented again
      }
    }
    todo.push_back(i);
  }
  const bool show = !b.quiet && isatty(STDERR_FILENO);
  std::size_t done = 0, failed = 0;
  for(const Row& r : rows)
    failed += r.status == "failed" ? 1 : 0;
  auto report = [&](const std::string& line) {
    if(show)
      std::fprintf(stderr, "\r\033[K");
    if(!line.empty())
      std::fprintf(stderr, "segment_teeth: %s\n", line.c_str());
  };
  auto progress = [&]() {
    if(!show)
      return;
    const double t = wall.time(), rate = done > 0 ? double(done) / t : 0.;
    std::string left = rate > 0 ? ", " + duration(double(todo.size() - done) / rate) + " left" : "";
    char line[256];
    std::snprintf(line, sizeof(line), "\r\033[Ksegment_teeth: %zu of %zu scans%s, %zu failed, %.2f scans/s%s",
                  done + (jobs.size() - todo.size()), jobs.size(),
                  todo.size() < jobs.size() ? " (some done before)" : "", failed, rate, left.c_str());
    std::fputs(line, stderr);
    std::fflush(stderr);
  };

  struct sigaction action, old_int, old_term;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = on_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);

  std::vector<Child> running;
  std::size_t next = 0;
  int poll_failed = 0; // errno of a failed poll()
  auto finish = [&](Child& c, int status) {
    close(c.fd);
    Row& row = rows[c.job];
    try
    {
      row.result = batch_result_from_json(nlohmann::json::parse(c.data));
    }
    catch(const std::exception&)
    {
      row.result = Batch_result();
      row.result.code = 2;
      row.result.error = jobs[c.job].input + ": the scan's process " +
                         (WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                                                    strsignal(WTERMSIG(status)) + ")"
                                              : "ended with status " + std::to_string(WEXITSTATUS(status))) +
                         " before it reported";
    }
    row.status = row.result.code == 0 ? "ok" : "failed";
    remove_parts(jobs[c.job]);
    if(stop_signal != 0 && WIFSIGNALED(status)) // stopped with the batch (a Ctrl-C reaches the whole group)
    {
      row.status = "interrupted";
      return;
    }
    ++done;
    if(row.result.code != 0)
    {
      ++failed;
      if(!b.quiet)
        report("FAILED " + row.result.error);
    }
  };
  while(stop_signal == 0)
  {
    try
    {
      while(running.size() < b.jobs && next < todo.size())
      {
        remove_parts(jobs[todo[next]]);
        std::filesystem::remove(jobs[todo[next]].record, e);
        running.push_back(launch(jobs[todo[next]], todo[next], segment));
        ++next;
      }
    }
    catch(const std::exception& x)
    {
      // no process could be started (too many processes, no memory): tried again once another
      // scan has ended; with none running, the scan fails and the batch goes on
      if(running.empty())
      {
        Row& row = rows[todo[next]];
        row.status = "failed";
        row.result.code = 2;
        row.result.error = jobs[todo[next]].input + ": " + x.what();
        ++next;
        ++done;
        ++failed;
        continue;
      }
    }
    if(running.empty())
      break;
    std::vector<pollfd> fds;
    for(const Child& c : running)
      fds.push_back(pollfd{c.fd, POLLIN, 0});
    const int ready = poll(fds.data(), fds.size(), 250);
    if(ready < 0 && errno != EINTR)
    {
      poll_failed = errno;
      break;
    }
    for(std::size_t k = running.size(); k-- > 0;)
    {
      if(ready <= 0 || fds[k].revents == 0)
        continue;
      char buffer[4096];
      ssize_t n = 0;
      while((n = read(running[k].fd, buffer, sizeof(buffer))) > 0)
        running[k].data.append(buffer, std::size_t(n));
      if(n == 0) // the scan's process has ended
      {
        int status = 0;
        while(waitpid(running[k].pid, &status, 0) < 0 && errno == EINTR)
          ;
        finish(running[k], status);
        running.erase(running.begin() + std::ptrdiff_t(k));
      }
    }
    progress();
  }
  const int stop = stop_signal;
  for(Child& c : running)
  {
    kill(c.pid, SIGTERM);
    int status = 0;
    while(waitpid(c.pid, &status, 0) < 0 && errno == EINTR)
      ;
    close(c.fd);
    remove_parts(jobs[c.job]);
    rows[c.job].status = "interrupted";
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  std::map<std::string, std::size_t> count;
  try
  {
    count = write_summary(b, jobs, rows, wall.time());
  }
  catch(const std::exception& x)
  {
    report(std::string("cannot write the summary: ") + x.what());
    return 2;
  }
  if(!b.quiet)
  {
    char line[512];
    std::snprintf(line, sizeof(line), "%zu scans: %zu segmented, %zu skipped (done before), %zu failed%s, in %.1f s "
                  "(%.2f scans/s, %zu at a time); summary in %s",
                  jobs.size(), count["ok"], count["skipped"], failed, stop ? ", the rest interrupted" : "", wall.time(),
                  done > 0 ? double(done) / wall.time() : 0., b.jobs,
                  (fs::path(b.output_dir) / "summary.csv").string().c_str());
    report(line);
  }
  if(stop)
    return 128 + stop;
  if(poll_failed)
  {
    report(std::string("waiting for the scans' processes failed: ") + std::strerror(poll_failed));
    return 2;
  }
  return failed > 0 ? 6 : 0;
}

#endif // DENTAL_SEGMENTATION_EXAMPLES_BATCH_H
