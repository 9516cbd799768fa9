// SPDX-License-Identifier: MIT
#pragma once
/// \file Prompt builders: commands (an instruction, one worked example per Lang2LTL
/// specification pattern, and household examples of tasks, deliveries and orders) and
/// preferences (the paper's appendix-B prompt, adapted to the world's task names and
/// words), plus the follow-up message that feeds an error back.
///
/// The command examples are a small curated set written for Tandem (not taken from the
/// Lang2LTL data or the household sets); the navigation ones are the patterns' definitions
/// over the placeholders `a b c d h` that lifting (`tandem/nl/lifting.hpp`) puts in the
/// text, the household ones follow `shared/notes/household-semantics.md` over names of
/// their own (`vacuum_hall`, `keys`, `shelf`), each with the propositions it may use.
///
/// The vocabulary is listed with its kinds and words, so that a model can name a task the
/// text mentions only by a pronoun ("vacuum room 1 before you mop it": `mop_room1` is "mop
/// room 1"), and knows that an object is picked up and a place is visited:
///
///     Use only these propositions: room1, vacuum_room1, mop_room1, book.
///     - room1: a place ("room 1", "room one")
///     - vacuum_room1: a task, vacuum done in room1 ("vacuum room 1", "vacuumed room 1")
///     - book: an object, true when a robot picks it up ("book", "the book")

#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/nl/detail/text.hpp>
#include <tandem/nl/llm_client.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl {

/// A worked example: an English command and its formula (Spot syntax).
struct PromptExample {
  std::string_view pattern;  ///< the Lang2LTL pattern it shows
  std::string_view text;
  std::string_view formula;
};

/// One example per Lang2LTL pattern (15), over the placeholders `a b c d h`.
const std::vector<PromptExample>& command_examples();

/// A household example: a command over its own vocabulary (`names`, as
/// `Vocabulary::from_names` reads them) and its formula.
struct HouseholdExample {
  std::string_view construction;  ///< the row of household-semantics.md it shows
  std::string_view text;
  std::string_view formula;
  std::vector<std::string> names;
};

/// Household commands: tasks, orders, deliveries, reactions, avoidance, "last".
const std::vector<HouseholdExample>& household_examples();

/// The lines that list `propositions` for a model: "Use only these propositions: a, b."
/// and, when any has a kind or words beyond its name, one line per proposition
/// ("- vacuum_room1: a task, vacuum done in room1 (\"vacuum room 1\", ...)").
std::string proposition_lines(const Vocabulary& propositions);

/// The paper's five preference examples (appendix B), over the letters it uses.
const std::vector<PromptExample>& preference_examples();

/// Messages asking for the formula of the command `text`, which may use only
/// `propositions` (empty: any). One system message, the examples as user/assistant turns
/// (navigation, then household), then the text with the propositions listed.
std::vector<ChatMessage> command_prompt(std::string_view text, const Vocabulary& propositions);

/// Messages asking for the preference formula of `text` (the paper's prompt). The
/// examples' task letters are replaced by the world's task names when `tasks` is not
/// empty, and the tasks are listed with their words. Only the vocabulary's tasks are
/// listed when it has any; else every name is taken for a task.
std::vector<ChatMessage> preference_prompt(std::string_view text, const Vocabulary& vocabulary);

/// The prompt for `kind`.
std::vector<ChatMessage> build_prompt(TextKind kind, std::string_view text,
                                      const Vocabulary& propositions);

/// The user turn that reports why `answer` was refused and asks again.
std::string retry_message(TextKind kind, std::string_view problem,
                          const std::vector<std::string>& propositions);

// Implementation

inline const std::vector<PromptExample>& command_examples() {
  static const std::vector<PromptExample> examples = {
      {"visit", "make sure that b and c both get a visit at some point", "F b & F c"},
      {"sequenced_visit", "head to a first, and once you are done there move on to c",
       "F(a & F c)"},
      {"ordered_visit", "you can go to d, but only after you have been to b", "(!d U b) & F d"},
      {"strictly_ordered_visit",
       "stop by a exactly one time and only later go to h, never returning to a before h",
       "(!h U a) & F h & (!a U (a U (!a U h)))"},
      {"patrolling", "keep circling between c and d forever", "G F c & G F d"},
      {"global_avoidance", "under no circumstances enter b or h", "G !b & G !h"},
      {"past_avoidance", "stay out of a until you have made it to c", "!a U c"},
      {"future_avoidance", "once you have passed through d, never set foot in b again",
       "G(d -> X G !b)"},
      {"upper_restricted_avoidance", "you may go to h, but not more than once",
       "!F(h & (h U (!h & (!h U F h))))"},
      {"lower_restricted_avoidance", "go to c on two separate occasions or more",
       "F(c & (c U (!c & (!c U F c))))"},
      {"exact_restricted_avoidance", "visit d precisely one time, no more and no less",
       "d M (!d | G(d | G !d))"},
      {"delayed_reaction", "every time a happens, make sure b happens sometime afterwards",
       "G(a -> F b)"},
      {"prompt_reaction", "whenever you see h, be at c at the very next step", "G(h -> X c)"},
      {"bound_delay", "d should hold at a step exactly when a holds at the step after it",
       "G(d <-> X a)"},
      {"wait", "remain at b until a becomes true", "b U a"},
  };
  return examples;
}

