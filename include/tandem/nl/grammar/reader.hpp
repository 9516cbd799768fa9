// SPDX-License-Identifier: MIT
#pragma once
/// \file The walk from a command to its formula: words, lexical edges (the vocabulary's
/// phrases and the lexicon's words), the chart parse, the rules' meanings, the discourse
/// passes, the formula.
///
/// `read_command(text, vocabulary)` returns the cheapest reading and, when the next
/// cheapest parse means something else, that one too; each reading carries its
/// derivation (which rule read which words) for explanations.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/nl/detail/english_words.hpp>
#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/detail/inflect.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/discourse.hpp>
#include <tandem/nl/grammar/lexicon.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/grammar/parse_walk.hpp>
#include <tandem/nl/grammar/preference_lexicon.hpp>
#include <tandem/nl/grammar/rules.hpp>
#include <tandem/nl/grammar/vocabulary_index.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

/// One step of a derivation: a rule and the words it read (1-based columns of the text).
struct RuleUse {
  std::string_view rule;
  std::size_t first_word = 0, last_word = 0;  ///< word indices, inclusive
  std::size_t column = 0;                     ///< column of the first word
  std::string words;                          ///< the words it spans
};

/// One reading of a command.
struct Reading {
  ltl::Formula formula;
  Meaning meaning;                   ///< after the discourse passes
  std::vector<RuleUse> derivation;   ///< the rules, outermost first
  std::vector<std::string> skipped;  ///< words read as filler
  /// The skipped words that are no filler, neither as a word ("please") nor as part of a
  /// phrase that carries nothing ("I'd be grateful if you could").
  std::vector<std::string> unread;
  bool said_again = false;  ///< a goal said "again" (`mark_again`)
  double cost = 0;
  bool names_task_or_object = false;  ///< a goal is a task or an object of the vocabulary
  /// The person's own part, set aside ("I will clean them myself": the tasks of the places
  /// "them" names); the formula does not say who does what (a preference does).
  std::vector<std::string> persons_part;
};

/// The cheapest reading, and the next one when it means something else.
struct CommandReadings {
  Reading best;
  std::optional<Reading> other;
};

/// The words of a command and its lexical edges (what each word or phrase can be).
struct Lexed {
  std::vector<detail::Word> words;
  std::vector<LexEdge> edges;
  std::vector<Value> values;  ///< one per edge: the terminal's semantic value
  std::vector<double> skip;   ///< per word: the cost of skipping it
  std::vector<bool> unknown;  ///< per word: no lexicon nor vocabulary knows it
  /// Misspelt words one edit from two words or more the vocabulary uses ("mpo": "mop" and
  /// "map"): the word and those words, left as written (a refusal names them).
  std::vector<std::pair<std::size_t, std::vector<std::string>>> ambiguous;
};

/// A refusal about the sentence itself ("and" and "or" mixed, a wrong number of rooms): no
/// other reader should guess at it.
class FirmRefusal : public TranslationError {
  using TranslationError::TranslationError;
};

/// Reads `text` as a command over `vocabulary`; throws `TranslationError` (naming the word
/// and its column; a `FirmRefusal` when the sentence itself is at fault) when no reading is
/// found.
CommandReadings read_command(std::string_view text, const Vocabulary& vocabulary);

/// The lexical edges of `text` (exposed for tests).
Lexed lex_command(std::string_view text, const Vocabulary& vocabulary);

// Implementation

