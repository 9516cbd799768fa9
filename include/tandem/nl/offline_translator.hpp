// SPDX-License-Identifier: MIT
#pragma once
/// \file `OfflineTranslator`: commands and preferences to formulas with no model server.
///
/// Commands are read by the typed grammar of `nl/grammar/` (a chart parse over a table of
/// weighted rules, a typed meaning, discourse passes, one function to a formula; see
/// `nl/grammar/reader.hpp`). While the navigation constructions move onto it, a command
/// that names no task and no object of the vocabulary is read by the older construction
/// reader (`nl/detail/offline_command.hpp`), which the Lang2LTL benchmark measures; the
/// grammar reads it when that reader refuses. In a household vocabulary, where the two read
/// a place-only command differently, the grammar's reading is taken when it read every word
/// but filler, else the command is refused as read two ways. A command that names a task or
/// an object and that the grammar refuses is refused (never guessed by the older reader). Preferences over
/// a vocabulary of tasks are read by the preference grammar (`nl/grammar/preference_reader.hpp`);
/// over letters and places only by the older reader (`nl/detail/offline_preference.hpp`).
///
/// Grounding: a name of the vocabulary is recognised by its phrases (`nl::Vocabulary`: "room
/// 1", "the vacuuming of room 1", "the washing-up"); a word in a place slot that is no name
/// ("go to the garage") is refused with a `TranslationError` naming it and its column. A
/// text written as a formula ("G !room2", one arrow: "d -> eventually b"), a negative count
/// and a number too large to be a count are refused. With an empty vocabulary, words in place slots become propositions.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/detail/offline_command.hpp>
#include <tandem/nl/detail/offline_preference.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/preference_reader.hpp>
#include <tandem/nl/grammar/reader.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl {

/// What the offline translator read, with how (for explanations).
struct OfflineReading {
  ltl::Formula formula;
  /// The next reading of the grammar when it means something else ("A before B" also as
  /// `F(a & F b)`); the CLI prints it with `--explain`.
  std::optional<ltl::Formula> alternative;
  /// Which rules read which words (outermost first); empty when the construction reader or
  /// the preference reader answered.
  std::vector<grammar::RuleUse> derivation;
  /// "grammar", "constructions" (the navigation reader), "preference grammar" or
  /// "preferences" (the older preference reader, for vocabularies without tasks).
  std::string reader;
  /// What the person said they will do themselves ("I will clean them myself": the tasks
  /// of the rooms "them" names), set aside: a command is the team's task and does not say
  /// who does what; a preference does.
  std::vector<std::string> persons_part;
};

/// The embedded offline translator (a `Translator`). Stateless and thread-safe.
class OfflineTranslator {
 public:
  /// The formula for `request.text`; throws `TranslationError` (empty or too long text,
  /// nothing of the vocabulary named, a place that is not in the vocabulary).
  ltl::Formula translate(const TranslationRequest& request) const {
    return read(request.text, request.kind, request.vocabulary).formula;
  }

  ltl::Formula translate(std::string_view text, TextKind kind, const Vocabulary& vocabulary) const {
    return read(text, kind, vocabulary).formula;
  }

  /// The formula, the grammar's other reading and its derivation.
  OfflineReading read(std::string_view text, TextKind kind, const Vocabulary& vocabulary) const;
  OfflineReading read(const TranslationRequest& request) const {
    return read(request.text, request.kind, request.vocabulary);
  }

  /// A command: `F(a & F b)` for "visit a, then b".
  ltl::Formula command(std::string_view text, const Vocabulary& vocabulary) const {
    return translate(text, TextKind::command, vocabulary);
  }

  /// A preference: `!a & b` for "I'll do a, could you do b?".
  ltl::Formula preference(std::string_view text, const Vocabulary& vocabulary) const {
    return translate(text, TextKind::preference, vocabulary);
  }

