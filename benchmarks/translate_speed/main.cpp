// SPDX-License-Identifier: MIT
/// \file Translation time per sentence (issue 12: each sentence in under 1 ms): the offline
/// translator over the development sets, in file order (the worlds alternate as the file
/// has them), a table per set of the mean, median, 90th percentile and slowest time, how
/// many sentences took 1 ms or more, and the slowest sentences.
///
/// Usage: bench_translate_speed [--passes N] [--slowest N] [--set commands|preferences|
///                              navigation|all] [--data DIR]
///
/// Pass 1 is each sentence's first reading in the process (after one warm-up sentence per
/// set, so that the lexicons' one-time construction is not charged to a sentence); passes
/// 2..N read the set again in the same order, and "repeat" is each sentence's least time
/// over them. Times are processor time of the process (`std::clock`), the wall time of the
/// first pass beside them; the slowest are ranked by processor time. A refused sentence is
/// timed like an answered one. Only development sets are read (never a held-out one).
///
/// Last, one table of every set against the anchor, issue 12's goal of 1 ms a sentence: the
/// share of sentences read in under 1 ms (target 100 %), the mean, the 99th percentile and the
/// slowest, first reading and repeat.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

#include <tandem/nl/offline_translator.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

#include "support/household_set.hpp"
#include "support/paraphrase_set.hpp"