namespace reader_detail {

inline bool is_filler(const std::string& w) {
  static const auto fillers = [] {
    std::vector<std::string> out;
    for (auto f : detail::vocabulary::alternatives(filler_words)) out.emplace_back(f);
    return out;
  }();
  return std::find(fillers.begin(), fillers.end(), w) != fillers.end();
}

/// A word of English (WordNet's common words and their inflections, the older reader's
/// lexicon, the household nouns, number and count words): never read as a misspelling of
/// another ("bits" is not "bins", "putting" not "cutting").
inline bool is_real_word(const std::string& w) {
  if (detail::english::is_english(w)) return true;
  for (const auto& c : detail::household::count_words)
    if (c.word == w) return true;
  if (detail::command_lexicon().known_words.count(w) != 0 ||
      detail::preference_lexicon().known_words.count(w) != 0)
    return true;
  for (auto list : {detail::household::place_nouns, detail::household::object_nouns})
    for (auto n : detail::vocabulary::alternatives(list))
      if (n == w || detail::plural(n) == w) return true;
  for (auto n : detail::household::number_words)
    if (n == w) return true;
  return false;
}

/// A word the preference lexicon reads (its phrases, fillers and filler phrases): never read
/// as a misspelling, English or not ("bots", slang for the robots, is one edit from "both"),
/// so that the preference grammar, which lexes with `lex_command`, sees it as written.
inline bool never_corrected(const std::string& w) {
  static const std::set<std::string> words = [] {
    std::set<std::string> out;
    for (const auto& p : preference_words)
      for (auto& x : phrase_words(p.phrase)) out.insert(std::move(x));
    for (auto f : detail::vocabulary::alternatives(preference_fillers)) out.emplace(f);
    for (auto f : detail::vocabulary::alternatives(preference_filler_phrases))
      for (auto& x : phrase_words(f)) out.insert(std::move(x));
    return out;
  }();
  return words.count(w) != 0;
}

}  // namespace reader_detail

