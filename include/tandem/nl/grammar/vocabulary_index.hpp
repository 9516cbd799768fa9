// SPDX-License-Identifier: MIT
#pragma once
/// \file The lexical indexes of the command reader (reader.hpp): the lexicon's own phrases,
/// built once, and a vocabulary's phrases with every word they use, cached per thread by the
/// vocabulary's revision.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/detail/inflect.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/lexicon.hpp>
#include <tandem/nl/grammar/terms.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar::reader_detail {

/// A phrase split into words as the text is ("the washing-up" -> the washing up).
inline std::vector<std::string> phrase_words(std::string_view phrase) {
  std::vector<std::string> out;
  for (auto& w : detail::split_words(phrase)) out.push_back(std::move(w.text));
  return out;
}

struct PhraseIndex {
  struct Item {
    std::vector<std::string> words;
    Term term;
    std::string text;  ///< the lemma or name
  };
  std::unordered_map<std::string, std::vector<Item>> by_first;
  void add(std::string_view phrase, Term term, std::string text) {
    auto w = phrase_words(phrase);
    if (w.empty()) return;
    auto& v = by_first[w.front()];
    v.push_back({std::move(w), term, std::move(text)});
  }
};

/// The lexicon's own words (function words, task verbs in every form): built once.
inline const PhraseIndex& lexicon_index() {
  static const PhraseIndex index = [] {
    PhraseIndex ix;
    for (const auto& f : function_words) {
      ix.add(f.phrase, f.term, std::string(f.phrase));
      if (f.verb)  // "takes", "took", "taken", "taking"; "picked up"
        for (const auto& form : detail::verb_forms(f.phrase).all())
          if (form != f.phrase) ix.add(form, f.term, std::string(f.phrase));
    }
    for (const auto& v : detail::household::task_verbs) {
      std::vector<std::string_view> lemmas{v.lemma};
      for (auto s : detail::vocabulary::alternatives(v.synonyms)) lemmas.push_back(s);
      for (auto l : lemmas)
        for (const auto& form : detail::verb_forms(l).all())
          ix.add(form, Term::task_verb, std::string(v.lemma));
    }
    // "clean" (not "do": that is a function word) in every form.
    for (const auto& g : detail::household::general_verbs)
      if (g.lemma != "do")
        for (const auto& form : detail::verb_forms(g.lemma).all())
          ix.add(form, Term::general_verb, std::string(g.lemma));
    return ix;
  }();
  return index;
}

/// The vocabulary's phrases as lexical items, its place nouns ("room", "rooms" for
/// room1..room4) and every word they use: built once per vocabulary revision and thread.
struct VocabularyIndex {
  PhraseIndex phrases;
  std::set<std::string> known;
};

inline VocabularyIndex build_vocabulary_index(const Vocabulary& vocabulary) {
  VocabularyIndex vx;
  PhraseIndex& vocab = vx.phrases;
  std::set<std::string> nouns;
  for (const auto& e : vocabulary.entries()) {
    const Term t = e.kind == EntryKind::task     ? Term::task
                   : e.kind == EntryKind::object ? Term::object
                                                 : Term::place;
    for (const auto& p : e.phrases) vocab.add(p, t, e.name);
    if (e.kind == EntryKind::place) {
      const auto w = detail::vocabulary::name_words(e.name);
      if (w.size() == 2 && nouns.insert(w[0]).second) {
        vocab.add(w[0], Term::place_noun, w[0]);
        vocab.add(detail::plural(w[0]), Term::place_noun, w[0]);
        vocab.add(detail::plural(w[0]), Term::place_plural, w[0]);
      }
    }
  }
  // The household synonyms of a place or an object ("the mug" for `cup`), when no entry of
  // the vocabulary is named by them; and the things tasks are done to ("flowers" of
  // `water_flowers`), for "water the balcony flowers".
  for (const auto& e : vocabulary.entries()) {
    if (e.kind == EntryKind::task) {
      // The thing by its lemma and by the words of the name after the verb ("plants" and
      // "flowers" of `water_flowers`); the edge names the task.
      std::vector<std::string> things;
      if (!e.thing.empty()) things.push_back(e.thing);
      const auto w = detail::vocabulary::name_words(e.name);
      if (w.size() >= 2 && w.front() == e.verb && e.place.empty()) {
        std::string rest;
        for (std::size_t k = 1; k < w.size(); ++k) rest += (rest.empty() ? "" : " ") + w[k];
        things.push_back(rest);
      }
      // The household synonyms of a thing ("hens" for the chickens of `feed_chickens`): the
      // task's verb, any form, and the synonym name the task ("feed the hens").
      for (const std::string& thing : things)
        for (auto group : detail::household::noun_synonyms) {
          const auto words = detail::vocabulary::alternatives(group);
          if (std::find(words.begin(), words.end(), thing) == words.end()) continue;
          for (auto other : words) {
            if (other == thing || e.verb.empty()) continue;
            for (const auto& form : detail::verb_forms(e.verb).all()) {
              vocab.add(form + " the " + std::string(other), Term::task, e.name);
              vocab.add(form + " " + std::string(other), Term::task, e.name);
            }
          }
        }
      for (const auto& t : things) {
        vocab.add(t, Term::thing, e.name);
        vocab.add("the " + t, Term::thing, e.name);
      }
      continue;
    }
    std::string said;
    for (const auto& w : detail::vocabulary::name_words(e.name))
      said += (said.empty() ? "" : " ") + w;
    for (auto group : detail::household::noun_synonyms) {
      const auto words = detail::vocabulary::alternatives(group);
      if (std::find(words.begin(), words.end(), said) == words.end()) continue;
      for (auto other : words) {
        if (other == said) continue;
        std::string name(other);
        std::replace(name.begin(), name.end(), ' ', '_');
        if (vocabulary.find(name) != nullptr) continue;
        const Term t = e.kind == EntryKind::object ? Term::object : Term::place;
        vocab.add(other, t, e.name);
        vocab.add("the " + std::string(other), t, e.name);
      }
    }
  }
  // Generic nouns of places for quantifiers ("all the rooms" of a flat with a bedroom).
  for (const char* g : {"room", "area", "place", "space", "spot"})
    if (nouns.insert(g).second) {
      vocab.add(g, Term::place_noun, g);
      vocab.add(detail::plural(g), Term::place_noun, g);
    }
  for (const PhraseIndex* ix : {static_cast<const PhraseIndex*>(&vocab), &lexicon_index()})
    for (const auto& [first, items] : ix->by_first)
      for (const auto& item : items)
        for (const auto& w : item.words) vx.known.insert(w);
  return vx;
}

/// The index of `vocabulary`, cached per thread by the vocabulary's revision (a revision
/// names one content: every change of a vocabulary gives it a new one).
inline const VocabularyIndex& vocabulary_index(const Vocabulary& vocabulary) {
  thread_local std::uint64_t revision = static_cast<std::uint64_t>(-1);
  thread_local VocabularyIndex index;
  if (revision != vocabulary.revision()) {
    index = build_vocabulary_index(vocabulary);
    revision = vocabulary.revision();
  }
  return index;
}

}  // namespace tandem::nl::grammar::reader_detail
