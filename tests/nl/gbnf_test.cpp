// SPDX-License-Identifier: MIT
/// \file The GBNF grammars: every string they derive (sampled by a small GBNF reader and
/// sampler written here) parses, with only the vocabulary's propositions.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <tandem/ltl/aps.hpp>
#include <tandem/ltl/parse.hpp>
#include <tandem/nl/gbnf.hpp>
#include <tandem/nl/llm_translator.hpp>

namespace gbnf_test {

using namespace tandem::nl;
using Catch::Matchers::Contains;

namespace {

/// A GBNF expression tree: the subset llama.cpp documents (literals, character classes,
/// rule references, groups, alternatives, `* + ?`), enough to read any grammar we emit.
struct Node {
  enum Kind { literal, char_class, ref, sequence, alternatives, star, plus, optional } kind;
  std::string text;                                   // literal / rule name
  std::vector<std::pair<char32_t, char32_t>> ranges;  // char_class
  bool negated = false;
  std::vector<std::shared_ptr<Node>> kids;
};
using NodePtr = std::shared_ptr<Node>;

class GbnfReader {
 public:
  explicit GbnfReader(std::string src) : s_(std::move(src)) {}

  std::map<std::string, NodePtr> read() {
    std::map<std::string, NodePtr> rules;
    skip(true);
    while (i_ < s_.size()) {
      const std::string name = name_token();
      skip(false);
      expect("::=");
      skip(true);
      NodePtr body = alternatives();
      if (rules.count(name) != 0) throw std::runtime_error("rule defined twice: " + name);
      rules[name] = body;
      skip(true);
    }
    return rules;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("GBNF at " + std::to_string(i_) + ": " + why);
  }
  void skip(bool newlines) {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
      } else if (c == ' ' || c == '\t' || (newlines && (c == '\n' || c == '\r'))) {
        ++i_;
      } else {
        break;
      }
    }
  }
  void expect(std::string_view t) {
    if (s_.compare(i_, t.size(), t) != 0) fail("expected " + std::string(t));
    i_ += t.size();
  }
  static bool name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-';
  }
  std::string name_token() {
    const std::size_t b = i_;
    while (i_ < s_.size() && name_char(s_[i_])) ++i_;
    if (i_ == b) fail("expected a rule name");
    return s_.substr(b, i_ - b);
  }
  /// The next rule starts on a new line with `name ::=`.
  bool at_rule_start() const {
    std::size_t j = i_;
    while (j < s_.size() && name_char(s_[j])) ++j;
    while (j < s_.size() && s_[j] == ' ') ++j;
    return j > i_ && s_.compare(j, 3, "::=") == 0;
  }
  char32_t escaped_char() {
    // after a backslash
    if (i_ >= s_.size()) fail("dangling escape");
    const char c = s_[i_++];
    switch (c) {
      case 'n':
        return '\n';
      case 'r':
        return '\r';
      case 't':
        return '\t';
      case 'x': {
        char32_t v = 0;
        for (int k = 0; k < 2; ++k) {
          const char h = s_[i_++];
          v = v * 16 +
              static_cast<char32_t>(std::isdigit(static_cast<unsigned char>(h))
                                        ? h - '0'
                                        : std::tolower(static_cast<unsigned char>(h)) - 'a' + 10);
        }
        return v;
      }
      default:
        return static_cast<unsigned char>(c);
    }
  }
  NodePtr alternatives() {
    auto alt = std::make_shared<Node>(Node{Node::alternatives, {}, {}, false, {}});
    alt->kids.push_back(sequence());
    while (true) {
      skip(false);
      if (i_ < s_.size() && s_[i_] == '|') {
        ++i_;
        skip(true);
        alt->kids.push_back(sequence());
        continue;
      }
      // A group may continue on the next line; a rule ends at a new `name ::=`.
      if (depth_ > 0 && i_ < s_.size() && (s_[i_] == '\n' || s_[i_] == '\r')) {
        skip(true);
        continue;
      }
      break;
    }
    return alt;
  }
  NodePtr sequence() {
    auto seq = std::make_shared<Node>(Node{Node::sequence, {}, {}, false, {}});
    while (true) {
      skip(false);
      if (i_ >= s_.size()) break;
      const char c = s_[i_];
      if (c == '|' || c == ')' || c == '\n' || c == '\r') break;
      NodePtr atom;
      if (c == '"') {
        ++i_;
        std::string lit;
        while (i_ < s_.size() && s_[i_] != '"') {
          if (s_[i_] == '\\') {
            ++i_;
            const char32_t e = escaped_char();
            lit += static_cast<char>(e);
          } else {
            lit += s_[i_++];
          }
        }
        if (i_ >= s_.size()) fail("unclosed literal");
        ++i_;
        atom = std::make_shared<Node>(Node{Node::literal, lit, {}, false, {}});
      } else if (c == '[') {
        ++i_;
        atom = std::make_shared<Node>(Node{Node::char_class, {}, {}, false, {}});
        if (i_ < s_.size() && s_[i_] == '^') {
          atom->negated = true;
          ++i_;
        }
        while (i_ < s_.size() && s_[i_] != ']') {
          char32_t lo = static_cast<unsigned char>(s_[i_++]);
          if (lo == '\\') lo = escaped_char();
          char32_t hi = lo;
          if (i_ + 1 < s_.size() && s_[i_] == '-' && s_[i_ + 1] != ']') {
            ++i_;
            hi = static_cast<unsigned char>(s_[i_++]);
            if (hi == '\\') hi = escaped_char();
          }
          atom->ranges.emplace_back(lo, hi);
        }
        if (i_ >= s_.size()) fail("unclosed character class");
        ++i_;
      } else if (c == '(') {
        ++i_;
        ++depth_;
        skip(true);
        atom = alternatives();
        skip(true);
        expect(")");
        --depth_;
      } else if (name_char(c)) {
        if (depth_ == 0 && at_rule_start()) break;
        atom = std::make_shared<Node>(Node{Node::ref, name_token(), {}, false, {}});
      } else {
        fail(std::string("unexpected '") + c + "'");
      }
      if (i_ < s_.size() && (s_[i_] == '*' || s_[i_] == '+' || s_[i_] == '?')) {
        const Node::Kind k = s_[i_] == '*'   ? Node::star
                             : s_[i_] == '+' ? Node::plus
                                             : Node::optional;
        ++i_;
        atom = std::make_shared<Node>(Node{k, {}, {}, false, {atom}});
      }
      seq->kids.push_back(atom);
    }
    return seq;
  }

  std::string s_;
  std::size_t i_ = 0;
  int depth_ = 0;
};