 private:
  static void check_text(std::string_view text);
  static std::string named_tasks(std::string_view text, const Vocabulary& vocabulary);
  static bool plain_route(const grammar::Reading& r);
  static bool filler_only(const grammar::Reading& r);
  static bool has_kind(const Vocabulary& vocabulary, EntryKind kind);
  static std::vector<std::string> places_of(const Vocabulary& vocabulary);
  static void answered_by(OfflineReading& out, std::string_view text, std::string reader,
                          std::string_view step);
};

static_assert(check_translator<OfflineTranslator>());

// Implementation

inline void OfflineTranslator::check_text(std::string_view text) {
  if (text.size() > detail::max_offline_text_length)
    throw TranslationError(std::string(text.substr(0, 60)) + "...",
                           "the text is too long (" + std::to_string(text.size()) +
                               " characters; at most " +
                               std::to_string(detail::max_offline_text_length) + ")");
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw TranslationError(std::string(text), "the text is empty");
  // Columns count code points, as the translator's other messages do.
  auto column = [&text](std::size_t at) {
    std::size_t c = 0;
    for (std::size_t i = 0; i <= at && i < text.size(); ++i)
      if ((static_cast<unsigned char>(text[i]) & 0xC0U) != 0x80U) ++c;
    return std::to_string(c);
  };
  auto alpha = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  auto is_arrow = [&text](std::size_t i) {
    const auto at = [&text](std::size_t k) {
      return k < text.size() ? static_cast<unsigned char>(text[k]) : 0U;
    };
    return ((at(i) == '-' || at(i) == '=') && at(i + 1) == '>') ||
           (at(i) == 0xE2U && (at(i + 1) == 0x86U || at(i + 1) == 0x87U) && at(i + 2) == 0x92U);
  };
  std::size_t arrows = 0;
  for (std::size_t i = 0; i < text.size(); ++i) arrows += is_arrow(i) ? 1U : 0U;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    // One arrow ("d -> eventually b", "d → b", U+2192 and U+21D2) is an implication; a
    // chain of them ("b -> c -> d") is a route, read as words.
    const bool arrow = arrows == 1 && is_arrow(i);
    const bool formula_sign =
        arrow || (c == '!' && (alpha(next) || next == '(')) || (c == '&' && next == '&') ||
        (c == '|' && next == '|') ||
        ((c == 'G' || c == 'F' || c == 'X') && (i == 0 || !alpha(text[i - 1])) &&
         (next == '(' || next == '!' ||
          (next == ' ' && i + 2 < text.size() && (text[i + 2] == '!' || text[i + 2] == '('))));
    if (formula_sign)
      throw TranslationError(std::string(text),
                             "this looks like a formula (\"" +
                                 std::string(text.substr(i, arrow && next != '>' ? 3 : 2)) +
                                 "\" at column " + column(i) +
                                 "); the translator reads plain language: give a formula to "
                                 "ltl::parse or `tandem dfa` instead");
    if (c == '-' && std::isdigit(static_cast<unsigned char>(next)) &&
        (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]))))
      throw TranslationError(std::string(text),
                             "a count cannot be negative (\"-\" at column " + column(i) + ")");
    if (std::isdigit(static_cast<unsigned char>(c)) &&
        (i == 0 || !std::isdigit(static_cast<unsigned char>(text[i - 1])))) {
      std::size_t j = i;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      if (j - i > 4)
        throw TranslationError(std::string(text),
                               "the number " + std::string(text.substr(i, j - i)) + " (column " +
                                   column(i) + ") is too large to be a count or a name");
    }
  }
}

/// Whether the vocabulary has an entry of `kind` (without making the list of its names).
inline bool OfflineTranslator::has_kind(const Vocabulary& vocabulary, EntryKind kind) {
  return std::any_of(vocabulary.entries().begin(), vocabulary.entries().end(),
                     [kind](const VocabularyEntry& e) { return e.kind == kind; });
}

