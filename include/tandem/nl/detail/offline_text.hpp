// SPDX-License-Identifier: MIT
#pragma once
/// \file The offline translator's front end: normalising, tokenising, grounding names (and
/// refusing a word in a place slot that names nothing).
///
/// Text is lower-cased, contractions are expanded ("don't" -> "do not", "I'll" -> "i will"),
/// punctuation becomes separate tokens, and letters and digits are split apart ("room1" ->
/// "room 1"). Then names of the vocabulary are found (as "room1", "room 1", "Room-1"; a
/// plural head with a list, "rooms 1 and 2", gives both), and the lexicon's phrases are
/// matched, longest first.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tandem/nl/detail/lexicon.hpp>
#include <tandem/nl/translator.hpp>

namespace tandem::nl::detail {

/// A word of the normalised text and where it started (1-based column, in code points).
struct Word {
  std::string text;
  std::size_t column = 0;
};

/// A lexical item: a symbol, with the proposition's name or the count it stands for.
struct Item {
  Sym sym = Sym::word;
  std::string prop;  ///< for Sym::prop
  int value = 0;     ///< for Sym::number
  std::string text;  ///< the words it came from
  std::size_t column = 0;
};

/// The longest text the offline translator accepts (characters).
inline constexpr std::size_t max_offline_text_length = 20000;

/// Splits `text` into normalised words (see the file comment).
inline std::vector<Word> split_words(std::string_view text) {
  std::vector<Word> out;
  std::string cur;
  std::size_t cur_col = 0;
  std::size_t col = 0;
  enum class Kind { none, alpha, digit } kind = Kind::none;
  auto flush = [&] {
    if (!cur.empty()) out.push_back({cur, cur_col});
    cur.clear();
    kind = Kind::none;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c & 0xC0U) != 0x80U) ++col;  // count code points
    // Curly apostrophe (U+2019) is read as '.
    if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        (static_cast<unsigned char>(text[i + 2]) == 0x99 ||
         static_cast<unsigned char>(text[i + 2]) == 0x98)) {
      if (kind == Kind::alpha) cur += '\'';
      i += 2;
      continue;
    }
    const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    const bool digit = c >= '0' && c <= '9';
    if (alpha) {
      if (kind == Kind::digit) flush();
      if (cur.empty()) cur_col = col;
      cur += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
      kind = Kind::alpha;
    } else if (digit) {
      if (kind == Kind::alpha) flush();
      if (cur.empty()) cur_col = col;
      cur += static_cast<char>(c);
      kind = Kind::digit;
    } else if (c == '\'' && kind == Kind::digit && i + 1 < text.size() &&
               (text[i + 1] == 's' || text[i + 1] == 'S') &&
               (i + 2 == text.size() || !std::isalpha(static_cast<unsigned char>(text[i + 2])))) {
      // "room 4's fine": the number, then "is".
      flush();
      out.push_back({"is", col});
      ++i;
      ++col;
    } else if (c == '\'' && kind == Kind::alpha && i + 1 < text.size() &&
               std::isalpha(static_cast<unsigned char>(text[i + 1]))) {
      cur += '\'';
    } else if (((c == '-' || c == '=') && i + 1 < text.size() && text[i + 1] == '>') ||
               (c == 0xE2 && i + 2 < text.size() &&
                (static_cast<unsigned char>(text[i + 1]) == 0x86 ||
                 static_cast<unsigned char>(text[i + 1]) == 0x87) &&
                static_cast<unsigned char>(text[i + 2]) == 0x92)) {
      // An arrow of a route ("c -> b -> h", "→", "⇒") is "then" (one arrow alone is refused
      // before as a formula's implication).
      flush();
      out.push_back({"then", col});
      i += c == 0xE2 ? 2 : 1;
      if (c != 0xE2) ++col;
    } else {
      flush();
      if (c == ',' || c == '.' || c == ';' || c == '!' || c == '?' || c == ':' || c == '&')
        out.push_back({std::string(1, static_cast<char>(c)), col});
      // A parenthesis sets off a clause as a comma does: "go to d (d not before h)".
      if (c == '(' || c == ')') out.push_back({",", col});
    }
  }
  flush();
  // Underscores inside words split like spaces ("desk_a" -> "desk a").
  std::vector<Word> split;
  for (auto& w : out) {
    std::size_t start = 0;
    std::size_t offset = 0;
    for (std::size_t k = 0; k <= w.text.size(); ++k) {
      if (k == w.text.size() || w.text[k] == '_') {
        if (k > start) split.push_back({w.text.substr(start, k - start), w.column + offset});
        offset = k + 1;
        start = k + 1;
      }
    }
  }
  // Contractions.
  std::vector<Word> words;
  auto push = [&words](std::string t, std::size_t c) { words.push_back({std::move(t), c}); };
  for (auto& w : split) {
    const std::string& t = w.text;
    auto ends = [&t](std::string_view s) {
      return t.size() > s.size() && t.compare(t.size() - s.size(), s.size(), s) == 0;
    };
    if (t.find('\'') == std::string::npos) {
      if (t == "cannot") {
        push("can", w.column);
        push("not", w.column);
      } else if (t == "gonna") {
        push("going", w.column);
        push("to", w.column);
      } else if (t == "wanna") {
        push("want", w.column);
        push("to", w.column);
      } else if (t == "uve") {
        push("you", w.column);
        push("have", w.column);
      } else if (t == "youve" || t == "youre" || t == "youll" || t == "youd" || t == "ive" ||
                 t == "weve" || t == "theyre" || t == "thats" || t == "theres" || t == "whats") {
        // Contractions written without the apostrophe.
        const std::size_t cut = t.size() - (t.back() == 'd' || t.back() == 's' ? 1 : 2);
        const std::string stem = t.substr(0, cut);
        const std::string tail = t.substr(cut);
        push(stem, w.column);
        push(tail == "ve"   ? "have"
             : tail == "re" ? "are"
             : tail == "ll" ? "will"
             : tail == "d"  ? "would"
                            : "is",
             w.column);
      } else if (t == "dont" || t == "doesnt" || t == "didnt" || t == "wont" || t == "cant" ||
                 t == "shouldnt" || t == "mustnt" || t == "isnt" || t == "arent") {
        const std::string stem = t.substr(0, t.size() - 2);
        push(stem == "wo" ? "will" : stem == "ca" ? "can" : stem, w.column);
        push("not", w.column);
      } else {
        push(t, w.column);
      }
      continue;
    }
    if (t == "won't") {
      push("will", w.column);
      push("not", w.column);
    } else if (t == "can't") {
      push("can", w.column);
      push("not", w.column);
    } else if (t == "shan't") {
      push("shall", w.column);
      push("not", w.column);
    } else if (t == "let's") {
      push("let", w.column);
      push("us", w.column);
    } else if (ends("n't")) {
      push(t.substr(0, t.size() - 3), w.column);
      push("not", w.column);
    } else if (ends("'ll")) {
      push(t.substr(0, t.size() - 3), w.column);
      push("will", w.column);
    } else if (ends("'re")) {
      push(t.substr(0, t.size() - 3), w.column);
      push("are", w.column);
    } else if (ends("'ve")) {
      push(t.substr(0, t.size() - 3), w.column);
      push("have", w.column);
    } else if (ends("'m")) {
      push(t.substr(0, t.size() - 2), w.column);
      push("am", w.column);
    } else if (ends("'d")) {
      push(t.substr(0, t.size() - 2), w.column);
      push("would", w.column);
    } else if (ends("'s")) {
      const std::string stem = t.substr(0, t.size() - 2);
      push(stem, w.column);
      if (stem == "it" || stem == "that" || stem == "there" || stem == "what" || stem == "here" ||
          stem == "he" || stem == "she")
        push("is", w.column);
    } else {
      std::string joined;
      for (char ch : t)
        if (ch != '\'') joined += ch;
      push(joined, w.column);
    }
  }
  return words;
}