/// Random derivations; past `max_depth` every choice takes the shortest way out.
class Sampler {
 public:
  Sampler(std::map<std::string, NodePtr> rules, std::uint32_t seed)
      : rules_(std::move(rules)), rng_(seed) {
    for (const auto& [name, body] : rules_) {
      (void)body;
      cost_[name] = inf;
    }
    for (bool changed = true; changed;) {  // least fixed point of the shortest derivation
      changed = false;
      for (const auto& [name, body] : rules_) {
        const std::size_t c = cost(*body);
        if (c < cost_[name]) {
          cost_[name] = c;
          changed = true;
        }
      }
    }
    for (const auto& [name, c] : cost_)
      if (c == inf) throw std::runtime_error("rule " + name + " derives no finite string");
  }

  std::string sample(const std::string& rule, std::size_t max_depth) {
    max_depth_ = max_depth;
    std::string out;
    emit(*ref_body(rule), 0, out);
    return out;
  }

 private:
  static constexpr std::size_t inf = std::numeric_limits<std::size_t>::max() / 4;

  const NodePtr& ref_body(const std::string& name) const {
    auto it = rules_.find(name);
    if (it == rules_.end()) throw std::runtime_error("undefined rule " + name);
    return it->second;
  }

  std::size_t cost(const Node& n) {
    switch (n.kind) {
      case Node::literal:
        return n.text.size();
      case Node::char_class:
        return 1;
      case Node::ref:
        return cost_.at(n.text);
      case Node::sequence: {
        std::size_t s = 0;
        for (const auto& k : n.kids) s = std::min(inf, s + cost(*k));
        return s;
      }
      case Node::alternatives: {
        std::size_t m = inf;
        for (const auto& k : n.kids) m = std::min(m, cost(*k));
        return m;
      }
      case Node::star:
      case Node::optional:
        return 0;
      case Node::plus:
        return cost(*n.kids[0]);
    }
    return inf;
  }

  void emit(const Node& n, std::size_t depth, std::string& out) {
    const bool deep = depth > max_depth_;
    switch (n.kind) {
      case Node::literal:
        out += n.text;
        return;
      case Node::char_class: {
        // Pick an ASCII character of the class (ours are ASCII).
        std::vector<char> chars;
        for (int c = 0x20; c < 0x7F; ++c) {
          bool in = false;
          for (auto [lo, hi] : n.ranges)
            in = in || (static_cast<char32_t>(c) >= lo && static_cast<char32_t>(c) <= hi);
          if (in != n.negated) chars.push_back(static_cast<char>(c));
        }
        REQUIRE(!chars.empty());
        out += chars[rng_() % chars.size()];
        return;
      }
      case Node::ref:
        emit(*ref_body(n.text), depth + 1, out);
        return;
      case Node::sequence:
        for (const auto& k : n.kids) emit(*k, depth, out);
        return;
      case Node::alternatives: {
        std::size_t pick = rng_() % n.kids.size();
        if (deep) {
          std::size_t best = inf;
          for (std::size_t i = 0; i < n.kids.size(); ++i) {
            const std::size_t c = cost(*n.kids[i]);
            if (c < best) {
              best = c;
              pick = i;
            }
          }
        }
        emit(*n.kids[pick], depth, out);
        return;
      }
      case Node::star:
      case Node::plus:
      case Node::optional: {
        std::size_t times = deep ? 0 : rng_() % 3;
        if (n.kind == Node::optional) times = std::min<std::size_t>(times, 1);
        if (n.kind == Node::plus) times = std::max<std::size_t>(times, 1);
        for (std::size_t t = 0; t < times; ++t) emit(*n.kids[0], depth + 1, out);
        return;
      }
    }
  }

