// SPDX-License-Identifier: MIT
#pragma once
/// \file What the tool writes, and where: output files are written whole or not at all
/// (a temporary file in the same folder, then a rename, so an interrupted run never leaves
/// half a trace), never over an input of the same command, with errors that say why
/// (`cannot write out.json: Permission denied`); a folder of outputs that holds files the
/// tool did not write is refused unless forced; and progress lines for long work go to
/// standard error only when it is a terminal (`--quiet` silences them; the environment
/// variable `TANDEM_PROGRESS=always` prints them anywhere, for logs and tests, `never`
/// nowhere; `TANDEM_PROGRESS_AFTER=SECONDS` moves the first line from one second). Every
/// command that can run long (dfa, equiv, plan, simulate, demo) follows these rules.

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#define TANDEM_CLI_POSIX_FILES 1
#endif

#include <tandem/automata/options.hpp>
#include <tandem/config.hpp>

#include "args.hpp"

namespace tandem::cli {

/// An output that could not be written (exit status 1).
class OutputError : public tandem::Error {
 public:
  using tandem::Error::Error;
};

/// Do `a` and `b` name the same file? (The same file when both exist, else the same
/// absolute, normalised path: an output not written yet cannot be an input.)
inline bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) {
    const bool same = std::filesystem::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const auto na = std::filesystem::weakly_canonical(std::filesystem::absolute(a, ec), ec);
  const auto nb = std::filesystem::weakly_canonical(std::filesystem::absolute(b, ec), ec);
  return na == nb;
}

/// Writes `text` to `path` whole or not at all: into a new temporary file beside it, then
/// renamed over it. Throws OutputError naming the file and the reason.
inline void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw OutputError("cannot write " + path.string() + ": it is a directory");
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  static thread_local std::mt19937_64 rng{
      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count())};
  auto fail = [&](const std::string& why) {
    return OutputError("cannot write " + path.string() + ": " + why);
  };
#ifdef TANDEM_CLI_POSIX_FILES
  fs::path tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
    tmp = dir / ("." + path.filename().string() + ".tmp-" + std::to_string(rng() % 1000000007));
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) throw fail(std::strerror(errno));
  }
  if (fd < 0) throw fail("no temporary file could be made beside it");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      fs::remove(tmp, ec);
      throw fail(why);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    fs::remove(tmp, ec);
    throw fail(why);
  }
#else
  const fs::path tmp =
      dir / ("." + path.filename().string() + ".tmp-" + std::to_string(rng() % 1000000007));
  {
    std::ofstream f(tmp, std::ios::binary);
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.close();
    if (!f) {
      fs::remove(tmp, ec);
      throw fail("the file could not be written");
    }
  }
#endif
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignore;
    fs::remove(tmp, ignore);
    throw fail(ec.message());
  }
}

/// The files one command reads and writes: an output that names an input, a directory or
/// another output is refused before anything is written.
class OutputPlan {
 public:
  void input(std::filesystem::path p) { inputs_.push_back(std::move(p)); }
  /// Claims `path` (given with `--option`) as an output; throws UsageError when it cannot be,
  /// OutputError when its folder does not exist.
  void output(const std::filesystem::path& path, std::string_view option) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw UsageError("--" + std::string(option) + " " + path.string() +
                       " is a directory; give a file name");
    for (const auto& in : inputs_)
      if (same_file(path, in))
        throw UsageError("--" + std::string(option) + " " + path.string() +
                         " would write over an input of this command (" + in.string() + ")");
    // A folder that is not there fails now, not after the work.
    const auto parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(parent, ec))
      throw OutputError(
          "cannot write " + path.string() + ": " +
          (std::filesystem::exists(parent, ec) ? std::strerror(ENOTDIR) : std::strerror(ENOENT)));
    for (const auto& [other, opt] : outputs_)
      if (same_file(path, other))
        throw UsageError("--" + std::string(option) + " and --" + opt + " name the same file " +
                         path.string());
    outputs_.emplace_back(path, std::string(option));
  }

 private:
  std::vector<std::filesystem::path> inputs_;
  std::vector<std::pair<std::filesystem::path, std::string>> outputs_;
};

