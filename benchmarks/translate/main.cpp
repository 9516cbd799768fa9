// SPDX-License-Identifier: MIT
/// \file Translation accuracy: commands (Lang2LTL, scored by meaning) and preferences.
///
/// Usage: bench_translate [--data FILE] [--limit N] [--brute] [--show-errors N] [--show-dev-errors N]
///                        [--dev-only] [--confusion]
///                        [--preferences FILE] [--household DIR] [--llm URL [--model NAME]]
///
/// Then the household sets of issue 12 (commands and preferences, development and held-out
/// scored separately; `--household DIR` reads them from DIR instead of tests/nl/data), and
/// the own paraphrase sets of tests/nl/data (development and held-out halves) per
/// pattern. A held-out set prints its aggregate only (rows right, refused, wrong), never a
/// breakdown by pattern or construction. `--show-dev-errors N` prints the first N wrong
/// sentences of the development half, and `--dev-only` scores no held-out set at all (for a
/// development loop: the held-out scores are for measuring, never a guide).
/// `--confusion` adds, per pattern, what the wrong answers mean: which pattern's form over
/// the row's places they are equivalent to (or stronger/weaker/incomparable); about a minute.
///
/// Every Lang2LTL utterance is translated with the offline translator (vocabulary
/// `a b c d h`) and compared with the reference by language equivalence over finite traces
/// (LTLf): `automata::equivalent` on the two minimal DFAs from `automata::to_dfa` (exact),
/// cross-checked on every distinct pair by an independent product of the same DFAs explored
/// letter by letter over the union of their propositions. `--brute` uses the brute-force LTLf
/// evaluator of tests/support instead (every trace up to a length bound: exact up to it).
/// Results are cached per distinct (prediction, reference) pair.

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tandem/automata/equivalence.hpp>
#include <tandem/automata/to_dfa.hpp>
#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/offline_translator.hpp>
#include <tandem/nl/translator.hpp>

#include "support/ltlf_eval.hpp"
#include "support/paraphrase_set.hpp"

#if defined(TANDEM_HAS_LLM_CLIENT)
#include <tandem/nl/llm_translator.hpp>

#include "llm_client/openai_client.hpp"
#define TANDEM_BENCH_LLM 1
#endif

namespace {

using tandem::ltl::Formula;

struct Row {
  std::string pattern;
  std::string utterance;
  std::string reference;
  std::vector<std::string> props;  ///< the placeholder propositions, in the column's order
  int type_fold = -1;
  bool valid = false;
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::optional<std::vector<Row>> read_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  auto col = [&header](const std::string& name) -> std::size_t {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    return header.size();
  };
  const std::size_t c_pat = col("pattern_type"), c_utt = col("utterance"),
                    c_ltl = col("ltl_prefix"), c_fold = col("type_fold"),
                    c_split = col("utterance_split_seed42"), c_props = col("props");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    auto f = split_csv_line(line);
    if (f.size() < header.size()) continue;
    Row r;
    r.pattern = f[c_pat];
    r.utterance = f[c_utt];
    r.reference = f[c_ltl];
    r.type_fold = c_fold < f.size() ? std::atoi(f[c_fold].c_str()) : -1;
    r.valid = c_split < f.size() && f[c_split] == "valid";
    if (c_props < f.size())  // "['a', 'b']"
      for (char ch : f[c_props])
        if (std::isalpha(static_cast<unsigned char>(ch))) r.props.emplace_back(1, ch);
    rows.push_back(std::move(r));
  }
  return rows;
}

/// Language equivalence over finite traces: `automata::equivalent`, and a letter-by-letter
/// product of the two DFAs as a cross-check (disagreements are counted).
class DfaEquivalence {
 public:
  std::size_t disagreements = 0;
  bool operator()(Formula a, Formula b) {
    const auto& da = dfa(a);
    const auto& db = dfa(b);
    const bool library = tandem::automata::equivalent(da, db);
    const bool product = product_equivalent(da, db);
    if (library != product) ++disagreements;
    return library;
  }