/// The words of a vocabulary name, as the text front end would split it
/// ("desk_a" -> {"desk", "a"}, "room1" -> {"room", "1"}, "DeskA" -> {"desk", "a"}).
inline std::vector<std::string> name_words(std::string_view name) {
  std::string spaced;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool upper = c >= 'A' && c <= 'Z';
    if (upper && i > 0 && name[i - 1] >= 'a' && name[i - 1] <= 'z') spaced += ' ';
    spaced += c == '-' || c == '.' ? ' ' : c;
  }
  std::vector<std::string> out;
  for (auto& w : split_words(spaced)) out.push_back(w.text);
  return out;
}

/// Whether `a` and `b` differ by one edit: a letter inserted, deleted, replaced, or two
/// neighbours swapped.
inline bool one_edit_apart(std::string_view a, std::string_view b) {
  if (a.size() > b.size()) std::swap(a, b);
  if (b.size() - a.size() > 1) return false;
  std::size_t i = 0;
  while (i < a.size() && a[i] == b[i]) ++i;
  if (a.size() == b.size()) {
    if (i == a.size()) return false;  // equal
    if (a.substr(i + 1) == b.substr(i + 1)) return true;
    return i + 1 < a.size() && a[i] == b[i + 1] && a[i + 1] == b[i] &&
           a.substr(i + 2) == b.substr(i + 2);
  }
  return a.substr(i) == b.substr(i + 1);
}