/// A folder of outputs (`tandem demo --out DIR`): the files the tool wrote there are
/// listed in `DIR/.tandem-files`; a folder that holds other files is refused unless `force`.
class OutputFolder {
 public:
  static constexpr const char* manifest_name = ".tandem-files";

  /// Creates the folder if needed; throws UsageError when it holds files the tool did not
  /// write (and `force` is false), OutputError when it cannot be made.
  OutputFolder(std::filesystem::path dir, bool force, std::string_view command)
      : dir_(std::move(dir)) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
      throw UsageError(dir_.string() + " exists and is not a folder");
    if (fs::exists(dir_, ec)) {
      std::set<std::string> ours;
      std::ifstream m(dir_ / manifest_name);
      for (std::string line; std::getline(m, line);)
        if (!line.empty()) ours.insert(line);
      std::vector<std::string> foreign;
      for (const auto& entry : fs::directory_iterator(dir_, ec)) {
        const std::string name = entry.path().filename().string();
        if (name == manifest_name || ours.count(name) != 0) continue;
        foreign.push_back(name);
      }
      std::sort(foreign.begin(), foreign.end());
      if (!foreign.empty() && !force) {
        std::string list;
        for (std::size_t k = 0; k < foreign.size() && k < 5; ++k)
          list += (k == 0 ? "" : ", ") + foreign[k];
        if (foreign.size() > 5) list += ", ...";
        throw UsageError(std::string(command) + ": the folder " + dir_.string() + " holds " +
                         std::to_string(foreign.size()) + " file" +
                         (foreign.size() == 1 ? "" : "s") + " the tool did not write (" + list +
                         "); choose another --out, or add --force to write there anyway");
      }
      for (const auto& name : ours) written_.insert(name);
    } else {
      fs::create_directories(dir_, ec);
      if (ec) throw OutputError("cannot create the folder " + dir_.string() + ": " + ec.message());
    }
  }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path operator/(std::string_view name) const { return dir_ / name; }
  /// Writes `name` in the folder whole or not at all, and records it as the tool's.
  void write(const std::string& name, std::string_view text) {
    written_.insert(name);
    record();
    write_file_atomically(dir_ / name, text);
  }
  /// Records a file another program wrote there for the tool (e.g. Graphviz's picture).
  void adopt(const std::string& name) {
    written_.insert(name);
    record();
  }

 private:
  void record() {
    std::string text;
    for (const auto& n : written_) text += n + "\n";
    write_file_atomically(dir_ / manifest_name, text);
  }
  std::filesystem::path dir_;
  std::set<std::string> written_;
};

/// Where progress lines go: standard error when it is a terminal (or when
/// `TANDEM_PROGRESS=always`), unless `--quiet`; else nowhere (nullptr).
inline std::ostream* progress_stream(const Args& args, std::ostream& err) {
  if (args.flag("quiet")) return nullptr;
  if (const char* env = std::getenv("TANDEM_PROGRESS"); env != nullptr) {
    if (std::string_view(env) == "always") return &err;
    if (std::string_view(env) == "never") return nullptr;
  }
#ifdef TANDEM_CLI_POSIX_FILES
  if (&err == &std::cerr && ::isatty(2) == 1) return &err;
#endif
  return nullptr;
}

/// Seconds of work before the first progress line: 1, or `TANDEM_PROGRESS_AFTER` (a number
/// of seconds from 0 to 3600; for logs and tests, which want a line from a short run).
inline double progress_after() {
  if (const char* env = std::getenv("TANDEM_PROGRESS_AFTER"); env != nullptr && *env != '\0') {
    char* end = nullptr;
    const double s = std::strtod(env, &end);
    if (end != env && *end == '\0' && s >= 0.0 && s <= 3600.0) return s;
  }
  return 1.0;
}