 private:
  static bool product_equivalent(const tandem::automata::Dfa& da, const tandem::automata::Dfa& db) {
    std::vector<std::string> aps = da.aps();
    for (const auto& p : db.aps())
      if (std::find(aps.begin(), aps.end(), p) == aps.end()) aps.push_back(p);
    if (aps.size() > 16) throw tandem::Error("too many propositions to compare");
    // Letter of the union -> letters of each DFA.
    const std::uint64_t n = std::uint64_t{1} << aps.size();
    std::vector<tandem::automata::Letter> la(n), lb(n);
    for (std::uint64_t l = 0; l < n; ++l) {
      std::vector<std::string> t;
      for (std::size_t i = 0; i < aps.size(); ++i)
        if ((l >> i) & 1U) t.push_back(aps[i]);
      la[l] = da.letter(t);
      lb[l] = db.letter(t);
    }
    using S = std::optional<tandem::automata::State>;
    std::set<std::pair<S, S>> seen;
    std::vector<std::pair<S, S>> todo{{da.initial(), db.initial()}};
    seen.insert(todo.front());
    while (!todo.empty()) {
      auto [x, y] = todo.back();
      todo.pop_back();
      for (std::uint64_t l = 0; l < n; ++l) {
        S nx = x ? da.successor(*x, la[l]) : S{};
        S ny = y ? db.successor(*y, lb[l]) : S{};
        const bool ax = nx && da.accepting(*nx);
        const bool ay = ny && db.accepting(*ny);
        if (ax != ay) return false;
        if (!nx && !ny) continue;
        if (seen.insert({nx, ny}).second) todo.push_back({nx, ny});
      }
    }
    return true;
  }

  const tandem::automata::Dfa& dfa(Formula f) {
    // Keyed by the formula, which keeps it alive: a freed formula's id is reused.
    auto it = cache_.find(f);
    if (it == cache_.end())
      it =
          cache_.emplace(f, tandem::automata::to_dfa(f, tandem::automata::Semantics::finite)).first;
    return it->second;
  }
  std::unordered_map<Formula, tandem::automata::Dfa> cache_;
};

/// Brute force: every trace up to a length bound (chosen so at most ~2^13 traces).
class BruteEquivalence {
 public:
  std::size_t max_len_used = 0;
  bool operator()(Formula a, Formula b) {
    std::vector<std::string> aps = tandem::ltl::atomic_propositions(a);
    for (const auto& p : tandem::ltl::atomic_propositions(b))
      if (std::find(aps.begin(), aps.end(), p) == aps.end()) aps.push_back(p);
    std::size_t len = 1;
    while (len < 8 && static_cast<double>(len + 1) * static_cast<double>(aps.size()) <= 13.0) ++len;
    max_len_used = std::max(max_len_used, len);
    tandem::testing::LtlfEvaluator ev(aps);
    bool same = true;
    tandem::testing::for_each_trace(static_cast<unsigned>(aps.size()), len,
                                    [&](const tandem::testing::Trace& t) {
                                      if (same && ev.holds(a, t) != ev.holds(b, t)) same = false;
                                    });
    return same;
  }
};

/// What a wrong answer means, in terms of the patterns' own forms over the row's places (an
/// aggregate of the translator's behaviour: no words of the data are kept or printed).
template <class Equal>
class AnswerClassifier {
 public:
  explicit AnswerClassifier(Equal& equal) : equal_(equal) {}

  std::string operator()(Formula answer, Formula reference, const std::vector<std::string>& props) {
    std::vector<std::string> distinct;
    for (const auto& p : props)
      if (std::find(distinct.begin(), distinct.end(), p) == distinct.end()) distinct.push_back(p);
    std::string key = std::to_string(answer.id()) + "/" + std::to_string(reference.id()) + "/";
    for (const auto& p : props) key += p;
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    kept_.push_back(answer);  // the ids in the key stay theirs while the memo lives
    kept_.push_back(reference);
    std::string label;
    const auto named = tandem::ltl::atomic_propositions(answer);
    std::size_t common = 0;
    for (const auto& p : named)
      common += std::find(distinct.begin(), distinct.end(), p) != distinct.end() ? 1U : 0U;
    if (common != distinct.size() || named.size() != distinct.size())
      label = "names " + std::to_string(common) + " of the " + std::to_string(distinct.size()) +
              " places" + (named.size() > common ? " and others" : "") + ": ";
    const std::string prefix = label;
    for (const auto& [name, text] : forms(distinct, props.size()))
      if (auto f = tandem::ltl::try_parse(text); f && equal_(answer, *f.formula)) {
        label = prefix + "means " + name;
        break;
      }
    if (label == prefix) {
      const bool stronger = equal_(answer & reference, answer);
      const bool weaker = equal_(answer | reference, answer);
      label += stronger ? "stronger than the reference (other form)"
               : weaker ? "weaker than the reference (other form)"
                        : "incomparable with the reference";
      if (distinct.size() >= 2) label += "; implies " + facts(answer, distinct);
    }
    return memo_.emplace(key, label).first->second;
  }