inline Lexed lex_command(std::string_view text, const Vocabulary& vocabulary) {
  using reader_detail::PhraseIndex;
  Lexed lx;
  // "dishes + trash": a plus sign is "and" (the word splitter drops it; "&", of the same
  // width, keeps the columns).
  std::string joined(text);
  std::replace(joined.begin(), joined.end(), '+', '&');
  lx.words = detail::split_words(joined);
  for (auto& w : lx.words)
    for (const auto& t : typos)
      if (w.text == t.typo) w.text = std::string(t.word);
  // "its", "thats" written for "it's", "that's" ("until its done").
  {
    std::vector<detail::Word> expanded;
    for (auto& w : lx.words) {
      if (w.text == "its" || w.text == "thats") {
        expanded.push_back({w.text.substr(0, w.text.size() - 1), w.column});
        expanded.push_back({"is", w.column});
      } else {
        expanded.push_back(std::move(w));
      }
    }
    lx.words = std::move(expanded);
  }
  const std::size_t n = lx.words.size();
  const reader_detail::VocabularyIndex& vx = reader_detail::vocabulary_index(vocabulary);
  const PhraseIndex& vocab = vx.phrases;
  // Misspelt words ("vaccum", "bathrom", "studdy"): a word of 4 letters or more that no
  // phrase uses, one edit from exactly one word a phrase uses, is read as that word.
  {
    const std::set<std::string>& known = vx.known;
    for (auto& w : lx.words) {
      // Real words are never "corrected" ("garage" is not "garbage", "five" not "give").
      if (w.text.size() < 4 || known.count(w.text) != 0 || reader_detail::is_filler(w.text) ||
          reader_detail::is_real_word(w.text) || reader_detail::never_corrected(w.text))
        continue;
      // A singular of a word it knows is a word ("chicken" is not "chickens").
      if (known.count(detail::plural(w.text)) != 0) continue;
      std::vector<std::string> near;
      for (const auto& k : known)
        if (k.size() >= 4 && detail::one_edit_apart(w.text, k)) near.push_back(k);
      // A noun and its plural are one word ("dishs": "dish" and "dishes"): the plural.
      if (near.size() == 2 && detail::plural(near[0]) == near[1]) near.erase(near.begin());
      if (near.size() == 2 && detail::plural(near[1]) == near[0]) near.pop_back();
      if (near.size() == 1) {
        w.text = near.front();
      } else if (near.size() > 1) {
        const auto at = static_cast<std::size_t>(&w - lx.words.data());
        lx.ambiguous.emplace_back(at, std::move(near));
      }
    }
  }
  const auto& words = lx.words;
  auto matches = [&](const std::vector<std::string>& ws, std::size_t i) {
    if (i + ws.size() > n) return false;
    for (std::size_t k = 0; k < ws.size(); ++k)
      if (words[i + k].text != ws[k]) return false;
    return true;
  };
  lx.skip.assign(n, skip_unknown);
  lx.unknown.assign(n, true);
  auto edge = [&](std::size_t from, std::size_t to, Term term, Value v) {
    lx.edges.push_back({from, to, static_cast<int>(term), 0.0});
    v.word = from;
    lx.values.push_back(std::move(v));
    for (std::size_t k = from; k < to; ++k) lx.unknown[k] = false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& w = words[i].text;
    const PhraseIndex* indexes[] = {&vocab, &reader_detail::lexicon_index()};
    for (const PhraseIndex* ix : indexes) {
      auto it = ix->by_first.find(w);
      if (it == ix->by_first.end()) continue;
      for (const auto& item : it->second) {
        if (!matches(item.words, i)) continue;
        Value v;
        v.text = item.text;
        if (item.term == Term::task || item.term == Term::place || item.term == Term::object) {
          Goal g;
          g.name = item.text;
          g.kind = item.term == Term::task     ? EntryKind::task
                   : item.term == Term::object ? EntryKind::object
                                               : EntryKind::place;
          g.word = i;
          v.meaning = Meaning(std::move(g));
          v.has_meaning = true;
        } else if (item.term == Term::pronoun || item.term == Term::quantifier) {
          if (item.term == Term::pronoun) {
            Goal g;
            g.ref = Reference::pronoun;
            g.word = i;
            g.name = item.text;
            v.meaning = Meaning(std::move(g));
            v.has_meaning = true;
          }
        }
        edge(i, i + item.words.size(), item.term, std::move(v));
      }
    }
    // Numbers: digits and number words.
    int number = -1;
    if (!w.empty() && w.size() <= 4 && w.find_first_not_of("0123456789") == std::string::npos)
      number = std::stoi(w);
    for (std::size_t k = 0; k < detail::household::number_words.size(); ++k)
      if (w == detail::household::number_words[k]) number = static_cast<int>(k);
    if (number >= 0) {
      Value v;
      v.number = number;
      v.text = w;
      edge(i, i + 1, Term::number, std::move(v));
    }
    for (const auto& c : detail::household::count_words)
      if (w == c.word) {
        Value v;
        v.number = c.count;
        v.text = w;
        edge(i, i + 1, Term::count_word, std::move(v));
      }
    if (reader_detail::is_filler(w)) {
      lx.skip[i] = skip_filler;
      lx.unknown[i] = false;
    } else if (!lx.unknown[i]) {
      lx.skip[i] = w.size() == 1 && std::string_view(",.;:!?").find(w[0]) != std::string_view::npos
                       ? 0.2
                       : skip_known;
    }
  }
  // A task said as done ("the dishes done", "the rubbish taken out"): the task, its edge
  // widened over the participle (an edge, not a rule: "done" is common).
  {
    const std::size_t edges = lx.edges.size();
    for (std::size_t e = 0; e < edges; ++e) {
      if (lx.edges[e].term != static_cast<int>(Term::task)) continue;
      const std::size_t at = lx.edges[e].to;
      if (at >= n) continue;
      const std::string& w = words[at].text;
      if (w != "done" && w != "taken" && w != "finished" && w != "sorted") continue;
      Value v = lx.values[e];
      edge(lx.edges[e].from, at + 1, Term::task, std::move(v));
    }
  }
  // "if" opening a phrase that carries nothing ("if you could pick it up") is no condition,
  // and a negation inside one ("if you don't mind", "no problem") negates nothing.
  {
    std::vector<bool> filler_at(n, false);
    std::vector<std::pair<std::size_t, std::size_t>> filler_spans;
    for (const auto& e : lx.edges)
      if (e.term == static_cast<int>(Term::filler)) {
        filler_at[e.from] = true;
        filler_spans.emplace_back(e.from, e.to);
      }
    auto inside_filler = [&filler_spans](const LexEdge& x) {
      return std::any_of(filler_spans.begin(), filler_spans.end(),
                         [&x](const auto& f) { return f.first <= x.from && x.to <= f.second; });
    };
    std::size_t kept = 0;
    for (std::size_t e = 0; e < lx.edges.size(); ++e) {
      if (lx.edges[e].term == static_cast<int>(Term::if_) &&
          (filler_at[lx.edges[e].from] || inside_filler(lx.edges[e])))
        continue;
      // "I" opening a phrase that carries nothing ("I would like the dishes done", "I need
      // two things"): no part of the person's own (a longer own phrase, "I would like to",
      // stays).
      if (lx.edges[e].term == static_cast<int>(Term::self_) &&
          std::any_of(filler_spans.begin(), filler_spans.end(), [&](const auto& f) {
            return f.first == lx.edges[e].from && f.second > lx.edges[e].to;
          }))
        continue;
      if ((lx.edges[e].term == static_cast<int>(Term::never) ||
           lx.edges[e].term == static_cast<int>(Term::not_)) &&
          inside_filler(lx.edges[e]))
        continue;
      if (kept != e) {
        lx.edges[kept] = lx.edges[e];
        lx.values[kept] = std::move(lx.values[e]);
      }
      ++kept;
    }
    lx.edges.resize(kept);
    lx.values.resize(kept);
  }
  // The words of a phrase that carries nothing ("at some point", "for me") are filler.
  for (const auto& e : lx.edges)
    if (e.term == static_cast<int>(Term::filler))
      for (std::size_t k = e.from; k < e.to; ++k) lx.skip[k] = std::min(lx.skip[k], skip_filler);
  return lx;
}