/// Is `err` the process's standard error, and a terminal?
inline bool is_terminal(const std::ostream& err) {
#ifdef TANDEM_CLI_POSIX_FILES
  return (&err == &std::cerr || &err == &std::clog) && ::isatty(2) == 1;
#else
  (void)err;
  return false;
#endif
}

/// Prints a progress line at most once a second, and only after `progress_after()`.
class ProgressClock {
 public:
  explicit ProgressClock(std::ostream* out)
      : out_(out), began_(std::chrono::steady_clock::now()), after_(progress_after()) {}
  /// Is it time for a line? (False when there is no stream.)
  bool due() {
    if (out_ == nullptr) return false;
    const auto now = std::chrono::steady_clock::now();
    if (now - began_ < after_ || now - last_ < std::chrono::seconds(1)) return false;
    last_ = now;
    return true;
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
  }
  std::ostream& out() { return *out_; }
  std::ostream* stream() const { return out_; }

 private:
  std::ostream* out_;
  std::chrono::steady_clock::time_point began_, last_{};
  std::chrono::duration<double> after_;
};

/// The progress of an automaton's construction (`tandem dfa`, `equiv`, and the task's
/// automaton of `plan`, `simulate`, `demo`), one format for all: on a terminal a line
/// rewritten in place and erased when the build ends; elsewhere (`TANDEM_PROGRESS=always`)
/// one line each time. `PREFIX: PHASE: N states (F to expand), X M diagram nodes[, Y MiB],
/// T s` (the memory only where the phase measures it, in KiB below a MiB: never "0 MiB").
class ProgressLine {
 public:
  ProgressLine(std::ostream& err, bool on, bool in_place = true, std::string prefix = "tandem")
      : err_(err), on_(on), in_place_(in_place), prefix_(std::move(prefix)) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { clear(); }

  /// The options' progress hook: this line, after `progress_after()`, at most once a second
  /// when not in place.
  void attach(automata::DfaOptions& o) {
    if (!on_) return;
    o.progress = [this](const automata::DfaProgress& p) { show(p); };
    o.progress_after = progress_after();
    o.progress_every = in_place_ ? 0.5 : 1.0;
  }
  void show(const automata::DfaProgress& p) {
    if (!on_) return;
    std::string s = in_place_ ? "\r" : "";
    s += text(p);
    s += in_place_ ? "\x1b[K" : "\n";
    err_ << s << std::flush;
    shown_ = in_place_;
  }
  void clear() {
    if (!shown_) return;
    err_ << "\r\x1b[K" << std::flush;
    shown_ = false;
  }
  std::string text(const automata::DfaProgress& p) const {
    std::string s =
        prefix_ + ": " + std::string(p.phase) + ": " + with_commas(p.states) + " states";
    if (p.frontier > 0) s += " (" + with_commas(p.frontier) + " to expand)";
    char tail[96];
    std::snprintf(tail, sizeof tail, ", %.1f M diagram nodes",
                  static_cast<double>(p.bdd_nodes) / 1e6);
    s += tail;
    // The tables' memory where the phase measures it, in MiB, or KiB below one MiB.
    if (p.memory >= (std::size_t{1} << 20U)) {
      s += ", " + std::to_string(p.memory >> 20U) + " MiB";
    } else if (p.memory > 0) {
      s += ", " + std::to_string((p.memory + 1023) >> 10U) + " KiB";
    }
    std::snprintf(tail, sizeof tail, ", %.1f s", p.seconds);
    return s + tail;
  }

 private:
  static std::string with_commas(std::size_t n) {
    std::string s = std::to_string(n);
    for (std::size_t i = s.size(); i > 3; i -= 3) s.insert(i - 3, ",");
    return s;
  }
  std::ostream& err_;
  bool on_;
  bool in_place_;
  std::string prefix_;
  bool shown_ = false;
};

}  // namespace tandem::cli
