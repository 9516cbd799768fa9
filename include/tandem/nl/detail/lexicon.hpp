// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline translator's lexicon: English words and phrases mapped to symbols.
///
/// Written by hand from ordinary English usage (no corpus was mined). Each entry is a
/// phrase of lower-case words (after contractions are expanded: "don't" is "do not") and
/// the symbols it stands for. Phrases match longest first, so "stay away from" is an
/// avoidance and "stay" alone is waiting.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace tandem::nl::detail {

/// The lexical categories the command and preference grammars read.
enum class Sym : std::uint8_t {
  word,         ///< a word the lexicon does not know (skipped, or an error in a slot)
  filler,       ///< a known word without meaning for the grammar ("please", "the")
  prop,         ///< a grounded proposition
  stop,         ///< end of a sentence: . ; ! ? :
  comma,        ///< ,
  and_,         ///< and, as well as, plus
  or_,          ///< or, either
  but_,         ///< but, while, whereas, also, additionally: starts a new conjunct
  visit,        ///< visit, go to, reach, head to, stop by, ...
  stay,         ///< stay at, remain in, wait at
  leave,        ///< leave, exit (with a negation: stay)
  avoid,        ///< avoid, stay away from, steer clear of
  neg,          ///< not, no, nor, without
  never,        ///< never, at no time, under no circumstances
  always,       ///< always, at all times
  repeat,       ///< keep, repeatedly, forever, patrol, infinitely often
  until,        ///< until, till, unless
  before,       ///< before, prior to
  after,        ///< after, following, subsequent to
  preceded,     ///< "preceded by", "comes after", "follows": the place after it comes first
  revisit,      ///< revisit, return to, go back to: a visit again (negated: only once)
  pronoun,      ///< them, it, one, ones, the latter: the places already named (no slot)
  then,         ///< then, and then, afterwards, followed by, finally
  first,        ///< first, initially, start with
  in_order,     ///< in order, in this order, sequentially, one after another
  once_conj,    ///< "once" as a conjunction ("once you reach a, ...")
  whenever,     ///< whenever, every time, each time, as soon as
  if_,          ///< if, when, in case, upon
  iff,          ///< if and only if, exactly when
  immediately,  ///< immediately, right away, at once, in the next step
  at_least,     ///< at least, no fewer than, a minimum of
  at_most,      ///< at most, no more than, a maximum of, up to
  exactly,      ///< exactly, precisely
  more_than,    ///< more than
  fewer_than,   ///< fewer than, less than
  or_more,      ///< "or more"
  or_fewer,     ///< "or fewer", "or less"
  number,       ///< a count: one, 2, twice, thrice, "once" as a count
  times,        ///< times, visits
  only,         ///< only, just, solely
  each,         ///< each, every, all, both
  modal,        ///< must, should, have to, need to, make sure
  you,          ///< you, robot, robots, team
  me,           ///< i, me, my, myself, mine, we, us
  article,      ///< a, an, the (a placeholder "a" is a prop unless an article noun follows)
  prep,         ///< to, at, by, from, in, into, through: before a place
  place_noun,   ///< location, place, spot, room, area: a head noun before a name
  // Preference words.
  do_,         ///< do, handle, take care of, deal with, work on, clean
  help,        ///< help, assist, support, a hand
  dislike,     ///< hate, dislike, frustrated, tired of, struggling with
  like,        ///< love, enjoy, like, prefer, want
  leave_to,    ///< leave ... to me, let me, allow me
  except,      ///< except, but not, other than, apart from
  rest,        ///< the rest, the other tasks, everything else
  everything,  ///< everything, all tasks
  done,        ///< done, taken care of, handled, finished, covered
  unable,      ///< can not, unable, too busy, no time, not good at
  touch,       ///< touch, bother with, worry about, interfere with
  request,     ///< could you, can you, would you, please, i need you to
};

/// One lexicon entry's meaning: a sequence of symbols (usually one) and a number.
struct LexMeaning {
  std::vector<Sym> syms;
  int value = 0;
};

/// The phrase table: first word -> (phrase words, meaning), longest phrases first.
struct Lexicon {
  struct Entry {
    std::vector<std::string> words;
    LexMeaning meaning;
  };
  std::unordered_map<std::string, std::vector<Entry>> by_first_word;
  /// Nouns that follow an article ("a visit", "a trip"): then "a" is not a proposition.
  std::unordered_map<std::string, bool> article_nouns;
  /// Every word of every phrase (and the article nouns): words that are never misspelt.
  std::set<std::string> known_words;
  /// The words a misspelt word may be read as: first words of phrases, of 4+ letters.
  std::vector<std::string> correctable;
};

/// The number a count word stands for, or -1 ("three" -> 3, "12" -> 12).
inline int number_word_value(std::string_view w) {
  static const std::unordered_map<std::string_view, int> words = {
      {"zero", 0},    {"one", 1},      {"two", 2},    {"three", 3},   {"four", 4},   {"five", 5},
      {"six", 6},     {"seven", 7},    {"eight", 8},  {"nine", 9},    {"ten", 10},   {"eleven", 11},
      {"twelve", 12}, {"twice", 2},    {"thrice", 3}, {"single", 1},  {"double", 2}, {"triple", 3},
      {"couple", 2},  {"a_couple", 2}, {"first", -1}, {"second", -1}, {"third", -1}};
  if (!w.empty() && w.size() <= 4 && w.find_first_not_of("0123456789") == std::string_view::npos)
    return std::stoi(std::string(w));
  auto it = words.find(w);
  return it == words.end() ? -1 : it->second;
}

