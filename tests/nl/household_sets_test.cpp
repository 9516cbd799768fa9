// SPDX-License-Identifier: MIT
/// \file The household sets themselves (tests/nl/data/household_*.tsv), not a translator:
/// every row is whole and its id unique, each meaning has two sentences by two writers on
/// the side the hash of its id gives, every gold and alt parses and names only its world's
/// propositions, is satisfiable and not valid, an alt differs from its gold, and MONA's DFA
/// of every formula is tandem's. The held-out files are read without their sentences
/// (`Sentences::skip`): this test is built into the translator's test executable.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <unistd.h>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/automata/equivalence.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/parse.hpp>

#include "support/household_set.hpp"
#include "support/mona.hpp"
#include "support/skip.hpp"

namespace household_sets_test {

namespace {

using tandem::automata::Dfa;
using tandem::ltl::Formula;
using tandem::ltl::Op;
using tandem::testing::HouseholdEntry;
using tandem::testing::HouseholdRow;
using tandem::testing::Sentences;

/// One of the four sets: its file, its kind, its side, its rows.
struct Set {
  std::string file;
  bool preferences = false;
  bool held_out = false;
  std::vector<HouseholdRow> rows;
};

struct Sets {
  std::vector<Set> sets;  // commands dev, commands held out, preferences dev, held out
  std::vector<HouseholdEntry> worlds;
};

const Sets& sets() {
  static const Sets loaded = [] {
    Sets s;
    const std::string dir = TANDEM_TEST_DATA;
    for (const bool prefs : {false, true})
      for (const bool held : {false, true}) {
        Set set;
        set.file = std::string("household_") + (prefs ? "preferences" : "commands") +
                   (held ? "_heldout.tsv" : "_dev.tsv");
        set.preferences = prefs;
        set.held_out = held;
        // Never the held-out sentences: only their ids, worlds, golds and constructions.
        auto rows = tandem::testing::read_household_set(dir + "/" + set.file,
                                                        held ? Sentences::skip : Sentences::read);
        if (!rows) throw tandem::testing::HouseholdSetError(set.file + " is missing in " + dir);
        set.rows = std::move(*rows);
        s.sets.push_back(std::move(set));
      }
    auto worlds = tandem::testing::read_household_worlds(dir + "/household_worlds.tsv");
    if (!worlds) throw tandem::testing::HouseholdSetError("household_worlds.tsv is missing");
    s.worlds = std::move(*worlds);
    return s;
  }();
  return loaded;
}

/// SHA-256 of `text` in lower-case hex (FIPS 180-4), for the held-out split.
std::string sha256_hex(std::string_view text) {
  static constexpr std::array<std::uint32_t, 64> k = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
      0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
      0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
      0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
      0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
      0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
      0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
      0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
      0xc67178f2};
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::string msg(text);
  const std::uint64_t bits = static_cast<std::uint64_t>(msg.size()) * 8U;
  msg.push_back(static_cast<char>(0x80));
  while (msg.size() % 64 != 56) msg.push_back('\0');
  for (int i = 7; i >= 0; --i) msg.push_back(static_cast<char>((bits >> (8 * i)) & 0xffU));
  auto rotr = [](std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  for (std::size_t block = 0; block < msg.size(); block += 64) {
    std::array<std::uint32_t, 64> w{};
    for (std::size_t i = 0; i < 16; ++i)
      for (std::size_t b = 0; b < 4; ++b)
        w[i] = (w[i] << 8) | static_cast<unsigned char>(msg[block + 4 * i + b]);
    for (std::size_t i = 16; i < 64; ++i) {
      const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    auto [a, b, c, d, e, f, g, hh] = h;
    for (std::size_t i = 0; i < 64; ++i) {
      const std::uint32_t t1 =
          hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
      const std::uint32_t t2 =
          (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      hh = g;
      g = f;
      f = e;
      e = d + t1;
      d = c;
      c = b;
      b = a;
      a = t1 + t2;
    }
    const std::array<std::uint32_t, 8> add = {a, b, c, d, e, f, g, hh};
    for (std::size_t i = 0; i < 8; ++i) h[i] += add[i];
  }
  std::string hex;
  char buf[9];
  for (const std::uint32_t x : h) {
    std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(x));
    hex += buf;
  }
  return hex;
}

/// The names of `world`, or only its tasks (a preference names tasks only).
std::vector<std::string> names_of(std::string_view world, bool tasks_only) {
  std::vector<std::string> out;
  for (const auto& e : sets().worlds)
    if (e.world == world && (!tasks_only || e.kind == "task")) out.push_back(e.name);
  return out;
}

/// Whether `f` is a conjunction of literals (a proposition or its negation), each
/// proposition once: the shape of a preference.
bool literal_conjunction(Formula f) {
  std::vector<Formula> lits;
  if (f.op() == Op::conjunction)
    for (std::size_t i = 0; i < f.arity(); ++i) lits.push_back(f[i]);
  else
    lits.push_back(f);
  std::set<std::string, std::less<>> seen;
  for (Formula l : lits) {
    const Formula p = l.op() == Op::negation ? l[0] : l;
    if (p.op() != Op::ap || !seen.emplace(p.ap_name()).second) return false;
  }
  return true;
}

/// The minimal DFA of a formula, built once per formula text.
const Dfa& dfa_of(const std::string& text) {
  static std::map<std::string, Dfa> cache;
  auto it = cache.find(text);
  if (it == cache.end())
    it = cache.emplace(text, tandem::automata::to_dfa(tandem::ltl::parse(text))).first;
  return it->second;
}

}  // namespace

TEST_CASE("Household sets: every row is whole, its id unique, each meaning two writers' sentences",
          "[nl][household][data]") {
  const auto& all = sets();
  const std::map<std::string, std::size_t> expected = {{"household_commands_dev.tsv", 444},
                                                       {"household_commands_heldout.tsv", 222},
                                                       {"household_preferences_dev.tsv", 226},
                                                       {"household_preferences_heldout.tsv", 114}};
  std::set<std::string> ids;
  std::set<std::string> worlds;
  for (const auto& e : all.worlds) worlds.insert(e.world);
  CHECK(worlds == std::set<std::string>{"F", "G", "H"});
  for (const auto& set : all.sets) {
    INFO(set.file);
    CHECK(set.rows.size() == expected.at(set.file));
    std::map<std::string, std::vector<const HouseholdRow*>> by_meaning;
    for (const auto& r : set.rows) {
      INFO(r.id);
      CHECK(ids.insert(r.id).second);  // unique over all four files
      CHECK(r.meaning.front() == (set.preferences ? 'p' : 'c'));
      CHECK(worlds.count(r.world) == 1);
      if (!set.held_out) {
        CHECK(r.sentence.find_first_not_of(' ') == 0);
        CHECK(r.sentence.back() != ' ');
      } else {
        CHECK(r.sentence.empty());  // read with Sentences::skip
      }
      if (set.preferences) CHECK(r.alt.empty());  // the note gives preferences no second reading
      by_meaning[r.meaning].push_back(&r);
    }
    for (const auto& [meaning, rows] : by_meaning) {
      INFO(meaning);
      REQUIRE(rows.size() == 2);
      const HouseholdRow& a = *rows[0];
      const HouseholdRow& b = *rows[1];
      CHECK(a.writer != b.writer);
      CHECK(a.world == b.world);
      CHECK(a.construction == b.construction);
      // Two sentences of one meaning have one gold, unless a sentence said another meaning.
      if (a.status != "regolded" && b.status != "regolded") {
        CHECK(a.gold == b.gold);
        CHECK(a.alt == b.alt);
      }
    }
  }
  // Malformed lines are refused with the file and line.
  const std::string bad = "/tmp/tandem_household_bad_" + std::to_string(::getpid()) + ".tsv";
  {
    std::ofstream out(bad);
    out << "# a comment\nc001-2\tH\t2\tdo the dishes\tF dishes\t\tmaybe\tsingle_task\n";
  }
  CHECK_THROWS_WITH(tandem::testing::read_household_set(bad),
                    Catch::Contains(":2: the status 'maybe'"));
  {
    std::ofstream out(bad);
    out << "c001-2\tH\t3\tdo the dishes\tF dishes\t\tok\tsingle_task\n";
  }
  CHECK_THROWS_WITH(tandem::testing::read_household_set(bad),
                    Catch::Contains(":1: the writer '3' is not the one"));
  {
    std::ofstream out(bad);
    out << "c001-2\tH\t2\tdo the dishes\tF dishes\n";
  }
  CHECK_THROWS_WITH(tandem::testing::read_household_set(bad), Catch::Contains("5 columns"));
  std::remove(bad.c_str());
  CHECK_FALSE(tandem::testing::read_household_set("/nonexistent/household.tsv"));
}

TEST_CASE("Household sets: the held-out side of each meaning is the one its id's hash gives",
          "[nl][household][data]") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex(std::string(1000, 'a')) ==
        "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
  for (const bool prefs : {false, true}) {
    // meaning -> (construction, held out)
    std::map<std::string, std::pair<std::string, bool>> meanings;
    for (const auto& set : sets().sets)
      if (set.preferences == prefs)
        for (const auto& r : set.rows) meanings[r.meaning] = {r.construction, set.held_out};
    std::vector<std::tuple<std::string, std::string, std::string>> order;  // construction, hash, id
    for (const auto& [id, v] : meanings)
      order.emplace_back(v.first, sha256_hex("tandem-household:" + id), id);
    std::sort(order.begin(), order.end());
    std::size_t held = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const auto& id = std::get<2>(order[k]);
      INFO(id);
      CHECK(meanings.at(id).second == (k % 3 == 0));
      held += meanings.at(id).second ? 1U : 0U;
    }
    CHECK(meanings.size() == (prefs ? 170U : 333U));
    CHECK(held == (prefs ? 57U : 111U));
  }
}

