// SPDX-License-Identifier: MIT
#pragma once
/// \file `tandem translate`: commands and preferences in English to formulas (CLI.md,
/// "Language").
///
/// Texts come from the arguments, or one per line from standard input; each prints one
/// formula line in Spot syntax on standard output. Without `--llm` (or `$TANDEM_LLM_URL`)
/// the embedded offline translator answers; with it, an OpenAI-compatible server does
/// (`LlmTranslator` over `llm_client::OpenAiClient`), the key coming from
/// `$TANDEM_LLM_API_KEY`.
///
/// Standard input is a batch: the output has exactly one line per input line, so that
/// answer N belongs to line N (`paste` works). A line that cannot be translated gives an
/// empty line on standard output and `error: LINE: cannot translate "TEXT": WHY` on standard
/// error (LINE counted from 1; for a model, its attempts follow); a blank line gives an
/// empty line and no error. Each line is answered as soon as it is read. From the
/// arguments, a text that cannot be translated prints only its `error:` line. Either way
/// the exit status is then 1.
///
/// `--scenario FILE` takes the vocabulary from a scenario (places, tasks with their
/// regions, objects: `grid::scenario_vocabulary`), `--vocabulary P,Q,...` from names.
/// `--explain` prints, after each formula, its reading in plain English on standard error
/// (`nl::explain`): `explain: LINE: vacuum room 1 before you mop room 1`; for the offline
/// translator also the other reading of an ambiguous sentence (`explain: LINE: other
/// reading: FORMULA: ...`) and which rules read which words (`explain: LINE: rule NAME
/// reads "WORDS" (column C)`, outermost first).
///
/// `--timeout S` is the whole wall-clock budget of one text's translation: every request,
/// every retry and every wait between them (a server answering 429 with `Retry-After:
/// 100000` does not hold the tool past it). Each wait is announced on standard error.
/// Everything printed that came from a model server is escaped (`nl::printable`) and has
/// the API key masked (`nl::masked`).

#include <chrono>
#include <cstdlib>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <tandem/ltl/print.hpp>
#include <tandem/nl/explain.hpp>
#include <tandem/nl/offline_translator.hpp>
#include <tandem/nl/safe_text.hpp>
#include <tandem/nl/translator.hpp>
#include <tandem/nl/vocabulary.hpp>

#include "args.hpp"
#include "grid_world/tandem_grid/scenario.hpp"
#include "grid_world/tandem_grid/vocabulary.hpp"

#if defined(TANDEM_HAS_LLM_CLIENT)
#include <tandem/nl/llm_translator.hpp>

#include "llm_client/openai_client.hpp"
#include "llm_client/timeout.hpp"
#endif