/// The names of the vocabulary's places, in its order ("every place" ranges over them).
inline std::vector<std::string> OfflineTranslator::places_of(const Vocabulary& vocabulary) {
  std::vector<std::string> out;
  for (const auto& e : vocabulary.entries())
    if (e.kind == EntryKind::place) out.push_back(e.name);
  return out;
}

/// A reading of visits alone, in sequence or in any order, with only filler skipped ("go to
/// room 1, then room 2, then room 1"): the grammar's reading of it is the older reader's
/// meaning where that reader is right, and keeps a return the older reader drops.
inline bool OfflineTranslator::filler_only(const grammar::Reading& r) {
  for (const auto& s : r.unread)
    if (s != "," && s != "but") return false;
  return true;
}

inline bool OfflineTranslator::plain_route(const grammar::Reading& r) {
  if (!filler_only(r)) return false;
  // Goals, a sequence of goals, or goals in any order (a set inside a sequence is left to the
  // older reader, which keeps the order of mention there: "visit a, b, then c").
  const grammar::Meaning& m = r.meaning;
  if (m.goal() != nullptr) return true;
  // A quantifier over places ("visit all four rooms, then the kitchen"): the older reader
  // has none and keeps the kitchen alone.
  for (const auto& u : r.derivation)
    if (u.rule == "go-quantifier" || u.rule == "go-to-quantifier") return true;
  // A visit said again ("go to the kitchen, then to the kitchen again"): the older reader
  // reads "again" as for ever.
  if (r.said_again) return true;
  // A visit while keeping out of places on the way ("go to the kitchen, but on the way do not
  // enter room 1"): the older reader keeps them out for ever.
  bool on_the_way = false;
  for (const auto& u : r.derivation)
    on_the_way = on_the_way || u.rule == "on-the-way" || u.rule == "keep-out-on-the-way" ||
                 u.rule == "on-the-way-first" || u.rule == "avoid-on-the-way" ||
                 u.rule == "avoiding";  // "without passing through K" on the way to a place
  if (on_the_way && m.is(grammar::Shape::all)) {
    std::size_t avoids = 0;
    bool plain = true;
    for (const auto& p : m.compound()->parts) {
      avoids += p.is(grammar::Shape::avoid_until) ? 1U : 0U;
      plain = plain && (p.goal() != nullptr || p.is(grammar::Shape::avoid_until) ||
                        p.is(grammar::Shape::sequence));
    }
    if (avoids == 1 && plain) return true;
  }
  const auto shape = m.compound()->shape;
  if (shape != grammar::Shape::sequence && shape != grammar::Shape::all) return false;
  for (const auto& p : m.compound()->parts)
    if (p.goal() == nullptr) return false;
  return true;
}

