// SPDX-License-Identifier: MIT
/// \file The offline translator on the writers' paraphrase sets (tests/nl/data/paraphrases_*):
/// 1,410 sentences of the fifteen Lang2LTL pattern types, written for this project by writers
/// who saw only the patterns' meanings. Scored exactly, by language equivalence of minimal
/// DFAs over finite traces (an independent check of the translator, by the automata layer).

#include <map>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/parse.hpp>
#include <tandem/nl/offline_translator.hpp>

#include "support/paraphrase_set.hpp"
#include "support/same_language.hpp"
#include "support/sanitizer.hpp"

namespace paraphrase_sets_test {

namespace {

struct Score {
  std::size_t right = 0, wrong = 0, total = 0;
  double rate() const {
    return total == 0 ? 0.0 : static_cast<double>(right) / static_cast<double>(total);
  }
};

/// Per pattern, and over all rows ("" key).
std::map<std::string, Score> score(const std::string& name) {
  const auto rows =
      tandem::testing::read_paraphrase_set(std::string(TANDEM_TEST_DATA) + "/" + name);
  REQUIRE(rows);
  const std::vector<std::string> vocab = {"a", "b", "c", "d", "h"};
  std::map<std::string, Score> out;
  for (std::size_t i = 0; i < rows->size(); i += tandem::testing::sample_stride) {
    const auto& [pattern, text, expected] = (*rows)[i];
    // A gold of REFUSE: a sentence of no one meaning, where refusing is right.
    const bool refuse = expected == "REFUSE";
    const auto want = tandem::ltl::try_parse(refuse ? std::string("true") : expected);
    INFO(name << ": " << expected);
    REQUIRE(want);
    bool ok = false, answered = false;
    try {
      const auto got = tandem::nl::OfflineTranslator{}.command(text, vocab);
      answered = true;
      ok = !refuse && tandem::testing::same_language(got, *want.formula);
    } catch (const tandem::nl::TranslationError&) {
      ok = refuse;
    }
    for (const auto& key : {pattern, std::string()}) {
      ++out[key].total;
      out[key].right += ok ? 1U : 0U;
      out[key].wrong += answered && !ok ? 1U : 0U;
    }
  }
  return out;
}

}  // namespace

TEST_CASE("Offline: the writers' paraphrase sets stay above their marks",
          "[nl][offline][heldout]") {
  // Development set (used to extend the grammar) and held-out third (never used): 81.6 % and
  // 81.1 % at the end of the session that wrote it; the marks leave room for trade-offs between patterns.
  const auto dev = score("paraphrases_dev.tsv");
  const auto held = score("paraphrases_heldout.tsv");
  INFO("development " << dev.at("").rate() << ", held out " << held.at("").rate());
  if (tandem::testing::sanitized) {  // a sample: memory and UB checks; the marks need all rows
    CHECK(dev.at("").total > 900 / tandem::testing::sample_stride);
    return;
  }
  REQUIRE(dev.at("").total > 900);
  REQUIRE(held.at("").total > 450);
  CHECK(dev.at("").rate() >= 0.78);
  CHECK(held.at("").rate() >= 0.75);
  // The simplest patterns stay nearly perfect.
  for (const auto* p : {"visit", "global_avoidance", "patrolling", "exact_restricted_avoidance"}) {
    INFO(p);
    CHECK(dev.at(p).rate() >= 0.80);
  }
}

TEST_CASE("Offline: a fresh writer's navigation sentences and nl-nav's own stay above their marks",
          "[nl][offline]") {
  // navigation_review6_dev.tsv: 300 sentences of a writer who saw only the patterns' meanings
  // (222 right before any change for them, 74.0 %); paraphrases_navdev.tsv: sentences
  // written for the constructions added with them (each fix is more than its first sentence).
  const auto review = score("navigation_review6_dev.tsv");
  const auto own = score("paraphrases_navdev.tsv");
  INFO("review6 " << review.at("").rate() << ", navdev " << own.at("").rate());
  if (tandem::testing::sanitized) {
    CHECK(review.at("").total > 290 / tandem::testing::sample_stride);
    return;
  }
  REQUIRE(review.at("").total == 300);
  CHECK(review.at("").rate() >= 0.84);
  // review6 was 260 right, 2 refused, 38 wrong at the start of stop 25; 260, 8, 32 after it.
  CHECK(review.at("").wrong <= 32);
  // nl-nav's sentences of the constructions fixed with them, and its risky sentences (the
  // "risky_" patterns: exceptions, "or", negated orders, counts, "not both", restarts,
  // asides), written before they were run: 34 right, 1 refused, 33 wrong at once; 44, 20, 4
  // at the end of stop 25.
  Score fixed, risky;
  for (const auto& [pattern, s] : own) {
    if (pattern.empty()) continue;
    Score& to = pattern.rfind("risky_", 0) == 0 ? risky : fixed;
    to.right += s.right;
    to.wrong += s.wrong;
    to.total += s.total;
  }
  REQUIRE(fixed.total > 90);
  REQUIRE(risky.total >= 60);
  CHECK(fixed.rate() >= 0.95);
  CHECK(risky.right >= 44);
  CHECK(risky.wrong <= 4);
}

}  // namespace paraphrase_sets_test