namespace reader_detail {

/// The meaning a parse tree builds (the rules' actions, bottom up).
inline Value evaluate(const ParseTree& t, const Lexed& lx, const ActionContext& cx) {
  if (t.rule < 0) return lx.values[static_cast<std::size_t>(t.edge)];
  std::vector<Value> kids;
  kids.reserve(t.kids.size());
  for (const auto& k : t.kids) kids.push_back(evaluate(k, lx, cx));
  return command_rules()[static_cast<std::size_t>(t.rule)].action(kids, cx);
}

inline void derivation(const ParseTree& t, const Lexed& lx, std::vector<RuleUse>& out) {
  // The rule table lives as long as the program: the names are views into it.
  const auto name_of = [](std::size_t k) -> std::string_view { return command_rules()[k].name; };
  derivation_walk(t, lx.words, name_of, out);
}

/// Words after which a skipped unknown word must be a name: "go to the garage".
inline bool opens_slot(const Lexed& lx, std::size_t word) {
  for (std::size_t e = 0; e < lx.edges.size(); ++e) {
    if (lx.edges[e].to != word &&
        !(lx.edges[e].to + 1 == word && word >= 1 && lx.words[word - 1].text == "the"))
      continue;
    const auto t = static_cast<Term>(lx.edges[e].term);
    if (t == Term::to || t == Term::go || t == Term::go_back || t == Term::carry ||
        t == Term::drop || t == Term::enter || t == Term::avoid || t == Term::task_verb ||
        t == Term::pick || t == Term::avoiding || t == Term::general_verb || t == Term::and_ ||
        t == Term::do_)
      return true;
  }
  return false;
}

/// The person's own part is said as one phrase: "I will" right before what they do ("I will
/// need you to mop it" is no own part: the words between are the robots' task).
inline void check_own_part(const ParseTree& t) {
  if (t.rule >= 0) {
    const std::string_view name = command_rules()[static_cast<std::size_t>(t.rule)].name;
    if (name.substr(0, 3) == "own" && name != "own-comma" && name != "own-sentence" &&
        name != "own-and" && name != "own-but" && name.substr(0, 9) != "own-first" &&
        t.kids.size() >= 2 && t.kids[1].from != t.kids[0].to)
      throw Refusal{"the words between \"I\" and what is done are not read", t.kids[0].to};
  }
  for (const auto& k : t.kids) check_own_part(k);
}

/// A place said alone ("then room 2", "then to the hall") beside a word the parse skipped
/// that is no filler ("it's been sitting on the patio", "the bedroom's a tip"): the place is
/// part of something the grammar does not read, not a visit.
inline void check_bare_places(const ParseTree& t, const Lexed& lx,
                              const std::vector<bool>& skipped) {
  if (t.rule >= 0) {
    const std::string_view name = command_rules()[static_cast<std::size_t>(t.rule)].name;
    if (name == "bare-place" || name == "to-place") {
      auto content = [&](std::size_t k) { return skipped[k] && lx.skip[k] > skip_filler; };
      auto filler = [&](std::size_t k) { return skipped[k] && lx.skip[k] <= skip_filler; };
      std::size_t before = t.from;
      while (before > 0 && filler(before - 1)) --before;
      std::size_t after = t.to;
      while (after < lx.words.size() && filler(after)) ++after;
      if (before > 0 && content(before - 1))
        throw Refusal{"an unread word before a place said alone", before - 1};
      if (after < lx.words.size() && content(after))
        throw Refusal{"an unread word after a place said alone", after};
    }
  }
  for (const auto& k : t.kids) check_bare_places(k, lx, skipped);
}

/// Whether a word of order ("after", "then", "once", "when", "before", "if") starts at `word`.
inline bool precedes_order(const Lexed& lx, std::size_t word) {
  for (const LexEdge& x : lx.edges) {
    if (x.from != word) continue;
    const auto t = static_cast<Term>(x.term);
    if (t == Term::after || t == Term::then || t == Term::once || t == Term::before ||
        t == Term::if_ || t == Term::whenever)
      return true;
  }
  return false;
}

/// A phrase that says how the tasks go together ("on the way", "until it is done", "before",
/// "in that order") whose words a parse skipped, every one: the phrase, unless a word is
/// also part of a phrase that carries nothing ("if you can"). A reading that drops such a
/// phrase means something else than the sentence, so it is refused instead.
inline std::optional<std::string> unread_marker(const Lexed& lx, std::size_t word,
                                                const std::vector<bool>& skipped) {
  std::optional<std::string> marker;
  for (std::size_t e = 0; e < lx.edges.size(); ++e) {
    const LexEdge& x = lx.edges[e];
    if (x.from > word || word >= x.to) continue;
    bool all_skipped = true;
    for (std::size_t k = x.from; k < x.to; ++k) all_skipped = all_skipped && skipped[k];
    switch (static_cast<Term>(x.term)) {
      case Term::fine:
      case Term::ever:  // emphasis of a prohibition: "not at any point", "at any time"
        // A release or an emphasis said whole and skipped drops nothing; one read in part
        // ("you can go out there again" read as a visit, "before, during or after" read as
        // "afterwards") is neither.
        if (all_skipped) return std::nullopt;
        break;
      case Term::filler:
      case Term::but:  // a connective ("..., but on the way do not enter room 1")
        return std::nullopt;
      case Term::on_the_way:
      case Term::go_back:
      case Term::until_done:
      case Term::until:
      case Term::before:
      case Term::after:
      case Term::last:
      case Term::except:
      case Term::whenever:
      case Term::if_:
      case Term::never:
      case Term::not_:
      case Term::avoid:
      case Term::avoiding:
      case Term::in_order:
      case Term::then:
      case Term::may:
      case Term::first:
      case Term::once:
      case Term::times:
      case Term::count_word:
      case Term::at_least:
      case Term::at_most:
      case Term::repeat:
        if (!marker && all_skipped) marker = words_between(lx.words, x.from, x.to);
        break;
      case Term::only:
        // "only" matters before a word of order ("only after", "only then", "only once").
        if (!marker && all_skipped && precedes_order(lx, x.to))
          marker = words_between(lx.words, x.from, x.to);
        break;
      default:
        break;
    }
  }
  return marker;
}

/// Whether the number word `word` is in a longer phrase of a pronoun skipped whole ("that
/// one": no count).
inline bool in_skipped_phrase(const Lexed& lx, std::size_t word, const std::vector<bool>& skipped) {
  for (const LexEdge& x : lx.edges) {
    if (x.term != static_cast<int>(Term::pronoun) || x.to - x.from < 2 || x.from > word ||
        word >= x.to)
      continue;
    bool all = true;
    for (std::size_t k = x.from; k < x.to; ++k) all = all && skipped[k];
    if (all) return true;
  }
  return false;
}

/// Whether `word` is in a phrase that carries nothing (`Term::filler`, of `least` words or
/// more) skipped whole.
inline bool in_skipped_filler(const Lexed& lx, std::size_t word, const std::vector<bool>& skipped,
                              std::size_t least = 1) {
  for (const LexEdge& x : lx.edges) {
    if (x.term != static_cast<int>(Term::filler) || x.from > word || word >= x.to ||
        x.to - x.from < least)
      continue;
    bool all = true;
    for (std::size_t k = x.from; k < x.to; ++k) all = all && skipped[k];
    if (all) return true;
  }
  return false;
}

/// Whether a place of the vocabulary where tasks are done is said at `word` ("the porch",
/// "room 2").
inline bool starts_place_of_tasks(const Lexed& lx, std::size_t word, const Vocabulary& v) {
  for (std::size_t e = 0; e < lx.edges.size(); ++e) {
    const LexEdge& x = lx.edges[e];
    if (x.term != static_cast<int>(Term::place) ||
        !(x.from == word ||
          (x.from == word + 1 && word < lx.words.size() && lx.words[word].text == "the")))
      continue;
    for (const auto& entry : v.entries())
      if (entry.kind == EntryKind::task && entry.place == lx.values[e].text) return true;
  }
  return false;
}

/// "then do the dishes again", "vacuum it once more": the goal said last before "again" is
/// one said before, done once more (`Goal::returns`; the discourse pass `order_returns`
/// orders what is between, as for a return to a place). Read after the parse, not by a rule:
/// the word is common and a rule of it would widen every chart.
/// Returns whether it marked one. ("once more": "once" may be read as a count of one.)
inline bool mark_again(Meaning& m, const Lexed& lx, const std::vector<bool>& skipped) {
  bool marked = false;
  for (const LexEdge& x : lx.edges) {
    if (x.term != static_cast<int>(Term::again) || !skipped[x.to - 1]) continue;
    Goal* last = nullptr;
    for_each_goal(m, [&](Goal& g) {
      if (g.word < x.from && (last == nullptr || g.word > last->word)) last = &g;
    });
    if (last != nullptr) last->returns = last->again = marked = true;
  }
  return marked;
}

inline std::string where(const Lexed& lx, std::size_t word) {
  if (word >= lx.words.size()) return "at the end";
  return "\"" + lx.words[word].text + "\" (column " + std::to_string(lx.words[word].column) + ")";
}

}  // namespace reader_detail