inline std::string OfflineTranslator::named_tasks(std::string_view text,
                                                  const Vocabulary& vocabulary) {
  const grammar::Lexed lx = grammar::lex_command(text, vocabulary);
  // The longest task phrase at each word.
  std::vector<std::size_t> end(lx.words.size(), 0);
  std::vector<const std::string*> name(lx.words.size(), nullptr);
  for (std::size_t e = 0; e < lx.edges.size(); ++e)
    if (lx.edges[e].term == static_cast<int>(grammar::Term::task) &&
        lx.edges[e].to > end[lx.edges[e].from]) {
      end[lx.edges[e].from] = lx.edges[e].to;
      name[lx.edges[e].from] = &lx.values[e].text;
    }
  // A task verb before a list of places names the verb's task at each ("mop rooms 1 and 2").
  auto edge_at = [&lx](std::size_t i, grammar::Term t) -> std::optional<std::size_t> {
    for (std::size_t e = 0; e < lx.edges.size(); ++e)
      if (lx.edges[e].from == i && lx.edges[e].term == static_cast<int>(t)) return e;
    return std::nullopt;
  };
  std::vector<std::string> listed(lx.words.size());
  for (std::size_t i = 0; i < lx.words.size(); ++i) {
    const auto verb = edge_at(i, grammar::Term::task_verb);
    if (!verb || name[i] != nullptr) continue;
    std::vector<std::string> tasks;
    std::size_t j = lx.edges[*verb].to;
    const auto plural = edge_at(j, grammar::Term::place_plural);
    if (plural) j = lx.edges[*plural].to;
    while (j < lx.words.size()) {
      const auto at_edge =
          plural ? edge_at(j, grammar::Term::number) : edge_at(j, grammar::Term::place);
      if (!at_edge) break;
      const std::string at =
          plural ? lx.values[*plural].text + std::to_string(lx.values[*at_edge].number)
                 : lx.values[*at_edge].text;
      std::string task;
      for (const auto& e : vocabulary.entries())
        if (e.kind == EntryKind::task && e.verb == lx.values[*verb].text && e.place == at)
          task = e.name;
      if (task.empty()) break;
      tasks.push_back(task);
      j = lx.edges[*at_edge].to;
      if (j < lx.words.size() && (lx.words[j].text == "and" || lx.words[j].text == ",")) ++j;
    }
    if (tasks.empty()) continue;
    if (j > 0 && (lx.words[j - 1].text == "and" || lx.words[j - 1].text == ",")) --j;
    std::string joined;
    for (const auto& t : tasks) joined += (joined.empty() ? "" : " and ") + t;
    listed[i] = joined;
    end[i] = j;
    name[i] = &listed[i];
  }
  if (std::none_of(name.begin(), name.end(), [](const std::string* n) { return n != nullptr; }))
    return std::string(text);
  std::string out;
  for (std::size_t i = 0; i < lx.words.size();) {
    out += out.empty() ? "" : " ";
    if (name[i] != nullptr) {
      out += *name[i];
      i = end[i];
    } else {
      out += lx.words[i].text;
      ++i;
    }
  }
  return out;
}

/// An older reader's answer (it has no derivation): the reader, and one step of the
/// derivation naming it over the whole text, so that `--explain` says who read the sentence.
inline void OfflineTranslator::answered_by(OfflineReading& out, std::string_view text,
                                           std::string reader, std::string_view step) {
  out.reader = std::move(reader);
  const std::vector<detail::Word> words = detail::split_words(text);
  grammar::RuleUse u;
  u.rule = step;
  u.last_word = words.empty() ? 0 : words.size() - 1;
  u.column = words.empty() ? 1 : words.front().column;
  for (const auto& w : words) u.words += (u.words.empty() ? "" : " ") + w.text;
  out.derivation.push_back(std::move(u));
}

