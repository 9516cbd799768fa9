// SPDX-License-Identifier: MIT
#pragma once
/// \file The first step of the walk from a command to its formula (`nl/grammar/reader.hpp`):
/// its words, with misspellings corrected where only one word is meant, and its lexical
/// edges (what each word or phrase can be: the vocabulary's phrases, the lexicon's words,
/// numbers), with the cost of skipping each word.

#include <algorithm>
#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/nl/detail/english_words.hpp>
#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/detail/inflect.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/actions.hpp>
#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/lexicon.hpp>
#include <tandem/nl/grammar/meaning.hpp>
#include <tandem/nl/grammar/parse_walk.hpp>
#include <tandem/nl/grammar/preference_lexicon.hpp>
#include <tandem/nl/grammar/vocabulary_index.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar {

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

/// The lexical edges of `text` (exposed for tests).
Lexed lex_command(std::string_view text, const Vocabulary& vocabulary);

// Implementation

namespace reader_detail {

/// A word of `filler_words` ("please", "just"; a hash set, `filler_word`).
inline bool is_filler(const std::string& w) { return filler_word(w); }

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
  if (household_noun(w)) return true;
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

namespace reader_detail {

/// The words and edges of `text`, its self-corrections left as said.
inline Lexed lex_command_once(std::string_view text, const Vocabulary& vocabulary) {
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
  // "rooms 2-4": a dash between two numbers is "through" (the word splitter drops it).
  {
    std::vector<std::size_t> byte_at{0};  // the byte of each code point, by 1-based column
    for (std::size_t b = 0; b < joined.size(); ++b)
      if ((static_cast<unsigned char>(joined[b]) & 0xC0U) != 0x80U) byte_at.push_back(b);
    auto digits = [](const std::string& w) {
      return !w.empty() && w.find_first_not_of("0123456789") == std::string::npos;
    };
    std::vector<detail::Word> ranged;
    for (std::size_t i = 0; i < lx.words.size(); ++i) {
      ranged.push_back(lx.words[i]);
      if (i + 1 == lx.words.size() || !digits(lx.words[i].text) || !digits(lx.words[i + 1].text))
        continue;
      for (std::size_t c = lx.words[i].column + lx.words[i].text.size();
           c < lx.words[i + 1].column && c < byte_at.size(); ++c)
        if (joined[byte_at[c]] == '-') {
          ranged.push_back({"through", c});
          break;
        }
    }
    lx.words = std::move(ranged);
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
      // A letter typed twice in a short word ("moop", "mopp"): the word it doubles.
      if (near.empty())
        for (std::size_t p = 0; p + 1 < w.text.size(); ++p)
          if (w.text[p] == w.text[p + 1]) {
            std::string once = w.text;
            once.erase(p, 1);
            if (once.size() >= 3 && known.count(once) != 0 &&
                std::find(near.begin(), near.end(), once) == near.end())
              near.push_back(once);
          }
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
    // "one of the rooms": no number (a choice the grammar does not read).
    if (w == "one" && i + 1 < n && words[i + 1].text == "of") number = -1;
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
  // "bring the book 2 desk a": "2" for "to" right before a place.
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (words[i].text != "2") continue;
    const std::size_t at = words[i + 1].text == "the" ? i + 2 : i + 1;
    const bool place = std::any_of(lx.edges.begin(), lx.edges.end(), [at](const LexEdge& x) {
      return x.from == at && x.term == static_cast<int>(Term::place);
    });
    if (place) {
      Value v;
      v.text = "to";
      edge(i, i + 1, Term::to, std::move(v));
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

/// The end of the name (a place, task or object of the vocabulary, "the" before it allowed)
/// that starts at `from`, and its kind; or `from` when none does. A task verb counts as a task.
inline std::pair<std::size_t, int> name_at(const Lexed& lx, std::size_t from) {
  std::size_t at = from < lx.words.size() && lx.words[from].text == "the" ? from + 1 : from;
  std::pair<std::size_t, int> best{from, -1};
  for (const LexEdge& e : lx.edges) {
    const auto t = static_cast<Term>(e.term);
    if (e.from != at || e.to <= best.first) continue;
    if (t == Term::place || t == Term::object || t == Term::task)
      best = {e.to, e.term};
    else if (t == Term::task_verb && at == from)
      best = {e.to, static_cast<int>(Term::task)};
  }
  return best;
}

/// A self-correction ("desk A, no, desk B", "room 1, sorry, room 2", "the hall, I mean the
/// kitchen", "mop, no, water the plants", "room 1 room 3 sorry"): the words from the name
/// taken back up to the name said in its place (the correction marker and the name taken back),
/// or an empty range when there is none. The name said in its place has the kind of the one
/// taken back (a task for a task verb).
inline std::pair<std::size_t, std::size_t> correction(const Lexed& lx) {
  static constexpr std::string_view markers[][3] = {
      {"no", "wait", ""},   {"no", "sorry", ""},   {"sorry", "i", "mean"}, {"i", "mean", ""},
      {"i", "meant", ""},   {"no", ",", ""},       {"sorry", "", ""},      {"wait", "", ""},
      {"make", "that", ""}, {"or", "rather", ""},  {"actually", "", ""},   {"oops", "", ""},
      {"hang", "on", ""},   {"correction", "", ""}};
  const auto& w = lx.words;
  const std::size_t n = w.size();
  auto marker_at = [&](std::size_t i) -> std::size_t {  // the marker's end, or i
    for (const auto& m : markers) {
      std::size_t len = 0;
      while (len < 3 && !m[len].empty() && i + len < n && w[i + len].text == m[len]) ++len;
      if (len > 0 && (len == 3 || m[len].empty())) return i + len;
    }
    return i;
  };
  auto commas = [&](std::size_t i) {
    while (i < n && (w[i].text == "," || w[i].text == "and")) ++i;
    return i;
  };
  for (std::size_t x = 0; x < n; ++x) {
    const auto [x_end, kind] = name_at(lx, x);
    if (kind < 0) continue;
    const std::size_t m = commas(x_end);
    const std::size_t m_end = marker_at(m);
    if (m_end != m) {
      // "X, no, Y", "X, sorry, not X, Y", "X and, wait, make that Y".
      std::size_t y = commas(m_end);
      while (y < n && marker_at(y) != y) y = commas(marker_at(y));
      if (y < n && w[y].text == "not") {
        const auto [not_end, not_kind] = name_at(lx, y + 1);
        if (not_kind == kind) y = commas(not_end);
      }
      const auto [y_end, y_kind] = name_at(lx, y);
      // The same name again ("then the dishes, no wait, dishes first"): the clause is said
      // anew, not the name; left as said.
      const std::size_t xs = w[x].text == "the" ? x + 1 : x, ys = w[y].text == "the" ? y + 1 : y;
      if (y_kind == kind && y_end > y && words_between(w, xs, x_end) != words_between(w, ys, y_end))
        return {x, y};
      continue;
    }
    // "X, Y, sorry": the second name, then the marker.
    const std::size_t y = commas(x_end);
    if (y >= n) continue;
    const auto [y_end, y_kind] = name_at(lx, y);
    if (y_kind != kind || kind == static_cast<int>(Term::task) || y_end == y) continue;
    std::size_t after = y_end;
    while (after < n && w[after].text == ",") ++after;
    if (after < n && marker_at(after) != after && w[after].text != "no") return {x, y};
  }
  return {0, 0};
}

}  // namespace reader_detail

/// The words and edges of `text`, each self-correction read as its correction alone ("bring
/// the cup to desk A, no, desk B": "bring the cup to desk B"); the words keep their columns.
inline Lexed lex_command(std::string_view text, const Vocabulary& vocabulary) {
  Lexed lx = reader_detail::lex_command_once(text, vocabulary);
  for (int round = 0; round < 4; ++round) {
    const auto [from, to] = reader_detail::correction(lx);
    if (from == to) break;
    std::vector<detail::Word> kept;
    std::string said;
    for (std::size_t i = 0; i < lx.words.size(); ++i) {
      if (from <= i && i < to) continue;
      kept.push_back(lx.words[i]);
      said += (said.empty() ? "" : " ") + lx.words[i].text;
    }
    Lexed again = reader_detail::lex_command_once(said, vocabulary);
    if (again.words.size() != kept.size()) break;
    for (std::size_t i = 0; i < kept.size(); ++i) again.words[i].column = kept[i].column;
    lx = std::move(again);
  }
  return lx;
}

}  // namespace tandem::nl::grammar