 private:
  /// Which facts of a tour over `d` the answer implies: O (order: !p(i+1) U p(i)), R (the
  /// reverse), S (strict: p(i) once before p(i+1)), F (each place visited), G (each avoided);
  /// one digit per pair or place.
  std::string facts(Formula answer, const std::vector<std::string>& d) {
    auto implied = [&](const std::string& text) {
      auto f = tandem::ltl::try_parse(text);
      return f && equal_(answer & *f.formula, answer) ? '1' : '0';
    };
    std::string o = "O:", r = " R:", st = " S:", fv = " F:", g = " G:";
    for (std::size_t i = 0; i + 1 < d.size(); ++i) {
      o += implied("!" + d[i + 1] + " U " + d[i]);
      r += implied("!" + d[i] + " U " + d[i + 1]);
      st += implied("!" + d[i] + " U (" + d[i] + " U (!" + d[i] + " U " + d[i + 1] + "))");
    }
    for (const auto& p : d) {
      fv += implied("F " + p);
      g += implied("G !" + p);
    }
    return o + r + st + fv + g;
  }

  static std::string at_least(const std::string& p, int k) {
    if (k == 1) return "F " + p;
    return "F(" + p + " & (" + p + " U (!" + p + " & " + at_least(p, k - 1) + ")))";
  }
  static std::vector<std::pair<std::string, std::string>> forms(const std::vector<std::string>& d,
                                                                std::size_t n_props) {
    std::vector<std::pair<std::string, std::string>> out;
    auto join = [&](const std::vector<std::string>& ps, auto&& f, const char* op) {
      std::string s;
      for (std::size_t i = 0; i < ps.size(); ++i) s += (i ? op : "") + f(i, ps);
      return s;
    };
    auto chain_forms = [&](const std::vector<std::string>& ps, const std::string& tag) {
      std::string seq;
      for (std::size_t i = ps.size(); i-- > 0;)
        seq = seq.empty() ? "F " + ps[i] : "F(" + ps[i] + " & " + seq + ")";
      std::string ord, strict;
      for (std::size_t i = 0; i + 1 < ps.size(); ++i) {
        ord += "(!" + ps[i + 1] + " U " + ps[i] + ") & ";
        strict += " & (!" + ps[i] + " U (" + ps[i] + " U (!" + ps[i] + " U " + ps[i + 1] + ")))";
      }
      ord += "F " + ps.back();
      out.emplace_back("sequenced_visit" + tag, seq);
      out.emplace_back("ordered_visit" + tag, ord);
      out.emplace_back("strictly_ordered_visit" + tag, ord + strict);
      out.emplace_back("sequence and ordered both" + tag, ord + " & " + seq);
    };
    if (d.size() == 1 && n_props >= 1) {
      const std::string& p = d[0];
      for (int k = 1; k <= 6; ++k) {
        out.emplace_back("at least " + std::to_string(k), at_least(p, k));
        out.emplace_back("at most " + std::to_string(k), "!" + at_least(p, k + 1));
        out.emplace_back("exactly " + std::to_string(k),
                         at_least(p, k) + " & !" + at_least(p, k + 1));
      }
      out.emplace_back("global_avoidance", "G !" + p);
      out.emplace_back("patrolling", "G F " + p);
      return out;
    }
    out.emplace_back("visit", join(
                                  d, [](std::size_t i, auto& ps) { return "F " + ps[i]; }, " & "));
    out.emplace_back("visit one of them",
                     join(
                         d, [](std::size_t i, auto& ps) { return "F " + ps[i]; }, " | "));
    out.emplace_back("patrolling",
                     join(
                         d, [](std::size_t i, auto& ps) { return "G F " + ps[i]; }, " & "));
    out.emplace_back("global_avoidance",
                     join(
                         d, [](std::size_t i, auto& ps) { return "G !" + ps[i]; }, " & "));
    chain_forms(d, "");
    std::vector<std::string> rev(d.rbegin(), d.rend());
    chain_forms(rev, ", reversed order");
    if (d.size() >= 3) {
      std::vector<std::string> head(d.begin(), d.end() - 1);
      chain_forms(head, ", last place left out");
      std::vector<std::string> tail(d.begin() + 1, d.end());
      chain_forms(tail, ", first place left out");
    }
    if (d.size() == 2) {
      const std::string& a = d[0];
      const std::string& b = d[1];
      for (int swap = 0; swap < 2; ++swap) {
        const std::string& x = swap ? b : a;
        const std::string& y = swap ? a : b;
        const std::string tag = swap ? ", places swapped" : "";
        out.emplace_back("wait" + tag, x + " U " + y);
        out.emplace_back("past_avoidance" + tag, "!" + x + " U " + y);
        out.emplace_back("delayed_reaction" + tag, "G(" + x + " -> F " + y + ")");
        out.emplace_back("prompt_reaction" + tag, "G(" + x + " -> X " + y + ")");
        out.emplace_back("bound_delay" + tag, "G(" + x + " <-> X " + y + ")");
        out.emplace_back("future_avoidance" + tag, "G(" + x + " -> X G !" + y + ")");
        out.emplace_back("every second place right after the first" + tag,
                         "G(X " + y + " -> " + x + ")");
        out.emplace_back("avoid the second from the first on" + tag,
                         "G(" + x + " -> G !" + y + ")");
        out.emplace_back("visit the first, avoid the second" + tag, "F " + x + " & G !" + y);
        out.emplace_back("visit the first only" + tag, "F " + x);
      }
    }
    return out;
  }

