// SPDX-License-Identifier: MIT
// Benchmark of the infix parser: 100,000 seeded random formulas (tree size 15-25 over 6
// propositions) printed in Spot syntax to a file, then parsed back, hash-consed formulas
// included. Prints a table beside the anchor of issue 2 (Spot's `ltlfilt -q` on the same
// kind of file) and, when `ltlfilt` is on PATH, times it on the same file.
//
// Both wall-clock and CPU seconds are shown: the machines are shared, and CPU time is the
// steadier of the two there. Rates and the "vs Spot" column use CPU time.
//
// The fresh child process maps the file (one mmap, no line copies) and parses each line;
// "whole process" is its CPU time from exec to exit, as for ltlfilt.
//
// Usage: bench_parse [--count N] [--file PATH]       (generate, then time)
//        bench_parse --parse-only PATH               (what the fresh child process runs)

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#include <tandem/ltl/parse.hpp>

#include "fuzz/spot_printer.hpp"
#include "support/random_formula.hpp"

#if __has_include(<tandem/ltl/print.hpp>)
#include <tandem/ltl/print.hpp>
#define TANDEM_BENCH_HAVE_PRINT 1
#endif

namespace {

using Clock = std::chrono::steady_clock;

struct Seconds {
  double wall = 0;
  double cpu = 0;
};

/// Measures wall-clock and process CPU time from construction.
class Stopwatch {
 public:
  Stopwatch() : wall_(Clock::now()), cpu_(std::clock()) {}
  Seconds elapsed() const {
    return {std::chrono::duration<double>(Clock::now() - wall_).count(),
            static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC};
  }

 private:
  Clock::time_point wall_;
  std::clock_t cpu_;
};

double children_cpu() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "bench_parse: cannot read " << path << "\n";
    std::exit(1);
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The file's bytes, mapped once (as a parsing tool reads its input: no copy, no line
/// buffers; the page-cache pages are mapped up front).
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    struct stat st {};
    if (fd < 0 || ::fstat(fd, &st) != 0) {
      std::cerr << "bench_parse: cannot read " << path << "\n";
      std::exit(1);
    }
    size_ = static_cast<std::size_t>(st.st_size);
    if (size_ != 0) {
      data_ = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (data_ == MAP_FAILED) {
        std::cerr << "bench_parse: cannot map " << path << "\n";
        std::exit(1);
      }
    }
    ::close(fd);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile() {
    if (size_ != 0) ::munmap(data_, size_);
  }
  std::string_view text() const {
    return size_ == 0 ? std::string_view()
                      : std::string_view(static_cast<const char*>(data_), size_);
  }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

/// Parses every line of `text` (each must parse); returns the number of formulas.
std::size_t parse_lines(std::string_view text, Seconds& took) {
  std::size_t formulas = 0;
  std::size_t checksum = 0;
  const Stopwatch watch;
  std::string_view rest = text;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    const std::string_view line = rest.substr(0, nl);
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    if (line.empty()) continue;
    checksum += tandem::ltl::parse(line).tree_size();
    ++formulas;
  }
  took = watch.elapsed();
  if (checksum == 0) std::cerr << "(empty)\n";
  return formulas;
}

/// Runs a shell command; returns its wall and CPU seconds (wall < 0 when it failed).
Seconds time_command(const std::string& command) {
  const double cpu0 = children_cpu();
  const auto start = Clock::now();
  const int status = std::system(command.c_str());
  Seconds s{std::chrono::duration<double>(Clock::now() - start).count(), children_cpu() - cpu0};
  if (status != 0) s.wall = -1;
  return s;
}

bool on_path(const char* tool) {
  return std::system(("command -v " + std::string(tool) + " >/dev/null 2>&1").c_str()) == 0;
}

constexpr double anchor_rate = 105000.0;  // issue 2: ltlfilt -q, 100,000 formulas in 0.95 s

void header() {
  std::printf("| %-46s | %7s | %7s | %11s | %7s | %7s |\n", "run", "wall s", "cpu s", "formulas/s",
              "MB/s", "vs Spot");
  std::printf("|%s|%s|%s|%s|%s|%s|\n", std::string(48, '-').c_str(), std::string(9, '-').c_str(),
              std::string(9, '-').c_str(), std::string(13, '-').c_str(),
              std::string(9, '-').c_str(), std::string(9, '-').c_str());
}

