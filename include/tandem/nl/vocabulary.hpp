// SPDX-License-Identifier: MIT
#pragma once
/// \file `Vocabulary`: the propositions of a world with their kinds (place, task, object)
/// and the words a person uses for each.
///
/// Built from a list of names, the kinds and words are derived from the names and the
/// household lexicon of lemmas (`nl/detail/household_lexicon.hpp`):
///
/// | name            | kind   | fields                          | some phrases                           |
/// |-----------------|--------|---------------------------------|----------------------------------------|
/// | `room1`         | place  |                                 | "room 1", "room one", "room1"          |
/// | `kitchen`       | place  |                                 | "kitchen", "the kitchen"               |
/// | `vacuum_room1`  | task   | verb vacuum, place room1        | "vacuum room 1", "vacuumed room 1",    |
/// |                 |        |                                 | "hoovering room 1", "the vacuuming of room 1" |
/// | `water_plants`  | task   | verb water, thing plants        | "water the plants", "the watering"     |
/// | `dishes`        | task   | thing dishes                    | "do the dishes", "the washing-up"      |
/// | `trash`         | task   | thing trash                     | "take out the trash", "the rubbish"    |
/// | `book`          | object |                                 | "book", "the book"                     |
///
/// A name that starts with a task verb is a task done in the place named by the rest (the
/// place is that name even when it is no entry); a name made of a place noun (and a number
/// or a letter) is a place; a name of a thing's noun is a task; an object noun is an
/// object; any other name is a place (as navigation's `a`, `b`, `c`).
///
/// A phrase names one entry: when two entries would share a phrase, the one whose own name
/// it spells keeps it ("the bins" is the place `bins`, not the task `trash`), and a phrase
/// two entries claim equally is dropped from both. A gerund alone ("the mopping") names the
/// task when the vocabulary has one task of that verb. Phrases are lower case, words
/// separated by one space.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/config.hpp>
#include <tandem/nl/detail/household_lexicon.hpp>
#include <tandem/nl/detail/inflect.hpp>

namespace tandem::nl {

/// What a proposition is.
enum class EntryKind { place, task, object };

/// "place", "task" or "object".
inline std::string_view to_string(EntryKind kind) noexcept {
  switch (kind) {
    case EntryKind::place:
      return "place";
    case EntryKind::task:
      return "task";
    case EntryKind::object:
      return "object";
  }
  return "place";
}

/// One proposition of the vocabulary and the words for it.
struct VocabularyEntry {
  std::string name;  ///< the proposition: "vacuum_room1", "desk_a", "book"
  EntryKind kind = EntryKind::place;
  std::string verb;   ///< task: the verb's lemma ("vacuum"); empty for a task named by its thing
  std::string place;  ///< task: the name of its place ("room1"); empty if none
  std::string thing;  ///< task without a place: the lemma of what it is done to ("dishes")
  std::vector<std::string> phrases;  ///< lower-case phrases that name the whole entry
  std::string description;           ///< optional words of the user
};

/// A bad name, or a name the vocabulary does not have.
class VocabularyError : public Error {
  using Error::Error;
};

/// The propositions of a world, with their kinds and words (see the file comment).
class Vocabulary {
 public:
  Vocabulary() = default;

  /// Kinds, verbs, places and phrases derived from `names` and the lexicon of lemmas. A
  /// repeated name is read once; an empty name, or one with a control character or a
  /// double quote, throws `VocabularyError`.
  static Vocabulary from_names(const std::vector<std::string>& names);

  /// `from_names(names)`; implicit, so a list of names is a vocabulary.
  Vocabulary(const std::vector<std::string>& names)  // NOLINT(google-explicit-constructor)
      : Vocabulary(from_names(names)) {}
  Vocabulary(std::initializer_list<std::string> names)
      : Vocabulary(from_names(std::vector<std::string>(names))) {}

