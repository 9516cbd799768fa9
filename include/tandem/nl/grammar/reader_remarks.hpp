// SPDX-License-Identifier: MIT
#pragma once
/// \file What a command says that no formula of the notes says, found in its words before
/// and after the parse (`nl/grammar/reader.hpp`):
///
/// - a sentence that asks or tells instead of asking for work: a question ("Is the cup on
///   desk B?", "You never go into the hall, do you?"), a report of work done ("I already
///   watered the plants", "So you mopped room 4?"), thanks or praise for it ("Thanks for
///   doing the dishes!"), a state ("the trash is out"). Its words may name tasks; a reading
///   that takes a goal from it is refused (`remark_spans`), the sentences around it are read;
/// - a time, a length of time or a manner ("for ten minutes", "at 5 pm", "tomorrow", "every
///   morning", "in a row", "at the same time"): refused wherever it is said (`unsaid_bound`);
/// - a command that opens by following something ("Once that's done, water the plants"):
///   nothing is said before it (`follows_nothing`).
///
/// Each finding names the words (and the column of the first) it is about.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/nl/detail/english_words.hpp>
#include <tandem/nl/detail/inflect.hpp>
#include <tandem/nl/grammar/actions.hpp>
#include <tandem/nl/grammar/parse_walk.hpp>
#include <tandem/nl/grammar/reader_lex.hpp>
#include <tandem/nl/grammar/terms.hpp>