  std::map<std::string, NodePtr> rules_;
  std::map<std::string, std::size_t> cost_;
  std::mt19937 rng_;
  std::size_t max_depth_ = 0;
};

}  // namespace

TEST_CASE("GBNF: every sampled command formula parses, over the vocabulary only", "[nl][gbnf]") {
  // Names that need care: quoting, Spot's F/G/X gluing, keywords, dots, digits.
  const std::vector<std::string> vocab{"desk_a", "desk a", "Fridge", "room1", "U",
                                       "xor",    "a.b",    "X2",     "N",     "say \"hi\""};
  const std::string grammar = formula_grammar(vocab);
  Sampler sampler(GbnfReader(grammar).read(), 20240601U);
  std::set<std::string> operators_seen;
  const std::vector<std::string> operators{" -> ", " <-> ", " | ", " & ", " U ",   " W ", " R ",
                                           "!",    "F ",    "G ",  "X ",  "X[!] ", "(",   "true"};
  tandem::ltl::ParseOptions options;
  options.vocabulary = vocab;
  for (int i = 0; i < 3000; ++i) {
    const std::string s = sampler.sample("root", 8 + static_cast<std::size_t>(i % 5));
    INFO(s);
    const auto r = tandem::ltl::try_parse(s, options);
    REQUIRE(r);
    for (const auto& ap : tandem::ltl::atomic_propositions(*r.formula))
      REQUIRE(std::find(vocab.begin(), vocab.end(), ap) != vocab.end());
    for (const auto& op : operators)
      if (s.find(op) != std::string::npos) operators_seen.insert(op);
  }
  CHECK(operators_seen.size() == operators.size());  // the samples cover the grammar
}

TEST_CASE("GBNF: options leave operators out", "[nl][gbnf]") {
  GbnfOptions o;
  o.next = false;
  o.strong_next = false;
  o.release = false;
  o.constants = false;
  const std::string grammar = formula_grammar({"a", "b"}, o);
  CHECK_THAT(grammar, !Contains("\"X ") && !Contains("\" R \"") && !Contains("\"true\""));
  Sampler sampler(GbnfReader(grammar).read(), 7U);
  for (int i = 0; i < 500; ++i) {
    const std::string s = sampler.sample("root", 6);
    INFO(s);
    const auto r = tandem::ltl::try_parse(s);
    REQUIRE(r);
    CHECK_FALSE(r.formula->has_next());
  }
}

TEST_CASE("GBNF: an empty vocabulary allows quoted names", "[nl][gbnf]") {
  Sampler sampler(GbnfReader(formula_grammar({})).read(), 99U);
  for (int i = 0; i < 500; ++i) {
    const std::string s = sampler.sample("root", 6);
    INFO(s);
    REQUIRE(tandem::ltl::try_parse(s));
  }
}

TEST_CASE("GBNF: every sampled preference is a conjunction of task literals", "[nl][gbnf]") {
  const std::vector<std::string> tasks{"vacuum", "mop", "clean room1", "Gardening"};
  Sampler sampler(GbnfReader(preference_grammar(tasks)).read(), 5U);
  tandem::ltl::ParseOptions options;
  options.vocabulary = tasks;
  for (int i = 0; i < 500; ++i) {
    const std::string s = sampler.sample("root", 6);
    INFO(s);
    const auto r = tandem::ltl::try_parse(s, options);
    REQUIRE(r);
    // `mop & !mop` folds to false: derivable, and refused by read_answer (below).
    CHECK((is_preference_formula(*r.formula) || r.formula->is_ff()));
  }
}

TEST_CASE("GBNF: literals are escaped as llama.cpp reads them", "[nl][gbnf]") {
  CHECK(gbnf_literal("a") == "\"a\"");
  CHECK(gbnf_literal("say \"hi\"\\") == "\"say \\\"hi\\\"\\\\\"");
  CHECK(gbnf_literal("\n\t\x01") == "\"\\n\\t\\x01\"");
  // The reader agrees with the writer.
  auto rules = GbnfReader("root ::= " + gbnf_literal("q\"\\\n") + "\n").read();
  Sampler s(rules, 1U);
  CHECK(s.sample("root", 3) == "q\"\\\n");
}

}  // namespace gbnf_test