  /// Adds `entry`, replacing an entry of the same name. Its kind is kept as given; a task
  /// with no verb, place nor thing gets them derived from its name. With no phrases given,
  /// the phrases are derived as `from_names` derives them.
  void add(VocabularyEntry entry);
  /// Adds a user's own phrases for the entry `name` (they win over derived ones); throws
  /// `VocabularyError` for an unknown name or an empty phrase.
  void add_phrases(std::string_view name, const std::vector<std::string>& phrases);
  /// Sets the user's description of `name`; throws `VocabularyError` for an unknown name.
  void describe(std::string_view name, std::string description);

  /// Every entry, in insertion order.
  const std::vector<VocabularyEntry>& entries() const noexcept { return entries_; }
  /// The entry `name`, or null.
  const VocabularyEntry* find(std::string_view name) const noexcept;
  /// Every name, in entry order.
  std::vector<std::string> names() const;
  /// The names of one kind, in entry order.
  std::vector<std::string> names(EntryKind kind) const;
  bool empty() const noexcept { return entries_.empty(); }
  /// A number that names this content: every change gives a new one, a copy keeps it (for
  /// caches of what is derived from a vocabulary).
  std::uint64_t revision() const noexcept { return revision_; }
  std::size_t size() const noexcept { return entries_.size(); }

 private:
  struct Source {
    std::vector<std::string> user;  ///< the user's phrases (given to add, or add_phrases)
    bool derive = true;             ///< derive phrases from the name and the lexicon
  };
  void rebuild();

  std::vector<VocabularyEntry> entries_;
  std::vector<Source> sources_;  ///< one per entry
  std::map<std::string, std::size_t, std::less<>> index_;
  std::uint64_t revision_ = 0;
};

// Implementation

namespace detail::vocabulary {

/// The words of a name: split at '_', '-', '.', blanks, lower-to-upper case and
/// letter-digit boundaries, lower-cased ("desk_a" -> desk a, "Room12" -> room 12).
inline std::vector<std::string> name_words(std::string_view name) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  auto is_digit = [](char c) { return c >= '0' && c <= '9'; };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool upper = c >= 'A' && c <= 'Z';
    if (c == '_' || c == '-' || c == '.' || c == ' ' || c == '\t') {
      flush();
      continue;
    }
    if (!cur.empty() && (is_digit(c) != is_digit(cur.back()))) flush();
    if (upper && i > 0 && name[i - 1] >= 'a' && name[i - 1] <= 'z') flush();
    cur += upper ? static_cast<char>(c - 'A' + 'a') : c;
  }
  flush();
  return out;
}