  Equal& equal_;
  std::unordered_map<std::string, std::string> memo_;
  std::vector<Formula> kept_;
};

struct Tally {
  std::size_t right = 0, total = 0;
  void add(bool ok) {
    ++total;
    right += ok ? 1 : 0;
  }
  std::string pct() const {
    if (total == 0) return "     -";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%5.1f%%",
                  100.0 * static_cast<double>(right) / static_cast<double>(total));
    return buf;
  }
};

struct PreferenceCase {
  std::string text;
  std::string expected;
  int tasks = 0;
  std::string structure;
};

std::vector<PreferenceCase> read_preferences(const std::string& path) {
  std::ifstream in(path);
  std::vector<PreferenceCase> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    PreferenceCase c;
    std::string tasks;
    std::getline(ss, tasks, '\t');
    std::getline(ss, c.structure, '\t');
    std::getline(ss, c.text, '\t');
    std::getline(ss, c.expected, '\t');
    c.tasks = std::atoi(tasks.c_str());
    if (!c.text.empty()) out.push_back(c);
  }
  return out;
}

/// Scores every row with translator `t` (any `Translator`).
bool show_confusion = false;  ///< --confusion

template <class T, class Equal>
int run_commands(T& translator, Equal& equal, const std::vector<Row>& rows, std::size_t show,
                 const char* method, const char* who = "offline (this run, no training)") {
  static_assert(tandem::nl::check_translator<T>());
  const std::vector<std::string> vocab = {"a", "b", "c", "d", "h"};
  std::map<std::string, Tally> all, valid, fold4;
  // By cell (pattern, number of propositions of the reference), with refusals: scores only.
  std::map<std::pair<std::string, std::size_t>, Tally> cells;
  std::map<std::pair<std::string, std::size_t>, std::size_t> cell_refusals;
  Tally t_all, t_valid, t_fold4, t_dedup;
  std::map<std::pair<std::uint32_t, std::uint32_t>, bool> cache;
  std::unordered_map<std::string, std::optional<Formula>> translations;
  std::unordered_map<std::string, Formula> references;
  std::set<std::pair<std::string, std::string>> distinct_pairs;
  std::size_t errors = 0, bad_refs = 0, shown = 0;
  std::map<std::string, std::size_t> error_kinds;
  // Per pattern: what the wrong answers mean (rows).
  std::map<std::string, std::map<std::string, std::size_t>> confusion;
  AnswerClassifier<Equal> classify(equal);
  const bool with_confusion = show_confusion;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& r : rows) {
    auto [tit, fresh] = translations.try_emplace(r.utterance);
    if (fresh) {
      try {
        tit->second = translator.translate({r.utterance, tandem::nl::TextKind::command, vocab});
      } catch (const tandem::nl::TranslationError& e) {
        // Counted by kind only: the benchmark's words are never printed (not a dev set).
        const std::string& why = e.reason();
        std::string kind = why.find("is not a name") != std::string::npos ? "a word in a place slot"
                           : why.find("is named") != std::string::npos    ? "no place named"
                                                                          : "other";
        if (kind == "a word in a place slot") {
          // Only whether the word before the refused one is a placeholder letter (an
          // aggregate of the grammar's behaviour; the words themselves are not kept).
          const auto cpos = why.find("(column ");
          const std::size_t col =
              cpos == std::string::npos ? 0 : std::strtoul(why.c_str() + cpos + 8, nullptr, 10);
          std::size_t last = col >= 2 ? col - 2 : 0;  // 0-based index before the word
          while (last > 0 && r.utterance[last] == ' ') --last;
          std::size_t b = last;
          while (b > 0 && std::isalpha(static_cast<unsigned char>(r.utterance[b - 1]))) --b;
          const std::string prev = col >= 2 ? r.utterance.substr(b, last - b + 1) : "";
          kind += prev.size() == 1 && std::string("abcdhABCDH").find(prev) != std::string::npos
                      ? ", after a placeholder letter"
                      : ", after another word";
          const auto q = why.find('"', 1);
          kind += q == std::string::npos ? "" : q - 1 <= 2 ? " (a word of 1-2 letters)" : "";
        }
        ++error_kinds[kind];
      } catch (const tandem::Error&) {
        ++error_kinds["other error (e.g. the model server)"];
      }
    }
    auto rit = references.find(r.reference);
    if (rit == references.end()) {
      auto parsed = tandem::ltl::try_parse_prefix(r.reference);
      if (!parsed) {
        ++bad_refs;
        continue;
      }
      rit = references.emplace(r.reference, *parsed.formula).first;
    }
    bool ok = false;
    if (tit->second) {
      const auto key = std::make_pair(tit->second->id(), rit->second.id());
      auto cit = cache.find(key);
      if (cit == cache.end()) cit = cache.emplace(key, equal(*tit->second, rit->second)).first;
      ok = cit->second;
    } else {
      ++errors;
    }
    if (with_confusion && !ok && tit->second && !r.props.empty())
      ++confusion[r.pattern + ", " +
                  std::to_string(tandem::ltl::atomic_propositions(rit->second).size()) +
                  " places"][classify(*tit->second, rit->second, r.props)];
    if (!ok && shown < show) {
      ++shown;
      std::cout << "  wrong [" << r.pattern << "] " << r.utterance << "\n    got "
                << (tit->second ? tandem::ltl::to_string(*tit->second) : std::string("(error)"))
                << "   want " << tandem::ltl::to_string(rit->second) << "\n";
    }
    all[r.pattern].add(ok);
    const auto cell =
        std::make_pair(r.pattern, tandem::ltl::atomic_propositions(rit->second).size());
    cells[cell].add(ok);
    if (!tit->second) ++cell_refusals[cell];
    t_all.add(ok);
    if (r.valid) {
      valid[r.pattern].add(ok);
      t_valid.add(ok);
    }
    if (r.type_fold == 4) {
      fold4[r.pattern].add(ok);
      t_fold4.add(ok);
    }
    if (distinct_pairs.insert({r.utterance, r.reference}).second) t_dedup.add(ok);
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "\nLang2LTL lifted, scored by " << method << "\n";
  std::cout << "rows " << rows.size() << ", distinct utterances " << translations.size()
            << ", distinct (utterance, reference) pairs " << distinct_pairs.size() << " ("
            << rows.size() - distinct_pairs.size() << " duplicate rows), refused " << errors
            << ", unreadable references " << bad_refs << ", distinct comparisons " << cache.size()
            << ", " << secs << " s\n\n";
  std::printf("%-28s %8s %8s %8s %8s\n", "pattern", "rows", "all", "valid", "fold 4");
  for (const auto& [p, t] : all)
    std::printf("%-28s %8zu %8s %8s %8s\n", p.c_str(), t.total, t.pct().c_str(),
                valid[p].pct().c_str(), fold4.count(p) ? fold4[p].pct().c_str() : "     -");
  std::printf("%-28s %8zu %8s %8s %8s\n", "overall", t_all.total, t_all.pct().c_str(),
              t_valid.pct().c_str(), t_fold4.pct().c_str());
  std::printf("%-28s %8zu %8s\n", "overall, duplicates removed", t_dedup.total,
              t_dedup.pct().c_str());
  std::printf("right: %zu of %zu rows (%.2f %%), %zu of %zu valid rows, %zu of %zu fold-4 rows\n",
              t_all.right, t_all.total,
              t_all.total
                  ? 100.0 * static_cast<double>(t_all.right) / static_cast<double>(t_all.total)
                  : 0.0,
              t_valid.right, t_valid.total, t_fold4.right, t_fold4.total);
  std::cout << "\nPublished (data README; exact-or-equivalent, Spot, infinite traces):\n"
               "  model                               utterance holdout  formula holdout  "
               "type holdout (fold 4)\n"
               "  T5-base fine-tuned                  91.8 %             59.4 %           "
               "0.09 % (0.06 %)\n"
               "  GPT-3 davinci fine-tuned            93.9 %             62.4 %           "
               "0.79 % (2.45 %)\n"
               "  GPT-4, 3 examples per cell          ~72 %              ~63 %            "
               "~29 % (~30 %)\n"
               "  "
            << who << std::string(36 - std::min<std::size_t>(35, std::strlen(who)), ' ')
            << t_valid.pct() << " (valid rows)   -                " << t_fold4.pct()
            << " (fold 4)\n";
  std::cout << "\nby cell (pattern, propositions of the reference):\n";
  std::printf("%-28s %6s %8s %8s %9s\n", "pattern", "props", "rows", "right", "refused");
  for (const auto& [c, t] : cells) {
    const double refused =
        t.total == 0 ? 0.0
                     : 100.0 * static_cast<double>(cell_refusals[c]) / static_cast<double>(t.total);
    std::printf("%-28s %6zu %8zu %8s %8.1f%%\n", c.first.c_str(), c.second, t.total,
                t.pct().c_str(), refused);
  }
  if (with_confusion)
    std::cout << "\nwrong answers by what they mean (rows; forms over the row's places):\n";
  for (const auto& [p, m] : confusion) {
    std::vector<std::pair<std::size_t, std::string>> sorted;
    for (const auto& [label, n] : m) sorted.emplace_back(n, label);
    std::sort(sorted.rbegin(), sorted.rend());
    std::cout << "  " << p << "\n";
    for (const auto& [n, label] : sorted) std::printf("    %6zu  %s\n", n, label.c_str());
  }
  if (!error_kinds.empty()) {
    std::cout << "\nrefusals by reason (distinct utterances):\n";
    for (const auto& [k, n] : error_kinds) std::cout << "  " << n << "  " << k << "\n";
  }
  return 0;
}