TEST_CASE(
    "Household sets: every gold and alt parses, names its world, is satisfiable and not "
    "valid; an alt differs from its gold",
    "[nl][household][data]") {
  std::size_t formulas = 0;
  for (const auto& set : sets().sets) {
    std::map<std::string, std::string> meaning_gold;  // the gold of an unchanged sentence
    for (const auto& r : set.rows)
      if (r.status != "regolded") meaning_gold[r.meaning] = r.gold;
    for (const auto& r : set.rows) {
      INFO(set.file << " " << r.id << ": " << r.gold << (r.alt.empty() ? "" : " / ") << r.alt);
      tandem::ltl::ParseOptions options;
      options.vocabulary = names_of(r.world, set.preferences);
      REQUIRE(!options.vocabulary->empty());
      std::vector<std::string> texts = {r.gold};
      if (!r.alt.empty()) texts.push_back(r.alt);
      bool parsed_all = true;
      for (const auto& text : texts) {
        const auto parsed = tandem::ltl::try_parse(text, options);
        INFO((parsed.error ? parsed.error->what() : std::string("parsed")));
        CHECK(parsed);
        parsed_all = parsed_all && parsed;
        if (!parsed) continue;
        if (set.preferences) CHECK(literal_conjunction(*parsed.formula));
        const Dfa& d = dfa_of(text);
        CHECK_FALSE(tandem::automata::is_empty(d));                          // satisfiable
        CHECK_FALSE(tandem::automata::is_empty(dfa_of("!(" + text + ")")));  // not valid
        ++formulas;
      }
      if (!parsed_all) continue;
      if (!r.alt.empty()) CHECK_FALSE(tandem::automata::equivalent(dfa_of(r.gold), dfa_of(r.alt)));
      // A regolded sentence says another meaning than the one its writer was given.
      if (r.status == "regolded" && meaning_gold.count(r.meaning) == 1)
        CHECK_FALSE(
            tandem::automata::equivalent(dfa_of(r.gold), dfa_of(meaning_gold.at(r.meaning))));
    }
  }
  CHECK(formulas >= 1006);
}

