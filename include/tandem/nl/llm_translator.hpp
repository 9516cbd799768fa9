// SPDX-License-Identifier: MIT
#pragma once
/// \file `LlmTranslator<Client>`: a `Translator` that asks a chat model (any `LlmClient`),
/// reads the formula out of its answer, checks it, and asks again with the error fed back.
///
/// For a command, the places and objects of the text are first lifted to placeholders
/// (`tandem/nl/lifting.hpp`) so that the model sees `go to a, then b`, and its formula is
/// lowered back to the vocabulary's names; a text that mentions a task is sent as written
/// (a task is a verb and its object: the model must see both). The prompt lists the
/// propositions the model may use with their kinds and words (`tandem/nl/prompt.hpp`). Each answer is read by `read_answer`: the
/// candidates of `formula_candidates` are parsed in order (Spot infix, then LBT prefix);
/// the first that parses, uses only the allowed propositions and, for a preference, is a
/// conjunction of task literals, wins. Otherwise the model is told what was wrong and asked
/// again, at most `max_attempts` times in all; then a `TranslationError` lists every
/// attempt. A failure of the model server itself (`LlmError`) ends the translation at once,
/// as a `TranslationError` saying so (the client has its own retries).
///
/// `LlmTranslatorOptions::time_budget` bounds one translation as a whole: every model call,
/// every retry of the client and every wait between them. The translator hands its
/// deadline to the client in each `ChatRequest` and asks no more once it has passed.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/ltl/print.hpp>
#include <tandem/nl/detail/text.hpp>
#include <tandem/nl/extract.hpp>
#include <tandem/nl/gbnf.hpp>
#include <tandem/nl/lifting.hpp>
#include <tandem/nl/llm_client.hpp>
#include <tandem/nl/prompt.hpp>
#include <tandem/nl/safe_text.hpp>
#include <tandem/nl/translator.hpp>

namespace tandem::nl {

/// The outcome of reading one answer.
struct AnswerReading {
  std::optional<ltl::Formula> formula;  ///< set when the answer was usable
  std::string problem;                  ///< else why not (for the retry message)
  explicit operator bool() const noexcept { return formula.has_value(); }
};

/// Reads the formula of a `kind` answer that may use only `allowed` (empty: any).
AnswerReading read_answer(std::string_view answer, TextKind kind,
                          const std::vector<std::string>& allowed);

/// Is `f` a preference: `true`, or a conjunction of task literals?
bool is_preference_formula(ltl::Formula f);

struct LlmTranslatorOptions {
  int max_attempts = 3;  ///< model calls per text, the first included (at least 1)
  double temperature = 0.0;
  int max_tokens = 256;
  std::optional<std::uint64_t> seed;
  bool lift = true;        ///< lift the referring expressions of commands
  bool constrain = false;  ///< send a GBNF grammar (llama.cpp) that allows only formulas
  /// The wall-clock budget of one `translate`, all model calls and waits included;
  /// nullopt: no bound but the client's own.
  std::optional<std::chrono::milliseconds> time_budget;
};

template <class Client>
class LlmTranslator {
  static_assert(detail::HasComplete<Client>,
                "tandem::nl::LlmTranslator: Client must provide `ChatResponse complete(const "
                "ChatRequest&)`; see tandem/nl/llm_client.hpp");

 public:
  explicit LlmTranslator(Client client, LlmTranslatorOptions options = {})
      : client_(std::forward<Client>(client)), options_(options) {}

  /// The formula of `request.text`; throws TranslationError.
  ltl::Formula translate(const TranslationRequest& request);

  Client& client() noexcept { return client_; }
  const LlmTranslatorOptions& options() const noexcept { return options_; }