inline const std::vector<HouseholdExample>& household_examples() {
  static const std::vector<HouseholdExample> examples = {
      {"A before B",
       "Vacuum the hall before you mop it.",
       "(!mop_hall U vacuum_hall) & F mop_hall",
       {"hall", "vacuum_hall", "mop_hall"}},
      {"take X to Y, one term per object",
       "Take the keys and the mug to the shelf.",
       "F(keys & F shelf) & F(mug & F shelf)",
       {"keys", "mug", "shelf", "office"}},
      {"A, then B; never enter K",
       "Water the plants, then do the laundry, and stay out of the office the whole time.",
       "F(water_plants & F laundry) & G !office",
       {"water_plants", "laundry", "office"}},
      {"whenever A, B afterwards",
       "Whenever you take out the trash, do the dishes afterwards.",
       "G(trash -> F dishes)",
       {"trash", "dishes", "kitchen"}},
      {"A and B in any order; keep out of K until A",
       "Dust bedroom 1 and bedroom 2 in any order, and keep out of the study until you have "
       "dusted bedroom 1.",
       "F dust_bedroom1 & F dust_bedroom2 & (!study U dust_bedroom1)",
       {"bedroom1", "bedroom2", "study", "dust_bedroom1", "dust_bedroom2"}},
      {"do A last (after B and C)",
       "Mop room 1, room 2 and room 3, and mop room 2 last.",
       "F(mop_room1 & F mop_room2) & F(mop_room3 & F mop_room2)",
       {"room1", "room2", "room3", "mop_room1", "mop_room2", "mop_room3"}},
  };
  return examples;
}

inline const std::vector<PromptExample>& preference_examples() {
  static const std::vector<PromptExample> examples = {
      {"pair", "I'll handle the other tasks, so could you please focus on e and g?", "e & g"},
      {"human", "Leave a to me, and you can handle the other responsibilities.", "!a"},
      {"human", "Do not touch a", "!a"},
      {"human", "c will be done for you", "!c"},
      {"robot", "I'm frustrated with a and could really use your help.", "a"},
  };
  return examples;
}

namespace detail::prompt {

inline std::string syntax_help() {
  return "Write formulas in Spot's LTL syntax: ! (not), & (and), | (or), -> (implies), "
         "<-> (if and only if), X (next), F (eventually), G (always), U (until), "
         "W (weak until), R (release), parentheses, true, false. Put spaces around binary "
         "operators.";
}

/// Replaces whole-word occurrences of the letters `from[i]` by `to[i]` in `s`.
inline std::string replace_letters(std::string_view s, const std::vector<std::string>& from,
                                   const std::vector<std::string>& to) {
  std::string out;
  auto is_word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '\'';
  };
  std::size_t i = 0;
  while (i < s.size()) {
    if (!is_word(s[i])) {
      out += s[i++];
      continue;
    }
    std::size_t j = i;
    while (j < s.size() && is_word(s[j])) ++j;
    std::string word(s.substr(i, j - i));
    for (std::size_t k = 0; k < from.size(); ++k)
      if (word == from[k]) {
        word = to[k];
        break;
      }
    out += word;
    i = j;
  }
  return out;
}

/// What an entry is, for the list of propositions.
inline std::string kind_text(const VocabularyEntry& e) {
  switch (e.kind) {
    case EntryKind::place:
      return "a place";
    case EntryKind::object:
      return "an object, true when a robot picks it up";
    case EntryKind::task:
      break;
  }
  std::string t = "a task";
  if (!e.verb.empty() && !e.place.empty()) t += ", " + e.verb + " done in " + e.place;
  return t;
}

/// Up to three of the entry's phrases that are more than its name ("the a" is not).
inline std::vector<std::string> words_of(const VocabularyEntry& e) {
  std::string spaced = e.name;
  for (char& c : spaced)
    if (c == '_') c = ' ';
  std::vector<std::string> out;
  for (const auto& p : e.phrases) {
    const std::string_view bare =
        p.rfind("the ", 0) == 0 ? std::string_view(p).substr(4) : std::string_view(p);
    if (bare == e.name || bare == spaced) continue;
    out.push_back("\"" + p + "\"");
    if (out.size() == 3) break;
  }
  return out;
}

}  // namespace detail::prompt

