// SPDX-License-Identifier: MIT
#pragma once
/// \file The preference grammar: who does which task, as a table of weighted rules over the
/// terminals of `grammar/preference_lexicon.hpp`, for the chart parser of `grammar/chart.hpp`.
///
/// A preference is a sequence of clauses. A clause says who does some tasks:
///
/// | clause (examples)                                              | the robots do them |
/// |----------------------------------------------------------------|--------------------|
/// | "I'll do T", "T is my job", "leave T to me", "let me do T"     | no (`!t`)          |
/// | "don't touch T", "none of you do T", "I have T covered"        | no                 |
/// | "could you do T", "T is yours", "the mopping of T is up to you"| yes (`t`)          |
/// | "I hate T", "I need help with T", "T is too much for me"       | yes                |
/// | "don't let me do T", "T is not my job", "I won't do T"         | yes                |
/// | "I'm handing T over to you", "I'm putting you in charge of T"  | yes                |
/// | "I'll let you do T", "T I leave to you"                        | yes                |
/// | "I won't let you do T", "don't let the robots do T"            | no                 |
/// | "take care of T for me", "water my plants" (an imperative)     | yes                |
/// | "let's split the mopping: rooms 1 and 3 are mine, ..."         | as each part says  |
/// | "you do A, B and C, but leave C to me" (C the exception)       | A, B yes; C no     |
///
/// Polarity comes from who does the task, never from one word: "me" in "don't let me vacuum"
/// is the person kept from it. The tasks T of a clause are a list of the vocabulary's tasks
/// ("the dishes", "mop rooms 1 and 2", "dust and vacuum the bedroom"), a reference ("it",
/// "those two", "either"), a quantifier ("all the mopping": every task of the verb; "all of
/// them", "the lot": the list named before) or nothing at all ("please don't": the tasks
/// just named). A clause may except tasks or places from its list ("all the vacuuming is
/// mine except the study"): the exceptions get the other polarity. A clause that names tasks
/// and says nothing of them (a topic: "Making the bed, dusting the bedroom: I'll do all of
/// them except ...") is resolved by the clauses after it (`grammar/preference_reader.hpp`).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/config.hpp>
#include <tandem/nl/grammar/chart.hpp>
#include <tandem/nl/grammar/preference_lexicon.hpp>