inline CommandReadings read_command(std::string_view text, const Vocabulary& vocabulary) {
  using namespace reader_detail;
  const Lexed lx = lex_command(text, vocabulary);
  const std::string whole(text);
  if (lx.words.size() > 150)
    throw TranslationError(whole, "the command is too long for the grammar (" +
                                      std::to_string(lx.words.size()) + " words; at most 150)");
  std::vector<ParseTree> trees;
  try {
    trees = parse_chart(command_chart_rules(), static_cast<int>(Term::count_),
                        static_cast<int>(Nt::text), lx.edges, lx.skip, 6);
  } catch (const ChartBudgetExceeded& e) {
    throw TranslationError(whole, e.what());
  }
  const ActionContext cx{vocabulary};
  std::vector<Reading> readings;
  std::optional<Refusal> first_refusal;
  for (const auto& t : trees) {
    std::vector<std::size_t> skips;
    skipped_walk(t, skips);
    try {
      check_own_part(t);
      std::vector<bool> is_skipped(lx.words.size(), false);
      for (std::size_t s : skips) is_skipped[s] = true;
      for (std::size_t s : skips) {
        if (const auto marker = unread_marker(lx, s, is_skipped))
          throw Refusal{"\"" + *marker + "\" is read by no construction here", s};
        if (lx.unknown[s] && opens_slot(lx, s))
          throw Refusal{"it is no place, task or object of the vocabulary", s};
        // A misspelt word right before a place of tasks ("swep the porch") may be the verb of
        // a task there: reading the place as a visit would guess, and so would another reader.
        if (lx.unknown[s] && !is_real_word(lx.words[s].text) &&
            starts_place_of_tasks(lx, s + 1, vocabulary))
          throw Refusal{"an unknown word before a place of tasks (a misspelt verb?)", s, true};
        // A word of a phrase that carries nothing, skipped whole ("make sure", "if that
        // makes sense"), drops nothing.
        if (in_skipped_filler(lx, s, is_skipped)) continue;
        for (std::size_t e = 0; e < lx.edges.size(); ++e) {
          const auto term = static_cast<Term>(lx.edges[e].term);
          if (lx.edges[e].from == s && term == Term::number &&
              !in_skipped_phrase(lx, s, is_skipped))
            throw Refusal{"the number is not read by any construction", s};
          // A task, place, object or task verb left unread: the reading would drop it.
          if (lx.edges[e].from <= s && s < lx.edges[e].to &&
              (term == Term::task || term == Term::place || term == Term::object ||
               term == Term::task_verb || term == Term::general_verb || term == Term::myself))
            throw Refusal{"no construction reads it here", s};
        }
      }
      check_bare_places(t, lx, is_skipped);
      Value v = evaluate(t, lx, cx);
      if (!v.has_meaning) continue;
      const bool again = mark_again(v.meaning, lx, is_skipped);
      Reading r;
      r.said_again = again;
      r.persons_part = resolve_discourse(v.meaning, vocabulary);
      r.formula = to_formula(v.meaning);
      r.meaning = std::move(v.meaning);
      derivation(t, lx, r.derivation);
      for (std::size_t s : skips) {
        r.skipped.push_back(lx.words[s].text);
        if (!is_filler(lx.words[s].text) && !in_skipped_filler(lx, s, is_skipped, 3))
          r.unread.push_back(lx.words[s].text);
      }
      r.cost = t.cost;
      for (const auto& name : r.persons_part) {
        const VocabularyEntry* e = vocabulary.find(name);
        r.names_task_or_object =
            r.names_task_or_object || (e != nullptr && e->kind != EntryKind::place);
      }
      for_each_goal(r.meaning, [&](const Goal& g) {
        const VocabularyEntry* e = vocabulary.find(g.name);
        r.names_task_or_object =
            r.names_task_or_object || (e != nullptr && e->kind != EntryKind::place);
      });
      bool seen = false;
      for (const auto& o : readings) seen = seen || o.formula == r.formula;
      if (!seen) readings.push_back(std::move(r));
      if (readings.size() == 2) break;
    } catch (const Refusal& r) {
      if (!first_refusal) first_refusal = r;
    }
  }
  if (readings.empty()) {
    // A misspelling of two words or more: the refusal names them.
    for (const auto& [word, near] : lx.ambiguous) {
      std::string words;
      for (std::size_t i = 0; i < near.size(); ++i)
        words += std::string(i == 0                 ? ""
                             : i + 1 == near.size() ? " or "
                                                    : ", ") +
                 "\"" + near[i] + "\"";
      const std::string message =
          where(lx, word) + " is one edit from " + words + ": which one is meant?";
      // A refusal about the sentence itself stays one (no other reader guesses at it).
      if (first_refusal && first_refusal->firm) throw FirmRefusal(whole, message);
      throw TranslationError(whole, message);
    }
    if (first_refusal && first_refusal->firm)
      throw FirmRefusal(whole, where(lx, first_refusal->word) + ": " + first_refusal->message);
    if (first_refusal)
      throw TranslationError(whole, where(lx, first_refusal->word) + ": " + first_refusal->message);
    // A place noun and a number that name no place: "room 7".
    for (const auto& e : lx.edges)
      if (e.term == static_cast<int>(Term::place_noun) && e.to < lx.words.size())
        for (const auto& x : lx.edges)
          if (x.from == e.to && x.term == static_cast<int>(Term::number))
            throw TranslationError(whole, where(lx, x.from) + ": \"" + lx.words[e.from].text + " " +
                                              lx.words[x.from].text +
                                              "\" is no place of the vocabulary");
    for (std::size_t i = 0; i < lx.words.size(); ++i)
      if (lx.unknown[i])
        throw TranslationError(whole, where(lx, i) +
                                          " is no word of the grammar nor a place, task or "
                                          "object of the vocabulary");
    throw TranslationError(whole, "no command could be read from these words");
  }
  CommandReadings out;
  out.best = std::move(readings.front());
  if (readings.size() > 1) out.other = std::move(readings[1]);
  return out;
}

}  // namespace tandem::nl::grammar
