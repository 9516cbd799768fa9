// SPDX-License-Identifier: MIT
#pragma once
/// \file The command grammar: a declarative table of weighted rules, each with the
/// meaning it builds from its children's (see `nl/grammar/meaning.hpp`).
///
/// Nonterminals: `text` (the whole command), `clauses` (clauses joined by "and", commas,
/// "then", sentence ends), `clause` (one construction: an action, an order of two, a
/// condition, a prohibition), `action` (one thing to do: a task, a visit, a delivery),
/// `places` (one place or `many`: a list, "rooms 1 and 2"), `objects`, `numbers`, `quant`
/// ("all four rooms except room 2"). A task verb takes `many` only: one task at one place
/// is the vocabulary's own phrase ("vacuum room 1"), so it has one parse. A rule's
/// weight says how much less likely its reading is; the parser picks the cheapest parse.
/// The symbols, values and actions are in `nl/grammar/actions.hpp` and
/// `nl/grammar/actions_order.hpp`.

#include <utility>
#include <vector>

#include <tandem/nl/grammar/actions.hpp>
#include <tandem/nl/grammar/actions_order.hpp>
#include <tandem/nl/grammar/chart.hpp>

namespace tandem::nl::grammar {

/// The rule table.
inline const std::vector<Rule>& command_rules() {
  using T = Term;
  using N = Nt;
  namespace a = actions;
  static const std::vector<Rule> rules = {
      {"text", N::text, {N::clauses}, 0, a::pass},
      {"text-stop", N::text, {N::clauses, T::stop}, 0, a::pass},
      // Groups of clauses opened by "also" (a "then" in a group orders that group only).
      {"text-groups", N::text, {N::groups}, 0, a::pass},
      {"text-groups-stop", N::text, {N::groups, T::stop}, 0, a::pass},
      // Clauses.
      {"one-clause", N::clauses, {N::clause}, 0, a::pass},
      {"and", N::clauses, {N::clauses, T::and_, N::clause}, 0.1, a::join<Shape::all>},
      {"comma", N::clauses, {N::clauses, T::comma, N::clause}, 0.2, a::join<Shape::all>},
      {"comma-and",
       N::clauses,
       {N::clauses, T::comma, T::and_, N::clause},
       0.1,
       a::join<Shape::all>},
      {"but", N::clauses, {N::clauses, T::but, N::clause}, 0.1, a::join<Shape::all>},
      {"sentence", N::clauses, {N::clauses, T::stop, N::clause}, 0.1, a::join<Shape::all>},
      // "Do the dishes, then take the rubbish out? And keep out of room 4": a new sentence.
      {"sentence-and",
       N::clauses,
       {N::clauses, T::stop, T::and_, N::clause},
       0.1,
       a::join<Shape::all>},
      {"then", N::clauses, {N::clauses, T::then, N::clause}, 0, a::join<Shape::sequence>},
      // "A, then B. Also, C, and after that D": "also" opens a new group of clauses.
      {"also", N::groups, {N::clauses, T::also, N::clauses}, 0, a::join<Shape::all>},
      {"or", N::clauses, {N::clauses, T::or_, N::clause}, 0.3, a::join<Shape::any>},
      // A third group and more ("A. Also B. Also C").
      {"also-more", N::groups, {N::groups, T::also, N::clauses}, 0, a::join<Shape::all>},
      // "A; B afterwards": B after A, across a sentence end.
      {"sentence-afterwards",
       N::clauses,
       {N::clauses, T::stop, N::clause, T::afterwards},
       0.3,
       a::join<Shape::sequence>},
      // "...; and last of all C": C after the clauses before.
      {"and-last",
       N::clauses,
       {N::clauses, T::and_, T::last, N::clause},
       0,
       a::join<Shape::sequence>},
      {"then-group", N::clauses, {N::clauses, T::then, N::group}, 0, a::join<Shape::sequence>},
      {"comma-then-group",
       N::clauses,
       {N::clauses, T::comma, T::then, N::group},
       0,
       a::join<Shape::sequence>},
      // "and once they are all done, C": C after everything before.
      // "..., and yes, I need both done": every task said before is wanted, also the ones
      // said only as kept back ("don't do the dishes until the trash has gone out").
      {"all-wanted", N::clauses, {N::clauses, T::set_ref, T::done}, 0.1, a::all_wanted},
      // "don't do the dishes until the rubbish is out, and do them eventually", "..., but do
      // do them", "..., then get it done": the task kept back is wanted too.
      {"kept-back-and",
       N::clauses,
       {N::clauses, T::and_, T::do_, T::pronoun},
       0.1,
       a::kept_back_wanted},
      {"kept-back-but",
       N::clauses,
       {N::clauses, T::but, T::do_, T::pronoun},
       0.1,
       a::kept_back_wanted},
      {"kept-back-then",
       N::clauses,
       {N::clauses, T::then, T::do_, T::pronoun},
       0.1,
       a::kept_back_wanted},
      // "...; do them in any order": the tasks said before (or the one kept back), again.
      {"restated", N::clauses, {N::clauses, T::stop, T::do_, T::pronoun}, 0.1, a::restated},
      {"kept-back-get-done",
       N::clauses,
       {N::clauses, T::then, T::be, T::pronoun, T::done},
       0.1,
       a::kept_back_wanted},
      // "A, and then, only once that is done, B": B not before A.
      {"then-only-then",
       N::clauses,
       {N::clauses, T::then, T::only, T::then, N::clause},
       0,
       a::wrap<Shape::order>},
      // "..., and then, only once both of those are done, C": C not before any of them.
      {"only-once-all-done",
       N::clauses,
       {N::clauses, T::then, T::only, T::once, T::set_ref, T::be, T::done, N::clause},
       0,
       a::wrap<Shape::order>},
      {"then-once-all-done",
       N::clauses,
       {N::clauses, T::then, T::once, T::set_ref, T::be, T::done, N::clause},
       0,
       a::join<Shape::sequence>},
      {"once-all-done",
       N::clauses,
       {N::clauses, T::once, T::set_ref, T::done, N::clause},
       0,
       a::join<Shape::sequence>},
      {"once-all-are-done",
       N::clauses,
       {N::clauses, T::once, T::set_ref, T::be, T::done, N::clause},
       0,
       a::join<Shape::sequence>},
      {"after-all-are-done",
       N::clauses,
       {N::clauses, T::after, T::set_ref, T::be, T::done, N::clause},
       0,
       a::join<Shape::sequence>},
      // "..., and room 2 afterwards": the clause after the ones before.
      // "A first, and then B afterwards": the same order said twice.
      {"then-afterwards",
       N::clauses,
       {N::clauses, T::then, N::clause, T::afterwards},
       0.1,
       a::join<Shape::sequence>},
      // "..., and B only after that": B not before the clauses said before it.
      {"only-after-that",
       N::clauses,
       {N::clauses, T::and_, N::action, T::only, T::then},
       0,
       a::wrap<Shape::order>},
      {"and-afterwards",
       N::clauses,
       {N::clauses, T::and_, N::clause, T::afterwards},
       0.3,
       a::join<Shape::sequence>},
      {"comma-afterwards",
       N::clauses,
       {N::clauses, T::comma, N::clause, T::afterwards},
       0.3,
       a::join<Shape::sequence>},
      {"then-last",
       N::clauses,
       {N::clauses, T::then, T::last, N::clause},
       0,
       a::join<Shape::sequence>},
      {"then-then",
       N::clauses,
       {N::clauses, T::then, T::then, N::clause},
       0,
       a::join<Shape::sequence>},
      {"until-done", N::clauses, {N::clauses, N::keep_out, T::until_done}, 0, a::on_the_way},
      {"until-done-first", N::clauses, {N::clauses, T::until_done, N::keep_out}, 0, a::on_the_way},
      {"keep-out-on-the-way",
       N::clauses,
       {N::clauses, N::keep_out, T::on_the_way},
       0,
       a::on_the_way},
      {"on-the-way-first", N::clauses, {N::clauses, T::on_the_way, N::keep_out}, 0, a::on_the_way},
      {"keep-out", N::keep_out, {T::avoid, N::places}, 0, a::pass},
      {"keep-out-do", N::keep_out, {T::never, N::action}, 0.1, a::pass},
      // "after that, room 4 is fine again": the end of a keep-out said before.
      {"release", N::clauses, {N::clauses, T::then, N::places, T::fine}, 0, a::release},
      {"release-it", N::clauses, {N::clauses, T::then, T::pronoun, T::fine}, 0, a::release},
      {"release-then", N::clauses, {N::clauses, T::then, T::fine}, 0, a::release},
      {"release-once",
       N::clause,
       {T::once, N::action, T::comma, N::places, T::fine},
       0,
       a::released},
      {"release-once-it", N::clause, {T::once, N::action, T::fine}, 0, a::released},
      // "On your way to the hall, don't go through room 3": the keep-out ends at the place.
      {"on-the-way-to",
       N::clause,
       {T::on_the_way, T::to, N::places, T::comma, N::keep_out},
       0,
       a::on_the_way_to},
      {"keep-out-enter", N::keep_out, {T::never, T::enter, N::places}, 0, a::pass},
      {"keep-out-go", N::keep_out, {T::never, T::go, N::places}, 0, a::pass},
      {"keep-out-go-to", N::keep_out, {T::never, T::go, T::to, N::places}, 0, a::pass},
      // "until the dishes are done, you not go to the hall" (said without "do").
      {"keep-out-not-go", N::keep_out, {T::not_, T::go, N::places}, 0.1, a::pass},
      {"in-order", N::clauses, {N::clauses, T::in_order}, 0, a::in_order},
      {"in-order-first", N::text, {T::in_order, N::clauses}, 0, a::in_order},
      {"any-order", N::clauses, {N::clauses, T::any_order}, 0, a::any_order},
      {"group-two", N::group, {N::clause, T::and_, N::clause}, 0.05, a::join<Shape::all>},
      {"group-more", N::group, {N::group, T::and_, N::clause}, 0.05, a::join<Shape::all>},
      {"on-the-way",
       N::clauses,
       {N::clauses, T::avoiding, N::places, T::on_the_way},
       0,
       a::on_the_way},
      {"avoiding", N::clauses, {N::clauses, T::avoiding, N::places}, 0.1, a::avoiding},
      {"comma-then",
       N::clauses,
       {N::clauses, T::comma, T::then, N::clause},
       0,
       a::join<Shape::sequence>},
      {"sentence-then",
       N::clauses,
       {N::clauses, T::stop, T::then, N::clause},
       0,
       a::join<Shape::sequence>},
      // Clauses: one construction each.
      {"do", N::clause, {N::action}, 0, a::pass},
      // What follows a trigger ("if you go into the hall, water the plants afterwards").
      {"response", N::response, {N::clause}, 0, a::pass},
      {"response-afterwards", N::response, {N::clause, T::afterwards}, 0, a::pass},
      // "..., room 2 must subsequently be vacuumed", "..., it must then be taken to desk B".
      {"response-passive-then",
       N::response,
       {T::place, T::then, T::be, T::task_verb},
       0.1,
       a::passive_then},
      {"response-delivered-then",
       N::response,
       {T::pronoun, T::then, T::be, T::carry, T::to, N::places},
       0.1,
       a::deliver},
      {"before", N::clause, {N::action, T::before, N::action}, 0.1, a::wrap<Shape::order>},
      {"before-then", N::clause, {N::action, T::before, N::action}, 0.4, a::join<Shape::sequence>},
      {"after",
       N::clause,
       {N::action, T::after, N::action},
       0.1,
       a::join_reversed<Shape::sequence>},
      // An action and what it must wait for ("mop room 1 only after vacuuming it", "water the
      // plants, but not until you have done the dishes"): the action not before the other.
      {"not-before-tail", N::clause, {N::action, N::not_before}, 0, a::join_reversed<Shape::order>},
      {"only-after", N::not_before, {T::only, T::after, N::action}, 0, a::pass},
      // "wash the car, but only after you have swept the driveway", "iron the shirts, but not
      // until you have fed the cat": the first not before the second.
      {"only-once", N::not_before, {T::only, T::once, N::action}, 0, a::pass},
      {"only-once-both", N::not_before, {T::only, T::once, T::quantifier, N::group}, 0, a::pass},
      // "..., but only after both the dishes and the laundry are done": not before either.
      {"only-after-both", N::not_before, {T::only, T::after, T::quantifier, N::group}, 0, a::pass},
      {"but-only-after-both",
       N::not_before,
       {T::but, T::only, T::after, T::quantifier, N::group},
       0,
       a::pass},
      {"not-before-after", N::not_before, {T::not_, T::before, N::action}, 0.1, a::pass},
      {"but-only-after", N::not_before, {T::but, T::only, T::after, N::action}, 0, a::pass},
      {"but-not-until", N::not_before, {T::but, T::not_, T::until, N::action}, 0, a::pass},
      {"but-not-before", N::not_before, {T::but, T::not_, T::before, N::action}, 0, a::pass},
      {"not-until-after", N::not_before, {T::not_, T::until, N::action}, 0.1, a::pass},
      // "not the dusting before the vacuuming": the first kept until the second is done.
      {"not-x-before",
       N::clause,
       {T::not_, N::action, T::before, N::action},
       0,
       a::wrap<Shape::avoid_until>},
      {"after-first", N::clause, {T::after, N::action, N::response}, 0.1, a::join<Shape::sequence>},
      {"once-first", N::clause, {T::once, N::action, N::response}, 0.1, a::join<Shape::sequence>},
      {"if", N::clause, {T::if_, N::action, N::response}, 0.1, a::wrap<Shape::reaction>},
      {"if-once", N::clause, {T::if_, N::action, N::response}, 0.4, a::wrap<Shape::condition>},
      {"whenever", N::clause, {T::whenever, N::action, N::response}, 0.1, a::wrap<Shape::reaction>},
      // "if you go into the hall, then water the plants": the same reaction.
      {"if-then",
       N::clause,
       {T::if_, N::action, T::then, N::response},
       0.1,
       a::wrap<Shape::reaction>},
      {"whenever-then",
       N::clause,
       {T::whenever, N::action, T::then, N::response},
       0.1,
       a::wrap<Shape::reaction>},
      {"avoid", N::clause, {T::avoid, N::places}, 0, a::wrap<Shape::avoid>},
      {"never-enter", N::clause, {T::never, T::enter, N::places}, 0, a::wrap<Shape::avoid>},
      {"never-do", N::clause, {T::never, N::action}, 0.1, a::wrap<Shape::avoid>},
      {"avoid-until",
       N::clause,
       {T::avoid, N::places, T::until, N::action},
       0,
       a::wrap<Shape::avoid_until>},
      {"avoid-on-the-way",
       N::clause,
       {T::avoid, N::places, T::on_the_way, T::to, N::places},
       0,
       a::wrap<Shape::avoid_until>},
      {"keep-out-until",
       N::clause,
       {T::never, T::enter, N::places, T::until, N::action},
       0,
       a::wrap<Shape::avoid_until>},
      // An action done last (one rule for every way of saying it: a tail that starts with
      // "last" is looked for only where "last" is said).
      {"last", N::clause, {N::action, N::last_tail}, 0, a::last_of},
      {"last-word", N::last_tail, {T::last}, 0.1, a::pass},
      // "do the dishes last, after both of those": after the goals "those" names.
      {"last-after", N::last_tail, {T::last, T::then}, 0.1, a::those},
      // "do the dishes last, once all of those are finished": the same.
      {"last-once-all-done",
       N::last_tail,
       {T::last, T::comma, T::once, T::set_ref, T::be, T::done},
       0,
       a::those},
      // "take the rubbish out last of all, after the laundry and the dishes".
      {"last-prior", N::last_tail, {T::last, N::prior}, 0.1, a::pass},
      {"last-comma-prior", N::last_tail, {T::last, T::comma, N::prior}, 0.1, a::pass},
      {"prior", N::prior, {T::after, N::action}, 0, a::pass},
      {"prior-group", N::prior, {T::after, N::group}, 0, a::pass},
      // "last, after the dishes and after mopping room 4": after each.
      {"prior-and-after",
       N::prior,
       {N::prior, T::and_, T::after, N::action},
       0,
       a::join<Shape::all>},
      // "last of all, go to desk B", "finish by mopping room 1", "finish in the hall, after
      // mopping room 3 and doing the laundry": the action done last.
      {"last-first", N::clause, {T::last, N::action}, 0.25, a::wrap<Shape::last>},
      {"last-first-comma", N::clause, {T::last, T::comma, N::action}, 0.25, a::wrap<Shape::last>},
      {"last-first-prior",
       N::clause,
       {T::last, N::action, T::comma, N::prior},
       0.25,
       a::last_first_prior},
      // "only do the dishes after the rubbish has gone out": the first not before the second.
      {"only-first-after",
       N::clause,
       {T::only, N::action, T::after, N::action},
       0,
       a::join_reversed<Shape::order>},
      {"only-first-once",
       N::clause,
       {T::only, N::action, T::once, N::action},
       0,
       a::join_reversed<Shape::order>},
      // "before you do the ironing, make the bed": the second before the first.
      {"before-first",
       N::clause,
       {T::before, N::action, T::comma, N::action},
       0.1,
       a::join_reversed<Shape::order>},
      // "until the shirts are ironed, don't set foot in the lounge".
      {"until-first", N::clause, {T::until, N::action, T::comma, N::keep_out}, 0, a::on_the_way_to},
      // "no mowing till the leaves are raked".
      {"no-until",
       N::clause,
       {T::not_, N::action, T::until, N::action},
       0.1,
       a::wrap<Shape::avoid_until>},
      // "room 3 is off limits".
      {"off-limits", N::clause, {T::place, T::be, T::off_limits}, 0, a::wrap<Shape::avoid>},
      {"off-limits-many", N::clause, {N::many, T::be, T::off_limits}, 0, a::wrap<Shape::avoid>},
      // "the kitchen is off limits until the trash has gone out", "until the plants are
      // watered, room 4 is off limits": kept out until then.
      {"off-limits-until",
       N::clause,
       {T::place, T::be, T::off_limits, T::until, N::action},
       0,
       a::wrap<Shape::avoid_until>},
      {"until-off-limits",
       N::clause,
       {T::until, N::action, T::comma, T::place, T::be, T::off_limits},
       0,
       a::on_the_way_to},
      // "wait until the laundry is finished before you water the plants": B not before A.
      {"until-before",
       N::clause,
       {T::until, N::action, T::before, N::action},
       0.1,
       a::wrap<Shape::order>},
      {"likewise", N::clause, {T::same, N::places}, 0, a::wrap<Shape::likewise>},
      {"likewise-objects", N::clause, {T::same, N::objects}, 0, a::wrap<Shape::likewise>},
      {"first", N::clause, {T::first, N::action}, 0.1, a::wrap<Shape::first>},
      {"first-comma", N::clause, {T::first, T::comma, N::action}, 0.1, a::wrap<Shape::first>},
      {"first-after", N::clause, {N::action, T::first}, 0.1, a::wrap<Shape::first>},
      // "start off by vacuuming the bedroom, that has to be the first thing".
      {"first-twice", N::clause, {T::first, N::action, T::first}, 0.1, a::wrap<Shape::first>},
      // "A and only then B": B not before A, as "A before B".
      {"only-then", N::clause, {N::action, T::only, T::then, N::action}, 0, a::wrap<Shape::order>},
      {"and-only-then",
       N::clause,
       {N::action, T::and_, T::only, T::then, N::action},
       0,
       a::wrap<Shape::order>},
      {"not-before",
       N::clause,
       {T::never, N::action, T::before, N::action},
       0,
       a::wrap<Shape::avoid_until>},
      {"count", N::clause, {N::action, N::count}, 0, a::count},
      {"count-word", N::count, {T::count_word}, 0, a::count_value},
      {"count-times", N::count, {T::number, T::times}, 0, a::count_value},
      {"count-at-least", N::count, {T::at_least, N::count}, 0, a::count_value},
      {"count-or-more", N::count, {T::number, T::at_least, T::times}, 0, a::count_value},
      {"repeat", N::clause, {N::action, T::repeat}, 0, a::wrap<Shape::repeat>},
      // "for each room, vacuum it, then mop it": the clauses for every place, "it" bound.
      {"for-each", N::clause, {N::quant, T::comma, N::clauses}, 0.1, a::for_each},
      {"in-each", N::clause, {T::to, N::quant, T::comma, N::clauses}, 0.1, a::for_each},
      {"not-until",
       N::clause,
       {T::never, N::action, T::until, N::action},
       0,
       a::wrap<Shape::avoid_until>},

      // The person's own part, said beside the robots' clauses.
      {"own-comma", N::clauses, {N::clauses, T::comma, N::own}, 0, a::join<Shape::all>},
      {"own-sentence", N::clauses, {N::clauses, T::stop, N::own}, 0, a::join<Shape::all>},
      {"own-and", N::clauses, {N::clauses, T::and_, N::own}, 0, a::join<Shape::all>},
      {"own-but", N::clauses, {N::clauses, T::but, N::own}, 0, a::join<Shape::all>},
      {"own-first", N::clauses, {N::own, T::comma, N::clause}, 0, a::join<Shape::all>},
      {"own-first-sentence", N::clauses, {N::own, T::stop, N::clause}, 0, a::join<Shape::all>},
      {"own", N::own, {T::self_, N::action, T::myself}, 0, a::own},
      {"own-plain", N::own, {T::self_, N::action}, 0.2, a::own},
      {"own-do", N::own, {T::self_, T::do_, N::places, T::myself}, 0, a::own_places},
      {"own-do-them", N::own, {T::self_, T::do_, T::pronoun, T::myself}, 0, a::own_reference},

      // Actions.
      {"task", N::action, {T::task}, 0, a::pass},
      {"do-task", N::action, {T::do_, T::task}, 0, a::pass},
      {"verb-places", N::action, {T::task_verb, N::many}, 0.1, a::verb_places},
      // verb + one place when the vocabulary's phrase is not said as it is ("hoover the
      // lounge", a word between).
      {"verb-place", N::action, {T::task_verb, T::place}, 0.5, a::verb_places},
      {"general-verb-place", N::action, {T::general_verb, T::place}, 0.1, a::verb_places},
      {"verb-pronoun", N::action, {T::task_verb, T::pronoun}, 0.1, a::verb_reference},
      // "mop 3 and 4": the numbers of the places that have the verb's task.
      {"verb-numbers", N::action, {T::task_verb, N::numbers}, 0.2, a::verb_numbers},
      {"verb-quantifier", N::action, {T::task_verb, N::quant}, 0.1, a::verb_reference},
      {"passive", N::action, {T::place, T::be, T::task_verb}, 0.1, a::passive},
      {"passive-pronoun", N::action, {T::pronoun, T::be, T::task_verb}, 0.2, a::passive_reference},
      // "every room except room 2 needs vacuuming": the verb of each place of a quantifier.
      {"passive-quantifier", N::action, {N::quant, T::be, T::task_verb}, 0.1, a::passive_reference},
      {"passive-quantifier-verbs",
       N::action,
       {N::quant, T::be, N::verbs},
       0.1,
       a::passive_reference_verbs},
      {"passive-task", N::action, {T::task, T::be, T::task_verb}, 0.1, a::passive_task},
      // Verbs of one place or quantifier in order ("needs dusting and then vacuuming").
      {"verbs-then", N::verb_seq, {T::task_verb, T::then, T::task_verb}, 0, a::verb_pair<2>},
      {"verbs-first-then",
       N::verb_seq,
       {T::task_verb, T::first, T::then, T::task_verb},
       0,
       a::verb_pair<3>},
      {"verbs-first-afterwards",
       N::verb_seq,
       {T::task_verb, T::first, T::and_, T::task_verb, T::afterwards},
       0,
       a::verb_pair<3>},
      {"passive-verb-seq", N::action, {T::place, T::be, N::verb_seq}, 0.1, a::passive_verb_seq},
      {"passive-quantifier-verb-seq",
       N::action,
       {N::quant, T::be, N::verb_seq},
       0.1,
       a::quantifier_verb_seq},
      // A task by its place ("do the driveway": the task said there).
      {"do-place", N::action, {T::do_, T::place}, 0.1, a::task_by_place},
      {"passive-many", N::action, {N::many, T::be, T::task_verb}, 0.1, a::passive},
      // A task verb alone ("don't dust before vacuuming"): the verb at the place said last.
      {"verb-bare", N::action, {T::task_verb}, 0.5, a::verb_bare},
      // "water the balcony flowers": the verb's task of the thing (the place said with it);
      // "water the flowers on the balcony": the task, at that place.
      {"verb-place-thing", N::action, {T::task_verb, T::place, T::thing}, 0.2, a::verb_thing},
      {"task-at-place", N::action, {T::task, T::to, T::place}, 0.3, a::task_at_place},
      // "every room, all four": the number said again, checked.
      {"quant-all-n", N::quant, {N::quant, T::quantifier, T::number}, 0.1, a::quantifier_count},
      {"participle-task", N::action, {T::task, T::task_verb}, 0.3, a::passive_task},
      {"participle", N::action, {T::place, T::task_verb}, 0.3, a::participle},
      // Task verbs said together, of one place, a quantifier or a reference.
      {"verbs-two", N::verbs, {T::task_verb, T::and_, T::task_verb}, 0, a::verb_list},
      {"verbs-comma-two", N::verbs, {T::task_verb, T::comma, T::task_verb}, 0.1, a::verb_list},
      {"verbs-comma", N::verbs, {N::verbs, T::comma, T::task_verb}, 0.1, a::verb_list},
      {"verbs-and", N::verbs, {N::verbs, T::and_, T::task_verb}, 0, a::verb_list},
      {"verbs-place", N::action, {N::verbs, N::places}, 0.1, a::verbs_each<a::verb_places>},
      {"verbs-quantifier", N::action, {N::verbs, N::quant}, 0.1, a::verbs_each<a::verb_reference>},
      {"verbs-pronoun", N::action, {N::verbs, T::pronoun}, 0.1, a::verbs_each<a::verb_reference>},
      {"passive-verbs", N::action, {T::place, T::be, N::verbs}, 0.1, a::passive_verbs},
      {"participle-verbs", N::action, {T::place, N::verbs}, 0.3, a::passive_verbs},
      {"passive-pronoun-verbs",
       N::action,
       {T::pronoun, T::be, N::verbs},
       0.2,
       a::passive_reference_verbs},
      {"go", N::action, {T::go, N::places}, 0, a::pass},
      // "go to all four rooms", "visit every room except room 2": each place of it.
      {"go-quantifier", N::action, {T::go, N::quant}, 0.1, a::pass},
      {"go-to", N::action, {T::go, T::to, N::places}, 0, a::pass},
      {"go-there", N::action, {T::go, T::pronoun}, 0.1, a::go_reference},
      {"go-back", N::action, {T::go_back, N::places}, 0, a::go_back},
      {"go-back-there", N::action, {T::go_back, T::pronoun}, 0.1, a::go_back},
      {"enter", N::action, {T::enter, N::places}, 0.1, a::pass},
      {"deliver", N::action, {T::carry, N::objects, T::to, N::places}, 0, a::deliver},
      // A delivery said without its verb, or of the objects ("book to desk a", "the cup
      // brought to the kitchen", "the keys need to end up in the hall").
      {"deliver-elided", N::action, {N::objects, T::to, N::places}, 0.3, a::deliver},
      {"deliver-elided-there", N::action, {N::objects, T::to, T::pronoun}, 0.4, a::deliver_there},
      {"delivered", N::action, {N::objects, T::carry, T::to, N::places}, 0.2, a::deliver},
      {"be-delivered", N::action, {N::objects, T::be, T::carry, T::to, N::places}, 0.1, a::deliver},
      {"end-up", N::action, {N::objects, T::end_up, T::to, N::places}, 0.1, a::deliver},
      {"need-end-up",
       N::action,
       {N::objects, T::be, T::to, T::end_up, T::to, N::places},
       0.1,
       a::deliver},
      {"deliver-there", N::action, {T::carry, N::objects, T::pronoun}, 0.1, a::deliver_there},
      {"deliver-it-there", N::action, {T::carry, T::pronoun, T::pronoun}, 0.2, a::deliver_there},
      // "give room 4 a hoover", "give the place a good hose down": the verb's task there.
      {"give-place", N::action, {T::give, T::place, T::task_verb}, 0.1, a::given<a::verb_places>},
      {"give-quantifier",
       N::action,
       {T::give, N::quant, T::task_verb},
       0.1,
       a::given<a::verb_reference>},
      {"give-pronoun",
       N::action,
       {T::give, T::pronoun, T::task_verb},
       0.2,
       a::given<a::verb_reference>},
      // An object said to be picked up (a trigger: "if the book gets picked up").
      {"picked-up", N::action, {N::objects, T::be, T::pick}, 0.1, a::pass},
      // An object said to go somewhere ("the keys go on the nightstand", "the mug needs to
      // go to the kitchen", "the cup should go back to the kitchen"): a delivery.
      {"object-goes", N::action, {N::objects, T::go, N::places}, 0.1, a::deliver},
      {"object-goes-on", N::action, {N::objects, T::go, T::to, N::places}, 0.1, a::deliver},
      {"object-must-go", N::action, {N::objects, T::be, T::go, N::places}, 0.1, a::deliver},
      {"object-goes-back", N::action, {N::objects, T::go_back, N::places}, 0.1, a::deliver},
      {"deliver-it", N::action, {T::carry, T::pronoun, T::to, N::places}, 0.1, a::deliver},
      // "it should end up in the kitchen", said of an object named before.
      {"it-goes", N::action, {T::pronoun, T::go, N::places}, 0.2, a::deliver},
      {"drop", N::action, {T::drop, N::objects, T::to, N::places}, 0, a::deliver},
      {"drop-it", N::action, {T::drop, T::pronoun, T::to, N::places}, 0.1, a::deliver},
      {"pick", N::action, {T::pick, N::objects}, 0, a::pass},
      {"fetch-to", N::action, {T::pick, N::objects, T::to, N::places}, 0, a::deliver},
      {"pick-it", N::action, {T::pick, T::pronoun}, 0.2, a::pick_reference},
      {"bare-place", N::action, {N::places}, 0.6, a::bare_place},
      {"to-place", N::action, {T::to, N::places}, 0.6, a::pass},
      // Noun phrases.
      {"place", N::places, {T::place}, 0, a::pass},
      {"many-places", N::places, {N::many}, 0, a::pass},
      {"places-and", N::many, {N::places, T::and_, T::place}, 0, a::every_place},
      {"places-comma", N::many, {N::places, T::comma, T::place}, 0.1, a::place_list},
      {"places-comma-and", N::many, {N::places, T::comma, T::and_, T::place}, 0, a::every_place},
      {"places-or", N::many, {N::places, T::or_, T::place}, 0.1, a::either},
      // "room 3 and 4": the number a place of the same noun.
      {"places-and-number", N::many, {N::places, T::and_, T::number}, 0.1, a::place_and_number},
      {"numbered", N::many, {T::place_plural, N::numbers}, 0, a::numbered},
      {"many-except", N::many, {N::many, T::exception, N::places}, 0.1, a::list_except},
      {"number", N::numbers, {T::number}, 0, a::numbers},
      {"numbers-and", N::numbers, {N::numbers, T::and_, T::number}, 0, a::numbers},
      {"numbers-comma", N::numbers, {N::numbers, T::comma, T::number}, 0, a::numbers},
      // "rooms 1 2 and 3" (the comma left out).
      {"numbers-bare", N::numbers, {N::numbers, T::number}, 0.3, a::bare_numbers},
      // "rooms 1 through 3", "rooms 2-4", "rooms two to four": every number between.
      {"numbers-range", N::numbers, {T::number, T::through, T::number}, 0, a::number_range},
      {"numbers-to", N::numbers, {T::number, T::to, T::number}, 0.1, a::number_range},
      {"object", N::objects, {T::object}, 0, a::pass},
      {"objects-and", N::objects, {N::objects, T::and_, T::object}, 0, a::join<Shape::all>},
      {"objects-comma", N::objects, {N::objects, T::comma, T::object}, 0.1, a::join<Shape::all>},
      {"objects-comma-and",
       N::objects,
       {N::objects, T::comma, T::and_, T::object},
       0,
       a::join<Shape::all>},
      {"every", N::quant, {T::quantifier, T::place_noun}, 0, a::quantify},
      {"all-n", N::quant, {T::quantifier, T::number, T::place_noun}, 0, a::quantify},
      {"except", N::quant, {N::quant, T::except, N::places}, 0, a::except},
      // "every room but 4": the numbers of places of the quantifier's noun.
      {"except-numbers", N::quant, {N::quant, T::except, N::numbers}, 0.1, a::except_numbers},
  };
  return rules;
}

/// The rule table as the chart parser reads it.
inline const std::vector<ChartRule>& command_chart_rules() {
  static const std::vector<ChartRule> table = [] {
    std::vector<ChartRule> t;
    for (const auto& r : command_rules()) {
      ChartRule c;
      c.lhs = static_cast<int>(r.lhs);
      for (Sym s : r.rhs) c.rhs.push_back(s.id);
      c.weight = r.weight;
      t.push_back(std::move(c));
    }
    check_rules(t, static_cast<int>(Term::count_));
    return t;
  }();
  return table;
}

}  // namespace tandem::nl::grammar