namespace tandem::nl::grammar {

/// The nonterminals of the preference grammar (numbered after the terminals).
enum class PNt : int {
  text = static_cast<int>(PTerm::count_),
  clause,
  tasks,
  item,
  places,
  numbers,
  verbs,
  sep,
  excepted,
  sentence,  ///< the root the reader parses: a text, with words before and after it skipped
};

/// What a rule builds (the action, one per kind).
enum class PAction : std::uint8_t {
  text_first,         ///< text -> clause
  text_next,          ///< text -> text [sep] clause
  pass,               ///< a unit rule: the child's value
  pass_last,          ///< the last child's value (", but": the conjunction)
  tasks_more,         ///< tasks -> tasks (and|,) item
  item_task,          ///< item -> task
  item_ref,           ///< item -> reference
  item_neither,       ///< item -> neither (a reference, the clause turned round)
  item_all,           ///< item -> everything
  item_rest,          ///< item -> rest
  item_quant,         ///< item -> quantifier task_verb | quantifier task
  item_verbal,        ///< item -> task_verb places | verbs places
  item_verb_ref,      ///< item -> task_verb reference ("feed them")
  item_place,         ///< item -> place (an exception: "except the study")
  places_more,        ///< places -> places (and|,) place
  places_rooms,       ///< places -> place_plural numbers ("rooms 1 and 2")
  numbers_more,       ///< numbers -> numbers (and|,) number
  numbers_range,      ///< numbers -> number through number
  verbs_two,          ///< verbs -> task_verb and task_verb
  clause_topic,       ///< clause -> tasks (no verdict: the clauses after say)
  clause_who,         ///< clause -> one of the patterns of who does the tasks
  clause_except,      ///< clause -> clause except tasks
  tasks_apposition,   ///< tasks -> tasks , reference ("A and B, both of them": the list again)
  item_compound,      ///< item -> a task with its verb or place said beside it, or places and a
                      ///< verb ("the car wash", "the balcony flowers", "bedroom and study dusting")
  item_quant_verb,    ///< item -> task_verb quantifier place_noun ("mop every room")
  vocative,           ///< clause -> you , clause | clause , you ("robots, the watering is yours")
  clause_likewise,    ///< clause -> likewise places ("likewise room 2": the clause before, there)
  item_gap,           ///< item -> do places (the verb of a task said beside: "you do room 3")
  item_places,        ///< item -> place_plural numbers (the same: "rooms 1 and 3 are mine")
  item_one_place,     ///< item -> place (the same: "room 1 is for you", "room 4, you mop it")
  item_other_places,  ///< item -> other_places (the same at the places not named)
  clause_split,       ///< clause -> split task_verb ("let's split the mopping": a topic)
  excepted_verb,      ///< excepted -> task_verb ("except the mopping": the tasks of the verb
                      ///< in the list excepted from)
  clause_correction,  ///< clause -> tasks correction | correction tasks ("room 2, I mean": the
                      ///< tasks replace those of the clause before)
};

/// One rule of the preference grammar.
struct PreferenceRule {
  std::string name;  ///< for the derivation and the coverage test
  PNt lhs;
  std::vector<int> rhs;
  double weight = 0;
  PAction action = PAction::pass;
  bool robot = false;       ///< clause_who: the robots do the tasks
  bool elliptic = false;    ///< clause_who: the tasks are the ones just named
  bool imperative = false;  ///< clause_who: said without a subject ("take care of T")
  bool subject_me = false;  ///< clause_who: the person is its subject ("I'll do T")
  bool elided = false;      ///< clause_who: its subject, the person, is the clause's before
                            ///< ("I'll leave A to you and do B myself")
  bool correction = false;  ///< clause_who: a bare "not T", correcting the list before it
};

namespace preference_detail {

/// The terminal of a pattern word, or nullopt.
inline std::optional<int> pattern_symbol(std::string_view w) {
  struct Name {
    std::string_view name;
    int id;
  };
  static const Name names[] = {
      {"T", static_cast<int>(PNt::tasks)},
      {"me", static_cast<int>(PTerm::me)},
      {"you", static_cast<int>(PTerm::you)},
      {"me_end", static_cast<int>(PTerm::me_end)},
      {"you_end", static_cast<int>(PTerm::you_end)},
      {"nobody", static_cast<int>(PTerm::nobody)},
      {"mine", static_cast<int>(PTerm::mine)},
      {"yours", static_cast<int>(PTerm::yours)},
      {"for_me", static_cast<int>(PTerm::for_me)},
      {"be", static_cast<int>(PTerm::be)},
      {"do", static_cast<int>(PTerm::do_)},
      {"particle", static_cast<int>(PTerm::particle)},
      {"like", static_cast<int>(PTerm::like)},
      {"dislike", static_cast<int>(PTerm::dislike)},
      {"too_hard", static_cast<int>(PTerm::too_hard)},
      {"help_with", static_cast<int>(PTerm::help_with)},
      {"neg", static_cast<int>(PTerm::neg)},
      {"let_me", static_cast<int>(PTerm::let_me)},
      {"let_you", static_cast<int>(PTerm::let_you)},
      {"leave", static_cast<int>(PTerm::leave)},
      {"to_me", static_cast<int>(PTerm::to_me)},
      {"to_you", static_cast<int>(PTerm::to_you)},
      {"alone", static_cast<int>(PTerm::alone)},
      {"keep_away", static_cast<int>(PTerm::keep_away)},
      {"touch", static_cast<int>(PTerm::touch)},
      {"hand_over", static_cast<int>(PTerm::hand_over)},
      {"in_charge", static_cast<int>(PTerm::in_charge)},
      {"put", static_cast<int>(PTerm::put)},
      {"have", static_cast<int>(PTerm::have)},
      {"covered", static_cast<int>(PTerm::covered)},
      {"done", static_cast<int>(PTerm::done)},
      {"request", static_cast<int>(PTerm::request)},
      {"verb", static_cast<int>(PTerm::task_verb)},
      {"myself", static_cast<int>(PTerm::myself)},
      {"it", static_cast<int>(PTerm::reference)},
      {"no_way", static_cast<int>(PTerm::no_way)},
  };
  for (const auto& n : names)
    if (n.name == w) return n.id;
  return std::nullopt;
}

/// A clause pattern: words of `pattern_symbol`, a trailing '?' marks an optional one.
// NOLINTNEXTLINE(clang-analyzer-optin.performance.Padding): rows read name, words, who, weight
struct Pattern {
  std::string_view name;
  std::string_view words;
  bool robot;
  double weight = 0.5;
  bool imperative = false;  ///< no subject: the clause may not follow a person's word
};

// clang-format off
/// Who does the tasks T, as patterns (the person: robot = false).
inline constexpr Pattern patterns[] = {
    // The person claims the tasks.
    {"claim: I do T", "me do? T myself?", false},
    {"claim: I want to do T", "me like do? T myself?", false},
    {"claim: I do not mind doing T", "me neg dislike do? T", false},
    {"claim: I do not need help with T", "me? neg help_with T", false},
    {"claim: T is mine", "T be? mine", false},
    {"claim: T is mine to <verb>", "T be? mine verb", false},
    {"claim: T, I do", "T me do", false},
    {"claim: T: me", "T me_end", false},
    {"claim: it is me who does T", "it be me do? T", false},
    {"refuse: it is not me who does T", "it be neg me do? T", true},
    {"hand over: it is you who do T", "it be you do? T", true},
    {"keep off: it is not you who do T", "it be neg you do? T", false},
    {"claim: leave T to me", "you? leave T? to_me", false},
    {"claim: leave T to me", "you? leave T for_me", false},
    {"claim: let me do T", "request? let_me do? T", false},
    {"claim: I have T covered", "me have T covered", false},
    {"claim: T is done", "T be done", false},
    {"claim: T is for me", "T be for_me", false},
    {"claim: I am in charge of T", "me be? in_charge T", false},
    {"claim: T to me", "T to_me", false},
    {"claim: it is my job to do T", "it be mine do? T", false},
    // The person keeps the robots from them.
    {"keep off: do not touch T", "request? neg touch T", false},
    {"keep off: do not do T", "request? neg do? T", false},
    {"keep off: you do not do T", "you neg do? T", false},
    {"keep off: you do not touch T", "you neg touch T", false},
    {"keep off: no robot does T", "nobody do? T", false},
    {"keep off: no robot touches T", "nobody touch T", false},
    {"keep off: not you", "neg you", false},
    {"keep off: no need for you to do T", "neg you do? T", false},
    {"keep off: do not you touch T", "neg you touch T", false},
    {"keep off: leave T alone", "you? leave T alone", false},
    {"keep off: keep away from T", "you? keep_away T", false},
    {"keep off: I will not let you do T", "me neg let_you do? T", false},
    {"keep off: I refuse to let you do T", "me dislike let_you do? T", false},
    {"keep off: I do not want you to do T", "me neg like you do? T", false},
    {"keep off: do not let you do T", "request? neg let_you do? T", false},
    {"keep off: I will not let you near T", "me neg let_you touch T", false},
    {"keep off: do not let you near T", "request? neg let_you touch T", false},
    // The person hands them over or asks.
    {"hand over: you do T", "you request? do? T for_me?", true},
    {"hand over: please do T", "request you? do? T for_me?", true},
    {"hand over: do T (an imperative)", "do T for_me?", true, 0.5, true},
    {"hand over: T is yours", "T be? yours", true},
    {"hand over: T is yours to <verb>", "T be? yours verb", true},
    {"hand over: T, you do", "T you request? do", true},
    {"hand over: T: you", "T you_end", true},
    {"hand over: I would like you to do T", "me like you do? T", true},
    {"hand over: I leave T to you", "me? leave T to_you", true},
    {"hand over: I leave to you T", "me? leave to_you T", true},
    {"hand over: T, I leave to you", "T me? leave to_you", true},
    {"hand over: I let you do T", "me? let_you do? T", true},
    {"hand over: I hand T over to you", "me? hand_over T particle? to_you", true},
    {"hand over: I hand T over", "me hand_over T particle", true},
    {"hand over: T, I hand over to you", "T me? hand_over particle? to_you", true},
    {"hand over: I put you in charge of T", "me? put you in_charge T", true},
    {"hand over: you are in charge of T", "you be? in_charge T", true},
    {"hand over: T to you", "T to_you", true},
    {"hand over: it is your job to do T", "it be yours do? T", true},
    // The person cannot or will not.
    {"refuse: I hate T", "me dislike do? T", true},
    {"refuse: hate T", "dislike do? T", true},
    {"refuse: T is too hard for me", "T be? too_hard", true},
    {"refuse: I do not want to do T", "me neg like do? T", true},
    {"refuse: I will not do T", "me neg do? T", true},
    {"refuse: I would rather not do T", "me like neg do? T", true},
    {"refuse: T is not mine", "T be? neg mine", true},
    {"refuse: do not let me do T", "request? neg let_me do? T", true},
    {"refuse: not me", "neg me", true, 1.0},
    {"refuse: no way am I doing T", "no_way me be? do? T", true},
    {"refuse: it is not my job to do T", "it be neg mine do? T", true},
    {"help: I need help with T", "me? help_with T", true},
    {"help: you help me with T", "you help_with T", true},
};
// clang-format on

/// An elliptic reading ("please don't", "u dont", "which i do") needs a word that says
/// what is done besides who (a bare "I" or "you" is no clause).
inline bool says_who(const std::vector<int>& rhs) {
  for (int s : rhs)
    if (s != static_cast<int>(PNt::tasks) && s != static_cast<int>(PTerm::request) &&
        s != static_cast<int>(PTerm::be) && s != static_cast<int>(PTerm::me) &&
        s != static_cast<int>(PTerm::you))
      return true;
  return false;
}

inline std::vector<PreferenceRule> build_rules() {
  std::vector<PreferenceRule> out;
  auto nt = [](PNt n) { return static_cast<int>(n); };
  auto t = [](PTerm x) { return static_cast<int>(x); };
  auto add = [&out](std::string name, PNt lhs, std::vector<int> rhs, double w, PAction a) {
    PreferenceRule r;
    r.name = std::move(name);
    r.lhs = lhs;
    r.rhs = std::move(rhs);
    r.weight = w;
    r.action = a;
    out.push_back(std::move(r));
  };
  add("text: one clause", PNt::text, {nt(PNt::clause)}, 0, PAction::text_first);
  add("text: clauses", PNt::text, {nt(PNt::text), nt(PNt::sep), nt(PNt::clause)}, 0,
      PAction::text_next);
  add("text: clauses side by side", PNt::text, {nt(PNt::text), nt(PNt::clause)}, 0.4,
      PAction::text_next);
  for (PTerm s : {PTerm::comma, PTerm::stop, PTerm::conj, PTerm::and_, PTerm::which, PTerm::rather})
    add("sep", PNt::sep, {t(s)}, 0, PAction::pass);
  add("sep: and so", PNt::sep, {t(PTerm::comma), t(PTerm::conj)}, 0, PAction::pass_last);
  add("sep: , and", PNt::sep, {t(PTerm::comma), t(PTerm::and_)}, 0, PAction::pass);
  add("sep: , which", PNt::sep, {t(PTerm::comma), t(PTerm::which)}, 0, PAction::pass);
  // Tasks.
  add("tasks: one", PNt::tasks, {nt(PNt::item)}, 0, PAction::pass);
  add("tasks: and", PNt::tasks, {nt(PNt::tasks), t(PTerm::and_), nt(PNt::item)}, 0,
      PAction::tasks_more);
  add("tasks: ,", PNt::tasks, {nt(PNt::tasks), t(PTerm::comma), nt(PNt::item)}, 0.1,
      PAction::tasks_more);
  // "don't vacuum room 3 or mop it": a choice only where a clause says no to each (checked
  // by preference_meaning.hpp).
  add("tasks: or", PNt::tasks, {nt(PNt::tasks), t(PTerm::or_), nt(PNt::item)}, 0.1,
      PAction::tasks_more);
  add("tasks: , and", PNt::tasks, {nt(PNt::tasks), t(PTerm::comma), t(PTerm::and_), nt(PNt::item)},
      0, PAction::tasks_more);
  add("tasks: A and B, both of them", PNt::tasks,
      {nt(PNt::tasks), t(PTerm::comma), t(PTerm::reference)}, 0.1, PAction::tasks_apposition);
  add("tasks: A, B and C, all", PNt::tasks, {nt(PNt::tasks), t(PTerm::comma), t(PTerm::everything)},
      0.1, PAction::tasks_apposition);
  add("item: a task", PNt::item, {t(PTerm::task)}, 0, PAction::item_task);
  add("item: a reference", PNt::item, {t(PTerm::reference)}, 0.2, PAction::item_ref);
  add("item: everything", PNt::item, {t(PTerm::everything)}, 0.2, PAction::item_all);
  add("item: the rest", PNt::item, {t(PTerm::rest)}, 0.2, PAction::item_rest);
  add("item: all the <verb>ing", PNt::item, {t(PTerm::quantifier), t(PTerm::task_verb)}, 0,
      PAction::item_quant);
  add("item: all the <verb>ing", PNt::item, {t(PTerm::everything), t(PTerm::task_verb)}, 0,
      PAction::item_quant);
  add("item: all the <task>", PNt::item, {t(PTerm::quantifier), t(PTerm::task)}, 0,
      PAction::item_quant);
  add("item: all the <task>", PNt::item, {t(PTerm::everything), t(PTerm::task)}, 0,
      PAction::item_quant);
  add("item: <verb> <places>", PNt::item, {t(PTerm::task_verb), nt(PNt::places)}, 0.1,
      PAction::item_verbal);
  add("item: <verbs> <places>", PNt::item, {nt(PNt::verbs), nt(PNt::places)}, 0.1,
      PAction::item_verbal);
  add("item: <verb> it", PNt::item, {t(PTerm::task_verb), t(PTerm::reference)}, 0.1,
      PAction::item_verb_ref);
  add("item: neither", PNt::item, {t(PTerm::neither)}, 0.2, PAction::item_neither);
  add("item: <verb> every room", PNt::item,
      {t(PTerm::task_verb), t(PTerm::quantifier), t(PTerm::place_noun)}, 0.1,
      PAction::item_quant_verb);
  add("item: <verb> every room", PNt::item,
      {t(PTerm::task_verb), t(PTerm::everything), t(PTerm::place_noun)}, 0.1,
      PAction::item_quant_verb);
  // A task with its verb or its place said beside its phrase, or places before a verb.
  add("item: <task> <verb>", PNt::item, {t(PTerm::task), t(PTerm::task_verb)}, 0.1,
      PAction::item_compound);
  add("item: <verb> <task>", PNt::item, {t(PTerm::task_verb), t(PTerm::task)}, 0.1,
      PAction::item_compound);
  add("item: <place> <task>", PNt::item, {t(PTerm::place), t(PTerm::task)}, 0.1,
      PAction::item_compound);
  add("item: <verb> <place> <task>", PNt::item,
      {t(PTerm::task_verb), t(PTerm::place), t(PTerm::task)}, 0.1, PAction::item_compound);
  add("item: <places> <verb>", PNt::item, {nt(PNt::places), t(PTerm::task_verb)}, 0.1,
      PAction::item_compound);
  add("excepted: tasks", PNt::excepted, {nt(PNt::tasks)}, 0, PAction::pass);
  add("excepted: a place", PNt::excepted, {nt(PNt::places)}, 0.2, PAction::item_place);
  add("excepted: the <verb>ing", PNt::excepted, {t(PTerm::task_verb)}, 0.2, PAction::excepted_verb);
  add("places: one", PNt::places, {t(PTerm::place)}, 0, PAction::pass);
  add("places: and", PNt::places, {nt(PNt::places), t(PTerm::and_), t(PTerm::place)}, 0,
      PAction::places_more);
  add("places: or", PNt::places, {nt(PNt::places), t(PTerm::or_), t(PTerm::place)}, 0.1,
      PAction::places_more);
  add("places: ,", PNt::places, {nt(PNt::places), t(PTerm::comma), t(PTerm::place)}, 0.1,
      PAction::places_more);
  add("places: rooms 1 and 2", PNt::places, {t(PTerm::place_plural), nt(PNt::numbers)}, 0,
      PAction::places_rooms);
  add("numbers: one", PNt::numbers, {t(PTerm::number)}, 0, PAction::pass);
  add("numbers: and", PNt::numbers, {nt(PNt::numbers), t(PTerm::and_), t(PTerm::number)}, 0,
      PAction::numbers_more);
  add("numbers: 1 through 3", PNt::numbers, {t(PTerm::number), t(PTerm::through), t(PTerm::number)},
      0, PAction::numbers_range);
  add("numbers: ,", PNt::numbers, {nt(PNt::numbers), t(PTerm::comma), t(PTerm::number)}, 0,
      PAction::numbers_more);
  add("verbs: <verb> and <verb>", PNt::verbs,
      {t(PTerm::task_verb), t(PTerm::and_), t(PTerm::task_verb)}, 0, PAction::verbs_two);
  // Clauses.
  add("topic: tasks named", PNt::clause, {nt(PNt::tasks)}, 0.6, PAction::clause_topic);
  // A bare imperative with the favour said ("mop room 3 for me"): who does it is settled as
  // for any bare imperative (preference_reader.hpp's resolve).
  add("topic: tasks for me", PNt::clause, {nt(PNt::tasks), t(PTerm::for_me)}, 0.6,
      PAction::clause_topic);
  add("topic: of tasks", PNt::clause, {t(PTerm::of), nt(PNt::tasks)}, 0.5, PAction::clause_topic);
  add("topic: there are tasks", PNt::clause, {t(PTerm::there_is), nt(PNt::tasks)}, 0.5,
      PAction::clause_topic);
  add("topic: split the <verb>ing", PNt::clause, {t(PTerm::split), t(PTerm::task_verb)}, 0.3,
      PAction::clause_split);
  add("except: all but tasks", PNt::clause, {nt(PNt::clause), t(PTerm::except), nt(PNt::excepted)},
      0.2, PAction::clause_except);
  add("except: all, but tasks", PNt::clause,
      {nt(PNt::clause), t(PTerm::comma), t(PTerm::except), nt(PNt::excepted)}, 0.2,
      PAction::clause_except);
  add("vocative: robots, <clause>", PNt::clause, {t(PTerm::you), t(PTerm::comma), nt(PNt::clause)},
      0.1, PAction::vocative);
  add("vocative: <clause>, robots", PNt::clause, {nt(PNt::clause), t(PTerm::comma), t(PTerm::you)},
      0.1, PAction::vocative);
  add("likewise: the same for <places>", PNt::clause, {t(PTerm::likewise), nt(PNt::places)}, 0.3,
      PAction::clause_likewise);
  add("item: do <places> (the verb said beside)", PNt::item, {t(PTerm::do_), nt(PNt::places)}, 0.2,
      PAction::item_gap);
  add("item: rooms <numbers> (the verb of a task said beside)", PNt::item,
      {t(PTerm::place_plural), nt(PNt::numbers)}, 0.4, PAction::item_places);
  add("item: the other rooms (the verb of a task said beside)", PNt::item, {t(PTerm::other_places)},
      0.2, PAction::item_other_places);
  add("item: <verb> the other rooms", PNt::item, {t(PTerm::task_verb), t(PTerm::other_places)}, 0.1,
      PAction::item_other_places);
  add("item: <place> (the verb of a task said beside)", PNt::item, {t(PTerm::task_place)}, 0.5,
      PAction::item_one_place);
  for (const auto& p : patterns) {
    // Expand the optional words: every subset of them.
    std::vector<std::pair<int, bool>> words;  // symbol, optional
    std::string_view rest = p.words;
    while (!rest.empty()) {
      const auto space = rest.find(' ');
      std::string_view w = rest.substr(0, space);
      rest = space == std::string_view::npos ? std::string_view{} : rest.substr(space + 1);
      const bool optional = !w.empty() && w.back() == '?';
      if (optional) w.remove_suffix(1);
      const auto s = pattern_symbol(w);
      if (!s) throw Error("preference grammar: unknown pattern word '" + std::string(w) + "'");
      words.emplace_back(*s, optional);
    }
    std::size_t optionals = 0;
    for (const auto& w : words) optionals += w.second ? 1U : 0U;
    for (std::size_t mask = 0; mask < (std::size_t{1} << optionals); ++mask) {
      std::vector<int> rhs;
      std::size_t k = 0;
      for (const auto& w : words) {
        if (w.second && ((mask >> k++) & 1U) == 0) continue;
        rhs.push_back(w.first);
      }
      if (rhs.empty()) continue;
      PreferenceRule r;
      r.name = std::string(p.name);
      r.lhs = PNt::clause;
      r.weight = p.weight;
      r.action = PAction::clause_who;
      r.robot = p.robot;
      r.imperative = p.imperative;
      const bool has_tasks = std::find(rhs.begin(), rhs.end(), nt(PNt::tasks)) != rhs.end();
      r.elliptic = !has_tasks;
      if (r.elliptic && !says_who(rhs)) continue;
      r.rhs = rhs;
      r.subject_me = rhs.front() == t(PTerm::me);
      r.correction = rhs == std::vector<int>{t(PTerm::neg), nt(PNt::tasks)};
      out.push_back(r);
      // The subject said once for two clauses ("I'll leave A to you and [I'll] do B myself"):
      // the clause without it, read only after "and" and a clause of the person
      // (preference_meaning.hpp).
      if (has_tasks && r.subject_me && !words.front().second && rhs.size() > 2) {
        PreferenceRule d = r;
        d.name = std::string(p.name) + " (its subject said before)";
        d.rhs.erase(d.rhs.begin());
        d.weight = r.weight + 0.3;
        d.elided = true;
        out.push_back(std::move(d));
      }
      // The elliptic reading: the tasks are the ones just named ("please don't", "u dont").
      if (has_tasks) {
        std::vector<int> short_rhs;
        for (int s : rhs)
          if (s != nt(PNt::tasks)) short_rhs.push_back(s);
        if (short_rhs.empty()) continue;
        PreferenceRule e = r;
        e.name = std::string(p.name) + " (the tasks just named)";
        e.weight = 1.0;
        e.elliptic = true;
        e.correction = false;
        // "which I will mop myself": a verb of the tasks in the place of them (the verb says
        // what is done, so "I" and a verb are a clause).
        e.rhs = rhs;
        std::replace(e.rhs.begin(), e.rhs.end(), nt(PNt::tasks), t(PTerm::task_verb));
        out.push_back(e);
        // (A bare "does" is no imperative of the tasks just named.)
        if (!says_who(short_rhs) || (r.imperative && short_rhs == std::vector<int>{t(PTerm::do_)}))
          continue;
        e.rhs = std::move(short_rhs);
        e.weight = 1.2;
        out.push_back(std::move(e));
      }
    }
  }
  // A self-correction: the tasks said replace those of the clause before, with its verdict
  // ("I'll vacuum room 3, room 2 I mean", "you do the trash, sorry, the laundry").
  add("correction: T, I mean", PNt::clause, {nt(PNt::tasks), t(PTerm::correction)}, 0.3,
      PAction::clause_correction);
  add("correction: I mean T", PNt::clause, {t(PTerm::correction), nt(PNt::tasks)}, 0.3,
      PAction::clause_correction);
  return out;
}

}  // namespace preference_detail

/// The rules of the preference grammar (built once; checked by `check_rules`).
inline const std::vector<PreferenceRule>& preference_rules() {
  static const std::vector<PreferenceRule> rules = preference_detail::build_rules();
  return rules;
}

/// The rules as the chart parser takes them: `preference_rules()`, in their order, and last
/// the root's one rule, `sentence -> text`. Only the root may skip words before its first
/// child and after its last, so a text of several clauses has each skipped word in one place
/// (a text that were the root could skip a word between two clauses inside itself or in the
/// text around it: the same parse twice, at the same cost, taking two of the reader's
/// `preference_parses` and doubling the chart's work). The reader takes the root's node
/// away (`preference_detail::unwrap`): a reading's text spans the sentence, as before.
inline const std::vector<ChartRule>& preference_chart_rules() {
  static const std::vector<ChartRule> rules = [] {
    std::vector<ChartRule> out;
    for (const auto& r : preference_rules())
      out.push_back({static_cast<int>(r.lhs), r.rhs, r.weight});
    out.push_back({static_cast<int>(PNt::sentence), {static_cast<int>(PNt::text)}, 0});
    check_rules(out, static_cast<int>(PTerm::count_));
    return out;
  }();
  return rules;
}

}  // namespace tandem::nl::grammar