void row(const std::string& what, std::size_t formulas, std::size_t bytes, Seconds s) {
  const double rate = static_cast<double>(formulas) / s.cpu;
  const double mbs = static_cast<double>(bytes) / 1e6 / s.cpu;
  std::printf("| %-46s | %7.3f | %7.3f | %11.0f | %7.2f | %6.2fx |\n", what.c_str(), s.wall, s.cpu,
              rate, mbs, rate / anchor_rate);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t count = 100000;
  std::string file = (std::filesystem::temp_directory_path() / "tandem_bench_parse.ltl").string();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--parse-only" && i + 1 < argc) {
      const MappedFile mapped(argv[i + 1]);
      const std::string_view text = mapped.text();
      Seconds took;
      const std::size_t n = parse_lines(text, took);
      std::printf("%zu %zu %.6f %.6f\n", n, text.size(), took.wall, took.cpu);
      return 0;
    }
    if (arg == "--count" && i + 1 < argc) {
      count = std::stoul(argv[++i]);
    } else if (arg == "--file" && i + 1 < argc) {
      file = argv[++i];
    } else {
      std::cerr << "usage: bench_parse [--count N] [--file PATH] | --parse-only PATH\n";
      return 2;
    }
  }

  // 1. Generate the formulas (timed: building them through the factories alone, in a fresh
  //    node table, is the floor any parser of these formulas pays for hash-consing), then
  //    print them to the file.
  // (Names given explicitly: the (seed, count) constructor trips g++ 12's -Wrestrict at -O3.)
  tandem::testing::RandomFormulas gen(20260213,
                                      std::vector<std::string>{"p0", "p1", "p2", "p3", "p4", "p5"});
  std::mt19937_64 sizes(42);
  std::vector<tandem::ltl::Formula> formulas;
  formulas.reserve(count);
  const Stopwatch build_watch;
  for (std::size_t i = 0; i < count; ++i) {
    formulas.push_back(gen(std::uniform_int_distribution<unsigned>(15, 25)(sizes)));
  }
  const Seconds build = build_watch.elapsed();
  const std::size_t nodes = tandem::ltl::interned_node_count();
  std::size_t tree_nodes = 0;
  for (const tandem::ltl::Formula f : formulas) tree_nodes += f.tree_size();
  {
    std::ofstream out(file, std::ios::binary);
#ifdef TANDEM_BENCH_HAVE_PRINT
    for (const tandem::ltl::Formula f : formulas) out << tandem::ltl::to_string(f) << '\n';
#else
    tandem::testing::SpotPrinter printer;
    for (const tandem::ltl::Formula f : formulas) out << printer(f) << '\n';
#endif
  }
  const std::string text = read_file(file);
#ifdef TANDEM_BENCH_HAVE_PRINT
  const char* printed_by = "tandem::ltl::to_string";
#else
  const char* printed_by = "the benchmark's minimal-parenthesis printer";
#endif
  std::printf(
      "file: %s\n%zu formulas, %.2f MB (%.1f bytes/formula), printed by %s; "
      "%zu distinct nodes; tree size %.1f on average after the factories' folding\n\n",
      file.c_str(), count, static_cast<double>(text.size()) / 1e6,
      static_cast<double>(text.size()) / static_cast<double>(count), printed_by, nodes,
      static_cast<double>(tree_nodes) / static_cast<double>(count));

  header();
  std::printf("| %-46s | %7.3f | %7s | %11.0f | %7.2f | %6.2fx |\n",
              "anchor: Spot ltlfilt -q, whole process (issue)", 0.95, "", anchor_rate, 3.6, 1.0);
  std::printf("| %-46s | %7s | %7s | %11.0f | %7.2f | %6.2fx |\n", "goal: 2x the anchor", "", "",
              2 * anchor_rate, 7.2, 2.0);
  row("floor: same formulas built by the factories", count, text.size(), build);

  // 2. A fresh process: parsing into an empty node table, and the whole process.
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string child_out =
      (std::filesystem::temp_directory_path() / "tandem_bench_parse.out").string();
  const Seconds whole =
      time_command("'" + self + "' --parse-only '" + file + "' > '" + child_out + "'");
  if (whole.wall > 0) {
    std::istringstream in(read_file(child_out));
    std::size_t n = 0;
    std::size_t bytes = 0;
    Seconds inside;
    in >> n >> bytes >> inside.wall >> inside.cpu;
    row("tandem parse, in-process, fresh node table", n, bytes, inside);
    row("tandem parse, whole process", n, bytes, whole);
  }

  // 3. In this process every node is already interned: the parser and the table lookups.
  Seconds warm;
  const std::size_t n = parse_lines(text, warm);
  row("tandem parse, in-process, nodes interned", n, text.size(), warm);

  // 4. Spot on the same file, when installed.
  if (on_path("ltlfilt")) {
    const Seconds s = time_command("ltlfilt -q -F '" + file + "'");
    if (s.wall > 0) {
      row("Spot ltlfilt -q -F, whole process (measured)", count, text.size(), s);
    } else {
      std::printf("ltlfilt failed on the file\n");
    }
  } else {
    std::printf(
        "\n(ltlfilt is not on PATH: Spot is not timed in this run; the anchor row "
        "is the issue's measurement on this machine kind)\n");
  }
  return 0;
}
