// SPDX-License-Identifier: MIT
#pragma once
/// \file The preference lexicon's words: who does a task ("I", "you"), requests, refusals,
/// negation.

#include <tandem/nl/detail/lexicon_symbols.hpp>

namespace tandem::nl::detail {

/// The words of preferences, after the words both grammars share.
inline void add_preference_words(Lexicon& l) {
  using S = Sym;
  // Preference words.
  l.many(
      "do|doing|does|done by|handle|handles|handling|take care of|taking care of|deal with|"
      "dealing with|work on|working on|clean|cleaning|tackle|tackling|manage|managing|"
      "cover|take over|take on|taking on|look after|looking after|complete|completing|"
      "finish|finishing|perform|performing|execute|carry out|carrying out|own|pick up|"
      "sort out|get done|focus on|focusing on|concentrate on|see to|attend to|"
      "be in charge of|in charge of|responsible for|take|taking|grab|claim|got|get|go for|"
      "run|work|start on|start|jump on|knock out|wrap up|be responsible for|get to|get on|"
      "hold onto|keep|keeping|tend to|fix|prepare|organize|organise|wash|cook|make|sweep|"
      "vacuum|tidy|mop|dust",
      S::do_);
  l.many("help|helping|assist|assistance|support|a hand|hand|backup|lend a hand|help out", S::help);
  l.many(
      "hate|refuse to|hates|dislike|dislikes|detest|loathe|frustrated|frustrating|tired|"
      "tired of|sick of|fed up with|fed up|struggling|struggle|struggling with|annoyed|"
      "annoying|bored|boring|overwhelmed|stuck|stressed|stressful|exhausted|exhausting|"
      "dread|dreading|hard|difficult|tough|painful|a pain|terrible|awful|worst|not fond of|"
      "can not stand|cannot stand|not a fan of|nightmare|confused|confusing|lost|afraid|"
      "scared|not good at|bad at|terrible at|too much|too busy|busy|no time|not have time|"
      "out of time|swamped|unable|incapable|can not|cannot|could not|do not know how|"
      "not know how|not sure how|no idea how|rather not|not want|not feel like|"
      "not in the mood|unwilling|reluctant|behind on|drowning in|burned out|burnt out|"
      "too tired|not up to|sick|injured|hurt|hopeless at|useless at|a struggle|upset|"
      "not able|mess up|hates doing|despise|resent|not enjoy|not like|do not like|"
      "not keen on|not love|averse to|worn out|not manage|cannot manage|overloaded|"
      "not capable",
      S::dislike);
  l.many(
      "love|loves|enjoy|enjoys|like|likes|prefer|prefers|want|wants|wish|happy to|glad to|"
      "keen to|keen on|eager to|fond of|would love|would like|would rather|excited|"
      "looking forward to|volunteer|volunteering|insist|insist on|plan to|planning to|"
      "intend to|going to|gonna|about to|will|shall|fine with|okay with|good at|great at|"
      "willing|pleased to|delighted to|down to",
      S::like);
  l.many("leave|let me|allow me|leave it to me|let|leave to me", S::leave_to);
  l.many(
      "except|except for|but not|other than|apart from|aside from|besides|excluding|"
      "save for|with the exception of|not including|everything but|all but",
      S::except);
  l.many(
      "the rest|rest|the others|the other tasks|other tasks|the remaining|remaining|"
      "everything else|all else|anything else|the remainder|the other ones|the other stuff|"
      "other stuff|the other responsibilities|other responsibilities|the other chores|"
      "other chores|the other things|other things",
      S::rest);
  l.many(
      "everything|all tasks|all the tasks|all of the tasks|all the chores|all chores|"
      "every task|all the work|all of it|each task",
      S::everything);
  l.many(
      "done|taken care of|handled|finished|covered|sorted|dealt with|managed|completed|"
      "taken|claimed|mine|under control|on it|been done|already done|got it|got this|"
      "in hand|my job|my task|my responsibility|on me|yours truly",
      S::done);
  l.many(
      "touch|touching|bother|bother with|worry about|interfere with|meddle with|mess with|"
      "go near|get involved with|concern yourself with|lay a finger on|need to do|"
      "have to do|need to worry|need to bother|need to handle|need to touch",
      S::touch);
  l.many(
      "could you|can you|would you|will you|please|i need you to|i want you to|"
      "i would like you to|you should|you must|you can|you could|you will|you need to|"
      "you have to|would you mind|i would appreciate it if you|i would appreciate|"
      "if you could|if you can|it would be great if you|it would help if you|how about you|"
      "why not|why do you not|you take|you handle|you do|your turn|you are up|"
      "i would love it if you|i would love for you to|i need your help|"
      "i could use your help|you go|go ahead|mind|i would be grateful if you|do you mind|"
      "you might|you may|let the robot|have the robot|i am asking you to|"
      "i am counting on you|i rely on you|your job|your task|over to you|is for you|"
      "are for you|is for u|robots job|the robots job|falls to you|one of you can|yours|"
      "for you to|you are in charge of",
      S::request);
  l.many("i|me|my|myself|mine|i myself|me myself|personally|on my own|by myself|my own", S::me);
  l.many("not|no|never|nor|without|none|neither", S::neg);
  l.add("no need", {S::neg, S::touch});
  l.add("there is no need", {S::neg, S::touch});
  l.add("not necessary", {S::neg, S::touch});
  l.add("unnecessary", {S::neg, S::touch});
  l.add("not mind", {S::like});
  l.add("would not mind", {S::like});
  l.add("leave alone", {S::neg, S::touch});
  l.add("hands off", {S::neg, S::touch});
  l.add("keep away from", {S::neg, S::touch});
  l.add("stay away from", {S::neg, S::touch});
  l.add("steer clear of", {S::neg, S::touch});
  l.add("skip", {S::neg, S::touch});
  l.add("ignore", {S::neg, S::touch});
  l.add("forget about", {S::neg, S::touch});
  l.add("it would be great if you", {S::request});
  l.add("love it if you", {S::request});
  l.add("like it if you", {S::request});
  l.add("prefer it if you", {S::request});
  l.add("prefer that you", {S::request});
  l.add("prefer you", {S::request});
  l.many(
      "must|should|have to|has to|need to|needs to|can|could|may|might|would|shall|"
      "ought to|got to",
      S::modal);
  l.many(
      "but|so|because|since|as|then|though|although|whereas|while|meanwhile|and meanwhile|"
      "instead|in the meantime|also|however|besides that|otherwise|for now|right now|today",
      S::but_);
  l.many(
      "task|tasks|job|jobs|chore|chores|part|duty|duties|item|items|work|one|ones|the task|"
      "the job|the chore|activity|assignment|errand|sub task|subtask",
      S::place_noun);
  l.many(
      "it|that|this|them|those|these|please|thanks|thank you|really|honestly|actually|just|"
      "totally|so much|very|absolutely|kind of|sort of|a bit|quite|pretty|bit|little|is|"
      "are|am|was|were|be|been|being|to|for|with|of|about|at|on|in|by|up|out|off|over|into|"
      "from|myself|alone|all|only|both|each|some|any|already|now|later|today|again|too|"
      "as well|right|okay|ok|sure|fine|well|there|here|what|which|who|how|when|if|think|"
      "guess|feel|believe|say|said|know|mean|going|go|getting|keep|will be|would be|have|"
      "has|had|having|need|needs|needed|want|really need|could really|use|some|lot|a lot|"
      "much|more|most|than|ever|currently|soon|first|next|yet|still|even|probably|maybe|"
      "perhaps|definitely|certainly|surely|hey|oh|hmm|um|well then|alright|great|good|nice|"
      "anyway|thing|things|stuff|part of|share|myself",
      S::filler);
}

}  // namespace tandem::nl::detail
