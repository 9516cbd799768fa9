// SPDX-License-Identifier: MIT
#pragma once
/// \file The language stage: the Translator and LlmClient concepts, prompts, answer
/// extraction, lifting, GBNF grammars, the LLM translator and the offline translator.

#include <tandem/nl/extract.hpp>
#include <tandem/nl/gbnf.hpp>
#include <tandem/nl/lifting.hpp>
#include <tandem/nl/llm_client.hpp>
#include <tandem/nl/llm_translator.hpp>
#include <tandem/nl/prompt.hpp>
#include <tandem/nl/translator.hpp>
#if __has_include(<tandem/nl/offline_translator.hpp>)
#include <tandem/nl/offline_translator.hpp>
#endif
