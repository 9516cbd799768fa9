// SPDX-License-Identifier: MIT
#pragma once
/// \file The command lexicon's words of movement and visiting, and its fillers (known words
/// with no meaning for the grammar).

#include <tandem/nl/detail/lexicon_symbols.hpp>

namespace tandem::nl::detail {

/// Movement and visiting: "visit", "go to", "stay away from", "end at", ...
inline void add_motion_words(Lexicon& l) {
  using S = Sym;
  // Movement and visiting.
  l.many(
      "visit|visits|visiting|visited|go|goes|going|went|gone|reach|reaches|reaching|"
      "reached|head|heading|headed|navigate|navigating|navigated|move|moving|moved|travel|"
      "traveling|travelling|travelled|traveled|arrive|arriving|arrived|get|getting|got|"
      "come|coming|came|enter|entering|entered|walk|walking|drive|driving|proceed|"
      "proceeding|stop by|stopping by|stop at|drop by|swing by|pop by|pass by|pass through|"
      "passing through|pass|make it to|make your way to|make a trip to|take a trip to|find|"
      "explore|exploring|attend|run to|run over to|see|seeing|saw|seen|check out|"
      "checking out|touch base at|show up at|end up at|end up in|be at|be in|arrival at|"
      "trip to|journey to|cross|crossing|tour|hit|land at|fly to|fly|roam to|wander to|"
      "pay a visit to|drop in on|stop over at|call at|call on|be present at|set foot in|"
      "set foot on|access|accessing|occupy|frequent|frequenting",
      S::visit);
  l.many(
      "stay|stays|staying|remain|remains|remaining|wait|waits|waiting|linger|lingering|"
      "stay put|hang around|hang out|hold|hold position|park|loiter|dwell|sit|stand by|"
      "keep staying|continue staying|be stationed|stick around|stick to|idle",
      S::stay);
  l.many(
      "leave|leaving|exit|exiting|depart|departing|depart from|move away from|go away from|"
      "get out of",
      S::leave);
  l.many(
      "avoid|avoids|avoiding|avoided|stay away from|staying away from|keep away from|"
      "keeping away from|keep out of|stay out of|staying out of|steer clear of|"
      "steering clear of|evade|evading|shun|shunning|bypass|bypassing|skip|skipping|"
      "stay clear of|keep clear of|keep off|stay off|refrain from|refraining from|"
      "abstain from|go around|circumvent|dodge|dodging|elude|keep off of|ignore|ignoring|"
      "forbidden|prohibited|banned|off limits|out of bounds|keep your distance from|"
      "stay far from|stay far away from|keep far from|be kept away from|not allowed in|"
      "keep clear|give a wide berth to|shy away from",
      S::avoid);
  l.many("not|no|nor|without|none|neither", S::neg);
  // "do not finish without going to a": a visit.
  l.many(
      "not finish without|not end without|not stop without|not be done without|"
      "never finish without|never end without",
      S::visit);
  // "keep being at a until b": a stay, not a repetition.
  l.many(
      "keep being at|keep being in|keep being there|keep occupying|keep staying at|"
      "keep staying in|keep standing at|keep holding|continue being at|keep on being at",
      S::stay);
  // "do not care how", "whichever comes first is fine": no order.
  l.many(
      "not care|whichever comes first|whichever first|whichever is first|"
      "whichever you reach first|not necessarily in that order|not necessarily in this order|"
      "not necessarily in order|not necessarily in the given order|without break|"
      "without interruption|without pause|without a pause",
      S::filler);
  // "keep checking on a", "keep an eye on b": a visit (no condition "on").
  l.many(
      "check on|checking on|check in on|checking in on|keep an eye on|keeping an eye on|"
      "look in on|looking in on|watch over|watching over|keep watch over|keep tabs on",
      S::visit);
  l.add("just the once", {S::only, S::number}, 1);
  l.add("only the once", {S::only, S::number}, 1);
  l.add("more then", {S::more_than});
  l.add("less then", {S::fewer_than});
  l.add("fewer then", {S::fewer_than});
  l.add("everytime", {S::whenever});
  // "a now and b next are either both true or both false": an equivalence.
  l.many(
      "is equivalent to|are equivalent|is the same as|are either both true or both false|"
      "either both true or both false|both true or both false|always go together|"
      "go together|goes together|happen together",
      S::iff);
  l.many("one step later|a step later|one step afterwards|one moment later", S::immediately);
  // An exception: over a quantifier, the places left out ("visit every place except a",
  // resolve_exceptions); before no place, "b never occurs other than right after a"
  // (read_reaction).
  l.many(
      "except|except for|apart from|aside from|save for|other than|excluding|not including|"
      "with the exception of",
      S::except);
  // What the constructions cannot read, refused rather than dropped: a restart ("go to a, no
  // wait, go to b": the last word is meant, not both), "not both" (no construction says
  // it), a statement that something never happens ("it must never happen that ...").
  l.many(
      "no wait|wait no|scratch that|make that|or rather|never mind|nevermind|i mean|"
      "i meant|correction|let me rephrase|on second thought|on second thoughts|not both|"
      "never both|not both of them|not go to both|not visit both|not enter both|"
      "never go to both|never visit both|never enter both|not to both|never happen that|"
      "never happens that|not happen that|must not happen that|sorry|oops|"
      // A time or a duration ("for half an hour", "tomorrow"): no construction says it.
      "half an hour|an hour|hours|minutes|minute|tonight|tomorrow",
      S::unsure);
  l.many("tour|tours", S::filler);  // known words ("a tour: d, then a"), never "hour"
  // "sooner or later": eventually ("later" a step after, as before; no "or").
  l.add("sooner or later", {S::word, S::then});
  // "from then on" (as before: "from", "then", "on"), said of a trigger.
  l.add("from then on", {S::prep, S::then, S::if_, S::thereafter});
  l.add("from then onwards", {S::prep, S::then, S::word, S::thereafter});
  l.add("from that point on", {S::then, S::if_, S::thereafter});
  l.add("from that point onwards", {S::then, S::word, S::thereafter});
  // "everywhere but a", "all but b", "every place but c": a quantifier and its exception.
  l.many("everywhere except|everywhere but|everywhere other than|everywhere apart from",
         {S::each, S::place_noun, S::except});
  l.many("all but|all of them but|each of them but|them all but", {S::each, S::except});
  l.many("place but|places but|location but|locations but|spot but|spots but|area but|areas but",
         {S::place_noun, S::except});
  // "the same goes for c": the statement before, said of other places (refused when there
  // is no such statement before it: "do the same for room 2.").
  const std::string_view same =
      "the same goes for|same goes for|the same for|same for|the same applies to|"
      "same applies to|the same holds for|same holds for|likewise for|do the same for|"
      "do the same with|the same with|same with|same thing for|the same is true for|"
      "ditto for|and likewise|likewise|the same thing in|same thing in|the same thing at|"
      "the same thing for|do the same in|do the same at";
  l.many(same, S::filler);
  for_each_phrase(same, [&](std::string_view p) { l.same_as_before.emplace(p); });
  // "you do not have to go to a, but if you do": no obligation ("not optional" is one).
  l.many(
      "not have to|not need to|not required to|not obliged to|not obligated to|"
      "no need to|not necessary to|not forced to|optional|free to|are free to|is free to|"
      "welcome to|as often as you like|as often as you want|as many times as you like",
      S::modal);
  l.many("not optional|is not optional", S::modal);
  // "on the way", "on your way to b": with a prohibition, until the place is reached (see
  // resolve_on_the_way); else a new conjunct.
  l.many(
      "on your way|on its way|on the way there|on your way there|en route|on the way to|"
      "on your way to|on its way to|en route to|along the way to|on the road to|on way to|"
      "on way",
      S::but_);
  // The phrases of a route (the conjunctions above, and "on the way" of the order words;
  // "on the road to" is a new conjunct only).
  for_each_phrase(
      "on your way|on its way|on the way there|on your way there|en route|on the way to|"
      "on your way to|on its way to|en route to|along the way to|along the way|on the way|"
      "on way to|on way",
      [&](std::string_view p) { l.route_phrases.emplace(p); });
  // "once you have been there", "if you do": the place and the verb said before.
  for_each_phrase("there|it|that|so|this|them",
                  [&](std::string_view p) { l.back_references.emplace(p); });
  for_each_phrase("do|does|did", [&](std::string_view p) { l.do_forms.emplace(p); });
  l.many(
      "never|at no time|at no point|under no circumstances|not ever|in no case|not once|"
      "no matter what|never ever|not at any time|at no moment|on no account",
      S::never);
  l.many("always|at all times|globally|constantly|all along", S::always);
  l.many(
      "keep|keeps|keeping|repeatedly|repeat|repeating|again and again|over and over|"
      "infinitely often|infinitely many times|infinitely|forever|endlessly|indefinitely|"
      "continuously|continually|perpetually|periodically|regularly|frequently|routinely|"
      "time and again|without end|never stop|do not stop|keep on|continue|continue to|"
      "continues|cycle|cycle through|circle|loop|loop through|round and round|on repeat|"
      "nonstop|non stop|all the time|from time to time|every so often|often|patrol|"
      "patrolling|patrols|guard|monitor|ceaselessly|incessantly|eternally|without stopping|"
      "never cease|never quit|cyclically|over and over again|an infinite number of times|"
      "again|recurrently|unceasingly|on a loop|in a loop|without ceasing",
      S::repeat);
  l.many("until|till|til|unless|up until|up till|until after|till after|not until after", S::until);
  l.add("before reaching", {S::before, S::visit});
  l.many("before|prior to|ahead of|earlier than|in advance of|previous to|preceding|beforehand",
         S::before);
  l.add("only then", {S::only, S::then});
  l.add("and only then", {S::only, S::then});
  l.add("only after that", {S::only, S::then});
  l.add("only afterwards", {S::only, S::then});
  l.add("only later", {S::only, S::then});
  l.many(
      "in any order|in no particular order|regardless of order|any order|does not matter|"
      "do not matter|is not important|no matter the order|no matter which order|"
      "no matter in which order|in whatever order|whatever order|in any sequence|"
      "order does not matter|the order does not matter|order is not important|"
      "in either order|in random order|at random|randomly|in an arbitrary order|arbitrarily",
      S::filler);
  l.many(
      "hold off on|hold off|wait with|hold back from|put off|postpone|delay|"
      "hold off visiting|hold off going to",
      S::avoid);
  l.many("earlier|sooner|previously|prior", S::filler);
  l.many("sooner than|no later than", S::before);
}

/// Fillers: known words with no meaning for the grammar.
inline void add_filler_words(Lexicon& l) {
  using S = Sym;
  // Fillers: known words with no meaning for the grammar.
  l.many(
      "eventually|sometime|some time|someday|at some point|ultimately go|sure|certain|"
      "certainly|definitely|surely|okay|ok|alright|now|soon|is|are|be|been|being|was|were|"
      "am|have|has|had|having|so|that|which|who|what|there|here|thing|things|way|ways|"
      "whole|entire|any|some|task|tasks|job|mission|goal is|objective|instructions|"
      "instruction|sometime in the future|in the future|at some time|one day|later on|hey|"
      "hello|hi|thanks|thank|thank you|oh|well|like|actually|really|simply|basically|"
      "quickly|slowly|carefully|safely|as|about|up|down|out|off|back|make|take|let|use|"
      "using|own|whatever|where|location is|its|their|his|her|anyway|possible|necessary|"
      "important|requirement|rule|obviously|mind|happen|happens|allowed|permitted|ever|yes|"
      "more|most|again later|fine|good|great|nice|very|go ahead|start|begin|end|stop|"
      "out of|up at|someplace|somewhere|anywhere|everywhere|even|still|yet again|same|"
      "other|another|different|course|of course|it is|its okay|than|how|ahead|along|"
      "eventually make|finish|finishing|finished|complete|completed|completing|done with|"
      "must be|will be|can be|should be|too|either way|in any case|no matter|at the end|"
      "stop at the",
      S::filler);
  l.many(
      "from there|from there on|from there go|from here|from that point|from that place|"
      "from that location",
      S::then);
  l.many(
      "continue on to|continue onto|proceed to|proceed on to|move on to|go on to|"
      "carry on to|then continue to|then proceed to|continue with|proceed with",
      {S::then, S::visit});
  l.many(
      "end at|end in|end with|end up at|end up in|finish at|finish with|finish in|"
      "finish by|conclude at|conclude with|wrap up at|wrap up with|end by|end the trip at|"
      "finish the trip at",
      S::then);
}

}  // namespace tandem::nl::detail