/// Every word of every vocabulary name.
inline std::set<std::string> names_words(const std::vector<std::string>& vocabulary) {
  std::set<std::string> out;
  for (const auto& v : vocabulary) {
    for (auto& w : name_words(v)) out.insert(w);
    for (auto& w : split_words(v)) out.insert(w.text);
  }
  return out;
}

/// Misspelt words ("untill", "befor", "vist"): a word of four letters or more that is no
/// word of the lexicon nor of a name, one edit from exactly one word the lexicon starts a
/// phrase with (of four letters or more), is read as that word.
inline void correct_spelling(std::vector<Word>& words, const std::set<std::string>& name_words,
                             const Lexicon& lex) {
  for (auto& w : words) {
    if (w.text.size() < 4 || lex.known_words.count(w.text) != 0 || name_words.count(w.text) != 0 ||
        number_word_value(w.text) >= 0)
      continue;
    const std::string* best = nullptr;
    bool ambiguous = false;
    for (const auto& k : lex.correctable)
      if (one_edit_apart(w.text, k)) {
        if (best != nullptr) ambiguous = true;
        best = &k;
      }
    if (best != nullptr && !ambiguous) w.text = *best;
  }
}

/// Grounds and lexes `text` against `vocabulary` (names of propositions). `lex` is the
/// command or the preference lexicon.
inline std::vector<Item> lex_text(std::string_view text, const std::vector<std::string>& vocabulary,
                                  const Lexicon& lex) {
  std::vector<Word> words = split_words(text);
  struct Name {
    std::vector<std::string> words;
    std::string name;
  };
  std::vector<Name> names;
  for (const auto& v : vocabulary) {
    auto ws = name_words(v);
    // Also the name as one lower-case word ("DeskA" written "deska").
    std::vector<std::string> plain;
    for (auto& w : split_words(v)) plain.push_back(w.text);
    if (!plain.empty() && plain != ws) names.push_back({std::move(plain), v});
    if (!ws.empty()) names.push_back({std::move(ws), v});
  }
  std::sort(names.begin(), names.end(),
            [](const Name& a, const Name& b) { return a.words.size() > b.words.size(); });
  correct_spelling(words, names_words(vocabulary), lex);
  auto matches_at = [&words](const std::vector<std::string>& ws, std::size_t i) {
    if (i + ws.size() > words.size()) return false;
    for (std::size_t k = 0; k < ws.size(); ++k)
      if (words[i + k].text != ws[k]) return false;
    return true;
  };
  auto is_function_word = [](std::string_view w) {
    return w == "a" || w == "an" || w == "the" || w == "i" || w == "to" || w == "at" || w == "in" ||
           w == "on" || w == "by" || w == "or" || w == "and" || w == "it";
  };

  // "Vacuum room 3 before you mop it": a task named verb + place (`mop_room3`) is found from
  // a verb and a pronoun, when the place part of the last name read (`room 3` of
  // `vacuum_room3`, or a place's own name) completes the verb to a name.
  std::vector<std::string> last_place;
  auto place_part = [&names](const Name& n) {
    if (n.words.size() < 2) return n.words;
    std::vector<std::string> rest(n.words.begin() + 1, n.words.end());
    for (const auto& other : names)
      if (other.words.size() == n.words.size() && other.words[0] != n.words[0] &&
          std::equal(rest.begin(), rest.end(), other.words.begin() + 1))
        return rest;  // another verb shares the place: n is verb + place
    return n.words;
  };
  auto pronoun_name = [&](std::size_t at) -> const Name* {
    if (last_place.empty() || at + 1 >= words.size()) return nullptr;
    const std::string& pronoun = words[at + 1].text;
    if (pronoun != "it" && pronoun != "there") return nullptr;
    for (const auto& n : names)
      if (n.words.size() == last_place.size() + 1 && n.words[0] == words[at].text &&
          std::equal(last_place.begin(), last_place.end(), n.words.begin() + 1))
        return &n;
    return nullptr;
  };

  std::vector<Item> items;
  std::size_t i = 0;
  while (i < words.size()) {
    const Word& w = words[i];
    if (const Name* n = pronoun_name(i)) {
      items.push_back({Sym::prop, n->name, 0, w.text + " " + words[i + 1].text, w.column});
      i += 2;
      continue;
    }
    if (w.text.size() == 1 && std::string_view(",.;!?:&").find(w.text[0]) != std::string::npos &&
        w.text != "&") {
      items.push_back({w.text == "," ? Sym::comma : Sym::stop, "", 0, w.text, w.column});
      ++i;
      continue;
    }
    // A vocabulary name (longest first).
    const Name* hit = nullptr;
    for (const auto& n : names)
      if (matches_at(n.words, i)) {
        hit = &n;
        break;
      }
    // A lexicon phrase (longest first).
    const Lexicon::Entry* phrase = nullptr;
    if (auto it = lex.by_first_word.find(w.text); it != lex.by_first_word.end())
      for (const auto& e : it->second)
        if (matches_at(e.words, i)) {
          phrase = &e;
          break;
        }
    if (hit != nullptr) {
      const bool single_function = hit->words.size() == 1 && is_function_word(hit->words[0]);
      bool take = true;
      if (phrase != nullptr && phrase->words.size() > hit->words.size()) take = false;
      if (single_function && i + 1 < words.size() &&
          lex.article_nouns.count(words[i + 1].text) != 0)
        take = false;
      // "a visit to a": the article of a noun "visit" (a verb would take no "to").
      if (single_function && i + 2 < words.size() &&
          (words[i + 1].text == "visit" || words[i + 1].text == "trip") &&
          (words[i + 2].text == "to" || words[i + 2].text == "of" || words[i + 2].text == "at"))
        take = false;
      if (take) {
        items.push_back({Sym::prop, hit->name, 0, w.text, w.column});
        last_place = place_part(*hit);
        i += hit->words.size();
        continue;
      }
    }
    // A plural head with a list of suffixes: "rooms 1 and 2" -> room1, room2.
    if (w.text.size() > 2 && w.text.back() == 's') {
      const std::string head = w.text.substr(0, w.text.size() - 1);
      auto suffix = [&](std::size_t j) -> const Name* {
        if (j >= words.size()) return nullptr;
        for (const auto& n : names)
          if (n.words.size() == 2 && n.words[0] == head && words[j].text == n.words[1]) return &n;
        return nullptr;
      };
      std::size_t j = i + 1;
      std::size_t found = 0;
      while (const Name* n = suffix(j)) {
        items.push_back({Sym::prop, n->name, 0, head + " " + words[j].text, words[j].column});
        ++found;
        ++j;
        if (j + 1 < words.size() &&
            (words[j].text == "and" || words[j].text == "," || words[j].text == "or") &&
            suffix(j + 1) != nullptr) {
          items.push_back({words[j].text == ","    ? Sym::comma
                           : words[j].text == "or" ? Sym::or_
                                                   : Sym::and_,
                           "", 0, words[j].text, words[j].column});
          ++j;
        }
      }
      if (found > 0) {
        i = j;
        continue;
      }
    }
    if (phrase != nullptr) {
      std::string t;
      for (const auto& pw : phrase->words) t += (t.empty() ? "" : " ") + pw;
      for (Sym s : phrase->meaning.syms)
        items.push_back({s, "", phrase->meaning.value, t, w.column});
      i += phrase->words.size();
      continue;
    }
    const int n = number_word_value(w.text);
    if (n >= 0) {
      items.push_back({Sym::number, "", n, w.text, w.column});
      ++i;
      continue;
    }
    items.push_back({Sym::word, "", 0, w.text, w.column});
    ++i;
  }
  return items;
}