/// `s` split at '|'.
inline std::vector<std::string_view> alternatives(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i <= s.size() && !s.empty()) {
    auto j = s.find('|', i);
    if (j == std::string_view::npos) j = s.size();
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

inline std::string join(const std::vector<std::string>& words, std::size_t from = 0,
                        std::size_t to = std::string::npos, std::string_view sep = " ") {
  std::string s;
  for (std::size_t i = from; i < words.size() && i < to; ++i) {
    if (i != from) s += sep;
    s += words[i];
  }
  return s;
}

/// Lower case, blanks collapsed to one space, trimmed.
inline std::string normal_phrase(std::string_view p) {
  std::string s;
  for (char c : p) {
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (blank) {
      if (!s.empty() && s.back() != ' ') s += ' ';
    } else {
      s += c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    }
  }
  if (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

/// Whether the words `w` from `from` on spell `phrase` (a lexicon phrase of one or more
/// words) exactly to the end.
inline bool spells(const std::vector<std::string>& w, std::size_t from, std::string_view phrase) {
  return from < w.size() && join(w, from) == phrase;
}

/// The lexicon's verb lemma that `w` starts with ("vacuum", also for "hoover"), and how
/// many words it takes; {"", 0} if none.
inline std::pair<std::string, std::size_t> leading_task_verb(const std::vector<std::string>& w) {
  std::pair<std::string, std::size_t> best{"", 0};
  for (const auto& v : detail::household::task_verbs) {
    std::vector<std::string_view> lemmas{v.lemma};
    for (auto s : alternatives(v.synonyms)) lemmas.push_back(s);
    for (auto l : lemmas) {
      const auto lw = name_words(l);
      if (lw.size() >= w.size() || lw.size() <= best.second) continue;
      if (std::equal(lw.begin(), lw.end(), w.begin())) best = {std::string(v.lemma), lw.size()};
    }
  }
  return best;
}

/// The thing lemma the words `w` from `from` on name ("trash" for "rubbish"), or "".
inline std::string thing_of(const std::vector<std::string>& w, std::size_t from) {
  for (const auto& t : detail::household::task_things)
    for (auto n : alternatives(t.nouns))
      if (spells(w, from, join(name_words(n)))) return std::string(t.lemma);
  return {};
}

inline bool in_list(std::string_view list, const std::string& phrase) {
  for (auto a : alternatives(list))
    if (a == phrase) return true;
  return false;
}

/// Whether the words are a place noun, optionally followed by a number or one letter.
inline bool is_place_words(const std::vector<std::string>& w) {
  if (w.empty()) return false;
  std::size_t n = w.size();
  const std::string& last = w.back();
  const bool id = last.size() == 1 || last.find_first_not_of("0123456789") == std::string::npos;
  if (id && n > 1) --n;
  return in_list(detail::household::place_nouns, join(w, 0, n));
}

/// Whether the words end in an object noun ("book", "red cup").
inline bool is_object_words(const std::vector<std::string>& w) {
  for (std::size_t from = 0; from < w.size(); ++from)
    if (in_list(detail::household::object_nouns, join(w, from))) return true;
  return false;
}

/// The kind, verb, place and thing of `e` derived from its name; `names` are the
/// vocabulary's names (a task's place is one of them when it can be).
inline void derive_fields(VocabularyEntry& e,
                          const std::map<std::string, std::size_t, std::less<>>& names) {
  const auto w = name_words(e.name);
  e.kind = EntryKind::place;
  e.verb.clear();
  e.place.clear();
  e.thing.clear();
  if (w.empty()) return;
  if (auto [verb, k] = leading_task_verb(w); k > 0) {
    e.kind = EntryKind::task;
    e.verb = verb;
    if (auto t = thing_of(w, k); !t.empty()) {
      e.thing = t;
      return;
    }
    // The place: the name after the verb's words, as written ("vacuum_room1" -> "room1"),
    // or another spelling of it that is a name.
    std::string cut;
    std::size_t seps = 0;
    for (std::size_t i = 0; i < e.name.size(); ++i)
      if (e.name[i] == '_' && ++seps == k) {
        cut = e.name.substr(i + 1);
        break;
      }
    const std::vector<std::string> spellings{cut, join(w, k, std::string::npos, ""),
                                             join(w, k, std::string::npos, "_")};
    for (const auto& s : spellings)
      if (!s.empty() && names.count(s) != 0) {
        e.place = s;
        return;
      }
    // The rest names a place by its noun ("vacuum_garage"), or else a thing ("feed_cat").
    if (is_place_words(
            std::vector<std::string>(w.begin() + static_cast<std::ptrdiff_t>(k), w.end())))
      e.place = cut.empty() ? spellings[2] : cut;
    else
      e.thing = join(w, k);
    return;
  }
  if (is_place_words(w)) return;
  for (std::size_t from = 0; from < w.size(); ++from)
    if (auto t = thing_of(w, from); !t.empty()) {
      e.kind = EntryKind::task;
      e.thing = t;
      if (from > 0) e.verb = join(w, 0, from);
      return;
    }
  if (is_object_words(w)) e.kind = EntryKind::object;
}

/// A phrase and its rank: -1 the user's, 0 spells the entry's name (with an article or
/// not), 1 comes from the lexicon, 2 is a gerund alone. A lower rank wins a phrase two entries share.
struct RankedPhrase {
  std::string text;
  int rank = 1;
};

/// The phrases that name a place whose name has the words `w`.
inline std::vector<RankedPhrase> place_phrases(const std::vector<std::string>& w) {
  std::vector<RankedPhrase> out;
  if (w.empty()) return out;
  out.push_back({join(w), 0});
  const std::string glued = join(w, 0, std::string::npos, "");
  if (glued != out.front().text) out.push_back({glued, 0});
  const std::string& last = w.back();
  const bool number = last.find_first_not_of("0123456789") == std::string::npos;
  if (number && w.size() > 1 && last.size() <= 2) {
    const auto n = static_cast<std::size_t>(std::stoi(last));
    if (n < detail::household::number_words.size())
      out.push_back(
          {join(w, 0, w.size() - 1) + " " + std::string(detail::household::number_words[n]), 1});
  }
  const bool id = w.size() > 1 && (number || last.size() == 1);
  if (!id && w.size() <= 3 && w.front() != "the") out.push_back({"the " + join(w), 0});
  return out;
}

/// Every form of every lemma of a verb and its synonyms.
inline std::vector<std::string> verb_surface_forms(std::string_view verb) {
  std::vector<std::string> out;
  std::vector<std::string_view> lemmas{verb};
  for (const auto& v : detail::household::task_verbs)
    if (v.lemma == verb)
      for (auto s : alternatives(v.synonyms)) lemmas.push_back(s);
  for (auto l : lemmas)
    for (auto& f : detail::verb_forms(l).all()) out.push_back(std::move(f));
  return out;
}

/// The derived phrases of `e` (its fields derived); `place` are the phrases of its place.
inline std::vector<RankedPhrase> derived_phrases(const VocabularyEntry& e,
                                                 const std::vector<RankedPhrase>& place) {
  const auto w = name_words(e.name);
  std::vector<RankedPhrase> out;
  if (e.kind != EntryKind::task) {
    if (e.kind == EntryKind::place) return place_phrases(w);
    out.push_back({join(w), 0});
    if (w.front() != "the") {
      out.push_back({"the " + join(w), 0});
      out.push_back({"a " + join(w), 0});
    }
    return out;
  }
  out.push_back({join(w), 0});
  if (e.thing.empty()) {
    // A verb done in a place: "vacuum room 1", "vacuumed the kitchen", "the vacuuming of
    // room 1".
    const auto forms = verb_surface_forms(e.verb);
    for (const auto& f : forms)
      for (const auto& p : place) out.push_back({f + " " + p.text, 1});
    std::vector<std::string> lemmas{e.verb};
    for (const auto& v : detail::household::task_verbs)
      if (v.lemma == e.verb)
        for (auto syn : alternatives(v.synonyms)) lemmas.emplace_back(syn);
    for (const auto& l : lemmas) {
      const std::string g = detail::verb_forms(l).gerund;
      for (const auto& p : place) {
        out.push_back({"the " + g + " of " + p.text, 1});
        out.push_back({g + " of " + p.text, 1});
        out.push_back({p.text + " " + g, 1});
      }
    }
    return out;
  }
  // A thing the lexicon does not know ("feed the cat"): its verb and its words.
  bool known = false;
  for (const auto& t : detail::household::task_things) known = known || t.lemma == e.thing;
  if (!known) {
    std::vector<std::string> verbs{e.verb};
    for (const auto& v : detail::household::task_verbs)
      if (v.lemma == e.verb)
        for (auto syn : alternatives(v.synonyms)) verbs.emplace_back(syn);
    out.insert(out.begin(), {e.verb + " the " + e.thing, 1});
    out.push_back({"the " + e.thing, 1});
    for (const auto& v : verbs) {
      const auto space = v.find(' ');
      for (const auto& f : detail::verb_forms(v).all()) {
        out.push_back({f + " the " + e.thing, 1});
        out.push_back({f + " " + e.thing, 1});
        if (space != std::string::npos) {
          const auto fs = f.find(' ');
          out.push_back({f.substr(0, fs) + " the " + e.thing + f.substr(fs), 1});
        }
      }
    }
    return out;
  }
  // A task named by its thing: "do the dishes", "take the trash out", "the washing-up";
  // the imperative with the first verb and noun comes first ("take out the trash").
  for (const auto& t : detail::household::task_things) {
    if (t.lemma != e.thing) continue;
    std::vector<std::string_view> verbs = alternatives(t.verbs);
    if (!e.verb.empty()) verbs.insert(verbs.begin(), e.verb);
    std::vector<std::string> nouns;
    for (auto n : alternatives(t.nouns)) nouns.emplace_back(n);
    out.insert(out.begin(), {std::string(verbs.front()) + " the " + nouns.front(), 1});
    for (const auto& n : nouns) {
      out.push_back({"the " + n, 1});
      out.push_back({n, 1});
    }
    for (auto v : verbs) {
      const auto space = v.find(' ');
      const auto forms = detail::verb_forms(v);
      for (const auto& f : forms.all())
        for (const auto& n : nouns) {
          out.push_back({f + " the " + n, 1});
          out.push_back({f + " " + n, 1});
          out.push_back({f + " all the " + n, 1});
          if (space != std::string_view::npos) {
            // "take the trash out": the thing between a phrasal verb's words.
            const auto fs = f.find(' ');
            out.push_back({f.substr(0, fs) + " the " + n + f.substr(fs), 1});
            out.push_back({f.substr(0, fs) + " " + n + f.substr(fs), 1});
          }
        }
      const std::string g = forms.gerund;
      for (const auto& n : nouns) out.push_back({"the " + g + " of the " + n, 1});
    }
    for (auto g : alternatives(t.gerunds)) {
      out.push_back({"the " + std::string(g), 1});
      out.push_back({std::string(g), 1});
    }
  }
  return out;
}

}  // namespace detail::vocabulary

inline Vocabulary Vocabulary::from_names(const std::vector<std::string>& names) {
  Vocabulary v;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if (n.empty())
      throw VocabularyError("bad vocabulary name at position " + std::to_string(i + 1) +
                            ": the name is empty");
    for (char c : n)
      if (static_cast<unsigned char>(c) < 0x20 || c == '"' || c == 0x7f)
        throw VocabularyError("bad vocabulary name \"" + n + "\" at position " +
                              std::to_string(i + 1) +
                              ": a name has no control character nor double quote");
    if (v.index_.count(n) != 0) continue;
    VocabularyEntry e;
    e.name = n;
    v.index_.emplace(n, v.entries_.size());
    v.entries_.push_back(std::move(e));
    v.sources_.push_back({});
  }
  // Kinds first (a task's place is another name), then the phrases.
  for (auto& e : v.entries_) detail::vocabulary::derive_fields(e, v.index_);
  v.rebuild();
  return v;
}

inline void Vocabulary::add(VocabularyEntry entry) {
  if (entry.name.empty()) throw VocabularyError("bad vocabulary entry: the name is empty");
  for (char c : entry.name)
    if (static_cast<unsigned char>(c) < 0x20 || c == '"' || c == 0x7f)
      throw VocabularyError("bad vocabulary name \"" + entry.name +
                            "\": a name has no control character nor double quote");
  Source src;
  for (auto& p : entry.phrases) {
    std::string n = detail::vocabulary::normal_phrase(p);
    if (n.empty())
      throw VocabularyError("bad vocabulary entry \"" + entry.name + "\": a phrase is empty");
    src.user.push_back(std::move(n));
  }
  src.derive = src.user.empty();
  entry.phrases.clear();
  if (entry.kind == EntryKind::task && entry.verb.empty() && entry.place.empty() &&
      entry.thing.empty()) {
    VocabularyEntry derived = entry;
    detail::vocabulary::derive_fields(derived, index_);
    if (derived.kind == EntryKind::task) {
      entry.verb = derived.verb;
      entry.place = derived.place;
      entry.thing = derived.thing;
    }
  }
  if (auto it = index_.find(entry.name); it != index_.end()) {
    entries_[it->second] = std::move(entry);
    sources_[it->second] = std::move(src);
  } else {
    index_.emplace(entry.name, entries_.size());
    entries_.push_back(std::move(entry));
    sources_.push_back(std::move(src));
  }
  rebuild();
}

inline void Vocabulary::add_phrases(std::string_view name,
                                    const std::vector<std::string>& phrases) {
  auto it = index_.find(name);
  if (it == index_.end())
    throw VocabularyError("unknown vocabulary name \"" + std::string(name) + "\"");
  for (auto& p : phrases) {
    std::string n = detail::vocabulary::normal_phrase(p);
    if (n.empty())
      throw VocabularyError("bad phrase for \"" + std::string(name) + "\": the phrase is empty");
    sources_[it->second].user.push_back(std::move(n));
  }
  rebuild();
}

inline void Vocabulary::describe(std::string_view name, std::string description) {
  auto it = index_.find(name);
  if (it == index_.end())
    throw VocabularyError("unknown vocabulary name \"" + std::string(name) + "\"");
  entries_[it->second].description = std::move(description);
  rebuild();
}

inline const VocabularyEntry* Vocabulary::find(std::string_view name) const noexcept {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : &entries_[it->second];
}

inline std::vector<std::string> Vocabulary::names() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

inline std::vector<std::string> Vocabulary::names(EntryKind kind) const {
  std::vector<std::string> out;
  for (const auto& e : entries_)
    if (e.kind == kind) out.push_back(e.name);
  return out;
}

inline void Vocabulary::rebuild() {
  static std::atomic<std::uint64_t> revisions{0};
  revision_ = ++revisions;
  namespace dv = detail::vocabulary;
  // Every entry's candidate phrases with ranks; the user's rank -1 (they always win).
  std::vector<std::vector<dv::RankedPhrase>> cand(entries_.size());
  std::map<std::string, int, std::less<>> verb_tasks;  // verb -> tasks with it
  for (const auto& e : entries_)
    if (e.kind == EntryKind::task && !e.verb.empty()) ++verb_tasks[e.verb];
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& e = entries_[i];
    for (const auto& u : sources_[i].user) cand[i].push_back({u, -1});
    if (!sources_[i].derive) continue;
    std::vector<dv::RankedPhrase> place;
    if (e.kind == EntryKind::task && !e.place.empty()) {
      const auto it = index_.find(e.place);
      const bool entry = it != index_.end() && entries_[it->second].kind != EntryKind::task;
      if (!entry || sources_[it->second].derive) place = dv::place_phrases(dv::name_words(e.place));
      if (entry)
        for (const auto& u : sources_[it->second].user) place.push_back({u, 1});
    }
    for (auto& p : dv::derived_phrases(e, place)) cand[i].push_back(std::move(p));
    // A gerund alone names the one task of its verb ("the mopping").
    if (e.kind == EntryKind::task && !e.verb.empty() && verb_tasks[e.verb] == 1) {
      const std::string g = detail::verb_forms(e.verb).gerund;
      cand[i].push_back({"the " + g, 2});
      cand[i].push_back({g, 2});
    }
  }
  // Each phrase goes to the entries of its best rank, unless two share that rank.
  std::map<std::string, std::pair<int, std::vector<std::size_t>>, std::less<>> owners;
  for (std::size_t i = 0; i < cand.size(); ++i)
    for (const auto& p : cand[i]) {
      auto [it, fresh] = owners.try_emplace(p.text, p.rank, std::vector<std::size_t>{i});
      auto& [rank, who] = it->second;
      if (fresh) continue;
      if (p.rank < rank) {
        rank = p.rank;
        who = {i};
      } else if (p.rank == rank && who.back() != i) {
        who.push_back(i);
      }
    }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    auto& out = entries_[i].phrases;
    out.clear();
    for (const auto& p : cand[i]) {
      const auto& [rank, who] = owners.find(p.text)->second;
      const bool mine = who.size() == 1 && who.front() == i;
      // Two user phrases may share words on purpose: both keep them.
      const bool shared_user = rank == -1 && p.rank == -1;
      if (!mine && !shared_user) continue;
      bool seen = false;
      for (const auto& o : out) seen = seen || o == p.text;
      if (!seen) out.push_back(p.text);
    }
  }
}

}  // namespace tandem::nl