/// How a held-out set is printed: its aggregate only (rows right, refused and wrong), never a
/// breakdown by pattern or construction, so that no one reads its rows by accident.
inline void print_held_out(std::size_t rows, std::size_t right, std::size_t refused) {
  std::printf("  held out: %zu rows, right %zu (%.1f %%), refused %zu, wrong %zu\n", rows, right,
              rows == 0 ? 0.0 : 100.0 * static_cast<double>(right) / static_cast<double>(rows),
              refused, rows - right - refused);
}

/// Own paraphrase sets (pattern <TAB> sentence <TAB> formula): accuracy per pattern by the
/// same equivalence; `show` prints the wrong ones of a set (our own sentences, not the data).
/// A held-out set (`held_out`) prints its aggregate only (`print_held_out`).
template <class T, class Equal>
void run_paraphrases(T& translator, Equal& equal, const std::string& path, std::size_t show,
                     bool held_out = false) {
  const auto rows = tandem::testing::read_paraphrase_set(path);
  if (!rows) {
    std::cout << "\nparaphrases: no set at " << path << " (skipped)\n";
    return;
  }
  const std::vector<std::string> vocab = {"a", "b", "c", "d", "h"};
  std::map<std::string, Tally> by_pattern;
  Tally total;
  std::size_t shown = 0, refused = 0;
  for (const auto& [pattern, text, expected] : *rows) {
    auto want = tandem::ltl::try_parse(expected);
    if (!want) throw tandem::Error(path + ": unreadable formula '" + expected + "'");
    std::string got = "(refused)";
    bool ok = false;
    try {
      const Formula f = translator.translate({text, tandem::nl::TextKind::command, vocab});
      got = tandem::ltl::to_string(f);
      ok = equal(f, *want.formula);
    } catch (const tandem::nl::TranslationError& e) {
      got += ": " + e.reason();
      ++refused;
    }
    by_pattern[pattern].add(ok);
    total.add(ok);
    if (!ok && shown < show) {
      ++shown;
      std::cout << "  wrong [" << pattern << "] " << text << "\n    got " << got << "\n   want "
                << expected << "\n";
    }
  }
  std::cout << "\nOwn paraphrases (" << path << "), scored by meaning:\n";
  if (held_out) {
    print_held_out(total.total, total.right, refused);
    return;
  }
  std::printf("  %-28s %6s %8s\n", "pattern", "rows", "right");
  for (const auto& [p, t] : by_pattern)
    std::printf("  %-28s %6zu %8s\n", p.c_str(), t.total, t.pct().c_str());
  std::printf("  %-28s %6zu %8s\n", "all", total.total, total.pct().c_str());
}