inline OfflineReading OfflineTranslator::read(std::string_view text, TextKind kind,
                                              const Vocabulary& vocabulary) const {
  check_text(text);
  OfflineReading out;
  if (kind == TextKind::preference) {
    if (has_kind(vocabulary, EntryKind::task)) {
      // A vocabulary of tasks: the preference grammar reads who does which, or refuses and
      // names the word (a verdict on a place or an object is refused where names are
      // resolved: a preference says who does a task).
      grammar::PreferenceReadings r = grammar::read_preference(text, vocabulary);
      out.formula = r.best.formula;
      if (r.other) out.alternative = r.other->formula;
      out.derivation = std::move(r.best.derivation);
      out.reader = "preference grammar";
      return out;
    }
    // Letters and places only (the navigation benchmarks' "a", "b"): the older reader.
    out.formula = detail::translate_preference(named_tasks(text, vocabulary), vocabulary.names());
    answered_by(out, text, "preferences", "older-reader:preferences");
    return out;
  }
  auto from_grammar = [&out](grammar::CommandReadings r) {
    out.formula = r.best.formula;
    if (r.other) out.alternative = r.other->formula;
    out.derivation = std::move(r.best.derivation);
    out.persons_part = std::move(r.best.persons_part);
    out.reader = "grammar";
    return out;
  };
  if (vocabulary.empty()) {
    out.formula = detail::translate_constructions(text, {});
    answered_by(out, text, "constructions", "older-reader:constructions");
    return out;
  }
  // The command is lexed once: the grammar, the check of its refusal and the route below read
  // the same edges.
  const grammar::Lexed lx = grammar::lex_command(text, vocabulary);
  std::optional<grammar::CommandReadings> readings;
  std::optional<TranslationError> refusal;
  try {
    readings = grammar::read_command(lx, text, vocabulary);
  } catch (const grammar::FirmRefusal&) {
    throw;
  } catch (const TranslationError& e) {
    refusal = e;
  }
  if (readings && (readings->best.names_task_or_object || plain_route(readings->best)))
    return from_grammar(std::move(*readings));
  if (refusal) {
    // A task or an object named, or a verb of the vocabulary's tasks, or a verb of carrying
    // when it has objects: the grammar's refusal stands.
    const bool objects = has_kind(vocabulary, EntryKind::object);
    for (std::size_t i = 0; i < lx.edges.size(); ++i) {
      using grammar::Term;
      const auto t = static_cast<Term>(lx.edges[i].term);
      bool verb_of_task = false;
      if (t == Term::task_verb)
        for (const auto& e : vocabulary.entries())
          verb_of_task = verb_of_task || (e.kind == EntryKind::task && e.verb == lx.values[i].text);
      if (t == Term::task || t == Term::object || t == Term::general_verb || verb_of_task ||
          (objects && (t == Term::carry || t == Term::pick || t == Term::drop)))
        throw *refusal;
    }
  }
  const bool household =
      has_kind(vocabulary, EntryKind::task) || has_kind(vocabulary, EntryKind::object);
  // In a household vocabulary, a command that keeps out of a place "on the way" or returns to
  // a place is the grammar's, its reading or its refusal (the older reader reads "on the way"
  // as for ever and drops a return).
  const bool routed =
      household && std::any_of(lx.edges.begin(), lx.edges.end(), [](const grammar::LexEdge& e) {
        return e.term == static_cast<int>(grammar::Term::on_the_way) ||
               e.term == static_cast<int>(grammar::Term::go_back);
      });
  ltl::Formula older;
  try {
    if (routed && !readings) throw *refusal;
    older = routed
                ? readings->best.formula
                : detail::translate_constructions(text, vocabulary.names(), places_of(vocabulary));
  } catch (const TranslationError&) {
    if (readings && filler_only(readings->best)) return from_grammar(std::move(*readings));
    throw;
  }
  // A household vocabulary (tasks or objects) where the grammar read places only and the
  // older reader reads another formula: the grammar's reading where it is complete (only
  // filler skipped: "go to desk a before desk b", "should you end up in the hall, head to
  // room 3 afterwards"), else refused, not guessed. "Would one of you go to the kitchen,
  // please? There is nothing you need to do there." is F kitchen to the grammar (which
  // skipped "nothing") and G !kitchen to the older reader: refused.
  if (household && readings && older != readings->best.formula) {
    if (filler_only(readings->best)) return from_grammar(std::move(*readings));
    std::string skipped;
    for (const auto& w : readings->best.skipped)
      if (!grammar::reader_detail::is_filler(w) && std::any_of(w.begin(), w.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) != 0;
          }))
        skipped += (skipped.empty() ? "\"" : " ") + w;
    throw TranslationError(std::string(text),
                           "read two ways (" + ltl::to_string(readings->best.formula) + " or " +
                               ltl::to_string(older) + "): the words " + skipped +
                               "\" are not understood; say it in other words");
  }
  out.formula = older;
  answered_by(out, text, "constructions", "older-reader:constructions");
  return out;
}

}  // namespace tandem::nl