namespace tandem::nl::grammar::reader_detail {

/// A stretch of words (`from` inclusive, `to` exclusive) and why no goal may be read there.
struct RemarkSpan {
  std::size_t from = 0, to = 0;
  std::string message;
};

/// Words that open a sentence without saying anything ("oh", "ok cool", "so", "sorry").
inline bool opener(std::string_view w) {
  static constexpr std::string_view words[] = {
      ",",    "oh",    "ok",   "okay",  "so",     "hey", "um",    "uh",      "er",   "erm",
      "well", "right", "cool", "sorry", "hmm",    "ah",  "great", "alright", "yeah", "yes",
      "hi",   "hello", "and",  "but",   "anyway", "wow", "aw",    "morning", "now"};
  return std::find(std::begin(words), std::end(words), w) != std::end(words);
}

/// Whether `w` is the past tense of a verb ("mopped", "watered", "spilled", "did", "took").
inline bool past_tense(const std::string& w) {
  for (const auto& irr : detail::irregular_verbs)
    if (irr.past == w && irr.past != irr.base) return true;
  if (w.size() < 5 || w.compare(w.size() - 2, 2, "ed") != 0) return false;
  const std::string stems[] = {w.substr(0, w.size() - 2), w.substr(0, w.size() - 1),
                               w.substr(0, w.size() - 3), w.substr(0, w.size() - 3) + "y"};
  for (const auto& s : stems)
    if (s.size() >= 2 && detail::english::is_english(s) && detail::inflect_detail::past(s) == w)
      return true;
  return false;
}

/// Whether an edge of `term` spans words [from, to) exactly, or starts at `from` (`to` = 0).
inline std::optional<std::size_t> edge_at(const Lexed& lx, std::size_t from, Term term) {
  std::optional<std::size_t> end;
  for (const LexEdge& e : lx.edges)
    if (e.from == from && e.term == static_cast<int>(term) && (!end || e.to > *end)) end = e.to;
  return end;
}

/// The sentences (words between sentence ends) of `lx` that ask or tell rather than ask for
/// work (see the file comment).
inline std::vector<RemarkSpan> remark_spans(const Lexed& lx) {
  std::vector<RemarkSpan> out;
  const auto& w = lx.words;
  const std::size_t n = w.size();
  auto is_stop = [&](std::size_t i) {
    return w[i].text == "." || w[i].text == "!" || w[i].text == "?" || w[i].text == ";";
  };
  std::size_t from = 0;
  while (from < n) {
    std::size_t to = from;
    while (to < n && !is_stop(to)) ++to;
    std::size_t end = to;  // the sentence's end marks, and more of them ("??", "!!")
    bool asks = false;
    for (; end < n && is_stop(end); ++end)
      if (w[end].text == "?") asks = true;
    std::size_t i = from;
    while (i < to && opener(w[i].text)) ++i;
    auto at = [&](std::size_t k) -> std::string_view {
      return i + k < to ? std::string_view(w[i + k].text) : std::string_view();
    };
    const std::string said = i < to ? words_between(w, i, to) : std::string();
    std::string why;
    // A question: opened by an auxiliary or a question word, and asked ("?"). "Do you mind",
    // "why don't you", "is it possible to" ask for work.
    // "did u take the trash out": "did" and "does" open no request, asked or not.
    if ((asks || at(0) == "did" || at(0) == "does" || at(0) == "didn't") && i < to) {
      static constexpr std::string_view aux[] = {"is",   "are",   "was",    "were",   "has",
                                                 "have", "had",   "did",    "does",   "do",
                                                 "am",   "isn't", "aren't", "didn't", "hasn't"};
      static constexpr std::string_view wh[] = {"what",   "which", "where", "who",
                                                "whose",  "why",   "how",   "where's",
                                                "what's", "how's", "who's"};
      static constexpr std::string_view asking[] = {"mind",   "think",   "want", "fancy",
                                                    "reckon", "suppose", "wanna"};
      static constexpr std::string_view polite[] = {"possible", "ok",   "okay", "alright",
                                                    "able",     "free", "too"};
      const std::string_view first = at(0);
      const bool opens_aux = std::find(std::begin(aux), std::end(aux), first) != std::end(aux);
      const bool opens_wh = std::find(std::begin(wh), std::end(wh), first) != std::end(wh);
      bool request = false;
      // "Do not rake the leaves until ...?", "do feed the cat": "do" before no subject asks
      // for work.
      if (first == "do" && at(1) != "you" && at(1) != "we" && at(1) != "they" && at(1) != "i")
        request = true;
      if (first == "do" && at(1) == "you")
        request = std::find(std::begin(asking), std::end(asking), at(2)) != std::end(asking);
      if ((first == "is" || first == "are") && (at(1) == "it" || at(1) == "you"))
        request = std::find(std::begin(polite), std::end(polite), at(2)) != std::end(polite);
      if (first == "why" && (at(1) == "don't" || at(1) == "not")) request = true;
      if ((first == "how" || first == "what") && at(1) == "about") request = true;
      if ((opens_aux || opens_wh) && !request) why = "a question, not a request: \"" + said + "\"";
      // A tag question after a comma ("..., do you?", "..., didn't you?").
      if (why.empty() && to >= from + 3 && w[to - 3].text == ",") {
        const std::string& t = w[to - 2].text;
        const std::string& s = w[to - 1].text;
        const bool tag_aux = std::find(std::begin(aux), std::end(aux), t) != std::end(aux) ||
                             t == "don't" || t == "doesn't" || t == "haven't" || t == "wasn't" ||
                             t == "weren't";
        if (tag_aux && (s == "you" || s == "it" || s == "they" || s == "we"))
          why = "a question, not a request: \"" + said + "\"";
      }
    }
    // A report of work done by the person or the robot ("I already watered the plants",
    // "you mopped room 3 yesterday").
    if (why.empty() && (at(0) == "i" || at(0) == "you" || at(0) == "we" || at(0) == "i've" ||
                        at(0) == "you've" || at(0) == "we've")) {
      std::size_t k = 1;
      while (at(k) == "already" || at(k) == "just" || at(k) == "have" || at(k) == "also" ||
             at(k) == "all")
        ++k;
      // "I wanted to ask", "I wondered if you could": a request said in the past tense.
      static constexpr std::string_view asking_past[] = {"wanted", "wondered", "hoped",
                                                         "needed", "asked",    "meant"};
      if (past_tense(std::string(at(k))) &&
          std::find(std::begin(asking_past), std::end(asking_past), at(k)) == std::end(asking_past))
        why = "a report of what was done, not a request: \"" + said + "\"";
    }
    // Thanks or praise for work done ("thanks for doing the dishes", "great job on the
    // laundry").
    if (why.empty()) {
      const bool thanks =
          (at(0) == "thanks" || at(0) == "thx" || at(0) == "ta" ||
           (at(0) == "thank" && at(1) == "you")) &&
          (at(at(0) == "thank" ? 2 : 1) == "for" || at(at(0) == "thank" ? 2 : 1) == "4");
      const bool praise =
          (at(0) == "good" || at(0) == "great" || at(0) == "nice" || at(0) == "well") &&
          (at(1) == "job" || at(1) == "work" || at(1) == "done") &&
          (at(2) == "on" || at(2) == "with" || at(2) == "for");
      const bool praise_after_opener =
          i > from && w[i - 1].text == "great" && at(0) == "job" && (at(1) == "on");
      if (thanks || praise || praise_after_opener)
        why = "thanks for what was done, not a request: \"" + said + "\"";
    }
    // A state ("the trash is out", "room 1 is vacuumed"): a task, place or object said to be
    // so, plainly (not "needs", "must be", "is to be").
    if (why.empty() && i < to) {
      std::size_t k = i + (w[i].text == "the" ? 1 : 0);
      std::optional<std::size_t> noun;
      for (Term t : {Term::task, Term::place, Term::object})
        if (auto e = edge_at(lx, k, t); e && (!noun || *e > *noun)) noun = e;
      if (noun && *noun < to) {
        std::size_t v = *noun;
        const std::string& be = w[v].text;
        if (be == "is" || be == "are" || be == "was" || be == "were")
          ++v;
        else if ((be == "has" || be == "have") && v + 1 < to && w[v + 1].text == "been")
          v += 2;
        else
          v = to;
        if (v < to && v + 1 == to) {
          const std::string& s = w[v].text;
          if (s == "out" || s == "done" || s == "finished" || s == "complete" || s == "completed" ||
              s == "clean" || s == "sorted" || edge_at(lx, v, Term::task_verb))
            why = "a statement of how things are, not a request: \"" + said + "\"";
        }
      }
    }
    if (!why.empty()) out.push_back({i, to, std::move(why)});
    from = end;
  }
  return out;
}

/// A time, a length of time, a recurrence by the clock or a manner the notes have no formula
/// for ("for ten minutes", "within the next hour", "at 5 pm", "by 9 tonight", "tomorrow",
/// "every morning", "in a row", "at the same time", "as fast as you can"), unless it is part
/// of a phrase that carries nothing ("when you get a minute").
inline std::optional<Refusal> unsaid_bound(const Lexed& lx) {
  const auto& w = lx.words;
  const std::size_t n = w.size();
  auto in_filler = [&](std::size_t k) {
    return std::any_of(lx.edges.begin(), lx.edges.end(), [k](const LexEdge& e) {
      return e.term == static_cast<int>(Term::filler) && e.from <= k && k < e.to;
    });
  };
  auto number_at = [&](std::size_t k) {
    return std::any_of(lx.edges.begin(), lx.edges.end(), [k](const LexEdge& e) {
      return e.from == k && e.term == static_cast<int>(Term::number);
    });
  };
  auto in_place = [&](std::size_t k) {
    return std::any_of(lx.edges.begin(), lx.edges.end(), [k](const LexEdge& e) {
      return e.from <= k && k < e.to && e.term == static_cast<int>(Term::place);
    });
  };
  auto found = [&](std::size_t from, std::size_t to, const char* what) {
    return Refusal{"\"" + words_between(w, from, to) + "\" is " + what +
                       ", which no formula of the commands says",
                   from, true};
  };
  static constexpr std::string_view units[] = {
      "second", "seconds", "sec",  "secs",  "minute", "minutes", "min",    "mins",
      "hour",   "hours",   "hr",   "hrs",   "day",    "days",    "week",   "weeks",
      "month",  "months",  "year", "years", "moment", "moments", "o'clock"};
  static constexpr std::string_view amounts[] = {"a",    "an",      "few",   "couple", "several",
                                                 "next", "another", "half",  "many",   "some",
                                                 "more", "other",   "coupla"};
  static constexpr std::string_view times_of_day[] = {"tomorrow", "noon", "midnight",
                                                      "tonight",  "pm",   "am"};
  static constexpr std::string_view periods[] = {
      "morning", "evening", "night",     "day",      "week",   "afternoon", "hour",   "weekend",
      "monday",  "tuesday", "wednesday", "thursday", "friday", "saturday",  "sunday", "month"};
  static constexpr std::string_view manners[][4] = {
      {"in", "a", "row", ""},      {"at", "the", "same", "time"}, {"as", "fast", "as", ""},
      {"as", "quickly", "as", ""}, {"as", "slowly", "as", ""},    {"twice", "as", "", ""},
      {"times", "as", "", ""},     {"as", "often", "as", ""},     {"quick", "about", "it", ""},
      {"real", "slow", "", ""},    {"at", "a", "time", ""}};
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& x = w[i].text;
    for (const auto& m : manners) {
      std::size_t len = 0;
      while (len < 4 && !m[len].empty() && i + len < n && w[i + len].text == m[len]) ++len;
      if (len > 0 && (len == 4 || m[len].empty()) && !in_filler(i))
        return found(i, i + len, "a manner or an amount");
    }
    if (in_filler(i)) continue;
    const bool unit = std::find(std::begin(units), std::end(units), x) != std::end(units);
    // "a second time", "a second visit": an ordinal, not a length of time.
    const bool ordinal = (x == "second" || x == "seconds" || x == "sec") &&
                         !(i > 0 && number_at(i - 1) && w[i - 1].text != "a");
    if (unit && !ordinal && i > 0 &&
        (number_at(i - 1) ||
         std::find(std::begin(amounts), std::end(amounts), w[i - 1].text) != std::end(amounts))) {
      std::size_t from = i - 1;
      while (from > 0 &&
             (number_at(from - 1) || w[from - 1].text == "the" || w[from - 1].text == "for" ||
              w[from - 1].text == "within" || w[from - 1].text == "in" ||
              w[from - 1].text == "every" || w[from - 1].text == "after" ||
              std::find(std::begin(amounts), std::end(amounts), w[from - 1].text) !=
                  std::end(amounts)))
        --from;
      if (x != "moment" && x != "moments") return found(from, i + 1, "a length of time");
    }
    if (std::find(std::begin(times_of_day), std::end(times_of_day), x) != std::end(times_of_day)) {
      if ((x == "am" || x == "pm") && !(i > 0 && number_at(i - 1))) continue;
      const std::size_t from = i > 0 && number_at(i - 1) ? i - 1 : i;
      return found(from, i + 1, "a time");
    }
    // "at 5", "by 9": a number after "at" or "by" that names no place.
    // (Digits, or a number word before "o'clock" or "tonight": "one by one" is no time.)
    if ((x == "at" || x == "by") && i + 1 < n && number_at(i + 1) && !in_place(i + 1) &&
        (std::isdigit(static_cast<unsigned char>(w[i + 1].text[0])) != 0 ||
         (i + 2 < n && (w[i + 2].text == "o'clock" || w[i + 2].text == "tonight"))))
      return found(i, i + 2, "a time");
    if (x == "every" && i + 1 < n &&
        std::find(std::begin(periods), std::end(periods), w[i + 1].text) != std::end(periods))
      return found(i, i + 2, "a recurrence by the clock");
  }
  return std::nullopt;
}

/// A command that opens by following something said before ("Once that's done, water the
/// plants", "After that, mop room 2"): the phrase names nothing.
inline std::optional<Refusal> follows_nothing(const Lexed& lx) {
  std::size_t i = 0;
  while (i < lx.words.size() && opener(lx.words[i].text)) ++i;
  for (Term t : {Term::then, Term::afterwards}) {
    const auto end = edge_at(lx, i, t);
    if (!end) continue;
    for (std::size_t k = i; k < *end; ++k) {
      const std::string& x = lx.words[k].text;
      if (x == "that" || x == "it" || x == "this" || x == "those" || x == "them" || x == "both" ||
          x == "everything" || x == "so")
        return Refusal{
            "\"" + words_between(lx.words, i, *end) + "\" follows nothing said before it", i, true};
    }
  }
  return std::nullopt;
}

}  // namespace tandem::nl::grammar::reader_detail