template <class T>
void run_preferences(T& translator, const std::string& path, std::size_t show) {
  const auto cases = read_preferences(path);
  if (cases.empty()) {
    std::cout << "\npreferences: no evaluation set at " << path << " (skipped)\n";
    return;
  }
  std::map<int, Tally> by_tasks;
  std::map<std::string, Tally> by_structure;
  std::size_t shown = 0;
  for (const auto& c : cases) {
    std::vector<std::string> vocab = {"a", "b", "c", "d", "e"};
    bool ok = false;
    std::string got = "(error)";
    try {
      const Formula f = translator.translate({c.text, tandem::nl::TextKind::preference, vocab});
      got = tandem::ltl::to_string(f);
      auto want = tandem::ltl::try_parse(c.expected);
      ok = want && *want.formula == f;
    } catch (const tandem::Error&) {
    }
    by_tasks[c.tasks].add(ok);
    by_structure[c.structure].add(ok);
    if (!ok && shown < show) {
      ++shown;
      std::cout << "  wrong preference: " << c.text << "\n    got " << got << "   want "
                << c.expected << "\n";
    }
  }
  std::size_t structures = by_structure.size();
  std::size_t perfect = 0;
  for (const auto& [s, t] : by_structure) perfect += t.right == t.total ? 1 : 0;
  std::cout << "\nPreferences (" << path << "): " << cases.size() << " sentences, " << structures
            << " sentence structures (" << perfect
            << " all right), scored by identical conjunction of literals\n";
  std::printf("  %-22s %8s %8s   %s\n", "tasks per sentence", "rows", "right", "paper / goal");
  std::printf("  %-22s %8zu %8s   %s\n", "one", by_tasks[1].total, by_tasks[1].pct().c_str(),
              "82 % (Llama2-7b, 5 examples) / 90 %");
  std::printf("  %-22s %8zu %8s   %s\n", "two", by_tasks[2].total, by_tasks[2].pct().c_str(),
              "(figure only) / 85 %");
}

}  // namespace

