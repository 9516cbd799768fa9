// SPDX-License-Identifier: MIT
#pragma once
/// \file The preference grammar's lexicon: the categories of the words people use to say who
/// does a task ("I'll do", "is yours", "could you", "I hate", "leave it to me"), as data.
///
/// The tasks themselves come from the `Vocabulary` through the command lexer
/// (`lex_command`): its task, place, task verb, number, list and exception edges are the
/// preference grammar's too. The phrases below are lower case, after the text front end has
/// expanded contractions ("don't" is "do not", "I'll" is "i will", "that's" is "that is").
/// A phrase of several words is one edge; where phrases overlap, the parse picks. A word no
/// phrase uses is skipped at a cost (see the end of the file).

#include <cstdint>
#include <string_view>

namespace tandem::nl::grammar {

/// The terminal categories of the preference grammar.
enum class PTerm : std::uint8_t {
  // Read from the command lexer's edges.
  task,          ///< a task of the vocabulary, any phrase ("the dishes", "mopping room 2")
  task_verbal,   ///< a task said as a verb phrase ("mop room 2", "do the dishes")
  place,         ///< a place where a task is done ("the study" in "except the study")
  task_verb,     ///< a verb of tasks, any form ("mop", "vacuuming", "hosing down")
  place_noun,    ///< "room", "rooms", "area"
  place_plural,  ///< "rooms" before numbers ("rooms 1 and 2")
  number,        ///< "1", "four"
  and_,          ///< and, as well as, plus
  or_,           ///< or
  comma,         ///< ,
  stop,          ///< . ; ! ?
  quantifier,    ///< all, all the, every, each
  // The preference lexicon's own.
  except,        ///< except, apart from, other than, but (not)
  conj,          ///< but, so, because, as, though, while: a boundary between clauses
  me,            ///< I, we: the person as the subject
  myself,        ///< myself, personally, on my own
  you,           ///< you, the robots, a robot, one of you, any of you
  nobody,        ///< no robot, none of you, neither of you
  mine,          ///< mine, my job, my own task, on me
  for_me,        ///< for me, with me (a favour asked: "could you do it for me"; no subject)
  yours,         ///< yours, your job, for you, down to you, falls to you, the robots' job
  be,            ///< is, are, am, will be
  do_,           ///< do, handle, take care of, deal with, take, take on, claim, focus on
  particle,      ///< over, on (take it over, take it on)
  like,          ///< like, love, enjoy, want to, would like to, fancy, would rather
  dislike,       ///< hate, dislike, struggle with, cannot face, refuse to, no time to, mind
  too_hard,      ///< too hard for me, too much for me
  help_with,     ///< help with, help me with, a hand with, need help with
  neg,           ///< not, never, do not, no need to
  neither,       ///< neither, neither of them (a reference, negated)
  let_me,        ///< let me, allow me
  leave,         ///< leave
  to_me,         ///< to me
  to_you,        ///< to you, over to you, to the robots
  alone,         ///< alone
  keep_away,     ///< keep away from, stay out of, hands off
  touch,         ///< touch, worry about, bother with
  hand_over,     ///< hand over, pass, give
  in_charge,     ///< in charge of, responsible for
  put,           ///< put, putting (you in charge)
  have,          ///< have, have got
  covered,       ///< covered, sorted, under control (I have X covered)
  done,          ///< done, taken care of, handled (X is done: the person has it)
  request,       ///< please, would you mind, it would be great if, I would be grateful if
  reference,     ///< it, them, that, those two, both, either, each of them, all of them
  everything,    ///< everything, all, the lot (the tasks listed before, or none)
  rest,          ///< the rest, the other tasks, everything else (no task named)
  which,         ///< which (a relative clause about the tasks just named)
  of,            ///< of ("of A, B and C, ...", "the watering of them")
  there_is,      ///< there is, there are (a list of tasks introduced)
  let_you,       ///< let you, allow you, let the robots (the person lets the robots do a task)
  likewise,      ///< likewise, the same for, same goes for (a clause again at other places)
  no_way,        ///< no way, no chance, not a chance (a refusal put first: "no way am I ...")
  split,         ///< split, share, divide up (the tasks of a verb, divided by the clauses after)
  through,       ///< through, to (a range of numbers: "rooms 1 through 3")
  rather,        ///< rather than, instead of (a boundary: the clause after is what is not wanted)
  other_places,  ///< the other rooms, the rest of the rooms (of the verb of a task said beside)
  correction,    ///< I mean, sorry, or rather (the tasks said next replace the ones just said)
  // Made by the preference lexer of the ones above.
  me_end,      ///< a word of the person that ends its clause ("Trash: me.")
  you_end,     ///< a word of the robots that ends its clause ("Plants: you.")
  task_place,  ///< a place where the vocabulary has a task ("room 1 is for you")
  count_,      ///< number of terms
};

/// One word or phrase of the preference lexicon.
// NOLINTNEXTLINE(clang-analyzer-optin.performance.Padding): the table's rows give phrase and term first
struct PreferenceWord {
  std::string_view phrase;  ///< lower-case words, separated by one space
  PTerm term;
  int count = -1;         ///< a reference's number ("those two": 2), or -1
  bool first = false;     ///< a reference to the first `count` tasks named ("the first two")
  bool contrast = false;  ///< a boundary that turns what follows against what came before
  bool object = false;    ///< the object form of a person ("me"): no subject after a verb
};

// clang-format off
/// The preference lexicon. Misspellings the writers of the household sets kept ("robts",
/// "urs", "niether") are here as words of their own when they are too short for the
/// one-edit correction of the lexer.
inline constexpr PreferenceWord preference_words[] = {
    // The person.
    {"i", PTerm::me}, {"we", PTerm::me}, {"ill", PTerm::me}, {"im", PTerm::me},
    {"id", PTerm::me}, {"i myself", PTerm::me}, {"me", PTerm::me, -1, false, false, true},
    {"myself", PTerm::myself}, {"personally", PTerm::myself}, {"on my own", PTerm::myself},
    {"by myself", PTerm::myself}, {"ourselves", PTerm::myself}, {"for myself", PTerm::myself},
    {"all by myself", PTerm::myself}, {"on our own", PTerm::myself},
    {"mine", PTerm::mine}, {"my job", PTerm::mine}, {"my task", PTerm::mine},
    {"my work", PTerm::mine}, {"my duty", PTerm::mine},
    {"my own job", PTerm::mine}, {"my own task", PTerm::mine}, {"my thing", PTerm::mine},
    {"my responsibility", PTerm::mine}, {"my chore", PTerm::mine}, {"my own", PTerm::mine},
    {"on me", PTerm::mine}, {"my department", PTerm::mine}, {"ours", PTerm::mine},
    {"our job", PTerm::mine}, {"all mine", PTerm::mine}, {"mine to do", PTerm::mine},
    {"my job to do", PTerm::mine}, {"my own thing", PTerm::mine},
    {"for me", PTerm::for_me}, {"for us", PTerm::for_me}, {"with me", PTerm::for_me},
    {"4 me", PTerm::for_me}, {"4 us", PTerm::for_me},
    {"with us", PTerm::for_me},
    // The robots.
    {"you", PTerm::you}, {"u", PTerm::you}, {"ur", PTerm::you}, {"ya", PTerm::you}, {"you robots", PTerm::you},
    {"u robots", PTerm::you}, {"robots", PTerm::you}, {"robot", PTerm::you},
    {"the robots", PTerm::you}, {"the robot", PTerm::you}, {"a robot", PTerm::you},
    {"one of you", PTerm::you}, {"one of u", PTerm::you}, {"one of you robots", PTerm::you},
    {"one of the robots", PTerm::you}, {"any of you", PTerm::you},
    {"any of you robots", PTerm::you}, {"any of u", PTerm::you}, {"you guys", PTerm::you},
    {"you all", PTerm::you}, {"you two", PTerm::you}, {"you lot", PTerm::you},
    {"bot", PTerm::you}, {"bots", PTerm::you}, {"robts", PTerm::you}, {"robot s", PTerm::you},
    {"team", PTerm::you}, {"the team", PTerm::you}, {"yourself", PTerm::you},
    {"yourselves", PTerm::you}, {"one of u robots", PTerm::you}, {"a robot or two", PTerm::you},
    {"no robot", PTerm::nobody}, {"no robots", PTerm::nobody}, {"none of you", PTerm::nobody},
    {"none of you robots", PTerm::nobody}, {"none of u", PTerm::nobody},
    {"neither of you", PTerm::nobody}, {"nobody", PTerm::nobody}, {"no one", PTerm::nobody},
    {"not one of you", PTerm::nobody}, {"nobody but me", PTerm::nobody},
    {"no one but me", PTerm::nobody}, {"nobody except me", PTerm::nobody},
    {"no one except me", PTerm::nobody}, {"no robot but me", PTerm::nobody}, {"none of the robots", PTerm::nobody},
    {"yours", PTerm::yours}, {"urs", PTerm::yours}, {"your job", PTerm::yours},
    {"your work", PTerm::yours}, {"your duty", PTerm::yours},
    {"your task", PTerm::yours}, {"your thing", PTerm::yours}, {"your chore", PTerm::yours},
    {"your responsibility", PTerm::yours}, {"ur job", PTerm::yours}, {"ur task", PTerm::yours},
    {"your department", PTerm::yours}, {"your own", PTerm::yours}, {"all yours", PTerm::yours},
    {"for you", PTerm::yours}, {"for u", PTerm::yours}, {"4 you", PTerm::yours}, {"4 u", PTerm::yours}, {"for you robots", PTerm::yours},
    {"for u robots", PTerm::yours}, {"for the robots", PTerm::yours},
    {"the robots job", PTerm::yours}, {"robots job", PTerm::yours},
    {"the robot job", PTerm::yours}, {"down to you", PTerm::yours},
    {"down to you robots", PTerm::yours}, {"up to you", PTerm::yours},
    {"up to you robots", PTerm::yours}, {"falls to you", PTerm::yours},
    {"falls to you robots", PTerm::yours}, {"on you", PTerm::yours},
    {"your job now", PTerm::yours}, {"yours to do", PTerm::yours}, {"ur thing", PTerm::yours},
    {"your business", PTerm::yours}, {"your problem", PTerm::yours},
    {"a robot job", PTerm::yours}, {"robot job", PTerm::yours}, {"a job for you", PTerm::yours},
    {"a job for the robots", PTerm::yours}, {"a job for a robot", PTerm::yours},
    {"to me", PTerm::to_me}, {"to myself", PTerm::to_me}, {"to us", PTerm::to_me},
    {"to you", PTerm::to_you}, {"to u", PTerm::to_you}, {"to you robots", PTerm::to_you},
    {"to the robots", PTerm::to_you}, {"to u robots", PTerm::to_you},
    {"over to you", PTerm::to_you}, {"over to you robots", PTerm::to_you},
    {"over to u", PTerm::to_you}, {"over to the robots", PTerm::to_you},
    // Being and doing.
    {"is", PTerm::be}, {"are", PTerm::be}, {"am", PTerm::be}, {"was", PTerm::be},
    {"stays", PTerm::be}, {"stay", PTerm::be}, {"remains", PTerm::be}, {"remain", PTerm::be},
    {"will be", PTerm::be}, {"would be", PTerm::be}, {"are both", PTerm::be},
    {"are all", PTerm::be}, {"is all", PTerm::be}, {"are each", PTerm::be},
    {"has been", PTerm::be}, {"have been", PTerm::be}, {"is now", PTerm::be},
    {"are now", PTerm::be}, {"is still", PTerm::be}, {"should be", PTerm::be},
    {"do", PTerm::do_}, {"does", PTerm::do_}, {"doing", PTerm::do_}, {"did", PTerm::do_},
    {"handle", PTerm::do_}, {"handling", PTerm::do_}, {"handles", PTerm::do_},
    {"look after", PTerm::do_}, {"looking after", PTerm::do_}, {"see to", PTerm::do_},
    {"seeing to", PTerm::do_},
    {"take care of", PTerm::do_}, {"taking care of", PTerm::do_},
    {"takes care of", PTerm::do_}, {"deal with", PTerm::do_}, {"dealing with", PTerm::do_},
    {"focus on", PTerm::do_}, {"focusing on", PTerm::do_}, {"work on", PTerm::do_},
    {"working on", PTerm::do_}, {"see to", PTerm::do_}, {"tackle", PTerm::do_},
    {"tackling", PTerm::do_}, {"manage", PTerm::do_}, {"look after", PTerm::do_},
    {"take", PTerm::do_}, {"taking", PTerm::do_}, {"takes", PTerm::do_},
    {"take over", PTerm::do_}, {"taking over", PTerm::do_}, {"take on", PTerm::do_},
    {"taking on", PTerm::do_}, {"claim", PTerm::do_}, {"claiming", PTerm::do_},
    {"got", PTerm::do_}, {"cover", PTerm::do_}, {"covering", PTerm::do_},
    {"sort out", PTerm::do_}, {"sort", PTerm::do_}, {"am on", PTerm::do_},
    {"are on", PTerm::do_}, {"be responsible for", PTerm::do_}, {"get on with", PTerm::do_},
    {"over", PTerm::particle}, {"on", PTerm::particle},
    {"like", PTerm::like}, {"likes", PTerm::like}, {"love", PTerm::like},
    {"loves", PTerm::like}, {"enjoy", PTerm::like}, {"enjoys", PTerm::like},
    {"want", PTerm::like}, {"want to", PTerm::like}, {"wants to", PTerm::like},
    {"would like", PTerm::like}, {"would like to", PTerm::like}, {"would love", PTerm::like},
    {"would love to", PTerm::like}, {"fancy", PTerm::like}, {"prefer", PTerm::like},
    {"prefer to", PTerm::like}, {"would prefer", PTerm::like}, {"happy to", PTerm::like},
    {"glad to", PTerm::like}, {"keen to", PTerm::like}, {"keen on", PTerm::like},
    {"planning to", PTerm::like}, {"plan to", PTerm::like}, {"intend to", PTerm::like},
    {"insist on", PTerm::like}, {"would rather", PTerm::like}, {"rather", PTerm::like},
    {"volunteer to", PTerm::like}, {"wish", PTerm::like}, {"wish to", PTerm::like},
    {"hate", PTerm::dislike}, {"hates", PTerm::dislike}, {"dislike", PTerm::dislike},
    {"detest", PTerm::dislike}, {"loathe", PTerm::dislike}, {"can not stand", PTerm::dislike},
    {"struggling with", PTerm::dislike}, {"struggle with", PTerm::dislike},
    {"struggling", PTerm::dislike}, {"can not face", PTerm::dislike},
    {"could not face", PTerm::dislike}, {"refuse to", PTerm::dislike},
    {"refuse", PTerm::dislike}, {"mind", PTerm::dislike}, {"tired of", PTerm::dislike},
    {"sick of", PTerm::dislike}, {"fed up with", PTerm::dislike},
    {"frustrated with", PTerm::dislike}, {"frustrated by", PTerm::dislike},
    {"frustrated", PTerm::dislike}, {"have no time to", PTerm::dislike},
    {"have no time for", PTerm::dislike}, {"no time to", PTerm::dislike},
    {"no time for", PTerm::dislike}, {"no time", PTerm::dislike},
    {"have not the time to", PTerm::dislike}, {"have not got time to", PTerm::dislike},
    {"have not got the time to", PTerm::dislike}, {"have not got time for", PTerm::dislike},
    {"too tired to", PTerm::dislike}, {"too tired for", PTerm::dislike},
    {"too busy to", PTerm::dislike}, {"too busy for", PTerm::dislike},
    {"too busy", PTerm::dislike}, {"exhausted", PTerm::dislike}, {"tired", PTerm::dislike},
    {"sick", PTerm::dislike}, {"ill", PTerm::dislike}, {"unwell", PTerm::dislike},
    {"poorly", PTerm::dislike}, {"not well", PTerm::dislike}, {"sick of", PTerm::dislike},
    {"not feeling well", PTerm::dislike}, {"under the weather", PTerm::dislike},
    {"tired of", PTerm::dislike}, {"so tired", PTerm::dislike}, {"too tired", PTerm::dislike}, {"shattered", PTerm::dislike},
    {"worn out", PTerm::dislike}, {"swamped", PTerm::dislike}, {"overwhelmed", PTerm::dislike},
    {"not good at", PTerm::dislike}, {"bad at", PTerm::dislike}, {"terrible at", PTerm::dislike},
    {"hopeless at", PTerm::dislike}, {"dread", PTerm::dislike}, {"dreading", PTerm::dislike},
    {"done with", PTerm::dislike}, {"bored of", PTerm::dislike}, {"behind on", PTerm::dislike},
    {"can not be bothered with", PTerm::dislike}, {"can not be bothered to", PTerm::dislike},
    {"not in the mood for", PTerm::dislike}, {"not up to", PTerm::dislike},
    {"too much for me", PTerm::too_hard}, {"too hard for me", PTerm::too_hard},
    {"too difficult for me", PTerm::too_hard}, {"too heavy for me", PTerm::too_hard},
    {"a struggle for me", PTerm::too_hard}, {"too hard", PTerm::too_hard},
    {"too much", PTerm::too_hard}, {"too difficult", PTerm::too_hard},
    {"beyond me", PTerm::too_hard}, {"a pain", PTerm::too_hard},
    {"a nightmare", PTerm::too_hard}, {"driving me crazy", PTerm::too_hard},
    {"help with", PTerm::help_with}, {"help me with", PTerm::help_with},
    {"help me out with", PTerm::help_with}, {"help out with", PTerm::help_with},
    {"a hand with", PTerm::help_with}, {"some help with", PTerm::help_with},
    {"need help with", PTerm::help_with}, {"need a hand with", PTerm::help_with},
    {"need some help with", PTerm::help_with}, {"have help with", PTerm::help_with},
    {"have some help with", PTerm::help_with}, {"get a hand with", PTerm::help_with},
    {"get some help with", PTerm::help_with}, {"get help with", PTerm::help_with},
    {"use a hand with", PTerm::help_with}, {"use some help with", PTerm::help_with},
    {"use your help with", PTerm::help_with}, {"assistance with", PTerm::help_with},
    {"lend a hand with", PTerm::help_with}, {"give me a hand with", PTerm::help_with},
    {"help", PTerm::help_with}, {"help me", PTerm::help_with}, {"need help", PTerm::help_with},
    {"use your help", PTerm::help_with}, {"need your help", PTerm::help_with},
    {"a hand", PTerm::help_with}, {"some help", PTerm::help_with},
    {"need your help with", PTerm::help_with}, {"help me out", PTerm::help_with},
    // Negation.
    {"not", PTerm::neg}, {"never", PTerm::neg}, {"do not", PTerm::neg},
    {"does not", PTerm::neg}, {"did not", PTerm::neg}, {"no", PTerm::neg},
    {"no need to", PTerm::neg}, {"no need for", PTerm::neg}, {"no need", PTerm::neg},
    {"there is no need", PTerm::neg}, {"there is no need for", PTerm::neg},
    {"there is no need to", PTerm::neg}, {"will not", PTerm::neg}, {"would not", PTerm::neg},
    {"should not", PTerm::neg}, {"must not", PTerm::neg}, {"need not", PTerm::neg},
    {"can not", PTerm::neg}, {"could not", PTerm::neg}, {"shall not", PTerm::neg},
    {"is not", PTerm::neg}, {"are not", PTerm::neg}, {"am not", PTerm::neg},
    {"have not", PTerm::neg}, {"has not", PTerm::neg}, {"do not need to", PTerm::neg},
    {"not need to", PTerm::neg}, {"do not have to", PTerm::neg}, {"not have to", PTerm::neg},
    {"neither", PTerm::neither}, {"neither of those", PTerm::neither},
    {"neither of them", PTerm::neither}, {"neither of these", PTerm::neither},
    {"neither one", PTerm::neither}, {"niether", PTerm::neither}, {"nor", PTerm::neither},
    {"none of those", PTerm::neither}, {"none of them", PTerm::neither},
    {"none of it", PTerm::neither},
    // Giving and keeping.
    {"let me", PTerm::let_me}, {"allow me", PTerm::let_me}, {"let us", PTerm::let_me},
    {"lemme", PTerm::let_me}, {"letting me", PTerm::let_me},
    {"letting you", PTerm::let_you}, {"letting u", PTerm::let_you},
    {"permit you", PTerm::let_you}, {"permit the robots", PTerm::let_you},
    {"permit a robot", PTerm::let_you}, {"permit any of you", PTerm::let_you},
    {"have the robots", PTerm::let_you}, {"having the robots", PTerm::let_you},
    {"have a robot", PTerm::let_you}, {"having a robot", PTerm::let_you},
    {"have one of you", PTerm::let_you}, {"having one of you", PTerm::let_you},
    {"have you robots", PTerm::let_you}, {"having you robots", PTerm::let_you},
    {"letting the robots", PTerm::let_you}, {"letting a robot", PTerm::let_you},
    {"letting one of you", PTerm::let_you}, {"letting any of you", PTerm::let_you},
    {"let you", PTerm::let_you}, {"let u", PTerm::let_you}, {"allow you", PTerm::let_you},
    {"let you robots", PTerm::let_you}, {"let the robots", PTerm::let_you},
    {"let a robot", PTerm::let_you}, {"let one of you", PTerm::let_you},
    {"let any of you", PTerm::let_you}, {"allow the robots", PTerm::let_you},
    {"leave", PTerm::leave}, {"leaving", PTerm::leave}, {"leave it to", PTerm::leave},
    {"alone", PTerm::alone}, {"well alone", PTerm::alone}, {"be", PTerm::alone},
    {"keep away from", PTerm::keep_away}, {"keep well away from", PTerm::keep_away},
    {"stay away from", PTerm::keep_away}, {"stay well away from", PTerm::keep_away},
    {"stay out of", PTerm::keep_away}, {"keep out of", PTerm::keep_away},
    {"keep off", PTerm::keep_away}, {"hands off", PTerm::keep_away},
    {"steer clear of", PTerm::keep_away}, {"stay clear of", PTerm::keep_away},
    {"keep your hands off", PTerm::keep_away}, {"keep away from both", PTerm::keep_away},
    {"touch", PTerm::touch}, {"touches", PTerm::touch}, {"touching", PTerm::touch}, {"worry about", PTerm::touch},
    {"bother with", PTerm::touch}, {"bothered with", PTerm::touch}, {"bother", PTerm::touch},
    {"mess with", PTerm::touch}, {"interfere with", PTerm::touch}, {"go near", PTerm::touch},
    {"near", PTerm::touch}, {"anywhere near", PTerm::touch},
    {"get involved with", PTerm::touch}, {"lay a finger on", PTerm::touch},
    {"worrying about", PTerm::touch}, {"be bothered with", PTerm::touch},
    {"hand over", PTerm::hand_over}, {"handing over", PTerm::hand_over},
    {"hand", PTerm::hand_over}, {"handing", PTerm::hand_over}, {"pass", PTerm::hand_over},
    {"passing", PTerm::hand_over}, {"pass on", PTerm::hand_over}, {"give", PTerm::hand_over},
    {"giving", PTerm::hand_over}, {"hand off", PTerm::hand_over},
    {"delegate", PTerm::hand_over}, {"delegating", PTerm::hand_over},
    {"assign", PTerm::hand_over}, {"assigning", PTerm::hand_over},
    {"in charge of", PTerm::in_charge}, {"responsible for", PTerm::in_charge},
    {"put", PTerm::put}, {"putting", PTerm::put},
    {"have", PTerm::have}, {"have got", PTerm::have}, {"has got", PTerm::have},
    {"covered", PTerm::covered}, {"sorted", PTerm::covered}, {"under control", PTerm::covered},
    {"in hand", PTerm::covered}, {"sorted out", PTerm::covered},
    {"done", PTerm::done}, {"taken care of", PTerm::done}, {"handled", PTerm::done},
    {"covered", PTerm::done}, {"sorted", PTerm::done}, {"finished", PTerm::done},
    {"dealt with", PTerm::done}, {"already done", PTerm::done}, {"been done", PTerm::done},
    {"already taken care of", PTerm::done}, {"sorted out", PTerm::done},
    // Asking.
    {"please", PTerm::request}, {"pls", PTerm::request}, {"plz", PTerm::request},
    {"kindly", PTerm::request}, {"would you mind", PTerm::request},
    {"could i trouble you to", PTerm::request}, {"may i trouble you to", PTerm::request},
    {"could i ask you to", PTerm::request}, {"may i ask you to", PTerm::request},
    {"do you mind", PTerm::request}, {"would one of you mind", PTerm::request},
    {"would any of you mind", PTerm::request}, {"would you robots mind", PTerm::request},
    {"be grateful if", PTerm::request}, {"grateful if", PTerm::request},
    {"it would be great if", PTerm::request}, {"would be great if", PTerm::request},
    {"love it if", PTerm::request}, {"like it if", PTerm::request},
    {"appreciate it if", PTerm::request}, {"if you could", PTerm::request},
    {"if you can", PTerm::request}, {"if one of you could", PTerm::request},
    {"how about", PTerm::request}, {"would be lovely if", PTerm::request},
    {"it would help if", PTerm::request}, {"prefer it if", PTerm::request},
    {"be very grateful if", PTerm::request}, {"is very welcome to", PTerm::request},
    {"is welcome to", PTerm::request}, {"are welcome to", PTerm::request},
    // References.
    {"it", PTerm::reference}, {"them", PTerm::reference}, {"that", PTerm::reference},
    {"this", PTerm::reference}, {"those", PTerm::reference}, {"these", PTerm::reference},
    {"that one", PTerm::reference}, {"this one", PTerm::reference},
    {"its", PTerm::reference}, {"her", PTerm::reference}, {"him", PTerm::reference}, {"each of them", PTerm::reference},
    {"each of those", PTerm::reference}, {"either", PTerm::reference},
    {"either of them", PTerm::reference}, {"either of those", PTerm::reference},
    {"all of them", PTerm::reference}, {"all of those", PTerm::reference},
    {"all of these", PTerm::reference}, {"all of it", PTerm::reference},
    {"that bit", PTerm::reference}, {"that part", PTerm::reference},
    {"that job", PTerm::reference}, {"that task", PTerm::reference},
    {"that chore", PTerm::reference}, {"those tasks", PTerm::reference},
    {"those jobs", PTerm::reference}, {"those chores", PTerm::reference},
    {"both", PTerm::reference, 2}, {"both of them", PTerm::reference, 2},
    {"both of those", PTerm::reference, 2}, {"both of these", PTerm::reference, 2},
    {"them both", PTerm::reference, 2}, {"those two", PTerm::reference, 2},
    {"these two", PTerm::reference, 2}, {"the two of them", PTerm::reference, 2},
    {"those three", PTerm::reference, 3}, {"these three", PTerm::reference, 3},
    {"all three", PTerm::reference, 3}, {"all three of them", PTerm::reference, 3},
    {"those four", PTerm::reference, 4}, {"all four", PTerm::reference, 4},
    {"all four of them", PTerm::reference, 4},
    {"the last two", PTerm::reference, 2}, {"the last three", PTerm::reference, 3},
    {"the last one", PTerm::reference, 1}, {"the first two", PTerm::reference, 2, true},
    {"the first three", PTerm::reference, 3, true}, {"the first one", PTerm::reference, 1, true},
    {"everything", PTerm::everything}, {"all", PTerm::everything},
    {"the lot", PTerm::everything}, {"all the tasks", PTerm::everything},
    {"every task", PTerm::everything}, {"all tasks", PTerm::everything},
    {"each task", PTerm::everything}, {"all the chores", PTerm::everything},
    {"all of the tasks", PTerm::everything}, {"all the jobs", PTerm::everything},
    {"the whole lot", PTerm::everything}, {"all of that", PTerm::everything},
    {"the rest", PTerm::rest}, {"the other tasks", PTerm::rest}, {"other tasks", PTerm::rest},
    {"the others", PTerm::rest}, {"everything else", PTerm::rest}, {"all else", PTerm::rest},
    {"anything else", PTerm::rest}, {"the remaining tasks", PTerm::rest},
    {"the remainder", PTerm::rest}, {"the other chores", PTerm::rest},
    {"the other jobs", PTerm::rest}, {"the other responsibilities", PTerm::rest},
    {"other responsibilities", PTerm::rest}, {"the other things", PTerm::rest},
    {"the rest of the tasks", PTerm::rest}, {"the rest of it", PTerm::rest},
    {"whatever is left", PTerm::rest}, {"the other ones", PTerm::rest},
    {"the other rooms", PTerm::other_places}, {"all the other rooms", PTerm::other_places},
    {"the rest of the rooms", PTerm::other_places}, {"the remaining rooms", PTerm::other_places},
    {"every other room", PTerm::other_places}, {"the others rooms", PTerm::other_places},
    // Structure.
    {"which", PTerm::which}, {"which one", PTerm::which},
    {"of", PTerm::of},
    {"there is", PTerm::there_is}, {"there are", PTerm::there_is},
    {"except", PTerm::except}, {"except for", PTerm::except}, {"apart from", PTerm::except},
    {"aside from", PTerm::except}, {"other than", PTerm::except}, {"but not", PTerm::except},
    {"besides", PTerm::except}, {"excluding", PTerm::except}, {"save for", PTerm::except},
    {"with the exception of", PTerm::except}, {"not including", PTerm::except},
    {"but", PTerm::except}, {"except that", PTerm::except},
    {"but", PTerm::conj, -1, false, true},
    {"rather than", PTerm::rather}, {"instead of", PTerm::rather}, {"so", PTerm::conj}, {"because", PTerm::conj}, {"as", PTerm::conj},
    {"though", PTerm::conj, -1, false, true}, {"although", PTerm::conj, -1, false, true}, {"while", PTerm::conj},
    {"whereas", PTerm::conj}, {"since", PTerm::conj}, {"and so", PTerm::conj},
    {"then", PTerm::conj}, {"however", PTerm::conj, -1, false, true}, {"meanwhile", PTerm::conj},
    {"cause", PTerm::conj}, {"cos", PTerm::conj}, {"coz", PTerm::conj},
    {"and then", PTerm::conj}, {"but also", PTerm::conj}, {"so that", PTerm::conj},
    {"also", PTerm::conj}, {"and also", PTerm::conj}, {"anyway", PTerm::conj},
    {"but instead", PTerm::conj, -1, false, true}, {"instead", PTerm::conj, -1, false, true},
    {"likewise", PTerm::likewise}, {"likewise for", PTerm::likewise},
    {"and likewise", PTerm::likewise}, {"and likewise for", PTerm::likewise},
    {"same for", PTerm::likewise}, {"the same for", PTerm::likewise},
    {"and the same for", PTerm::likewise}, {"same with", PTerm::likewise},
    {"the same with", PTerm::likewise}, {"same goes for", PTerm::likewise},
    {"the same goes for", PTerm::likewise}, {"ditto for", PTerm::likewise},
    {"split", PTerm::split}, {"split up", PTerm::split}, {"share", PTerm::split},
    {"share out", PTerm::split}, {"divide", PTerm::split}, {"divide up", PTerm::split},
    {"we split", PTerm::split}, {"we share", PTerm::split}, {"we can split", PTerm::split},
    {"we will split", PTerm::split}, {"lets split", PTerm::split}, {"lets share", PTerm::split},
    {"through", PTerm::through}, {"thru", PTerm::through}, {"to", PTerm::through},
    {"i mean", PTerm::correction}, {"i meant", PTerm::correction}, {"sorry", PTerm::correction},
    {"no wait", PTerm::correction}, {"wait no", PTerm::correction}, {"or rather", PTerm::correction},
    {"scratch that", PTerm::correction}, {"make that", PTerm::correction},
    {"bar", PTerm::except},
    // Scots negations ("dinnae touch the plants").
    {"dinnae", PTerm::neg}, {"dinna", PTerm::neg}, {"didnae", PTerm::neg}, {"disnae", PTerm::neg},
    {"cannae", PTerm::neg}, {"canna", PTerm::neg}, {"wouldnae", PTerm::neg},
    {"widnae", PTerm::neg}, {"couldnae", PTerm::neg}, {"shouldnae", PTerm::neg},
    {"willnae", PTerm::neg}, {"winnae", PTerm::neg}, {"isnae", PTerm::neg}, {"wasnae", PTerm::neg},
    {"no way", PTerm::no_way}, {"no chance", PTerm::no_way}, {"not a chance", PTerm::no_way},
    {"not a hope", PTerm::no_way}, {"no way on earth", PTerm::no_way},
};
// clang-format on

/// Words that carry no meaning for the preference grammar: skipped at a small cost.
inline constexpr std::string_view preference_fillers =
    "the|a|an|to|really|honestly|just|very|quite|actually|right|okay|ok|yeah|yes|oh|well|now|"
    "today|tonight|lately|always|too|thanks|thank|if|possibly|officially|for|would|will|shall|"
    "can|could|should|must|may|might|need|needs|going|gonna|about|with|at|in|from|any|some|my|"
    "our|lol|ugh|hey|hi|um|hmm|alright|goodness|sure|fine|guys|please|pls|plz|kindly|also|"
    "still|do|does|have|has|had|been|being|got|get|gets|instead|together|again|every|single|"
    "so|absolutely|completely|totally|definitely|certainly|surely|probably|maybe|perhaps|"
    "even|ever|yet|already|mostly|usually|normally|generally|basically|literally|seriously|"
    "teh|thx|ty|yep|nah|um|er|erm|like|let|us|off|up|down|out|then|by|as|that|this|there|"
    "here|one|ones|kind|sort|bit|little|much|lot|lots|bunch|whole|own|other|later|soon";

/// Phrases that carry no meaning for the preference grammar (every word of one is filler
/// where the whole phrase is said): politeness and time ("no worries", "from now on").
inline constexpr std::string_view preference_filler_phrases =
    "thank you|thank you very much|no worries|no problem|no rush|from now on|for good|"
    "if you please|if that is alright|if that is alright with you|if that is ok|"
    "if that is okay|if that is fine|if that is all right|if you would not mind|"
    "if you do not mind|if you will|on the other hand|to be honest|in the meantime|"
    "after dinner|this weekend|that is fine|that would be lovely|that would be great|"
    "that would be lovely|as well|of course|for now|at the moment|right now|for the day|"
    "this week|next week|every day|each day|all day|at all|for a change|as usual|okay|"
    "you know|i guess|i think|i suppose|i am afraid|to be fair|in a bit|"
    "one of those days|be a darling|be a dear|that is all|ever so|so much|for once|"
    "i would be ever so grateful|i would be grateful|that would be great thanks|"
    "is fine by me|is fine with me|is ok by me|is ok with me|is okay by me|is okay with me|"
    "fine by me|fine with me|ok by me|ok with me|okay by me|okay with me|"
    "if it is not too much to ask|if it is not too much trouble|i think it best that|"
    "i think it best if|it is best that|it is best if|it would be best if|it would be best that";

/// Phrases that leave open who does a task ("someone should do the dishes", "either of us
/// can", "up to whoever") or whether it is done by the person at all ("I may or may not",
/// "maybe not", "it depends"): a preference with one says nobody's share, and is refused.
inline constexpr std::string_view preference_open_phrases =
    "someone|somebody|some one|whoever|whomever|one of us|either of us|either one of us|"
    "any of us|you or me|you or i|me or you|i or you|either you or|either me or|either i or|"
    "may or may not|maybe not|might not|i might|we might|not sure|unsure|undecided|"
    "can not decide|cannot decide|cant decide|not decided|have not decided|depends on|"
    "it depends|whether i|whether we|whether you|whether to|do not care who|dont care who|"
    "does not matter who|doesnt matter who|do not mind who|dont mind who|do not mind about|"
    "dont mind about|let us get|lets get";

/// Phrases with which the person takes back what they just said ("you do the dishes - no
/// wait, I'll do them"; the lexer adds "no" said alone): a task given one way and then the
/// other across one is given the later way.
inline constexpr std::string_view preference_retractions =
    "i mean|i meant|sorry|no wait|wait|hang on|hold on|scratch that|or rather|"
    "make that|on second thought|on second thoughts|correction|my mistake|my bad";

/// The cost of skipping a word: filler, a known word the parse did not use, a word of the
/// person or the robots (a subject left out can turn a reading round), a negation (it
/// would), a word no lexicon knows.
inline constexpr double pskip_filler = 0.3;
inline constexpr double pskip_known = 1.5;
inline constexpr double pskip_person = 2.5;
inline constexpr double pskip_negation = 4.0;
inline constexpr double pskip_unknown = 3.0;
inline constexpr double pskip_punctuation = 0.2;
/// A sentence's end (. ; ! ?) costs more: no clause runs over one, and a parse that skips one
/// inside a clause is dearer than those that end the clause there.
inline constexpr double pskip_stop = 2.0;

}  // namespace tandem::nl::grammar