namespace {

struct Sentence {
  std::string text;
  const tandem::nl::Vocabulary* vocabulary = nullptr;
  tandem::nl::TextKind kind = tandem::nl::TextKind::command;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

/// One reading's time in microseconds: processor time (what the table ranks by: a loaded
/// machine stretches wall time by whatever else runs) and wall time.
struct Time {
  double cpu = 0, wall = 0;
  long faults = 0;  ///< minor page faults (new memory touched), where the system counts them
};

long page_faults() {
#if defined(__unix__) || defined(__APPLE__)
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
#else
  return 0;
#endif
}

/// Times one reading of `s` (a refusal is a reading too).
Time time_one(const tandem::nl::OfflineTranslator& offline, const Sentence& s, int& refused) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu = std::clock();
  const long faults = page_faults();
  try {
    (void)offline.translate(s.text, s.kind, *s.vocabulary);
  } catch (const tandem::nl::TranslationError&) {
    ++refused;
  }
  const double wall =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  return {static_cast<double>(std::clock() - cpu) * 1e6 / CLOCKS_PER_SEC, wall,
          page_faults() - faults};
}

/// One set's times against the anchor (1 ms), for the closing table.
struct Latency {
  std::string set, reading;
  std::size_t sentences = 0, under = 0;  ///< under: read in less than 1 ms
  double mean = 0, p99 = 0, max = 0;     ///< ms
};

Latency latency(std::string set, std::string reading, const std::vector<double>& us) {
  Latency l{std::move(set), std::move(reading), us.size()};
  double sum = 0;
  for (double x : us) {
    sum += x;
    l.under += x < 1000 ? 1U : 0U;
  }
  l.mean = us.empty() ? 0 : sum / static_cast<double>(us.size()) / 1000;
  l.p99 = quantile(us, 0.99) / 1000;
  l.max = us.empty() ? 0 : *std::max_element(us.begin(), us.end()) / 1000;
  return l;
}

void report(const char* name, const char* short_name, const std::vector<Sentence>& set, int passes,
            std::size_t slowest, std::vector<Latency>& table) {
  if (set.empty()) return;
  const tandem::nl::OfflineTranslator offline;
  int refused = 0;
  (void)time_one(offline, set.front(), refused);  // warm-up: the lexicons are built once
  refused = 0;
  std::vector<double> first, first_wall, repeat(set.size(), 1e300);
  std::vector<long> faults;
  for (const auto& s : set) {
    const Time t = time_one(offline, s, refused);
    first.push_back(t.cpu);
    first_wall.push_back(t.wall);
    faults.push_back(t.faults);
  }
  const int answered = static_cast<int>(set.size()) - refused;
  for (int p = 1; p < passes; ++p)
    for (std::size_t i = 0; i < set.size(); ++i) {
      int unused = 0;
      repeat[i] = std::min(repeat[i], time_one(offline, set[i], unused).cpu);
    }
  auto line = [](const char* what, const std::vector<double>& t) {
    double sum = 0;
    std::size_t over = 0;
    for (double x : t) {
      sum += x;
      over += x >= 1000 ? 1U : 0U;
    }
    std::printf("  %-12s mean %7.3f ms  median %7.3f  p90 %7.3f  slowest %7.3f  >= 1 ms: %zu\n",
                what, sum / static_cast<double>(t.size()) / 1000, quantile(t, 0.5) / 1000,
                quantile(t, 0.9) / 1000, *std::max_element(t.begin(), t.end()) / 1000, over);
  };
  std::printf("\n%s: %zu sentences (%d answered, %d refused)\n", name, set.size(), answered,
              refused);
  line("first", first);
  line("first, wall", first_wall);
  if (passes > 1) line("repeat", repeat);
  table.push_back(latency(short_name, "first", first));
  if (passes > 1) table.push_back(latency(short_name, "repeat", repeat));
  std::vector<std::size_t> order(set.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&first](std::size_t a, std::size_t b) { return first[a] > first[b]; });
  long all_faults = 0;
  for (long f : faults) all_faults += f;
  std::printf("  page faults in the first pass: %ld\n", all_faults);
  std::printf(
      "  slowest (first reading, least repeat: processor ms; first reading's page faults):\n");
  for (std::size_t k = 0; k < std::min(slowest, order.size()); ++k) {
    const std::size_t i = order[k];
    std::printf("  %8.3f %8.3f %6ld  %s\n", first[i] / 1000, passes > 1 ? repeat[i] / 1000 : 0.0,
                faults[i], set[i].text.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  using tandem::nl::TextKind;
  using tandem::nl::Vocabulary;
  std::string dir = TANDEM_NL_TEST_DATA, only = "all";
  int passes = 3;
  std::size_t slowest = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_translate_speed: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--passes") {
      passes = std::max(1, std::atoi(value().c_str()));
    } else if (a == "--slowest") {
      slowest = static_cast<std::size_t>(std::max(0, std::atoi(value().c_str())));
    } else if (a == "--set") {
      only = value();
    } else if (a == "--data") {
      dir = value();
    } else {
      std::fprintf(stderr,
                   "usage: bench_translate_speed [--passes N] [--slowest N] "
                   "[--set commands|preferences|navigation|all] [--data DIR]\n");
      return 2;
    }
  }
  try {
    const auto worlds = tandem::testing::read_household_worlds(dir + "/household_worlds.tsv");
    if (!worlds) throw tandem::testing::HouseholdSetError(dir + "/household_worlds.tsv is missing");
    std::map<std::string, Vocabulary> vocab;
    for (const auto& e : *worlds)
      if (vocab.count(e.world) == 0)
        vocab[e.world] = Vocabulary::from_names(tandem::testing::world_names(*worlds, e.world));
    auto household = [&](const std::string& file, TextKind kind) {
      std::vector<Sentence> out;
      const auto rows = tandem::testing::read_household_set(dir + "/" + file);
      if (!rows) throw tandem::testing::HouseholdSetError(dir + "/" + file + " is missing");
      for (const auto& r : *rows) {
        auto it = vocab.find(r.world);
        if (it == vocab.end())
          throw tandem::testing::HouseholdSetError(file + ": row " + r.id + " has no world " +
                                                   r.world);
        if (r.scored()) out.push_back({r.sentence, &it->second, kind});
      }
      return out;
    };
    std::vector<Latency> table;
    if (only == "all" || only == "commands")
      report("household commands (household_commands_dev.tsv)", "commands",
             household("household_commands_dev.tsv", TextKind::command), passes, slowest, table);
    if (only == "all" || only == "preferences")
      report("household preferences (household_preferences_dev.tsv)", "preferences",
             household("household_preferences_dev.tsv", TextKind::preference), passes, slowest,
             table);
    if (only == "all" || only == "navigation") {
      const Vocabulary letters = Vocabulary::from_names({"a", "b", "c", "d", "h"});
      std::vector<Sentence> nav;
      const auto rows = tandem::testing::read_paraphrase_set(dir + "/paraphrases_dev.tsv");
      if (!rows) throw tandem::testing::HouseholdSetError(dir + "/paraphrases_dev.tsv is missing");
      for (const auto& r : *rows) nav.push_back({r.text, &letters, TextKind::command});
      report("navigation paraphrases (paraphrases_dev.tsv, vocabulary a b c d h)", "navigation",
             nav, passes, slowest, table);
    }
    std::printf(
        "\nper-sentence latency against the anchor, 1 ms a sentence (issue 12; target: 100 %% "
        "under it), processor time\n");
    std::printf("  %-12s %-7s %9s %11s %9s %9s %9s\n", "set", "reading", "sentences", "under 1 ms",
                "mean ms", "p99 ms", "max ms");
    for (const Latency& l : table)
      std::printf("  %-12s %-7s %9zu %9.1f %% %9.3f %9.3f %9.3f\n", l.set.c_str(),
                  l.reading.c_str(), l.sentences,
                  l.sentences == 0
                      ? 0.0
                      : 100.0 * static_cast<double>(l.under) / static_cast<double>(l.sentences),
                  l.mean, l.p99, l.max);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_translate_speed: %s\n", e.what());
    return 1;
  }
  return 0;
}