/// The household sets (issue 12): household_worlds.tsv gives each world's names (the
/// vocabulary is `Vocabulary::from_names` of them, as a user's list of names gives it); a
/// set's rows are id, world, writer, sentence, gold, alt, status, construction. A row is right
/// when the answer means the gold or the accepted second reading (DFA equivalence); excluded
/// rows are not scored. Prints accuracy per construction, and the time per sentence (mean and
/// slowest, in microseconds of wall time). `show` prints the wrong rows (development sets only);
/// a held-out set (`held_out`) prints its aggregate and its time only (`print_held_out`).
template <class Equal>
void run_household(Equal& equal, const std::string& dir, const std::string& file,
                   tandem::nl::TextKind kind, std::size_t show, bool held_out = false) {
  auto cols = [](const std::string& line) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, '\t')) c.push_back(x);
    return c;
  };
  std::ifstream worlds(dir + "/household_worlds.tsv");
  std::ifstream in(dir + "/" + file);
  if (!worlds || !in) {
    std::cout << "\nhousehold: no set " << file << " in " << dir << " (skipped)\n";
    return;
  }
  std::map<std::string, std::vector<std::string>> names;
  std::string line;
  while (std::getline(worlds, line))
    if (!line.empty() && line[0] != '#') {
      const auto c = cols(line);
      if (c.size() >= 2) names[c[0]].push_back(c[1]);
    }
  std::map<std::string, tandem::nl::Vocabulary> vocab;
  for (const auto& [w, n] : names) vocab[w] = tandem::nl::Vocabulary::from_names(n);
  const tandem::nl::OfflineTranslator offline;
  std::map<std::string, Tally> by_construction;
  Tally total;
  std::size_t shown = 0, refused = 0;
  double total_us = 0, max_us = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    auto c = cols(line);
    c.resize(8);
    if (c[6].rfind("excluded", 0) == 0) continue;
    const auto gold = tandem::ltl::try_parse(c[4]);
    if (!gold) throw tandem::Error(file + ": unreadable gold '" + c[4] + "'");
    const auto alt = c[5].empty() ? tandem::ltl::try_parse("false") : tandem::ltl::try_parse(c[5]);
    bool ok = false;
    std::string got = "(refused)";
    const auto start = std::chrono::steady_clock::now();
    try {
      const Formula f = offline.translate(c[3], kind, vocab[c[1]]);
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
              .count();
      total_us += us;
      max_us = std::max(max_us, us);
      got = tandem::ltl::to_string(f);
      ok = equal(f, *gold.formula) || (!c[5].empty() && alt && equal(f, *alt.formula));
    } catch (const tandem::nl::TranslationError& e) {
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
              .count();
      total_us += us;
      max_us = std::max(max_us, us);
      got += ": " + e.reason();
      ++refused;
    }
    by_construction[c[7]].add(ok);
    total.add(ok);
    if (!ok && shown < show) {
      ++shown;
      std::cout << "  wrong [" << c[7] << "] " << c[3] << "\n    got " << got << "\n   want "
                << c[4] << "\n";
    }
  }
  std::cout << "\nHousehold " << to_string(kind) << "s (" << dir << "/" << file
            << "), scored by meaning:\n";
  if (held_out) {
    print_held_out(total.total, total.right, refused);
  } else {
    std::printf("  %-28s %6s %8s\n", "construction", "rows", "right");
    for (const auto& [p, t] : by_construction)
      std::printf("  %-28s %6zu %8s\n", p.c_str(), t.total, t.pct().c_str());
    std::printf("  %-28s %6zu %8s\n", "all", total.total, total.pct().c_str());
  }
  std::printf("  time per sentence: mean %.0f us, slowest %.0f us (goal < 1000 us)\n",
              total.total == 0 ? 0.0 : total_us / static_cast<double>(total.total), max_us);
}