/// Builds the command lexicon (`preference == false`) or the preference lexicon.
inline Lexicon make_lexicon(bool preference) {
  {
    Lexicon l;
    auto add = [&l](std::string_view phrase, std::initializer_list<Sym> syms, int value = 0) {
      Lexicon::Entry e;
      std::size_t i = 0;
      while (i < phrase.size()) {
        std::size_t j = phrase.find(' ', i);
        if (j == std::string_view::npos) j = phrase.size();
        e.words.emplace_back(phrase.substr(i, j - i));
        i = j + 1;
      }
      e.meaning.syms.assign(syms.begin(), syms.end());
      e.meaning.value = value;
      l.by_first_word[e.words.front()].push_back(std::move(e));
    };
    auto many = [&add](std::initializer_list<std::string_view> phrases, Sym s) {
      for (auto p : phrases) add(p, {s});
    };
    using S = Sym;
    // Shared by both grammars.
    many({"you", "your", "yourself", "yourselves", "robot", "robots", "the robot", "the robots",
          "team", "the team", "bot", "the bot", "the agent", "agent", "guys", "you guys", "you all",
          "you two"},
         S::you);
    many({"the", "an", "this", "that", "those", "these"}, S::article);
    add("a", {S::article});
    many({"and", "as well as", "along with", "together with", "plus", "&", "and also",
          "in addition to"},
         S::and_);
    many({"or", "either", "or else"}, S::or_);
    if (!preference) {
      // Movement and visiting.
      many({"visit",
            "visits",
            "visiting",
            "visited",
            "go",
            "goes",
            "going",
            "went",
            "gone",
            "reach",
            "reaches",
            "reaching",
            "reached",
            "head",
            "heading",
            "headed",
            "navigate",
            "navigating",
            "navigated",
            "move",
            "moving",
            "moved",
            "travel",
            "traveling",
            "travelling",
            "travelled",
            "traveled",
            "arrive",
            "arriving",
            "arrived",
            "get",
            "getting",
            "got",
            "come",
            "coming",
            "came",
            "enter",
            "entering",
            "entered",
            "walk",
            "walking",
            "drive",
            "driving",
            "proceed",
            "proceeding",
            "stop by",
            "stopping by",
            "stop at",
            "drop by",
            "swing by",
            "pop by",
            "pass by",
            "pass through",
            "passing through",
            "pass",
            "make it to",
            "make your way to",
            "make a trip to",
            "take a trip to",
            "find",
            "explore",
            "exploring",
            "attend",
            "run to",
            "run over to",
            "see",
            "seeing",
            "saw",
            "seen",
            "check out",
            "checking out",
            "touch base at",
            "show up at",
            "end up at",
            "end up in",
            "be at",
            "be in",
            "arrival at",
            "trip to",
            "journey to",
            "cross",
            "crossing",
            "tour",
            "hit",
            "land at",
            "fly to",
            "fly",
            "roam to",
            "wander to",
            "pay a visit to",
            "drop in on",
            "stop over at",
            "call at",
            "call on",
            "be present at",
            "set foot in",
            "set foot on",
            "access",
            "accessing",
            "occupy",
            "frequent",
            "frequenting"},
           S::visit);
      many({"stay",
            "stays",
            "staying",
            "remain",
            "remains",
            "remaining",
            "wait",
            "waits",
            "waiting",
            "linger",
            "lingering",
            "stay put",
            "hang around",
            "hang out",
            "hold",
            "hold position",
            "park",
            "loiter",
            "dwell",
            "sit",
            "stand by",
            "keep staying",
            "continue staying",
            "be stationed",
            "stick around",
            "stick to",
            "idle"},
           S::stay);
      many({"leave", "leaving", "exit", "exiting", "depart", "departing", "depart from",
            "move away from", "go away from", "get out of"},
           S::leave);
      many({"avoid",
            "avoids",
            "avoiding",
            "avoided",
            "stay away from",
            "staying away from",
            "keep away from",
            "keeping away from",
            "keep out of",
            "stay out of",
            "staying out of",
            "steer clear of",
            "steering clear of",
            "evade",
            "evading",
            "shun",
            "shunning",
            "bypass",
            "bypassing",
            "skip",
            "skipping",
            "stay clear of",
            "keep clear of",
            "keep off",
            "stay off",
            "refrain from",
            "refraining from",
            "abstain from",
            "go around",
            "circumvent",
            "dodge",
            "dodging",
            "elude",
            "keep off of",
            "ignore",
            "ignoring",
            "forbidden",
            "prohibited",
            "banned",
            "off limits",
            "out of bounds",
            "keep your distance from",
            "stay far from",
            "stay far away from",
            "keep far from",
            "be kept away from",
            "not allowed in",
            "keep clear",
            "give a wide berth to",
            "shy away from"},
           S::avoid);
      many({"not", "no", "nor", "without", "none"}, S::neg);
      many({"never", "at no time", "at no point", "under no circumstances", "not ever",
            "in no case", "not once", "no matter what", "never ever", "not at any time",
            "at no moment", "on no account"},
           S::never);
      many({"always", "at all times", "globally", "constantly", "all along"}, S::always);
      many({"keep",
            "keeps",
            "keeping",
            "repeatedly",
            "repeat",
            "repeating",
            "again and again",
            "over and over",
            "infinitely often",
            "infinitely many times",
            "infinitely",
            "forever",
            "endlessly",
            "indefinitely",
            "continuously",
            "continually",
            "perpetually",
            "periodically",
            "regularly",
            "frequently",
            "routinely",
            "time and again",
            "without end",
            "never stop",
            "do not stop",
            "keep on",
            "continue",
            "continue to",
            "continues",
            "cycle",
            "cycle through",
            "circle",
            "loop",
            "loop through",
            "round and round",
            "on repeat",
            "nonstop",
            "non stop",
            "all the time",
            "from time to time",
            "every so often",
            "often",
            "patrol",
            "patrolling",
            "patrols",
            "guard",
            "monitor",
            "ceaselessly",
            "incessantly",
            "eternally",
            "without stopping",
            "never cease",
            "never quit",
            "cyclically",
            "over and over again",
            "an infinite number of times",
            "again",
            "recurrently",
            "unceasingly",
            "on a loop",
            "in a loop",
            "without ceasing"},
           S::repeat);
      many({"until", "till", "til", "unless", "up until", "up till", "until after", "till after",
            "not until after"},
           S::until);
      add("before reaching", {S::before, S::visit});
      many({"before", "prior to", "ahead of", "earlier than", "in advance of", "previous to",
            "preceding", "beforehand"},
           S::before);
      add("only then", {S::only, S::then});
      add("and only then", {S::only, S::then});
      add("only after that", {S::only, S::then});
      add("only afterwards", {S::only, S::then});
      add("only later", {S::only, S::then});
      many({"in any order",
            "in no particular order",
            "regardless of order",
            "any order",
            "does not matter",
            "do not matter",
            "is not important",
            "no matter the order",
            "no matter which order",
            "no matter in which order",
            "in whatever order",
            "whatever order",
            "in any sequence",
            "order does not matter",
            "the order does not matter",
            "order is not important",
            "in either order",
            "in random order",
            "at random",
            "randomly",
            "in an arbitrary order",
            "arbitrarily"},
           S::filler);
      many({"hold off on", "hold off", "wait with", "hold back from", "put off", "postpone",
            "delay", "hold off visiting", "hold off going to"},
           S::avoid);
      many({"earlier", "sooner", "previously", "prior", "beforehand"}, S::filler);
      // Nouns and verbs of the run itself, never places: "for the rest of the trip", "with
      // nothing in between", "one visit per place", "the place that comes after it".
      many({"in between",
            "between",
            "per",
            "the run",
            "the trip",
            "the journey",
            "journey",
            "route",
            "the route",
            "path",
            "the path",
            "the mission",
            "episode",
            "the remainder of",
            "remainder",
            "the rest of",
            "current moment",
            "the current moment",
            "comes",
            "goes",
            "day",
            "the day",
            "the whole time",
            "the entire time",
            "the whole way",
            "the entire way",
            "en route",
            "the current step",
            "in total",
            "in all",
            "altogether",
            "all together",
            "overall",
            "total"},
           S::filler);
      many({"under any circumstances", "under any circumstance", "in any case", "whatsoever",
            "at all"},
           S::filler);
      many({"keep in mind", "keep in mind to", "bear in mind", "keep in mind that", "do not forget",
            "do not forget to", "never forget", "never forget to", "without forgetting",
            "not forgetting", "remember to", "keep sure", "keep in view"},
           S::modal);
      many({"forget about", "forget", "nowhere near", "go nowhere near", "stay out", "keep out"},
           S::avoid);
      // "do not go to b before that", "not too early": a release that is the place named
      // last before the statement.
      many({"before that", "before then", "before this", "prior to that", "prior to this",
            "before doing so", "before doing that", "until that", "early", "too early", "too soon",
            "prematurely", "ahead of time", "ahead of its turn", "before its turn",
            "before their turn", "earlier than that", "sooner than that"},
           S::before);
      // "a, then b, never the other way round": the reverse order (read like "early").
      many({"the other way round", "the other way around", "vice versa", "in reverse",
            "in reverse order", "in the reverse order", "the reverse order",
            "in the opposite order", "the opposite order", "backwards", "out of turn order"},
           S::before);
      // "you cannot go to b without first going to a": not b until a.
      for (auto ph : {"no sooner than", "no earlier than", "not sooner than", "never sooner than",
                      "never earlier than"})
        add(ph, {S::neg, S::before});
      for (auto ph : {"without first", "without having first", "without previously",
                      "without having previously"})
        add(ph, {S::until});
      many({"preceded by", "is preceded by", "be preceded by", "come after", "comes after",
            "follow", "follows", "must follow", "coming after", "came after", "go after",
            "goes after", "happen after", "happens after", "be after", "is after"},
           S::preceded);
      many({"precede", "precedes", "preceded", "come before", "comes before", "coming before",
            "go before", "goes before", "happen before", "happens before", "be before", "is before",
            "ahead of"},
           S::before);
      many({"revisit",
            "revisits",
            "revisiting",
            "revisited",
            "return to",
            "returns to",
            "returning to",
            "returned to",
            "return",
            "returning",
            "go back to",
            "going back to",
            "went back to",
            "come back to",
            "coming back to",
            "came back to",
            "get back to",
            "head back to",
            "heading back to",
            "go back",
            "going back",
            "come back",
            "coming back",
            "visit again",
            "visiting again",
            "be back at",
            "go back into",
            "double back to",
            "retrace your steps to",
            "backtrack to",
            "backtracking to"},
           S::revisit);
      many({"them",           "ones",
            "the latter",     "the former",
            "latter",         "former",
            "each other",     "one another",
            "itself",         "themselves",
            "the same place", "the same location",
            "that place",     "that location",
            "this place",     "this location",
            "any location",   "any place",
            "anywhere else",  "any of them",
            "either of them", "both of them",
            "the others",     "others",
            "the next one",   "the previous one",
            "the last one",   "the first one",
            "everything",     "anything",
            "elsewhere",      "somewhere else",
            "any other"},
           S::pronoun);
      for (auto ph :
           {"none of them", "none of these", "none of those", "none of the places",
            "none of the locations", "no place", "no location", "nothing", "neither of them"})
        add(ph, {S::neg, S::pronoun});
      add("multiple times", {S::at_least, S::number, S::times}, 2);
      add("several times", {S::at_least, S::number, S::times}, 2);
      add("many times", {S::at_least, S::number, S::times}, 2);
      add("more than one time", {S::at_least, S::number, S::times}, 2);
      add("more than once", {S::at_least, S::number}, 2);
      many({"after", "following", "subsequent to", "later than", "past the point of"}, S::after);
      many({"then",
            "and then",
            "after that",
            "afterwards",
            "afterward",
            "thereafter",
            "next",
            "later",
            "subsequently",
            "followed by",
            "follow with",
            "finally",
            "lastly",
            "at last",
            "second",
            "secondly",
            "third",
            "thirdly",
            "after which",
            "and after that",
            "then after",
            "and afterwards",
            "last",
            "in the end",
            "ultimately",
            "and finally",
            "after this",
            "once done",
            "once finished",
            "when done",
            "when finished",
            "once that is done",
            "after you are done",
            "after doing so",
            "following that",
            "following this",
            "and later",
            "eventually after that",
            "fourth",
            "fifth"},
           S::then);
      many({"in response to", "respond to", "responding to", "react to", "reacting to",
            "in reaction to", "as a response to", "as a reaction to", "in answer to",
            "following each", "following every", "after each", "after every"},
           S::whenever);
      many({"followed", "is followed", "be followed", "must be followed"}, S::then);
      many({"implies",      "imply",      "triggers", "trigger", "leads to",
            "lead to",      "results in", "causes",   "entails", "means that",
            "requires",     "calls for",  "means",    "mean",    "obligates",
            "necessitates", "demands",    "forces",   "obliges", "commits you to"},
           S::then);
      many({"first", "firstly", "first of all", "to begin", "to start", "start by", "begin by",
            "initially", "start with", "begin with", "start at", "begin at", "to begin with",
            "at first", "in the beginning", "start off", "starting with", "beginning with"},
           S::first);
      // "in the given sequence", "in a sequential manner": order nouns and adjectives.
      many({"order",
            "sequence",
            "succession",
            "sequential",
            "sequential order",
            "sequential manner",
            "sequential fashion",
            "an orderly fashion",
            "orderly",
            "in a row",
            "one by one",
            "one at a time",
            "step by step",
            "chronologically",
            "chronological order",
            "the order listed",
            "the order given",
            "the order stated",
            "the order mentioned",
            "the same sequence",
            "this sequence",
            "that sequence",
            "the sequence",
            "the specified sequence",
            "the given sequence",
            "ordered"},
           S::in_order);
      add("out of order", {S::neg, S::in_order});
      // Words of a constraint on every place of a tour ("no place before its predecessor in
      // the list", "each in its turn"): no place slots.
      many({"list",         "the list",      "this list",  "that list",     "predecessor",
            "predecessors", "successor",     "successors", "its turn",      "their turn",
            "turn",         "previous",      "prior one",  "preceding one", "previous one",
            "next one",     "following one", "stops",      "step",          "steps",
            "item",         "items",         "entry",      "entries"},
           S::filler);
      for (auto ph : {"skip ahead", "skipping ahead", "jump ahead", "jumping ahead", "out of turn",
                      "go out of order", "going out of order", "skip any", "skipping any",
                      "skip one", "skipping one", "skip a step", "skipping a step"})
        add(ph, {S::neg, S::in_order});
      add("out of sequence", {S::neg, S::in_order});
      many({"in no specific order",
            "in no particular sequence",
            "in no special order",
            "no specific order",
            "no particular order",
            "any sequence",
            "no particular sequence",
            "any order you like",
            "any order you want",
            "up to you",
            "is up to you",
            "the order is not important",
            "the order does not matter",
            "order is irrelevant",
            "the order is irrelevant",
            "without any order",
            "in no set order",
            "in no fixed order",
            "no set order",
            "in any order you like",
            "in any order you want",
            "any particular order",
            "not in any particular order",
            "irrespective of order",
            "in whichever order",
            "whichever order",
            "in any arrangement",
            "in any manner",
            "in any way"},
           S::filler);
      many({"rotate",
            "rotating",
            "rotate between",
            "rotation",
            "in rotation",
            "alternate",
            "alternate between",
            "alternating",
            "alternating between",
            "alternately",
            "cyclic",
            "cyclical",
            "cyclically",
            "in a circuit",
            "in circles",
            "ad infinitum",
            "perpetual",
            "endless",
            "unending",
            "infinite",
            "time after time",
            "every now and then",
            "now and then",
            "over time",
            "persistently",
            "tirelessly",
            "in perpetuity",
            "for eternity",
            "for all time",
            "till the end of time",
            "on and on",
            "nonstop",
            "never ending",
            "never-ending",
            "without a break",
            "with no end",
            "a loop",
            "loops",
            "looping",
            "cycles",
            "cycling",
            "cycling through",
            "circling",
            "circle around",
            "make rounds",
            "do rounds",
            "keep on visiting",
            "revolve",
            "go round",
            "go around in circles",
            "infinitely many",
            "unlimited times"},
           S::repeat);
      many({"in order",
            "in this order",
            "in that order",
            "in the order",
            "in sequence",
            "sequentially",
            "one after another",
            "one after the other",
            "consecutively",
            "in succession",
            "in the given order",
            "in the following order",
            "in the same order",
            "in the order given",
            "in the stated order",
            "in the listed order",
            "in series",
            "in a sequence",
            "successively",
            "in turn",
            "in order of"},
           S::in_order);
      many({"whenever", "every time", "each time", "any time", "anytime", "as soon as",
            "the moment", "every single time", "each and every time", "right when", "the instant",
            "immediately when", "at any point", "whenever you", "each instance"},
           S::whenever);
      many({"if", "when", "in case", "upon", "in the event", "provided", "in the case",
            "in case of", "on"},
           S::if_);
      many({"if and only if", "iff", "exactly when", "only when", "precisely when", "just when",
            "only if"},
           S::iff);
      many({"immediately",
            "right away",
            "at once",
            "instantly",
            "directly",
            "straight away",
            "straightaway",
            "without delay",
            "promptly",
            "right then",
            "in the next step",
            "at the next step",
            "on the next step",
            "in the next time step",
            "at the next time step",
            "the very next",
            "with no delay",
            "with no wait",
            "without waiting",
            "instantaneously",
            "right",
            "just",
            "straight",
            "next step",
            "at the very next",
            "the next moment",
            "in the next moment",
            "right afterwards",
            "immediately afterwards",
            "immediately afterward",
            "then immediately",
            "in the very next step",
            "without any delay",
            "no delay",
            "in the following step",
            "at the following step",
            "the following step",
            "the step after",
            "in the step after",
            "at the next moment",
            "the following moment",
            "in the following moment"},
           S::immediately);
      for (auto ph : {"one step after", "a step after", "exactly one step after",
                      "one step later than", "one time step after", "a moment after"})
        add(ph, {S::immediately, S::after});
      many({"at least", "no fewer than", "no less than", "not fewer than", "not less than",
            "a minimum of", "minimum of", "minimum", "at the least", "at minimum", "at a minimum",
            "but no fewer than", "but no less than", "but not less than", "but not fewer than"},
           S::at_least);
      many({"at most", "no more than", "not more than", "a maximum of", "maximum of", "maximum",
            "up to", "at the most", "at maximum", "at a maximum", "max", "not over",
            "but no more than", "but not more than", "and no more than", "and not more than"},
           S::at_most);
      many({"exactly", "precisely", "strictly"}, S::exactly);
      many({"more than", "over", "greater than", "above"}, S::more_than);
      many({"fewer than", "less than", "under"}, S::fewer_than);
      many({"or more", "or more times", "and more", "or above", "plus"}, S::or_more);
      many({"or fewer", "or less", "or fewer times", "or less times", "and no more", "but no more"},
           S::or_fewer);
      add("once", {S::number}, 1);
      add("one time", {S::number, S::times}, 1);
      add("a single time", {S::number, S::times}, 1);
      add("a single", {S::number}, 1);
      add("a couple of", {S::number}, 2);
      add("a couple", {S::number}, 2);
      add("twice", {S::number}, 2);
      add("thrice", {S::number}, 3);
      many({"times", "time", "visits", "occasions", "rounds", "trips", "instances"}, S::times);
      many({"only", "solely", "merely"}, S::only);
      add("just once", {S::only, S::number}, 1);
      add("only once", {S::only, S::number}, 1);
      many({"each", "every", "all", "both", "all of", "each of", "every one of", "all of them",
            "each one", "each of them", "them all", "all the"},
           S::each);
      many({"must",
            "should",
            "have to",
            "has to",
            "need to",
            "needs to",
            "got to",
            "ought to",
            "are required to",
            "is required to",
            "make sure",
            "ensure",
            "be sure to",
            "remember to",
            "shall",
            "will",
            "would",
            "can",
            "could",
            "may",
            "might",
            "required to",
            "supposed to",
            "are to",
            "is to",
            "gotta",
            "are obliged to",
            "it is necessary to",
            "try to",
            "want to",
            "wanna",
            "go ahead and",
            "make certain",
            "guarantee",
            "be certain to",
            "you are allowed to",
            "allowed to",
            "permitted to",
            "able to",
            "do",
            "does",
            "did",
            "doing",
            "please",
            "kindly",
            "let us",
            "go and",
            "are going to",
            "is going to",
            "going to"},
           S::modal);
      many({"we", "us", "our", "ourselves", "it", "someone"}, S::you);
      many({"to",        "at",      "by",     "from",      "in",     "into",    "through",
            "towards",   "toward",  "of",     "onto",      "inside", "within",  "near",
            "past",      "via",     "around", "across",    "for",    "over to", "out to",
            "up to the", "down to", "on to",  "across to", "back to"},
           S::prep);
      many({"location",
            "locations",
            "place",
            "places",
            "spot",
            "spots",
            "area",
            "areas",
            "region",
            "regions",
            "landmark",
            "landmarks",
            "point",
            "points",
            "destination",
            "destinations",
            "site",
            "sites",
            "position",
            "positions",
            "zone",
            "zones",
            "target",
            "targets",
            "waypoint",
            "waypoints",
            "node",
            "nodes",
            "goal",
            "goals",
            "station",
            "stations",
            "checkpoint",
            "checkpoints",
            "building",
            "buildings",
            "spot marked",
            "address",
            "venue",
            "place called",
            "location called",
            "the location of",
            "room",
            "rooms",
            "point of interest",
            "both of",
            "either of"},
           S::place_noun);
      many({"with", "also", "besides"}, S::and_);
      many({"but",
            "while",
            "whilst",
            "whereas",
            "however",
            "additionally",
            "moreover",
            "furthermore",
            "meanwhile",
            "but also",
            "and while",
            "but while",
            "yet",
            "although",
            "though",
            "while also",
            "at the same time",
            "all the while",
            "throughout",
            "along the way",
            "on the way",
            "in the meantime",
            "in addition",
            "as well",
            "too"},
           S::but_);
      // "as well" / "too" at the end of a clause are fillers in effect: a but_ at the end of a
      // statement starts an empty conjunct, which is dropped.
      // Fillers: known words with no meaning for the grammar.
      many({"eventually",
            "sometime",
            "some time",
            "someday",
            "at some point",
            "ultimately go",
            "sure",
            "certain",
            "certainly",
            "definitely",
            "surely",
            "okay",
            "ok",
            "alright",
            "now",
            "soon",
            "is",
            "are",
            "be",
            "been",
            "being",
            "was",
            "were",
            "am",
            "have",
            "has",
            "had",
            "having",
            "so",
            "that",
            "which",
            "who",
            "what",
            "there",
            "here",
            "thing",
            "things",
            "way",
            "ways",
            "whole",
            "entire",
            "any",
            "some",
            "task",
            "tasks",
            "job",
            "mission",
            "goal is",
            "objective",
            "instructions",
            "instruction",
            "sometime in the future",
            "in the future",
            "at some time",
            "one day",
            "later on",
            "hey",
            "hello",
            "hi",
            "thanks",
            "thank",
            "thank you",
            "oh",
            "well",
            "like",
            "actually",
            "really",
            "simply",
            "basically",
            "quickly",
            "slowly",
            "carefully",
            "safely",
            "as",
            "about",
            "up",
            "down",
            "out",
            "off",
            "back",
            "make",
            "take",
            "let",
            "use",
            "using",
            "own",
            "whatever",
            "where",
            "location is",
            "its",
            "their",
            "his",
            "her",
            "anyway",
            "possible",
            "necessary",
            "important",
            "requirement",
            "rule",
            "obviously",
            "mind",
            "happen",
            "happens",
            "allowed",
            "permitted",
            "ever",
            "yes",
            "more",
            "most",
            "again later",
            "fine",
            "good",
            "great",
            "nice",
            "very",
            "go ahead",
            "start",
            "begin",
            "end",
            "stop",
            "out of",
            "up at",
            "someplace",
            "somewhere",
            "anywhere",
            "everywhere",
            "even",
            "still",
            "yet again",
            "same",
            "other",
            "another",
            "different",
            "course",
            "of course",
            "it is",
            "its okay",
            "than",
            "how",
            "ahead",
            "along",
            "eventually make",
            "finish",
            "finishing",
            "finished",
            "complete",
            "completed",
            "completing",
            "done with",
            "must be",
            "will be",
            "can be",
            "should be",
            "too",
            "either way",
            "in any case",
            "no matter",
            "at the end",
            "stop at the"},
           S::filler);
      many({"from there", "from there on", "from there go", "from here", "from that point",
            "from that place", "from that location"},
           S::then);
      for (auto ph : {"continue on to", "continue onto", "proceed to", "proceed on to",
                      "move on to", "go on to", "carry on to", "then continue to",
                      "then proceed to", "continue with", "proceed with"})
        add(ph, {S::then, S::visit});
      many({"end at", "end in", "end with", "end up at", "end up in", "finish at", "finish with",
            "finish in", "finish by", "conclude at", "conclude with", "wrap up at", "wrap up with",
            "end by", "end the trip at", "finish the trip at"},
           S::then);
    } else {
      // Preference words.
      many({"do",
            "doing",
            "does",
            "done by",
            "handle",
            "handles",
            "handling",
            "take care of",
            "taking care of",
            "deal with",
            "dealing with",
            "work on",
            "working on",
            "clean",
            "cleaning",
            "tackle",
            "tackling",
            "manage",
            "managing",
            "cover",
            "take over",
            "take on",
            "taking on",
            "look after",
            "looking after",
            "complete",
            "completing",
            "finish",
            "finishing",
            "perform",
            "performing",
            "execute",
            "carry out",
            "carrying out",
            "own",
            "pick up",
            "sort out",
            "get done",
            "focus on",
            "focusing on",
            "concentrate on",
            "see to",
            "attend to",
            "be in charge of",
            "in charge of",
            "responsible for",
            "take",
            "taking",
            "grab",
            "claim",
            "got",
            "get",
            "go for",
            "run",
            "work",
            "start on",
            "start",
            "jump on",
            "knock out",
            "wrap up",
            "be responsible for",
            "get to",
            "get on",
            "hold onto",
            "keep",
            "keeping",
            "tend to",
            "fix",
            "prepare",
            "organize",
            "organise",
            "wash",
            "cook",
            "make",
            "sweep",
            "vacuum",
            "tidy",
            "mop",
            "dust"},
           S::do_);
      many({"help", "helping", "assist", "assistance", "support", "a hand", "hand", "backup",
            "lend a hand", "help out"},
           S::help);
      many({"hate",
            "hates",
            "dislike",
            "dislikes",
            "detest",
            "loathe",
            "frustrated",
            "frustrating",
            "tired",
            "tired of",
            "sick of",
            "fed up with",
            "fed up",
            "struggling",
            "struggle",
            "struggling with",
            "annoyed",
            "annoying",
            "bored",
            "boring",
            "overwhelmed",
            "stuck",
            "stressed",
            "stressful",
            "exhausted",
            "exhausting",
            "dread",
            "dreading",
            "hard",
            "difficult",
            "tough",
            "painful",
            "a pain",
            "terrible",
            "awful",
            "worst",
            "not fond of",
            "can not stand",
            "cannot stand",
            "not a fan of",
            "nightmare",
            "confused",
            "confusing",
            "lost",
            "afraid",
            "scared",
            "not good at",
            "bad at",
            "terrible at",
            "too much",
            "too busy",
            "busy",
            "no time",
            "not have time",
            "out of time",
            "swamped",
            "unable",
            "incapable",
            "can not",
            "cannot",
            "could not",
            "do not know how",
            "not know how",
            "not sure how",
            "no idea how",
            "rather not",
            "not want",
            "not feel like",
            "not in the mood",
            "unwilling",
            "reluctant",
            "behind on",
            "drowning in",
            "burned out",
            "burnt out",
            "too tired",
            "not up to",
            "sick",
            "injured",
            "hurt",
            "hopeless at",
            "useless at",
            "a struggle",
            "upset",
            "not able",
            "mess up",
            "hates doing",
            "despise",
            "resent",
            "not enjoy",
            "not like",
            "do not like",
            "not keen on",
            "not love",
            "averse to",
            "worn out",
            "not manage",
            "cannot manage",
            "overloaded",
            "not capable"},
           S::dislike);
      many({"love",         "loves",
            "enjoy",        "enjoys",
            "like",         "likes",
            "prefer",       "prefers",
            "want",         "wants",
            "wish",         "happy to",
            "glad to",      "keen to",
            "keen on",      "eager to",
            "fond of",      "would love",
            "would like",   "would rather",
            "excited",      "looking forward to",
            "volunteer",    "volunteering",
            "insist",       "insist on",
            "plan to",      "planning to",
            "intend to",    "going to",
            "gonna",        "about to",
            "will",         "shall",
            "fine with",    "okay with",
            "good at",      "great at",
            "willing",      "pleased to",
            "delighted to", "down to"},
           S::like);
      many({"leave", "let me", "allow me", "leave it to me", "let", "leave to me"}, S::leave_to);
      many({"except", "except for", "but not", "other than", "apart from", "aside from", "besides",
            "excluding", "save for", "with the exception of", "not including", "everything but",
            "all but"},
           S::except);
      many({"the rest",
            "rest",
            "the others",
            "the other tasks",
            "other tasks",
            "the remaining",
            "remaining",
            "everything else",
            "all else",
            "anything else",
            "the remainder",
            "the other ones",
            "the other stuff",
            "other stuff",
            "the other responsibilities",
            "other responsibilities",
            "the other chores",
            "other chores",
            "the other things",
            "other things"},
           S::rest);
      many({"everything", "all tasks", "all the tasks", "all of the tasks", "all the chores",
            "all chores", "every task", "all the work", "all of it", "each task"},
           S::everything);
      many({"done",          "taken care of",
            "handled",       "finished",
            "covered",       "sorted",
            "dealt with",    "managed",
            "completed",     "taken",
            "claimed",       "mine",
            "under control", "on it",
            "been done",     "already done",
            "got it",        "got this",
            "in hand",       "my job",
            "my task",       "my responsibility",
            "on me",         "yours truly"},
           S::done);
      many({"touch", "touching", "bother", "bother with", "worry about", "interfere with",
            "meddle with", "mess with", "go near", "get involved with", "concern yourself with",
            "lay a finger on", "need to do", "have to do", "need to worry", "need to bother",
            "need to handle", "need to touch"},
           S::touch);
      many({"could you",
            "can you",
            "would you",
            "will you",
            "please",
            "i need you to",
            "i want you to",
            "i would like you to",
            "you should",
            "you must",
            "you can",
            "you could",
            "you will",
            "you need to",
            "you have to",
            "would you mind",
            "i would appreciate it if you",
            "i would appreciate",
            "if you could",
            "if you can",
            "it would be great if you",
            "it would help if you",
            "how about you",
            "why not",
            "why do you not",
            "you take",
            "you handle",
            "you do",
            "your turn",
            "you are up",
            "i would love it if you",
            "i would love for you to",
            "i need your help",
            "i could use your help",
            "you go",
            "go ahead",
            "mind",
            "i would be grateful if you",
            "do you mind",
            "you might",
            "you may",
            "let the robot",
            "have the robot",
            "i am asking you to",
            "i am counting on you",
            "i rely on you",
            "your job",
            "your task",
            "yours",
            "for you to",
            "you are in charge of"},
           S::request);
    }
    if (preference) {
      many({"i", "me", "my", "myself", "mine", "i myself", "me myself", "personally", "on my own",
            "by myself", "my own"},
           S::me);
      many({"not", "no", "never", "nor", "without", "none", "neither"}, S::neg);
      add("no need", {S::neg, S::touch});
      add("there is no need", {S::neg, S::touch});
      add("not necessary", {S::neg, S::touch});
      add("unnecessary", {S::neg, S::touch});
      add("not mind", {S::like});
      add("would not mind", {S::like});
      add("leave alone", {S::neg, S::touch});
      add("hands off", {S::neg, S::touch});
      add("keep away from", {S::neg, S::touch});
      add("stay away from", {S::neg, S::touch});
      add("steer clear of", {S::neg, S::touch});
      add("skip", {S::neg, S::touch});
      add("ignore", {S::neg, S::touch});
      add("forget about", {S::neg, S::touch});
      add("it would be great if you", {S::request});
      add("love it if you", {S::request});
      add("like it if you", {S::request});
      add("prefer it if you", {S::request});
      add("prefer that you", {S::request});
      add("prefer you", {S::request});
      many({"must", "should", "have to", "has to", "need to", "needs to", "can", "could", "may",
            "might", "would", "shall", "ought to", "got to"},
           S::modal);
      many({"but",          "so",
            "because",      "since",
            "as",           "then",
            "though",       "although",
            "whereas",      "while",
            "meanwhile",    "and meanwhile",
            "instead",      "in the meantime",
            "also",         "however",
            "besides that", "otherwise",
            "for now",      "right now",
            "today"},
           S::but_);
      many({"task",       "tasks",  "job",      "jobs",    "chore",     "chores",
            "part",       "duty",   "duties",   "item",    "items",     "work",
            "one",        "ones",   "the task", "the job", "the chore", "activity",
            "assignment", "errand", "sub task", "subtask"},
           S::place_noun);
      many({"it",        "that",      "this",        "them",         "those",      "these",
            "please",    "thanks",    "thank you",   "really",       "honestly",   "actually",
            "just",      "totally",   "so much",     "very",         "absolutely", "kind of",
            "sort of",   "a bit",     "quite",       "pretty",       "bit",        "little",
            "is",        "are",       "am",          "was",          "were",       "be",
            "been",      "being",     "to",          "for",          "with",       "of",
            "about",     "at",        "on",          "in",           "by",         "up",
            "out",       "off",       "over",        "into",         "from",       "myself",
            "alone",     "all",       "only",        "both",         "each",       "some",
            "any",       "already",   "now",         "later",        "today",      "again",
            "too",       "as well",   "right",       "okay",         "ok",         "sure",
            "fine",      "well",      "there",       "here",         "what",       "which",
            "who",       "how",       "when",        "if",           "think",      "guess",
            "feel",      "believe",   "say",         "said",         "know",       "mean",
            "going",     "go",        "getting",     "keep",         "will be",    "would be",
            "have",      "has",       "had",         "having",       "need",       "needs",
            "needed",    "want",      "really need", "could really", "use",        "some",
            "lot",       "a lot",     "much",        "more",         "most",       "than",
            "ever",      "currently", "soon",        "first",        "next",       "yet",
            "still",     "even",      "probably",    "maybe",        "perhaps",    "definitely",
            "certainly", "surely",    "hey",         "oh",           "hmm",        "um",
            "well then", "alright",   "great",       "good",         "nice",       "anyway",
            "thing",     "things",    "stuff",       "part of",      "share",      "myself"},
           S::filler);
    }
    for (auto n :
         {"trip",    "time",     "round",       "quick",    "single",   "couple",    "few",
          "total",   "maximum",  "minimum",     "lap",      "way",      "point",     "moment",
          "number",  "second",   "little",      "bit",      "detour",   "location",  "place",
          "visitor", "lot",      "fan",         "pain",     "struggle", "nightmare", "chance",
          "favor",   "favour",   "task",        "job",      "room",     "spot",      "area",
          "region",  "landmark", "destination", "site",     "zone",     "target",    "waypoint",
          "goal",    "station",  "checkpoint",  "building", "robot",    "wide",      "long",
          "short",   "good",     "great",       "bad",      "new",      "single",    "subsequent",
          "brief"})
      l.article_nouns[n] = true;
    for (auto& [first, entries] : l.by_first_word) {
      std::stable_sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
        return a.words.size() > b.words.size();
      });
      for (const auto& e : entries) l.known_words.insert(e.words.begin(), e.words.end());
      if (first.size() >= 4) l.correctable.push_back(first);
    }
    for (const auto& [n, yes] : l.article_nouns) l.known_words.insert(n);
    std::sort(l.correctable.begin(), l.correctable.end());
    return l;
  }
}

/// The lexicon of commands, built once.
inline const Lexicon& command_lexicon() {
  static const Lexicon lex = make_lexicon(false);
  return lex;
}

/// The lexicon of preferences, built once.
inline const Lexicon& preference_lexicon() {
  static const Lexicon lex = make_lexicon(true);
  return lex;
}

}  // namespace tandem::nl::detail