namespace tandem::cli {

#if defined(TANDEM_HAS_LLM_CLIENT)
/// The HTTP client's options for `--llm URL --model NAME` (a bad URL is a usage error);
/// shared by every subcommand that can ask a model server.
inline llm_client::ClientOptions llm_client_options(const std::string& url,
                                                    const std::string& model) {
  llm_client::ClientOptions options;
  try {
    options.base_url = llm_client::parse_url(url).to_string();
  } catch (const llm_client::UrlError& e) {
    throw UsageError(std::string("--llm: ") + e.what());
  }
  options.model = model;
  return options;
}
#endif

namespace detail::translate {

inline void usage(std::ostream& out) {
  out << "usage: tandem translate [--kind command|preference] [--llm URL] [--model NAME]\n"
         "                        [--timeout SECONDS] [--vocabulary P,Q,...|--scenario FILE]\n"
         "                        [--explain] [TEXT ...]\n"
         "\n"
         "Translates each TEXT (or each line of standard input) to a formula, printed one a\n"
         "line in Spot syntax.\n"
         "  --kind        command (default): a task, as LTL over finite traces;\n"
         "                preference: who does what, as task literals ('I'll do a' -> !a)\n"
         "  --vocabulary  the propositions (places, tasks, objects) the formula may use,\n"
         "                comma-separated (vacuum_room1 is the task 'vacuum room 1')\n"
         "  --scenario    take the vocabulary from a scenario file: its regions, tasks and\n"
         "                objects\n"
         "  --explain     after each formula, print on standard error how it reads in plain\n"
         "                English ('explain: ...'), to check it before the robots start\n"
         "  --llm URL     an OpenAI-compatible server, e.g. http://127.0.0.1:8080/v1 (default:\n"
         "                $TANDEM_LLM_URL; without either, or with 'offline', the embedded\n"
         "                offline translator answers); key from $TANDEM_LLM_API_KEY\n"
         "  --model NAME  the model to ask for (default: $TANDEM_LLM_MODEL, else the server's)\n"
         "  --timeout S   the whole time budget of one text with --llm, every request, retry\n"
         "                and wait included (0.001 to 86400 seconds; default 120)\n"
         "An answer that does not parse, or uses propositions outside --vocabulary, is asked\n"
         "again with the error fed back (3 attempts in all). A text that cannot be translated\n"
         "prints an 'error:' line for it, and the exit status is 1. Reading standard input,\n"
         "the output has one line per input line: a line that cannot be translated (or a\n"
         "blank one) gives an empty line, and its error names the line number.\n";
}

inline std::vector<std::string> split_vocabulary(const std::string& list) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    std::string name =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto b = name.find_first_not_of(" \t");
    const auto e = name.find_last_not_of(" \t");
    name = b == std::string::npos ? std::string() : name.substr(b, e - b + 1);
    if (name.empty())
      throw UsageError("--vocabulary has an empty name in '" + list +
                       "' (write names separated by commas)");
    names.push_back(std::move(name));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return names;
}

/// `--timeout`: whole milliseconds, 1 ms to one day (a usage error that says the range).
inline std::chrono::milliseconds timeout_of(const Args& args) {
  const auto v = args.value("timeout");
  if (!v) return std::chrono::milliseconds(120'000);
#if defined(TANDEM_HAS_LLM_CLIENT)
  try {
    return llm_client::parse_timeout(*v);
  } catch (const llm_client::TimeoutValueError& e) {
    throw UsageError(std::string("--timeout ") + e.what());
  }
#else
  return std::chrono::milliseconds(120'000);
#endif
}

/// What the tool prints of text it did not write: control characters escaped, the API key
/// masked.
struct Shown {
  std::string api_key;
  std::string operator()(std::string_view text) const {
    return nl::masked(nl::printable(text, nl::Newlines::keep), api_key);
  }
};

/// One text to translate: its line (standard input) or argument number, from 1.
struct Text {
  std::size_t number = 0;
  std::string text;
};

/// Calls `fn(text)` for every text: the arguments, else each line of `in` as it is read
/// (a byte-order mark before the first line and a final carriage return are dropped).
template <class Fn>
void for_each_text(const std::vector<std::string>& arguments, std::istream& in, Fn&& fn) {
  if (!arguments.empty()) {
    for (std::size_t i = 0; i < arguments.size(); ++i) fn(Text{i + 1, arguments[i]});
    return;
  }
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (number == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    fn(Text{number, std::move(line)});
  }
}

/// What `--explain` prints after a formula: nothing, or its reading.
struct Explainer {
  const nl::Vocabulary* vocabulary = nullptr;  ///< null: no --explain
  nl::TextKind kind = nl::TextKind::command;
};

/// A translator's answer: the formula, and what the offline translator says beside it.
struct Answer {
  ltl::Formula formula;
  std::optional<ltl::Formula> other;  ///< the other reading of an ambiguous sentence
  std::vector<std::string> rules;     ///< `rule NAME reads "WORDS" (column C)`
};

/// The offline translator's answer to `r`; with `with_reading`, also the other reading of
/// an ambiguous sentence and which rules read which words.
inline Answer answer_of(const nl::OfflineTranslator& t, const nl::TranslationRequest& r,
                        bool with_reading) {
  if (!with_reading) return Answer{t.translate(r), {}, {}};
  const nl::OfflineReading reading = t.read(r);
  Answer a{reading.formula, reading.alternative, {}};
  for (const auto& use : reading.derivation)
    a.rules.push_back("rule " + std::string(use.rule) + " reads \"" + use.words + "\" (column " +
                      std::to_string(use.column) + ")");
  return a;
}

/// Translates every text (see the file comment for what is printed); the exit status.
template <class Translate>
int run_texts(const std::vector<std::string>& arguments, std::istream& in, Translate&& translate,
              std::ostream& out, std::ostream& err, const Shown& shown,
              const Explainer& explainer = {}) {
  const bool batch = arguments.empty();
  int status = 0;
  for_each_text(arguments, in, [&](const Text& t) {
    if (batch && t.text.find_first_not_of(" \t") == std::string::npos) {
      out << "\n" << std::flush;
      return;
    }
    try {
      const Answer a = translate(t.text);
      out << ltl::to_string(a.formula) << "\n" << std::flush;
      if (explainer.vocabulary != nullptr) {
        const std::string at =
            "explain: " + (batch ? std::to_string(t.number) + ": " : std::string());
        auto reading = [&](ltl::Formula f) {
          return nl::explain(f, *explainer.vocabulary, explainer.kind).text;
        };
        err << at << reading(a.formula) << "\n";
        if (a.other)
          err << at << "other reading: " << ltl::to_string(*a.other) << ": " << reading(*a.other)
              << "\n";
        for (const std::string& rule : a.rules) err << at << shown(rule) << "\n";
        err << std::flush;
      }
    } catch (const Error& e) {
      if (batch) out << "\n" << std::flush;
      err << "error: " << (batch ? std::to_string(t.number) + ": " : std::string())
          << shown(e.what()) << "\n"
          << std::flush;
      status = 1;
    }
  });
  return status;
}

}  // namespace detail::translate

/// The vocabulary of `--vocabulary P,Q,...` or `--scenario FILE` (both: a usage error;
/// neither: empty, any proposition). A scenario that cannot be read prints its error on
/// `err` and gives nullopt (exit status 1); a bad name is a usage error.
inline std::optional<nl::Vocabulary> vocabulary_option(const Args& args, std::ostream& err) {
  const auto names = args.value("vocabulary");
  const auto scenario = args.value("scenario");
  if (names && scenario) throw UsageError("give --vocabulary or --scenario, not both");
  if (scenario) {
    try {
      return grid::scenario_vocabulary(grid::load_scenario(*scenario));
    } catch (const Error& e) {
      err << "error: " << nl::printable(e.what()) << "\n";
      return std::nullopt;
    }
  }
  if (!names) return nl::Vocabulary();
  try {
    return nl::Vocabulary::from_names(detail::translate::split_vocabulary(*names));
  } catch (const nl::VocabularyError& e) {
    throw UsageError(std::string("--vocabulary: ") + e.what());
  }
}

inline int run_translate_command(const std::vector<std::string>& argv, std::istream& in,
                                 std::ostream& out, std::ostream& err) {
  const Args args(argv, {"kind", "llm", "model", "timeout", "vocabulary", "scenario"}, {"explain"});
  if (args.flag("help")) {
    detail::translate::usage(out);
    return 0;
  }
  const std::string kind_name = args.choice("kind", {"command", "preference"}, "command");
  const nl::TextKind kind = *nl::text_kind_from_string(kind_name);
  const std::optional<nl::Vocabulary> vocabulary_read = vocabulary_option(args, err);
  if (!vocabulary_read) return 1;
  const nl::Vocabulary& vocabulary = *vocabulary_read;
  const bool explain = args.flag("explain");
  const std::chrono::milliseconds timeout = detail::translate::timeout_of(args);
  std::optional<std::string> url = args.value("llm");
  if (!url) {
    if (const char* env = std::getenv("TANDEM_LLM_URL"); env != nullptr && *env != '\0') url = env;
  }
  if (url && (url->empty() || *url == "offline")) url.reset();
  std::string model = args.value_or("model", "");
  if (model.empty())
    if (const char* env = std::getenv("TANDEM_LLM_MODEL")) model = env;
  const std::vector<std::string>& texts = args.positional();

  if (url) {
#if defined(TANDEM_HAS_LLM_CLIENT)
    llm_client::ClientOptions options = llm_client_options(*url, model);
    options.timeout = timeout;
    const char* key = std::getenv("TANDEM_LLM_API_KEY");
    options.api_key = key != nullptr ? key : "";
    const detail::translate::Shown shown{*options.api_key};
    options.on_retry_wait = [&](const llm_client::RetryWait& w) {
      err << "note: waiting " << nl::seconds_text(w.wait) << " before attempt " << w.next_attempt
          << " of " << w.max_attempts << " (" << (w.server_asked ? "as the server asked: " : "")
          << shown(w.reason) << ")\n"
          << std::flush;
    };
    llm_client::OpenAiClient client(options);
    nl::LlmTranslatorOptions topts;
    topts.time_budget = timeout;
    nl::LlmTranslator<llm_client::OpenAiClient&> translator(client, topts);
    return detail::translate::run_texts(
        texts, in,
        [&](const std::string& text) {
          return detail::translate::Answer{translator.translate({text, kind, vocabulary}), {}, {}};
        },
        out, err, shown, {explain ? &vocabulary : nullptr, kind});
#else
    (void)timeout;
    err << "error: this tandem was built without the HTTP client, so --llm (or TANDEM_LLM_URL) "
           "cannot be used; rebuild with the tandem_llm_client target linked\n";
    return 1;
#endif
  }
  (void)timeout;
  nl::OfflineTranslator offline;
  return detail::translate::run_texts(
      texts, in,
      [&](const std::string& text) {
        return detail::translate::answer_of(offline, {text, kind, vocabulary}, explain);
      },
      out, err, detail::translate::Shown{}, {explain ? &vocabulary : nullptr, kind});
}

}  // namespace tandem::cli
