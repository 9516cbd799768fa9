// SPDX-License-Identifier: MIT
#pragma once
/// \file The terminal categories of the command grammar: what a word or phrase can be to the
/// grammar (the lexicon, `nl/grammar/lexicon.hpp`, gives each word of English its categories;
/// the vocabulary gives the names of the world theirs).

#include <cstdint>

namespace tandem::nl::grammar {

/// The terminal categories (what a word or phrase can be to the grammar).
enum class Term : std::uint8_t {
  task,          ///< a task of the vocabulary ("vacuum room 1", "the dishes")
  place,         ///< a place of the vocabulary ("room 1", "the kitchen")
  object,        ///< an object of the vocabulary ("the book")
  task_verb,     ///< a verb of tasks, any form ("mop", "vacuumed", "hoovering")
  place_noun,    ///< a noun of places, singular or plural ("room", "rooms")
  place_plural,  ///< a noun of places in the plural, before numbers ("rooms 1 and 2")
  number,        ///< "1", "four"
  go,            ///< go to, visit, head to
  carry,         ///< take, bring, carry, deliver
  pick,          ///< grab, pick up, fetch, get
  drop,          ///< drop, put, leave, place, set down
  to,            ///< to, at, on, onto, into, in
  and_,          ///< and, as well as, plus
  or_,           ///< or
  comma,         ///< ,
  stop,          ///< . ; ! ?
  then,          ///< then, and then, afterwards, after that, next
  before,        ///< before, prior to, ahead of
  after,         ///< after, following
  once,          ///< once, when, as soon as
  only,          ///< only
  if_,           ///< if, in case
  whenever,      ///< whenever, every time, each time
  avoid,         ///< avoid, stay out of, keep out of, stay away from
  never,         ///< never, do not, don't, must not
  enter,         ///< enter, go into, go in, set foot in
  until,         ///< until, till
  avoiding,      ///< avoiding, while avoiding, without entering, staying out of
  on_the_way,    ///< on the way, along the way, en route
  pronoun,       ///< it, them, there, that room, the same place
  quantifier,    ///< all, every, each, both, any
  except,        ///< except, but not, apart from, other than
  same,          ///< do the same for, likewise for, the same for
  be,            ///< is, are, has been, have been, gets, needs
  last,          ///< last, at the end
  first,         ///< first, to begin with
  but,           ///< but, while, also
  do_,           ///< do, take care of, deal with
  of,            ///< of
  in_order,      ///< in that order, in sequence
  any_order,     ///< in any order, either order
  until_done,    ///< until that is done, until you have done so, before that is done
  // Added with the household commands (issue 12):
  thing,         ///< what a task is done to, from the vocabulary ("the car", "the shirts")
  not_,          ///< not, no
  ever,          ///< emphasis of a prohibition: "at any time", "at all", "ever"
  fine,          ///< a place released again: "is fine", "is ok", "doesn't matter"
  done,          ///< done, finished, doing (as in "needs doing")
  end_up,        ///< end up (as in "the keys need to end up in the hall")
  give,          ///< give (as in "give room 4 a hoover")
  rest,          ///< the rest, everything else, the others
  also,          ///< also, in addition, oh and (a new group of tasks)
  set_ref,       ///< a reference to what was just said, for connectives: "both", "all of them"
  filler,        ///< phrases that carry nothing for the grammar: "at some point", "for me"
  self_,         ///< the person as the one who acts: "I will", "I'm going to", "I can"
  myself,        ///< myself, by myself, on my own
  general_verb,  ///< a verb naming other verbs' tasks: "clean" (household `general_verbs`)
  afterwards,    ///< afterwards, after that, later: "vacuum it afterwards" after a trigger
  may,           ///< a permission, not a task: "you can", "you may" (no rule reads it yet)
  times,         ///< "times" after a number ("3 times")
  count_word,    ///< a count in one word: "twice", "thrice" (household `count_words`)
  at_least,      ///< at least, a minimum of, no fewer than (before a count); or more (after)
  at_most,       ///< at most, exactly, no more than: a bound no rule reads (refused, not dropped)
  repeat,        ///< repeatedly, again and again, over and over: `G F a`
  go_back,       ///< go back to, come back to, return to: a visit to a place said before
  off_limits,    ///< said of a place: "is off limits", "is out of bounds"
  again,         ///< again, once more: a goal said before, done once more after what is between
  through,       ///< through, thru, a dash between numbers: "rooms 1 through 3", "rooms 2-4"
  exception,     ///< except, apart from, with the exception of (not "but": a contrast after a list)
  count_,        ///< number of terms
};

}  // namespace tandem::nl::grammar