inline std::string proposition_lines(const Vocabulary& propositions) {
  if (propositions.empty()) return {};
  std::string lines =
      "Use only these propositions: " + detail::text::join(propositions.names(), ", ") + ".";
  std::string described;
  bool worth_it = false;
  for (const VocabularyEntry& e : propositions.entries()) {
    const auto words = detail::prompt::words_of(e);
    worth_it = worth_it || e.kind != EntryKind::place || !words.empty();
    described += "\n- " + e.name + ": " + detail::prompt::kind_text(e);
    if (!words.empty()) described += " (" + detail::text::join(words, ", ") + ")";
  }
  return worth_it ? lines + described : lines;
}

inline std::vector<ChatMessage> command_prompt(std::string_view text,
                                               const Vocabulary& propositions) {
  std::string system =
      "You translate commands given to a team of robots into Linear Temporal Logic (LTL) "
      "formulas, read over finite traces. " +
      detail::prompt::syntax_help() +
      " The propositions are places to visit or tasks to do. Answer with the formula only, on "
      "one line, with no explanation.";
  std::vector<ChatMessage> messages{{"system", std::move(system)}};
  for (const auto& ex : command_examples()) {
    messages.push_back({"user", "Command: " + std::string(ex.text)});
    messages.push_back({"assistant", std::string(ex.formula)});
  }
  for (const auto& ex : household_examples()) {
    messages.push_back({"user", "Command: " + std::string(ex.text) + "\n" +
                                    proposition_lines(Vocabulary::from_names(ex.names))});
    messages.push_back({"assistant", std::string(ex.formula)});
  }
  std::string ask = "Command: " + std::string(text);
  if (!propositions.empty()) ask += "\n" + proposition_lines(propositions);
  messages.push_back({"user", std::move(ask)});
  return messages;
}

inline std::vector<ChatMessage> preference_prompt(std::string_view text,
                                                  const Vocabulary& vocabulary) {
  // The paper's appendix B (Llama 2 chat; the [INST]/<<SYS>> wrapping is the chat
  // template's job, so the system line is a system message here).
  std::vector<const VocabularyEntry*> entries;
  for (const VocabularyEntry& e : vocabulary.entries())
    if (e.kind == EntryKind::task) entries.push_back(&e);
  if (entries.empty())
    for (const VocabularyEntry& e : vocabulary.entries()) entries.push_back(&e);
  std::vector<std::string> tasks;
  for (const VocabularyEntry* e : entries) tasks.push_back(e->name);
  std::vector<std::string> from{"e", "g", "a", "c"};
  std::vector<std::string> to = from;
  if (!tasks.empty())
    for (std::size_t k = 0; k < from.size(); ++k) to[k] = tasks[k % tasks.size()];
  // Two different letters of one example must stay different tasks.
  if (tasks.size() == 1) to[1] = to[0] == "g" ? "b" : "g";
  std::string user =
      "The AI has been trained to answer questions, provide recommendations, and help with "
      "decision making. The AI needs to do task allocation with human. The AI follows user "
      "requests and understands user feelings. The AI should offer to help when needed.\n\n"
      "Translate the human-robot coordination conversation below into a logical expression "
      "regarding what the robot should do. If human requests the robot to do something, the AI "
      "should do it. If human is unwilling to or can't do something, the AI should do it. "
      "However, if human elects to do something, then the AI should not do it. For each human "
      "sentence, give a logic command for what the robot should do. Start your solution for "
      "each entry with \"Logical Command for AI:\" and put your expression in the quotes. Write "
      "the expression as task names joined by & (and), with ! (not) before a task the robot "
      "must not do.\n";
  if (!tasks.empty()) {
    user += "\nThe tasks are: " + detail::text::join(tasks, ", ") + ".\n";
    for (const VocabularyEntry* e : entries)
      if (const auto words = detail::prompt::words_of(*e); !words.empty())
        user += "- " + e->name + ": " + detail::text::join(words, ", ") + "\n";
  }
  user += "\n";
  for (const auto& ex : preference_examples()) {
    user += "Human Sentence: " + detail::prompt::replace_letters(ex.text, from, to) +
            " Logical Command for AI: \"" + detail::prompt::replace_letters(ex.formula, from, to) +
            "\"\n\n";
  }
  user += "Human Sentence: " + std::string(text) + " Logical Command for AI:";
  return {{"system", "You are a robot trying to do task allocation with human."},
          {"user", std::move(user)}};
}

inline std::vector<ChatMessage> build_prompt(TextKind kind, std::string_view text,
                                             const Vocabulary& propositions) {
  return kind == TextKind::command ? command_prompt(text, propositions)
                                   : preference_prompt(text, propositions);
}

inline std::string retry_message(TextKind kind, std::string_view problem,
                                 const std::vector<std::string>& propositions) {
  std::string m = "That answer could not be used: " + std::string(problem) + "\n";
  if (kind == TextKind::command) {
    m += "Answer again with only the LTL formula, on one line.";
  } else {
    m += "Answer again as: Logical Command for AI: \"...\" with a conjunction of task names, "
         "each possibly negated with !.";
  }
  if (!propositions.empty())
    m += " Use only these propositions: " + detail::text::join(propositions, ", ") + ".";
  return m;
}

}  // namespace tandem::nl