/// "a, b, c" (the vocabulary, for messages; at most 12 names).
inline std::string vocabulary_list(const std::vector<std::string>& vocabulary) {
  std::string s;
  for (std::size_t i = 0; i < vocabulary.size() && i < 12; ++i)
    s += (i ? ", " : "") + vocabulary[i];
  if (vocabulary.size() > 12) s += ", ...";
  return s;
}

/// Finds a word in a place slot that is not a name of the vocabulary ("go to the garage").
/// With an empty vocabulary, such words become propositions instead (joined by '_').
inline void ground_slots(std::vector<Item>& items, const std::vector<std::string>& vocabulary,
                         std::string_view text) {
  for (std::size_t k = 0; k < items.size(); ++k) {
    // A run of unknown words (with a vocabulary) or of unknown words and place nouns (without
    // one: "the server room" is the proposition server_room).
    if (items[k].sym != Sym::word && !(vocabulary.empty() && items[k].sym == Sym::place_noun))
      continue;
    std::optional<Sym> prev;
    bool after_article = false;
    for (std::size_t j = k; j-- > 0;) {
      const Sym s = items[j].sym;
      if (s == Sym::article || s == Sym::place_noun) {
        after_article = true;
        continue;
      }
      prev = s;
      break;
    }
    std::size_t end = k;
    while (end < items.size() && (items[end].sym == Sym::word || items[end].sym == Sym::place_noun))
      ++end;
    const std::optional<Sym> next =
        end < items.size() ? std::optional<Sym>(items[end].sym) : std::nullopt;
    const bool verb_slot =
        prev && (*prev == Sym::prep || *prev == Sym::visit || *prev == Sym::revisit ||
                 *prev == Sym::avoid || *prev == Sym::stay || *prev == Sym::leave);
    // After a connective, a bare unknown word is more likely a verb ("and return"): with a
    // vocabulary it is a name only after an article ("and the garage").
    const bool list_slot =
        prev && (vocabulary.empty() || after_article) &&
        (*prev == Sym::then || *prev == Sym::and_ || *prev == Sym::comma || *prev == Sym::until ||
         *prev == Sym::before || *prev == Sym::after || *prev == Sym::or_);
    const bool next_is_boundary =
        !next || *next == Sym::stop || *next == Sym::comma || *next == Sym::and_ ||
        *next == Sym::or_ || *next == Sym::then || *next == Sym::but_ || *next == Sym::until ||
        *next == Sym::before || *next == Sym::after || *next == Sym::number ||
        *next == Sym::times || *next == Sym::at_least || *next == Sym::at_most ||
        *next == Sym::exactly || *next == Sym::repeat || *next == Sym::immediately;
    // Only the last word of a noun phrase is a name: "go to the garage", "then the garage."
    // Adverbs (-ly) and participles (-ed, -ing) are never names.
    const std::string& last = items[end - 1].text;
    auto ends_with = [&last](std::string_view suf) {
      return last.size() > suf.size() + 2 &&
             last.compare(last.size() - suf.size(), suf.size(), suf) == 0;
    };
    if (ends_with("ly") || ends_with("ed") || ends_with("ing")) continue;
    if (!((verb_slot || list_slot) && next_is_boundary)) continue;
    if (!vocabulary.empty()) {
      std::string words;
      for (std::size_t j = k; j < end; ++j) words += (j > k ? " " : "") + items[j].text;
      throw TranslationError(std::string(text), "\"" + words + "\" (column " +
                                                    std::to_string(items[k].column) +
                                                    ") is not a name of the vocabulary (" +
                                                    vocabulary_list(vocabulary) + ")");
    }
    std::string name;
    for (std::size_t j = k; j < end; ++j) name += (j > k ? "_" : "") + items[j].text;
    items[k].sym = Sym::prop;
    items[k].prop = name;
    items.erase(items.begin() + static_cast<std::ptrdiff_t>(k + 1),
                items.begin() + static_cast<std::ptrdiff_t>(end));
  }
}

}  // namespace tandem::nl::detail
