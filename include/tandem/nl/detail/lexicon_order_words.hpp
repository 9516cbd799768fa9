// SPDX-License-Identifier: MIT
#pragma once
/// \file The command lexicon's words of order and constraint: "before", "only after",
/// "never the other way round", "in the given sequence", "each in its turn", ...

#include <string>
#include <utility>

#include <tandem/nl/detail/lexicon_symbols.hpp>

namespace tandem::nl::detail {

/// Order, release and constraint words of commands.
inline void add_order_words(Lexicon& l) {
  using S = Sym;
  // "b is to be visited, but a must be visited beforehand": a comes first.
  l.many("beforehand|in advance|ahead of time first", S::first);
  // Nouns and verbs of the run itself, never places: "for the rest of the trip", "with
  // nothing in between", "one visit per place", "the place that comes after it".
  l.many("keeping to|keep to|sticking to|stick to|adhering to|adhere to|respecting|respect",
         S::filler);
  l.many(
      "in between|between|per|the run|the trip|the journey|journey|route|the route|path|"
      "the path|the mission|episode|the remainder of|remainder|the rest of|current moment|"
      "the current moment|comes|goes|day|the day|the whole time|the entire time|"
      "the whole way|the entire way|the current step|in total|in all|altogether|"
      "all together|overall|total",
      S::filler);
  l.many("under any circumstances|under any circumstance|in any case|whatsoever|at all", S::filler);
  l.many(
      "keep in mind|keep in mind to|bear in mind|keep in mind that|do not forget|"
      "do not forget to|never forget|never forget to|without forgetting|not forgetting|"
      "remember to|keep sure|keep in view",
      S::modal);
  l.many(
      "unvisited|untouched|unentered|remain unvisited|stay unvisited|steer clear from|"
      "stay clear from|keep clear from|do not go there|do not go in there|"
      "do not enter them|no-go|no go|a no-go|a no go|no-go zones|no go zones|no-go zone|"
      "no go zone|out of reach",
      S::avoid);
  l.many("forget about|forget|nowhere near|go nowhere near|stay out|keep out", S::avoid);
  // "do not go to b before that", "not too early": a release that is the place named
  // last before the statement.
  l.many(
      "before that|before then|before this|prior to that|prior to this|before doing so|"
      "before doing that|until that|early|too early|too soon|prematurely|ahead of time|"
      "ahead of its turn|before its turn|before their turn|earlier than that|"
      "sooner than that",
      S::before);
  // "a, then b, never the other way round": the reverse order (read like "early").
  l.many(
      "the other way round|the other way around|vice versa|in reverse|in reverse order|"
      "in the reverse order|the reverse order|in the opposite order|the opposite order|"
      "backwards|out of turn order",
      S::before);
  // "you cannot go to b without first going to a": not b until a.
  l.many("no sooner than|no earlier than|not sooner than|never sooner than|never earlier than",
         {S::neg, S::before});
  // "visit a, b, c in order, never earlier", "no visiting ahead": a negated release with no
  // place (as "early"); "earlier then" is "earlier than" misspelt.
  l.many("never earlier|not earlier|none earlier|not go ahead|never go ahead",
         {S::never, S::before});
  l.many(
      "earlier then|sooner then|visiting ahead|going ahead|get ahead|getting ahead|"
      "run ahead|running ahead|move ahead|moving ahead|rush ahead",
      S::before);
  // "keep the order": an order kept, no repetition.
  l.many(
      "keep the order|keep this order|keep that order|keep to the order|keep the sequence|"
      "keeping the order|keep the given order|keep order|keep the same order",
      S::in_order);
  // "before you are done", "by the end": the end of the run, no place to be before.
  l.many(
      "before you are done|before you are finished|before you finish|before finishing|"
      "before the task is over|before the task ends|before the run is over|before the run ends|"
      "before the end|by the end|before it is over|before the mission is over|"
      "before the mission ends|before the end of the run|by the end of the run|"
      "before you wrap up|before you stop|before stopping|by the time you are done|"
      "by the time you finish",
      S::filler);
  // "wait until you reach b", "up to the point where you are at b": a release.
  l.many(
      "up to the point where|up to the point when|up to the point|up to the moment|"
      "up to the moment when|up to the time|up to the time when|until the moment|"
      "until the point|until the time",
      S::until);
  // "at the step before", "if you just came from a": the step before.
  l.many(
      "the step before|the previous step|the step just before|one step before|"
      "the preceding step|the prior step|just came from|have just been at|were just at",
      S::immediately);
  // Ordinal visits: "never visit c for the third time" (at most 2).
  for (const auto& [ordinal, n] :
       {std::pair<const char*, int>{"second", 2}, {"third", 3}, {"fourth", 4}, {"fifth", 5}}) {
    const std::string o(ordinal);
    l.many("for the " + o + " time|for a " + o + " time|a " + o + " time|the " + o + " time",
           {S::number, S::times}, n);
  }
  // "one visit each", "a single visit per place": one visit.
  l.many(
      "one visit|one single visit|a single visit|single visit|one stop|"
      "one visit only|one single stop",
      {S::number, S::times}, 1);
  l.many("just one visit|only one visit|only one stop|just one stop|only a single visit",
         {S::only, S::number, S::times}, 1);
  l.many("without first|without having first|without previously|without having previously",
         {S::until});
  l.many(
      "preceded by|is preceded by|be preceded by|come after|comes after|follow|follows|"
      "must follow|coming after|came after|go after|goes after|happen after|happens after|"
      "be after|is after",
      S::preceded);
  l.many(
      "precede|precedes|preceded|come before|comes before|coming before|go before|"
      "goes before|happen before|happens before|be before|is before|ahead of",
      S::before);
  l.many(
      "revisit|revisits|revisiting|revisited|return to|returns to|returning to|returned to|"
      "return|returning|go back to|going back to|went back to|come back to|coming back to|"
      "came back to|get back to|head back to|heading back to|go back|going back|come back|"
      "coming back|visit again|visiting again|be back at|go back into|double back to|"
      "retrace your steps to|backtrack to|backtracking to|backtracking|backtrack|doubling back|"
      "double back|returns",
      S::revisit);
  l.many(
      "them|ones|the latter|the former|latter|former|each other|one another|itself|"
      "themselves|the same place|the same location|that place|that location|this place|"
      "this location|any location|any place|anywhere else|any of them|either of them|"
      "both of them|the others|others|the next one|the previous one|the last one|"
      "the first one|everything|anything|elsewhere|somewhere else|any other",
      S::pronoun);
  l.many(
      "none of them|none of these|none of those|none of the places|none of the locations|"
      "no place|no location|nothing|neither of them",
      {S::neg, S::pronoun});
  l.add("multiple times", {S::at_least, S::number, S::times}, 2);
  l.add("several times", {S::at_least, S::number, S::times}, 2);
  l.add("many times", {S::at_least, S::number, S::times}, 2);
  l.add("more than one time", {S::at_least, S::number, S::times}, 2);
  l.add("more than once", {S::at_least, S::number}, 2);
  l.many("after|following|subsequent to|later than|past the point of", S::after);
  l.many(
      "then|and then|after that|afterwards|afterward|thereafter|next|later|subsequently|"
      "followed by|follow with|finally|lastly|at last|second|secondly|third|thirdly|"
      "after which|and after that|then after|and afterwards|last|in the end|ultimately|"
      "and finally|after this|once done|once finished|when done|when finished|"
      "once that is done|after you are done|after doing so|following that|following this|"
      "and later|eventually after that|fourth|fifth",
      S::then);
  l.many(
      "in response to|respond to|responding to|react to|reacting to|in reaction to|"
      "as a response to|as a reaction to|in answer to|following each|following every|"
      "after each|after every",
      S::whenever);
  l.many("followed|is followed|be followed|must be followed", S::then);
  l.many(
      "implies|imply|triggers|trigger|leads to|lead to|results in|causes|entails|"
      "means that|requires|calls for|means|mean|obligates|necessitates|demands|forces|"
      "obliges|commits you to",
      S::then);
  l.many(
      "first|firstly|first of all|to begin|to start|start by|begin by|initially|start with|"
      "begin with|start at|begin at|to begin with|at first|in the beginning|start off|"
      "starting with|beginning with",
      S::first);
  // "in the given sequence", "in a sequential manner": order nouns and adjectives.
  l.many(
      "order|sequence|succession|sequential|sequential order|sequential manner|"
      "sequential fashion|an orderly fashion|orderly|in a row|one by one|one at a time|"
      "step by step|chronologically|chronological order|the order listed|the order given|"
      "the order stated|the order mentioned|the same sequence|this sequence|that sequence|"
      "the sequence|the specified sequence|the given sequence|ordered",
      S::in_order);
  l.add("out of order", {S::neg, S::in_order});
  // Words of a constraint on every place of a tour ("no place before its predecessor in
  // the list", "each in its turn"): no place slots.
  l.many(
      "list|the list|this list|that list|predecessor|predecessors|successor|successors|"
      "its turn|their turn|turn|previous|prior one|preceding one|previous one|next one|"
      "following one|stops|step|steps|item|items|entry|entries",
      S::filler);
  l.many(
      "skip ahead|skipping ahead|jump ahead|jumping ahead|out of turn|go out of order|"
      "going out of order|skip any|skipping any|skip one|skipping one|skip a step|"
      "skipping a step",
      {S::neg, S::in_order});
  l.add("out of sequence", {S::neg, S::in_order});
  l.many(
      "in no specific order|in no particular sequence|in no special order|"
      "no specific order|no particular order|any sequence|no particular sequence|"
      "any order you like|any order you want|up to you|is up to you|"
      "the order is not important|the order does not matter|order is irrelevant|"
      "the order is irrelevant|without any order|in no set order|in no fixed order|"
      "no set order|in any order you like|in any order you want|any particular order|"
      "not in any particular order|irrespective of order|in whichever order|"
      "whichever order|in any arrangement|in any manner|in any way",
      S::filler);
  l.many(
      "rotate|rotating|rotate between|rotation|in rotation|alternate|alternate between|"
      "alternating|alternating between|alternately|cyclic|cyclical|cyclically|in a circuit|"
      "in circles|ad infinitum|perpetual|endless|unending|infinite|time after time|"
      "every now and then|now and then|over time|persistently|tirelessly|in perpetuity|"
      "for eternity|for all time|till the end of time|on and on|nonstop|never ending|"
      "never-ending|without a break|with no end|a loop|loops|looping|cycles|cycling|"
      "cycling through|circling|circle around|make rounds|do rounds|keep on visiting|"
      "revolve|go round|go around in circles|infinitely many|unlimited times",
      S::repeat);
  l.many(
      "in order|in this order|in that order|in the order|in sequence|sequentially|"
      "one after another|one after the other|consecutively|in succession|"
      "in the given order|in the following order|in the same order|in the order given|"
      "in the stated order|in the listed order|in series|in a sequence|successively|"
      "in turn|in order of",
      S::in_order);
  l.many(
      "whenever|every time|each time|any time|anytime|as soon as|the moment|"
      "every single time|each and every time|right when|the instant|immediately when|"
      "at any point|whenever you|each instance",
      S::whenever);
  l.many("if|when|in case|upon|in the event|provided|in the case|in case of|on", S::if_);
  l.many("if and only if|iff|exactly when|only when|precisely when|just when|only if", S::iff);
  l.many(
      "immediately|right away|at once|instantly|directly|straight away|straightaway|"
      "without delay|promptly|right then|in the next step|at the next step|"
      "on the next step|in the next time step|at the next time step|the very next|"
      "with no delay|with no wait|without waiting|instantaneously|right|just|straight|"
      "next step|at the very next|the next moment|in the next moment|right afterwards|"
      "immediately afterwards|immediately afterward|then immediately|in the very next step|"
      "without any delay|no delay|in the following step|at the following step|"
      "the following step|the step after|in the step after|at the next moment|"
      "the following moment|in the following moment",
      S::immediately);
  l.many(
      "one step after|a step after|exactly one step after|one step later than|"
      "one time step after|a moment after",
      {S::immediately, S::after});
  l.many(
      "at least|no fewer than|no less than|not fewer than|not less than|a minimum of|"
      "minimum of|minimum|at the least|at minimum|at a minimum|but no fewer than|"
      "but no less than|but not less than|but not fewer than",
      S::at_least);
  l.many(
      "at most|no more than|not more than|a maximum of|maximum of|maximum|up to|"
      "at the most|at maximum|at a maximum|max|not over|but no more than|but not more than|"
      "and no more than|and not more than|not exceed|not exceeding|never exceed|"
      "without exceeding|maximally|tops|at the maximum",
      S::at_most);
  l.many("exactly|precisely|strictly", S::exactly);
  l.many("more than|over|greater than|above", S::more_than);
  l.many("fewer than|less than|under", S::fewer_than);
  l.many("or more|or more times|and more|or above|plus", S::or_more);
  l.many("or fewer|or less|or fewer times|or less times|and no more|but no more", S::or_fewer);
  l.add("once", {S::number}, 1);
  l.add("one time", {S::number, S::times}, 1);
  l.add("a single time", {S::number, S::times}, 1);
  l.add("a single", {S::number}, 1);
  l.add("a couple of", {S::number}, 2);
  l.add("a couple", {S::number}, 2);
  l.add("twice", {S::number}, 2);
  l.add("thrice", {S::number}, 3);
  l.many(
      "times|time|visits|occasions|rounds|trips|instances|occasion|separate occasions|"
      "different occasions|distinct occasions",
      S::times);
  l.many("only|solely|merely", S::only);
  l.add("just once", {S::only, S::number}, 1);
  l.add("only once", {S::only, S::number}, 1);
  l.many(
      "each|every|all|both|all of|each of|every one of|all of them|each one|each of them|"
      "them all|all the",
      S::each);
  l.many(
      "must|should|have to|has to|need to|needs to|got to|ought to|are required to|"
      "is required to|make sure|ensure|be sure to|remember to|shall|will|would|can|could|"
      "may|might|required to|supposed to|are to|is to|gotta|are obliged to|"
      "it is necessary to|try to|want to|wanna|go ahead and|make certain|guarantee|"
      "be certain to|you are allowed to|allowed to|permitted to|able to|do|does|did|doing|"
      "please|kindly|let us|go and|are going to|is going to|going to",
      S::modal);
  l.many("we|us|our|ourselves|it|someone", S::you);
  l.many(
      "to|at|by|from|in|into|through|towards|toward|of|onto|inside|within|near|past|via|"
      "around|across|for|over to|out to|up to the|down to|on to|across to|back to",
      S::prep);
  l.many(
      "location|locations|place|places|spot|spots|area|areas|region|regions|landmark|"
      "landmarks|point|points|destination|destinations|site|sites|position|positions|zone|"
      "zones|target|targets|waypoint|waypoints|node|nodes|goal|goals|station|stations|"
      "checkpoint|checkpoints|building|buildings|spot marked|address|venue|place called|"
      "location called|the location of|room|rooms|point of interest|both of|either of",
      S::place_noun);
  l.many("with|also|besides", S::and_);
  l.many(
      "but|while|whilst|whereas|however|additionally|moreover|furthermore|meanwhile|"
      "but also|and while|but while|yet|although|though|while also|at the same time|"
      "all the while|throughout|along the way|on the way|in the meantime|in addition|"
      "as well|too",
      S::but_);
  // "as well" / "too" at the end of a clause are fillers in effect: a but_ at the end of a
  // statement starts an empty conjunct, which is dropped.
}

}  // namespace tandem::nl::detail
