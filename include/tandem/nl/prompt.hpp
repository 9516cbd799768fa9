// SPDX-License-Identifier: MIT
#pragma once
/// \file Prompt builders: commands (an instruction and one worked example per Lang2LTL
/// specification pattern) and preferences (the paper's appendix-B prompt, adapted to the
/// world's task names), plus the follow-up message that feeds an error back.
///
/// The command examples are a small curated set written for Tandem (not taken from the
/// Lang2LTL data); their formulas are the patterns' definitions, over the placeholders
/// `a b c d h` that lifting (`tandem/nl/lifting.hpp`) puts in the text.

#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/nl/detail/text.hpp>
#include <tandem/nl/llm_client.hpp>
#include <tandem/nl/translator.hpp>

namespace tandem::nl {

/// A worked example: an English command and its formula (Spot syntax).
struct PromptExample {
  std::string_view pattern;  ///< the Lang2LTL pattern it shows
  std::string_view text;
  std::string_view formula;
};

/// One example per Lang2LTL pattern (15), over the placeholders `a b c d h`.
const std::vector<PromptExample>& command_examples();

/// The paper's five preference examples (appendix B), over the letters it uses.
const std::vector<PromptExample>& preference_examples();

/// Messages asking for the formula of the command `text`, which may use only
/// `propositions` (empty: any). One system message, the examples as user/assistant turns,
/// then the text.
std::vector<ChatMessage> command_prompt(std::string_view text,
                                        const std::vector<std::string>& propositions);

/// Messages asking for the preference formula of `text` (the paper's prompt). The
/// examples' task letters are replaced by the world's task names when `tasks` is not
/// empty, and the tasks are listed.
std::vector<ChatMessage> preference_prompt(std::string_view text,
                                           const std::vector<std::string>& tasks);

/// The prompt for `kind`.
std::vector<ChatMessage> build_prompt(TextKind kind, std::string_view text,
                                      const std::vector<std::string>& propositions);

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

}  // namespace detail::prompt

inline std::vector<ChatMessage> command_prompt(std::string_view text,
                                               const std::vector<std::string>& propositions) {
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
  std::string ask = "Command: " + std::string(text);
  if (!propositions.empty())
    ask += "\n(Use only these propositions: " + detail::text::join(propositions, ", ") + ".)";
  messages.push_back({"user", std::move(ask)});
  return messages;
}

inline std::vector<ChatMessage> preference_prompt(std::string_view text,
                                                  const std::vector<std::string>& tasks) {
  // The paper's appendix B (Llama 2 chat; the [INST]/<<SYS>> wrapping is the chat
  // template's job, so the system line is a system message here).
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
  if (!tasks.empty()) user += "\nThe tasks are: " + detail::text::join(tasks, ", ") + ".\n";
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
                                             const std::vector<std::string>& propositions) {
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
