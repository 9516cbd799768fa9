// SPDX-License-Identifier: MIT
#pragma once
/// \file The lexical indexes of the command reader (reader.hpp): the lexicon's own phrases,
/// built once, and a vocabulary's phrases with every word they use, cached per thread for the
/// last few vocabularies read, by revision or by content (`vocabulary_index`); and the word
/// sets the reader asks of every word (`filler_word`, `household_noun`), built once.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/detail/inflect.hpp>
#include <tandem/nl/detail/offline_text.hpp>
#include <tandem/nl/grammar/lexicon.hpp>
#include <tandem/nl/grammar/terms.hpp>
#include <tandem/nl/vocabulary.hpp>

namespace tandem::nl::grammar::reader_detail {

/// A phrase split into words as the text is ("the washing-up" -> the washing up). The text's
/// splitting reads each space-separated token alone, so a token's words are kept, per thread,
/// for the next phrase that has it (a vocabulary's index splits thousands of phrases made of
/// a few dozen tokens; the words kept are forgotten past 4,096 tokens).
inline std::vector<std::string> phrase_words(std::string_view phrase) {
  thread_local std::unordered_map<std::string, std::vector<std::string>> tokens;
  std::vector<std::string> out;
  for (std::size_t from = 0; from < phrase.size();) {
    std::size_t to = phrase.find(' ', from);
    if (to == std::string_view::npos) to = phrase.size();
    if (to > from) {
      std::string token(phrase.substr(from, to - from));
      auto it = tokens.find(token);
      if (it == tokens.end()) {
        if (tokens.size() >= 4096) tokens.clear();
        std::vector<std::string> words;
        for (auto& w : detail::split_words(token)) words.push_back(std::move(w.text));
        it = tokens.emplace(std::move(token), std::move(words)).first;
      }
      out.insert(out.end(), it->second.begin(), it->second.end());
    }
    from = to + 1;
  }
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
    auto add_words = [&ix](const auto& words) {
      for (const auto& f : words) {
        ix.add(f.phrase, f.term, std::string(f.phrase));
        if (f.verb)  // "takes", "took", "taken", "taking"; "picked up"
          for (const auto& form : detail::verb_forms(f.phrase).all())
            if (form != f.phrase) ix.add(form, f.term, std::string(f.phrase));
      }
    };
    add_words(function_words);
    add_words(framing_words);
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

/// Whether `w` is a word of `filler_words` ("please", "just"): a hash set built once (the
/// reader asks it of every word).
inline bool filler_word(std::string_view w) {
  static const std::unordered_set<std::string_view> words = [] {
    std::unordered_set<std::string_view> out;
    for (auto f : detail::vocabulary::alternatives(filler_words)) out.insert(f);
    return out;
  }();
  return words.count(w) != 0;
}

/// Whether `w` is a household place or object noun of the lexicon ("hallway", "mug") or the
/// plural of one: a hash set built once (the plurals are made once, not per word read), of
/// views into the lexicon and into the plurals it keeps, so that a lookup makes no string.
inline bool household_noun(std::string_view w) {
  struct Nouns {
    std::vector<std::string> plurals;
    std::unordered_set<std::string_view> words;
  };
  static const Nouns nouns = [] {
    Nouns out;
    std::vector<std::string_view> lemmas;
    for (auto list : {detail::household::place_nouns, detail::household::object_nouns})
      for (auto n : detail::vocabulary::alternatives(list)) lemmas.push_back(n);
    for (auto n : lemmas) out.plurals.push_back(detail::plural(n));
    for (auto n : lemmas) out.words.insert(n);
    for (const auto& p : out.plurals) out.words.insert(p);
    return out;
  }();
  return nouns.words.count(w) != 0;
}

/// The words of the lexicon's own phrases (`lexicon_index`), every vocabulary's index starts
/// from: built once.
inline const std::set<std::string>& lexicon_known() {
  static const std::set<std::string> words = [] {
    std::set<std::string> out;
    for (const auto& [first, items] : lexicon_index().by_first)
      for (const auto& item : items) out.insert(item.words.begin(), item.words.end());
    return out;
  }();
  return words;
}

/// The groups of household synonyms (`noun_synonyms`), split once.
inline const std::vector<std::vector<std::string_view>>& noun_synonym_groups() {
  static const std::vector<std::vector<std::string_view>> groups = [] {
    std::vector<std::vector<std::string_view>> out;
    for (auto group : detail::household::noun_synonyms)
      out.push_back(detail::vocabulary::alternatives(group));
    return out;
  }();
  return groups;
}

/// The vocabulary's phrases as lexical items, its place nouns ("room", "rooms" for
/// room1..room4) and every word they use.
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
        for (const auto& words : noun_synonym_groups()) {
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
    for (const auto& words : noun_synonym_groups()) {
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
  // The lexicon's words copied whole (a copy of a tree, no comparisons), then the
  // vocabulary's own, each once.
  std::vector<std::string_view> own;
  for (const auto& [first, items] : vocab.by_first)
    for (const auto& item : items) own.insert(own.end(), item.words.begin(), item.words.end());
  std::sort(own.begin(), own.end());
  own.erase(std::unique(own.begin(), own.end()), own.end());
  vx.known = lexicon_known();
  for (std::string_view w : own) vx.known.emplace(w);
  return vx;
}

/// What a cached index is kept for: the vocabulary's revision (a number that names one
/// content: every change gives a new one, a copy keeps it, so a copy shares the index) and a
/// fingerprint of the content itself (the entries' names, kinds and phrase counts), which a
/// vocabulary moved from (its revision kept, its entries gone) or one of another counter of
/// revisions (a second copy of the library in a process) does not share.
struct VocabularyKey {
  std::uint64_t revision = 0;
  std::uint64_t fingerprint = 0;
  bool operator==(const VocabularyKey&) const = default;
};

inline VocabularyKey vocabulary_key(const Vocabulary& vocabulary) noexcept {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  auto mix = [&h](std::uint64_t x) { h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
  mix(vocabulary.size());
  for (const auto& e : vocabulary.entries()) {
    mix(std::hash<std::string>{}(e.name));
    mix(static_cast<std::uint64_t>(e.kind));
    mix(e.phrases.size());
  }
  return {vocabulary.revision(), h};
}

/// Whether two entries are the same to `build_vocabulary_index`: the fields it reads (not the
/// user's description), so that two vocabularies with the same of them, in the same order,
/// have the same index.
inline bool same_indexed(const VocabularyEntry& a, const VocabularyEntry& b) {
  return a.name == b.name && a.kind == b.kind && a.verb == b.verb && a.place == b.place &&
         a.thing == b.thing && a.phrases == b.phrases;
}

inline bool same_content(const std::vector<VocabularyEntry>& content,
                         const Vocabulary& vocabulary) {
  return std::equal(content.begin(), content.end(), vocabulary.entries().begin(),
                    vocabulary.entries().end(), same_indexed);
}

/// The indexes of the last few vocabularies a thread read, the least recently read one
/// replaced by a new one (a run that alternates worlds builds each world's index once). A
/// slot is found by its key, or else by its content: a vocabulary made again from the same
/// names (a list of names given with each request, `Vocabulary`'s implicit constructor; the
/// older reader's own vocabulary of the names) shares the index, which takes longer to build
/// (about 0.7 ms for the household world) than a sentence to read.
struct VocabularyIndexCache {
  static constexpr std::size_t capacity = 8;
  struct Slot {
    VocabularyKey key;
    std::uint64_t used = 0;  ///< when it was last read (0: empty)
    std::unique_ptr<const VocabularyIndex> index;
    std::vector<VocabularyEntry> content;  ///< the entries the index was built of
  };
  std::array<Slot, capacity> slots;
  std::uint64_t clock = 0;
  std::size_t builds = 0;  ///< indexes built by this thread (for tests)
};

inline VocabularyIndexCache& vocabulary_index_cache() {
  thread_local VocabularyIndexCache cache;
  return cache;
}

/// The index of `vocabulary`, from this thread's cache (`VocabularyIndexCache`), built when
/// the cache has none for its key nor for its content. The reference stays valid until this thread has read
/// `VocabularyIndexCache::capacity` other vocabularies.
inline const VocabularyIndex& vocabulary_index(const Vocabulary& vocabulary) {
  VocabularyIndexCache& cache = vocabulary_index_cache();
  const VocabularyKey key = vocabulary_key(vocabulary);
  VocabularyIndexCache::Slot* oldest = &cache.slots.front();
  for (auto& slot : cache.slots) {
    if (slot.used != 0 && slot.key == key) {
      slot.used = ++cache.clock;
      return *slot.index;
    }
    if (slot.used < oldest->used) oldest = &slot;
  }
  for (auto& slot : cache.slots)
    if (slot.used != 0 && slot.key.fingerprint == key.fingerprint &&
        same_content(slot.content, vocabulary)) {
      slot.key = key;  // the vocabulary read last is found by its key next
      slot.used = ++cache.clock;
      return *slot.index;
    }
  oldest->index = std::make_unique<const VocabularyIndex>(build_vocabulary_index(vocabulary));
  oldest->content = vocabulary.entries();
  oldest->key = key;
  oldest->used = ++cache.clock;
  ++cache.builds;
  return *oldest->index;
}

}  // namespace tandem::nl::grammar::reader_detail
