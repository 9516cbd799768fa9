// SPDX-License-Identifier: MIT
// Benchmark of the infix parser: 100,000 seeded random formulas (tree size 15-25 over 6
// propositions) printed in Spot syntax to a file, then parsed back, hash-consed formulas
// included. Prints a table beside the anchor of issue 2 (Spot's `ltlfilt -q` on the same
// kind of file) and, when `ltlfilt` is on PATH, times it on the same file.
//
// Usage: bench_parse [--count N] [--file PATH]       (generate, then time)
//        bench_parse --parse-only PATH               (what the fresh child process runs)

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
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

struct Timing {
  std::size_t formulas = 0;
  std::size_t bytes = 0;
  double seconds = 0;
};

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

/// Parses every line of `text`; returns the count (and checks that every line parses).
Timing parse_lines(const std::string& text) {
  Timing t;
  t.bytes = text.size();
  std::size_t checksum = 0;
  const auto start = Clock::now();
  std::string_view rest(text);
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    const std::string_view line = rest.substr(0, nl);
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    if (line.empty()) continue;
    checksum += tandem::ltl::parse(line).tree_size();
    ++t.formulas;
  }
  t.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (checksum == 0) std::cerr << "(empty)\n";
  return t;
}

/// Runs a shell command; returns its wall-clock seconds (negative when it failed).
double time_command(const std::string& command) {
  const auto start = Clock::now();
  const int status = std::system(command.c_str());
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  return status == 0 ? s : -1.0;
}

bool on_path(const char* tool) {
  return std::system(("command -v " + std::string(tool) + " >/dev/null 2>&1").c_str()) == 0;
}

void row(const std::string& what, std::size_t formulas, std::size_t bytes, double seconds,
         double anchor_rate) {
  const double rate = static_cast<double>(formulas) / seconds;
  const double mbs = static_cast<double>(bytes) / 1e6 / seconds;
  std::printf("| %-44s | %8.3f | %12.0f | %7.2f | %6.2fx |\n", what.c_str(), seconds, rate, mbs,
              rate / anchor_rate);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t count = 100000;
  std::string file = (std::filesystem::temp_directory_path() / "tandem_bench_parse.ltl").string();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--parse-only" && i + 1 < argc) {
      const Timing t = parse_lines(read_file(argv[i + 1]));
      std::printf("%zu %zu %.6f\n", t.formulas, t.bytes, t.seconds);
      return 0;
    }
    if (arg == "--count" && i + 1 < argc)
      count = std::stoul(argv[++i]);
    else if (arg == "--file" && i + 1 < argc)
      file = argv[++i];
    else {
      std::cerr << "usage: bench_parse [--count N] [--file PATH] | --parse-only PATH\n";
      return 2;
    }
  }

  // 1. Generate and write the formulas.
  // (names given explicitly: the (seed, count) constructor trips g++ 12's -Wrestrict at -O3)
  tandem::testing::RandomFormulas gen(20260213,
                                      std::vector<std::string>{"p0", "p1", "p2", "p3", "p4", "p5"});
  std::mt19937_64 sizes(42);
  tandem::testing::SpotPrinter printer;
  // Building the formulas through the factories alone, in a fresh node table: the floor
  // that any parser of these formulas pays for hash-consing.
  std::vector<tandem::ltl::Formula> formulas;
  formulas.reserve(count);
  const auto build_start = Clock::now();
  for (std::size_t i = 0; i < count; ++i) {
    formulas.push_back(gen(std::uniform_int_distribution<unsigned>(15, 25)(sizes)));
  }
  const double build_seconds = std::chrono::duration<double>(Clock::now() - build_start).count();
  const std::size_t nodes = tandem::ltl::interned_node_count();
  {
    std::ofstream out(file, std::ios::binary);
    for (const tandem::ltl::Formula f : formulas) {
#ifdef TANDEM_BENCH_HAVE_PRINT
      out << tandem::ltl::to_string(f) << '\n';
#else
      out << printer(f) << '\n';
#endif
    }
  }
  const std::string text = read_file(file);
#ifdef TANDEM_BENCH_HAVE_PRINT
  const char* printed_by = "tandem::ltl::to_string";
#else
  const char* printed_by = "the benchmark's own minimal-parenthesis printer";
#endif
  std::printf(
      "file: %s\n%zu formulas, %.2f MB (%.1f bytes/formula), printed by %s\n"
      "%zu distinct nodes\n\n",
      file.c_str(), count, static_cast<double>(text.size()) / 1e6,
      static_cast<double>(text.size()) / static_cast<double>(count), printed_by, nodes);

  // Anchor (issue 2): ltlfilt -q on 100,000 such formulas, 3.4 MB, 0.95 s whole process.
  const double anchor_rate = 105000.0;
  std::printf("| %-44s | %8s | %12s | %7s | %7s |\n", "run", "seconds", "formulas/s", "MB/s",
              "vs Spot");
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(46, '-').c_str(), std::string(10, '-').c_str(),
              std::string(14, '-').c_str(), std::string(9, '-').c_str(),
              std::string(9, '-').c_str());
  std::printf("| %-44s | %8.3f | %12.0f | %7.2f | %6.2fx |\n",
              "anchor: Spot ltlfilt -q (issue 2, whole proc.)", 0.95, anchor_rate, 3.6, 1.0);
  std::printf("| %-44s | %8s | %12.0f | %7.2f | %6.2fx |\n", "goal (2x the anchor)", "",
              2 * anchor_rate, 7.2, 2.0);

  row("floor: the same formulas built by factories", count, text.size(), build_seconds,
      anchor_rate);

  // 2. A fresh process: parsing with an empty formula table, and the whole process.
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string child_out =
      (std::filesystem::temp_directory_path() / "tandem_bench_parse.out").string();
  const double whole =
      time_command("'" + self + "' --parse-only '" + file + "' > '" + child_out + "'");
  if (whole > 0) {
    std::istringstream in(read_file(child_out));
    Timing t;
    in >> t.formulas >> t.bytes >> t.seconds;
    row("tandem parse, in-process (fresh node table)", t.formulas, t.bytes, t.seconds, anchor_rate);
    row("tandem parse, whole process", t.formulas, t.bytes, whole, anchor_rate);
  }

  // 3. In this process every node is already interned: parsing alone.
  const Timing warm = parse_lines(text);
  row("tandem parse, in-process (nodes interned)", warm.formulas, warm.bytes, warm.seconds,
      anchor_rate);

  // 4. Spot on the same file, when installed.
  if (on_path("ltlfilt")) {
    const double s = time_command("ltlfilt -q -F '" + file + "'");
    if (s > 0)
      row("Spot ltlfilt -q -F, whole process (measured)", count, text.size(), s, anchor_rate);
    else
      std::printf("ltlfilt failed on the file\n");
  } else {
    std::printf(
        "\n(ltlfilt is not on PATH: Spot not timed in this run; the anchor row is "
        "the issue's measurement)\n");
  }
  return 0;
}