 private:
  Client client_;
  LlmTranslatorOptions options_;
};

// Implementation

inline bool is_preference_formula(ltl::Formula f) {
  if (f.is_tt() || f.is_literal()) return true;
  if (f.op() != ltl::Op::conjunction) return false;
  for (ltl::Formula k : f.children())
    if (!k.is_literal()) return false;
  return true;
}

inline AnswerReading read_answer(std::string_view answer, TextKind kind,
                                 const std::vector<std::string>& allowed) {
  const auto candidates = formula_candidates(answer);
  if (candidates.empty()) return {std::nullopt, "the answer is empty"};
  std::string first_problem;
  auto note = [&](std::string p) {
    if (first_problem.empty()) first_problem = std::move(p);
  };
  for (const auto& c : candidates) {
    ltl::ParseResult r = ltl::try_parse(c);
    if (!r) {
      const std::string infix_error = r.error ? std::string(r.error->what()) : "does not parse";
      r = ltl::try_parse_prefix(c);
      if (!r) {
        note("`" + c + "` is not a formula: " + infix_error);
        continue;
      }
    }
    const ltl::Formula f = *r.formula;
    // A name the vocabulary does not bound is still printed: no control characters in it.
    std::string hidden;
    for (const auto& ap : ltl::atomic_propositions(f))
      if (hidden.empty() && printable(ap) != ap) hidden = printable(ap);
    if (!hidden.empty()) {
      note("`" + c + "` names a proposition with control characters: \"" + hidden + "\"");
      continue;
    }
    if (!allowed.empty()) {
      std::vector<std::string> unknown;
      for (const auto& ap : ltl::atomic_propositions(f))
        if (std::find(allowed.begin(), allowed.end(), ap) == allowed.end()) unknown.push_back(ap);
      if (!unknown.empty()) {
        note("`" + c + "` uses " + (unknown.size() == 1 ? "a proposition" : "propositions") +
             " outside the vocabulary: " + detail::text::join(unknown, ", ") +
             " (allowed: " + detail::text::join(allowed, ", ") + ")");
        continue;
      }
    }
    if (kind == TextKind::preference && f.is_ff()) {
      note("`" + c + "` contradicts itself: it asks the robots both to do a task and not to");
      continue;
    }
    if (kind == TextKind::preference && !is_preference_formula(f)) {
      note("`" + c +
           "` is not a preference: write a conjunction of task names, each possibly "
           "negated, such as `a & !b`");
      continue;
    }
    return {f, {}};
  }
  return {std::nullopt, first_problem};
}

template <class Client>
ltl::Formula LlmTranslator<Client>::translate(const TranslationRequest& request) {
  const TextKind kind = request.kind;
  std::optional<LiftedText> lifted;
  Vocabulary shown = request.vocabulary;  // the propositions the model sees
  std::string text = request.text;
  if (kind == TextKind::command && options_.lift && !request.vocabulary.empty()) {
    try {
      LiftedText l = lift(request.text, request.vocabulary);
      if (!l.placeholders.empty()) {
        // The placeholders, with the kinds and words of what they stand for.
        shown = Vocabulary();
        for (const auto& [letter, name] : l.placeholders) {
          VocabularyEntry e;
          e.name = letter;
          if (const VocabularyEntry* of = request.vocabulary.find(name)) {
            e.kind = of->kind;
            e.phrases = of->phrases;
          }
          if (e.phrases.empty()) e.phrases = {letter};
          shown.add(std::move(e));
        }
        text = l.text;
        lifted = std::move(l);
      }
    } catch (const LiftingError& e) {
      throw TranslationError(request.text, e.what());
    }
  }
  // A preference is over tasks: only the tasks, when the vocabulary says which they are.
  std::vector<std::string> shown_names = shown.names();
  if (kind == TextKind::preference && !shown.names(EntryKind::task).empty())
    shown_names = shown.names(EntryKind::task);
  // The model may answer with the placeholders or, when it ignores the lifting, with the
  // vocabulary's own names.
  std::vector<std::string> allowed = shown_names;
  if (lifted)
    for (const auto& name : request.vocabulary.names())
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) allowed.push_back(name);

  ChatRequest chat;
  chat.messages = build_prompt(kind, text, shown);
  chat.temperature = options_.temperature;
  chat.max_tokens = options_.max_tokens;
  chat.seed = options_.seed;
  chat.stop = kind == TextKind::command ? std::vector<std::string>{"\nCommand:"}
                                        : std::vector<std::string>{"\nHuman Sentence:"};
  if (options_.constrain)
    chat.grammar =
        kind == TextKind::command ? formula_grammar(shown_names) : preference_grammar(shown_names);

  using clock = std::chrono::steady_clock;
  if (options_.time_budget) chat.deadline = clock::now() + *options_.time_budget;

  std::vector<TranslationAttempt> attempts;
  const int max_attempts = options_.max_attempts < 1 ? 1 : options_.max_attempts;
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    if (chat.deadline && clock::now() >= *chat.deadline)
      throw TranslationError(request.text,
                             "the time budget of " + seconds_text(*options_.time_budget) +
                                 " ran out after " + std::to_string(attempt) +
                                 (attempt == 1 ? " answer" : " answers"),
                             std::move(attempts));
    ChatResponse response;
    try {
      response = client_.complete(chat);
    } catch (const LlmError& e) {
      throw TranslationError(request.text, std::string("the model server failed: ") + e.what(),
                             std::move(attempts));
    }
    AnswerReading reading = read_answer(response.text, kind, allowed);
    if (reading) return lifted ? lower(*reading.formula, *lifted) : *reading.formula;
    attempts.push_back({response.text, reading.problem});
    chat.messages.push_back({"assistant", response.text});
    chat.messages.push_back({"user", retry_message(kind, reading.problem, shown_names)});
  }
  throw TranslationError(request.text,
                         "no usable answer in " + std::to_string(max_attempts) +
                             (max_attempts == 1 ? " attempt" : " attempts"),
                         std::move(attempts));
}

}  // namespace tandem::nl