TEST_CASE("Household sets: MONA's DFA of every gold and alt is tandem's", "[nl][household][data]") {
  if (!tandem::testing::mona_available())
    TANDEM_SKIP("mona is not installed (/usr/bin/mona): the MONA oracle did not run");
  std::set<std::string> texts;
  for (const auto& set : sets().sets)
    for (const auto& r : set.rows) {
      texts.insert(r.gold);
      if (!r.alt.empty()) texts.insert(r.alt);
    }
  const std::vector<std::string> all(texts.begin(), texts.end());
  // MONA's batch program conjoins its exports (run_mona_batch), and the product of many golds
  // over twenty-odd propositions explodes (about 400,000 states after 10 golds) and aborts.
  // So each formula f is followed by the empty `p & !p` on f's first proposition: the running
  // product stays empty, and MONA's order of conjunction (statement order) keeps it so.
  std::size_t compared = 0;
  constexpr std::size_t batch = 100;  // formulas per MONA process (its start-up dominates)
  for (std::size_t start = 0; start < all.size(); start += batch) {
    std::vector<Formula> fs;
    std::vector<std::vector<std::string>> aps;
    for (std::size_t k = start; k < std::min(all.size(), start + batch); ++k) {
      fs.push_back(tandem::ltl::parse(all[k]));
      aps.push_back(dfa_of(all[k]).aps());
      const Formula p = Formula::ap(aps.back().front());
      fs.push_back(p & !p);
      aps.push_back({aps.back().front()});
    }
    const auto mona = tandem::testing::run_mona_batch(fs, aps, 120);
    REQUIRE(mona.size() == fs.size());
    for (std::size_t k = 0; k < fs.size(); k += 2) {
      const std::string& text = all[start + k / 2];
      INFO(text);
      REQUIRE(mona[k]);
      REQUIRE(mona[k + 1]);
      CHECK(tandem::automata::is_empty(mona[k + 1]->dfa));
      const auto w = tandem::automata::distinguishing_word(dfa_of(text), mona[k]->dfa);
      INFO("distinguishing word: " << (w ? tandem::automata::to_string(*w) : "none"));
      CHECK_FALSE(w);
      ++compared;
    }
  }
  CHECK(compared == all.size());
  CHECK(compared >= 500);
}

}  // namespace household_sets_test