int main(int argc, char** argv) {
  std::string data = std::string(TANDEM_SHARED_DATA) + "/lang2ltl/lang2ltl_lifted.csv";
  std::string prefs = std::string(TANDEM_NL_TEST_DATA) + "/preferences_eval.tsv";
  const std::string para_dev = std::string(TANDEM_NL_TEST_DATA) + "/paraphrases_dev.tsv";
  const std::string para_heldout = std::string(TANDEM_NL_TEST_DATA) + "/paraphrases_heldout.tsv";
  std::string household = TANDEM_NL_TEST_DATA;  // --household DIR: where the household sets are
  std::size_t show_dev = 0;
  std::size_t limit = 0, show = 0;
  bool brute = false;
  bool dev_only = false;  // --dev-only: no held-out set is scored (a development loop)
  std::optional<std::string> llm;
  std::string model;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "bench_translate: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--data")
      data = value();
    else if (a == "--household")
      household = value();
    else if (a == "--preferences")
      prefs = value();
    else if (a == "--limit")
      limit = std::stoul(value());
    else if (a == "--show-errors")
      show = std::stoul(value());
    else if (a == "--brute")
      brute = true;
    else if (a == "--show-dev-errors")
      show_dev = std::stoul(value());
    else if (a == "--dev-only")
      dev_only = true;
    else if (a == "--confusion")
      show_confusion = true;
    else if (a == "--llm")
      llm = value();
    else {
      std::cerr << "usage: bench_translate [--data FILE] [--limit N] [--brute] "
                   "[--show-errors N] [--show-dev-errors N] [--dev-only] [--confusion] "
                   "[--preferences FILE] "
                   "[--household DIR] "
                   "[--llm URL]\n";
      return 2;
    }
  }
  if (llm) {
#ifdef TANDEM_BENCH_LLM
    // The same scoring with an LLM behind any OpenAI-compatible server (one request per
    // distinct utterance: use --limit for a sample).
    tandem::llm_client::ClientOptions options;
    options.base_url = *llm;
    options.model = model;
    options.timeout = std::chrono::milliseconds(60'000);
    tandem::nl::LlmTranslator<tandem::llm_client::OpenAiClient> translator{
        tandem::llm_client::OpenAiClient(options)};
    try {  // one probe first: a server that is down is one clear error, not 50,000
      translator.translate({"visit a", tandem::nl::TextKind::command, {"a"}});
    } catch (const tandem::nl::TranslationError& e) {
      if (e.reason().rfind("the model server failed", 0) == 0) {
        std::cerr << "bench_translate: the model server at " << *llm
                  << " does not answer: " << e.reason() << "\n";
        return 1;
      }
    } catch (const tandem::Error& e) {
      std::cerr << "bench_translate: the model server at " << *llm
                << " does not answer: " << e.what() << "\n";
      return 1;
    }
    auto llm_rows = read_rows(data);
    if (!llm_rows) {
      std::cout << "Lang2LTL data not found at " << data << ": command benchmark skipped\n";
    } else {
      if (limit > 0 && llm_rows->size() > limit) llm_rows->resize(limit);
      DfaEquivalence eq;
      run_commands(translator, eq, *llm_rows, show, "language equivalence of minimal DFAs",
                   "LLM (this run)");
    }
    run_preferences(translator, prefs, show);
    return 0;
#else
    std::cerr << "bench_translate: --llm needs the LLM client (configure with "
                 "TANDEM_BUILD_EXAMPLES=ON so that the tandem_llm_client target exists)\n";
    return 2;
#endif
  }
  tandem::nl::OfflineTranslator offline;
  auto rows = read_rows(data);
  if (!rows) {
    std::cout << "Lang2LTL data not found at " << data << ": command benchmark skipped\n";
  } else {
    if (limit > 0 && rows->size() > limit) rows->resize(limit);
    if (brute) {
      BruteEquivalence eq;
      run_commands(offline, eq, *rows, show,
                   "the brute-force LTLf evaluator (every trace up to a length bound: "
                   "exact up to it)");
      std::cout << "longest trace length used: " << eq.max_len_used << "\n";
    } else {
      DfaEquivalence eq;
      run_commands(offline, eq, *rows, show,
                   "language equivalence of minimal DFAs (automata::to_dfa + "
                   "automata::equivalent, finite traces; exact)");
      std::cout << "cross-check (independent DFA product): " << eq.disagreements
                << " disagreements\n";
    }
  }
  {
    DfaEquivalence eq;
    run_paraphrases(offline, eq, para_dev, show_dev);
    if (!dev_only) run_paraphrases(offline, eq, para_heldout, 0, true);  // aggregate only
  }
  run_preferences(offline, prefs, show);
  {
    DfaEquivalence eq;
    using tandem::nl::TextKind;
    run_household(eq, household, "household_commands_dev.tsv", TextKind::command, show_dev);
    if (!dev_only)
      run_household(eq, household, "household_commands_heldout.tsv", TextKind::command, 0, true);
    run_household(eq, household, "household_preferences_dev.tsv", TextKind::preference, show_dev);
    if (!dev_only)
      run_household(eq, household, "household_preferences_heldout.tsv", TextKind::preference, 0,
                    true);
  }
  return 0;
}
