// SPDX-License-Identifier: MIT
#pragma once
/// \file The Spirit X3 grammar of the infix LTL syntax (internal: include ltl/parse.hpp).
///
/// The grammar builds the `Formula` directly, without an intermediate AST: every token
/// parser pushes onto the explicit operand/operator stacks of a `ParseState` (reached
/// through the X3 context), and each precedence level folds its own operands when it is
/// done. Positions travel with the operators, so every error (including an unknown
/// proposition or a formula nested too deeply) points at a column. The only recursion is
/// through parentheses, and it is bounded by `max_depth`; chains of prefix operators and of
/// binary operators are loops, folded iteratively.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <boost/spirit/home/x3.hpp>

#include <tandem/ltl/detail/lexical.hpp>
#include <tandem/ltl/formula.hpp>
#include <tandem/ltl/parse_error.hpp>

namespace tandem::ltl::detail::grammar {

namespace x3 = boost::spirit::x3;

// ---------------------------------------------------------------------------------------
// Characters and the skipper

constexpr bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

/// Thrown by the skipper at a `/*` that is never closed (turned into a ParseError).
struct UnclosedComment {
  const char* where;
};

/// Skips blanks and (nestable) `/* */` comments. When a comment is not closed, stops at its
/// `/*` and sets `*unclosed` (if given) or throws UnclosedComment.
inline const char* skip_blanks(const char* p, const char* end, const char** unclosed = nullptr) {
  for (;;) {
    while (p != end && is_blank(*p)) ++p;
    if (end - p < 2 || p[0] != '/' || p[1] != '*') return p;
    const char* open = p;
    p += 2;
    std::size_t depth = 1;
    while (depth > 0) {
      if (end - p < 2) {
        if (unclosed == nullptr) throw UnclosedComment{open};
        *unclosed = open;
        return open;
      }
      if (p[0] == '*' && p[1] == '/') {
        --depth;
        p += 2;
      } else if (p[0] == '/' && p[1] == '*') {
        ++depth;
        p += 2;
      } else {
        ++p;
      }
    }
  }
}

/// The X3 skipper: blanks and comments.
struct Skipper : x3::parser<Skipper> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;
  template <class It, class Ctx, class RCtx, class Attr>
  bool parse(It& first, const It& last, const Ctx&, RCtx&, Attr&) const {
    // Most calls stand at a token already (every operator of every level asks): inline.
    if (first == last || (!is_blank(*first) && *first != '/')) return false;
    const char* p = skip_blanks(first, last);
    if (p == first) return false;
    first = p;
    return true;
  }
};
inline constexpr Skipper skipper{};

// ---------------------------------------------------------------------------------------
// Operator spellings

/// One spelling of an operator. A `word` spelling (`U`, `xor`) must not be followed by an
/// identifier character (`Ub` is a proposition).
struct Spelling {
  std::string_view text;
  Op op;
  bool word = false;
};

inline constexpr Spelling implication_spellings[] = {
    {"<-->", Op::equivalence},   {"<->", Op::equivalence},
    {"<=>", Op::equivalence},    {"\u2194", Op::equivalence},  // ↔
    {"\u21d4", Op::equivalence},                               // ⇔
    {"-->", Op::implication},    {"->", Op::implication},
    {"=>", Op::implication},     {"\u2192", Op::implication},  // →
    {"\u27f6", Op::implication},                               // ⟶
    {"\u21d2", Op::implication},                               // ⇒
    {"\u27f9", Op::implication},                               // ⟹
};
inline constexpr Spelling disjunction_spellings[] = {
    {"||", Op::disjunction},     {"|", Op::disjunction},
    {"\\/", Op::disjunction},    {"\u2228", Op::disjunction},  // ∨
    {"\u222a", Op::disjunction},                               // ∪
    {"+", Op::disjunction},
};
inline constexpr Spelling xor_spellings[] = {
    {"^", Op::exclusive_or}, {"xor", Op::exclusive_or, true}, {"\u2295", Op::exclusive_or},  // ⊕
};
inline constexpr Spelling conjunction_spellings[] = {
    {"&&", Op::conjunction},     {"&", Op::conjunction},
    {"/\\", Op::conjunction},    {"\u2227", Op::conjunction},  // ∧
    {"\u2229", Op::conjunction},                               // ∩
};
inline constexpr Spelling temporal_spellings[] = {
    {"U", Op::until, true},   {"W", Op::weak_until, true},     {"R", Op::release, true},
    {"V", Op::release, true}, {"M", Op::strong_release, true},
};
/// Prefix operators spelled with symbols (the letters X F G N are handled in code).
inline constexpr Spelling prefix_spellings[] = {
    {"!", Op::negation},
    {"~", Op::negation},
    {"\u00ac", Op::negation},     // ¬
    {"\u25cb", Op::next},         // ○
    {"\u25ef", Op::next},         // ◯
    {"()", Op::next},             // Spot's ASCII next
    {"\u24cd", Op::strong_next},  // Ⓧ
    {"<>", Op::finally},
    {"\u25c7", Op::finally},  // ◇
    {"\u22c4", Op::finally},  // ⋄
    {"\u2662", Op::finally},  // ♢
    {"[]", Op::globally},
    {"\u25a1", Op::globally},  // □
    {"\u2b1c", Op::globally},  // ⬜
    {"\u25fb", Op::globally},  // ◻
};

/// The first bytes of a table's spellings, as a 256-bit set.
struct FirstBytes {
  std::uint64_t bits[4] = {};
  constexpr bool has(char c) const noexcept {
    const auto u = static_cast<unsigned char>(c);
    return ((bits[u >> 6U] >> (u & 63U)) & 1U) != 0;
  }
};

constexpr FirstBytes first_bytes(std::span<const Spelling> table) noexcept {
  FirstBytes f;
  for (const Spelling& s : table) {
    const auto u = static_cast<unsigned char>(s.text[0]);
    f.bits[u >> 6U] |= std::uint64_t{1} << (u & 63U);
  }
  return f;
}

/// `n` bytes at `a` and `b` are equal (a loop: the texts compared here are a few bytes, too
/// short for a call to memcmp to pay).
constexpr bool same_bytes(const char* a, const char* b, std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

/// The first spelling of `table` at `p`, or nullptr.
inline const Spelling* match_spelling(std::span<const Spelling> table, const char* p,
                                      const char* end) noexcept {
  const auto avail = static_cast<std::size_t>(end - p);
  for (const Spelling& s : table) {
    const std::size_t n = s.text.size();
    if (s.text[0] != *p) continue;  // most attempts end here, without a call
    if (avail >= n && same_bytes(p, s.text.data(), n) &&
        (!s.word || avail == n || !is_ident_char(p[n])))
      return &s;
  }
  return nullptr;
}

/// Words that are operators, not propositions (`true`/`false` in any case are constants).
inline bool is_reserved_word(std::string_view w) noexcept {
  return w == "U" || w == "W" || w == "R" || w == "V" || w == "M" || w == "N" || w == "X" ||
         w == "F" || w == "G" || w == "xor";
}

/// A short description of the token at `p`, for "unexpected ..." messages.
inline std::string describe_token(const char* p, const char* end) {
  using parse_errors::cat;
  if (p == end) return "end of input";
  const char c = *p;
  if (c == '"') return "quoted proposition";
  if (c == '(') return "'('";
  if (c == ')') return "')'";
  if (is_ident_char(c)) {
    const char* q = p;
    while (q != end && is_ident_char(*q)) ++q;
    const std::string_view w(p, static_cast<std::size_t>(q - p));
    if (is_digit(c)) return w == "0" || w == "1" ? cat({"constant `", w, "`"}) : cat({"`", w, "`"});
    if (iequals(w, "true") || iequals(w, "false")) return cat({"constant `", w, "`"});
    if ((c == 'F' || c == 'G' || c == 'X') && !(q - p > 1 && is_digit(p[1]))) {
      return cat({"operator `", std::string_view(p, 1), "`"});
    }
    if (is_reserved_word(w)) return cat({"operator `", w, "`"});
    return cat({"proposition `", w, "`"});
  }
  for (std::span<const Spelling> table :
       {std::span<const Spelling>(implication_spellings),
        std::span<const Spelling>(disjunction_spellings), std::span<const Spelling>(xor_spellings),
        std::span<const Spelling>(conjunction_spellings),
        std::span<const Spelling>(prefix_spellings)}) {
    if (const Spelling* s = match_spelling(table, p, end)) return cat({"operator `", s->text, "`"});
  }
  // One code point, shown as it is (an invisible byte-order mark by its name).
  if (bom_length(std::string_view(p, static_cast<std::size_t>(end - p))) != 0)
    return "byte-order mark U+FEFF (only the start of the input may have one)";
  std::size_t n = 1;
  while (p + n != end && (static_cast<unsigned char>(p[n]) & 0xC0U) == 0x80U && n < 4) ++n;
  return cat({"character `", std::string_view(p, n), "`"});
}

// ---------------------------------------------------------------------------------------
// The parse state: explicit stacks

/// The shape of a pending prefix operator.
enum class PrefixForm : std::uint8_t { plain, next_n, finally_range, globally_range };

/// A pending operator: prefix (applied when its operand is complete) or binary.
struct PendingOp {
  Op op;
  PrefixForm form = PrefixForm::plain;
  bool strong = false;     ///< bounded forms: strong next (`X[n!]`, `F[n..m!]`)
  std::uint32_t low = 0;   ///< bounded forms: n
  std::uint32_t high = 0;  ///< bounded forms: m (unbounded_bound for `$`/`inf`)
  std::size_t offset = 0;  ///< byte offset of the operator in the text
};

inline constexpr std::uint32_t unbounded_bound = 0xffffffffU;

/// Everything one parse needs; reached from the grammar through the X3 context.
class ParseState {
 public:
  ParseState(std::string_view text, const std::vector<std::string>* vocabulary,
             std::size_t max_depth)
      : text_(text), vocabulary_(vocabulary), max_depth_(max_depth) {
    operands_.reserve(16);
    ops_.reserve(16);
  }

  std::string_view text() const noexcept { return text_; }
  std::size_t offset(const char* p) const noexcept {
    return static_cast<std::size_t>(p - text_.data());
  }
  std::size_t max_depth() const noexcept { return max_depth_; }

  std::vector<Formula>& operands() noexcept { return operands_; }
  std::vector<PendingOp>& ops() noexcept { return ops_; }
  std::vector<std::size_t>& open_parens() noexcept { return open_parens_; }
  std::string& scratch() noexcept { return scratch_; }

  /// Pushes the proposition `name` found at `p` (checked against the vocabulary).
  void push_proposition(std::string_view name, const char* p) {
    if (vocabulary_ != nullptr) {
      bool known = false;
      for (const std::string& v : *vocabulary_) {
        if (v == name) {
          known = true;
          break;
        }
      }
      if (!known) throw parse_errors::unknown_proposition(text_, offset(p), name, *vocabulary_);
    }
    operands_.push_back(proposition(name));
  }

  /// `Formula::ap(name)`, through a small per-thread cache of the last propositions seen,
  /// so that a formula over a few names does not lock the node table for every leaf. The
  /// cache holds its formulas (at most 64 propositions a thread stay alive because of it).
  static Formula proposition(std::string_view name) {
    constexpr std::size_t size = 64;
    thread_local Formula cache[size];  // `true`: an empty entry
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    Formula& cached = cache[(h ^ (h >> 29U)) & (size - 1)];
    const Node* n = cached.node();
    if (n->op == Op::ap && n->name.size() == name.size() &&
        same_bytes(n->name.data(), name.data(), name.size()))
      return cached;
    cached = Formula::ap(name);
    return cached;
  }

  void check_depth(Formula f, std::size_t at) const {
    if (f.depth() > max_depth_) throw parse_errors::nested_too_deeply(text_, at, max_depth_);
  }

  /// Folds the operands above `mark` with the binary operators between them, to the right:
  /// `a U b R c` is `a U (b R c)`.
  void fold_right(std::size_t mark) {
    const std::size_t k = operands_.size() - mark - 1;
    if (k == 0) return;
    Formula r = std::move(operands_.back());
    for (std::size_t i = 0; i < k; ++i) {
      const PendingOp& p = ops_[ops_.size() - 1 - i];
      r = Formula::binop(p.op, std::move(operands_[operands_.size() - 2 - i]), std::move(r));
      check_depth(r, p.offset);
    }
    ops_.resize(ops_.size() - k);
    operands_.resize(mark);
    operands_.push_back(std::move(r));
  }

  /// The last two operands become `a xor b` (left associative, folded as it goes).
  void fold_left_pair() {
    const PendingOp p = ops_.back();
    ops_.pop_back();
    Formula b = std::move(operands_.back());
    operands_.pop_back();
    Formula& a = operands_.back();
    a = Formula::binop(p.op, std::move(a), std::move(b));
    check_depth(a, p.offset);
  }

  /// The operands above `mark` become one n-ary `op` (one factory call, however many).
  void fold_nary(Op op, std::size_t mark) {
    const std::size_t n = operands_.size() - mark;
    if (n <= 1) return;
    const std::size_t at = ops_[ops_.size() - (n - 1)].offset;
    Formula r = Formula::multop(op, std::span<const Formula>(operands_.data() + mark, n));
    ops_.resize(ops_.size() - (n - 1));
    operands_.resize(mark);
    check_depth(r, at);  // before the move: a moved-from Formula is `true`, depth 1
    operands_.push_back(std::move(r));
  }

  /// Applies the prefix operators above `mark` to the last operand, innermost first.
  void fold_prefix(std::size_t mark) {
    Formula& f = operands_.back();
    while (ops_.size() > mark) {
      f = apply_prefix(ops_.back(), f);
      ops_.pop_back();
    }
  }

 private:
  Formula apply_prefix(const PendingOp& p, const Formula& operand) const {
    const Op next_op = p.strong ? Op::strong_next : Op::next;
    auto step = [&](Formula g) {
      check_depth(g, p.offset);
      return g;
    };
    if (p.form == PrefixForm::plain) return step(Formula::unop(p.op, operand));
    Formula f = operand;
    switch (p.form) {
      case PrefixForm::plain:
      case PrefixForm::next_n:
        break;
      case PrefixForm::finally_range:
      case PrefixForm::globally_range: {
        const bool fin = p.form == PrefixForm::finally_range;
        if (p.high == unbounded_bound) {
          f = step(Formula::unop(fin ? Op::finally : Op::globally, f));
        } else {
          // F[0..k] f = f | X(f | X(... f)), G[0..k] f = f & X(f & X(... f)).
          Formula g = f;
          for (std::uint32_t i = p.low; i < p.high; ++i) {
            g = step(fin ? f | Formula::unop(next_op, g) : f & Formula::unop(next_op, g));
          }
          f = g;
        }
        break;
      }
    }
    for (std::uint32_t i = 0; i < p.low; ++i) f = step(Formula::unop(next_op, f));
    return f;
  }

  std::string_view text_;
  const std::vector<std::string>* vocabulary_;
  std::size_t max_depth_;
  std::vector<Formula> operands_;
  std::vector<PendingOp> ops_;
  std::vector<std::size_t> open_parens_;
  std::string scratch_;
};

struct state_tag;

template <class Ctx>
ParseState& state_of(const Ctx& ctx) {
  return *x3::get<state_tag>(ctx);
}

// ---------------------------------------------------------------------------------------
// Token parsers (X3 primitives that push onto the state)

/// A base for the token parsers: no attribute, pre-skips, works on `const char*`.
template <class Derived>
struct TokenParser : x3::parser<Derived> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;
  template <class Ctx, class RCtx, class Attr>
  bool parse(const char*& first, const char* const& last, const Ctx& ctx, RCtx&, Attr&) const {
    x3::skip_over(first, last, ctx);
    if (first == last) return false;
    const char* p = static_cast<const Derived&>(*this).scan(first, last, state_of(ctx));
    if (p == nullptr) return false;
    first = p;
    return true;
  }
};

/// A binary operator of one precedence level; pushes it (with its position).
template <const auto& Table>
struct BinaryOpParser : TokenParser<BinaryOpParser<Table>> {
  static constexpr FirstBytes first = first_bytes(Table);
  const char* scan(const char* p, const char* end, ParseState& st) const {
    if (!first.has(*p)) return nullptr;  // most attempts: no operator of this level here
    const Spelling* s = match_spelling(Table, p, end);
    if (s == nullptr) return nullptr;
    st.ops().push_back(PendingOp{s->op, PrefixForm::plain, false, 0, 0, st.offset(p)});
    return p + s->text.size();
  }
};

/// Reads a decimal bound at `p` (at most `limit`); throws on overflow.
inline const char* scan_bound(const char* p, const char* end, std::uint32_t& value,
                              const ParseState& st) {
  const char* start = p;
  std::uint64_t v = 0;
  while (p != end && is_digit(*p)) {
    v = v * 10 + static_cast<std::uint64_t>(*p - '0');
    if (v > st.max_depth()) {
      throw parse_errors::bad_bound(st.text(), st.offset(start),
                                    parse_errors::cat({"a bound larger than the nesting limit ",
                                                       std::to_string(st.max_depth())}));
    }
    ++p;
  }
  value = static_cast<std::uint32_t>(v);
  return p;
}

/// One prefix operator: `! ~ ¬`, `X` `X[!]` `X[n]` `X[n!]` `○ ◯ Ⓧ ()`, `N`, `F` `F[n..m]`
/// `<> ◇`, `G` `G[n..m]` `[] □`. `F`, `G`, `X` followed by an identifier character other
/// than a digit are operators glued to what follows (`Fbook` is `F(book)`), as in Spot.
struct PrefixOpParser : TokenParser<PrefixOpParser> {
  const char* scan(const char* p, const char* end, ParseState& st) const {
    const char c = *p;
    const char* q = p + 1;
    PendingOp op{Op::negation, PrefixForm::plain, false, 0, 0, st.offset(p)};
    if (c == 'X' || c == 'F' || c == 'G') {
      if (q != end && is_digit(*q)) return nullptr;  // `F0`, `X2b`: propositions
      if (c == 'F') {
        // `false` in any case is the constant, not F(alse).
        const char* w = p;
        while (w != end && is_ident_char(*w)) ++w;
        if (iequals(std::string_view(p, static_cast<std::size_t>(w - p)), "false")) return nullptr;
      }
      op.op = c == 'X' ? Op::next : c == 'F' ? Op::finally : Op::globally;
      if (q != end && *q == '[') q = scan_bracket(c, q, end, op, st);
    } else if (c == 'N') {
      if (q != end && is_ident_char(*q)) return nullptr;  // `Na`, `North`: propositions
      op.op = Op::strong_next;
    } else {
      static constexpr FirstBytes first = first_bytes(prefix_spellings);
      if (!first.has(c)) return nullptr;
      const Spelling* s = match_spelling(prefix_spellings, p, end);
      if (s == nullptr) return nullptr;
      op.op = s->op;
      q = p + s->text.size();
    }
    st.ops().push_back(op);
    return q;
  }

  /// `[` after X/F/G: `X[!]`, `X[n]`, `X[n!]`, `F[n..m]`, `F[n..m!]`, `G[...]` (`..` may be
  /// `:` or `,`; m may be `$` or `inf`). Anything else leaves the `[` alone (`X[]a` is
  /// `X [] a`). Returns the position after the bracket.
  static const char* scan_bracket(char c, const char* q, const char* end, PendingOp& op,
                                  const ParseState& st) {
    const char* p = q + 1;
    auto at = [&](std::string_view s) {
      return static_cast<std::size_t>(end - p) >= s.size() &&
             std::memcmp(p, s.data(), s.size()) == 0;
    };
    if (c == 'X' && at("!]")) {
      op.op = Op::strong_next;
      return p + 2;
    }
    if (p == end || !is_digit(*p)) return q;
    auto fail = [&](std::string_view problem) {
      throw parse_errors::bad_bound(st.text(), st.offset(p), problem);
    };
    p = scan_bound(p, end, op.low, st);
    if (c == 'X') {
      op.form = PrefixForm::next_n;
    } else {
      op.form = c == 'F' ? PrefixForm::finally_range : PrefixForm::globally_range;
      if (at("..")) {
        p += 2;
      } else if (at(":") || at(",")) {
        p += 1;
      } else {
        fail("expected '..' after the lower bound");
      }
      if (at("$")) {
        op.high = unbounded_bound;
        p += 1;
      } else if (at("inf")) {
        op.high = unbounded_bound;
        p += 3;
      } else if (p != end && is_digit(*p)) {
        p = scan_bound(p, end, op.high, st);
        if (op.high < op.low) fail("the upper bound is smaller than the lower bound");
      } else {
        fail("expected an upper bound (a number, '$' or 'inf')");
      }
    }
    if (at("!")) {
      op.strong = true;
      p += 1;
    }
    if (!at("]")) fail("expected ']'");
    return p + 1;
  }
};

/// A constant (`true false 1 0`, any case) or a proposition (identifier or quoted name).
struct AtomParser : TokenParser<AtomParser> {
  const char* scan(const char* p, const char* end, ParseState& st) const {
    const char c = *p;
    if (c == '"') return scan_quoted(p, end, st);
    if (!is_ident_char(c)) return nullptr;
    const char* q = p + 1;
    while (q != end && is_ident_char(*q)) ++q;
    const std::string_view w(p, static_cast<std::size_t>(q - p));
    if (is_digit(c)) {
      if (w != "0" && w != "1") return nullptr;
      st.operands().push_back(Formula::constant(c == '1'));
    } else if (iequals(w, "true") || iequals(w, "false")) {
      st.operands().push_back(Formula::constant(w[0] == 't' || w[0] == 'T'));
    } else if (is_reserved_word(w)) {
      return nullptr;
    } else {
      st.push_proposition(w, p);
    }
    return q;
  }

  /// `"..."` with `\"` and `\\` escapes (another backslash is kept as it is).
  static const char* scan_quoted(const char* p, const char* end, ParseState& st) {
    const char* q = p + 1;
    bool escaped = false;
    while (q != end && *q != '"') {
      if (*q == '\\' && q + 1 != end && (q[1] == '"' || q[1] == '\\')) {
        escaped = true;
        ++q;
      }
      ++q;
    }
    if (q == end) throw parse_errors::unclosed_string(st.text(), st.offset(p));
    std::string_view name(p + 1, static_cast<std::size_t>(q - p - 1));
    if (name.empty()) throw parse_errors::empty_name(st.text(), st.offset(p));
    if (escaped) {
      std::string& s = st.scratch();
      s.clear();
      for (std::size_t i = 0; i < name.size(); ++i) {
        if (name[i] == '\\' && i + 1 < name.size() && (name[i + 1] == '"' || name[i + 1] == '\\'))
          ++i;
        s.push_back(name[i]);
      }
      name = s;
    }
    st.push_proposition(name, p);
    return q + 1;
  }
};

struct primary_class;
struct formula_class;

/// Parentheses are the grammar's only recursion: each level costs about 1 KB of stack in an
/// optimised build (about 5.5 KB at -O0 with ASan). Whatever max_depth says, at most this
/// many levels are accepted, so that no input can overflow an 8 MB stack in an optimised
/// build (the default max_depth, 1000, also fits an -O0 ASan build).
inline constexpr std::size_t max_paren_nesting = 4000;

/// `(` formula `)`, with the nesting counted against max_depth.
struct ParenParser : x3::parser<ParenParser> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;
  template <class Ctx, class RCtx, class Attr>
  bool parse(const char*& first, const char* const& last, const Ctx& ctx, RCtx& rctx, Attr&) const;
};

// ---------------------------------------------------------------------------------------
// The grammar: one rule per precedence level, lowest first

// A level's attribute is a local variable: the operand-stack size when the level started.
using Mark = std::size_t;
inline const x3::rule<formula_class, Mark> formula = "a formula";
inline const x3::rule<struct disjunction_class, Mark> disjunction_level = "a formula";
inline const x3::rule<struct xor_class> xor_level = "a formula";
inline const x3::rule<struct conjunction_class, Mark> conjunction_level = "a formula";
inline const x3::rule<struct temporal_class, Mark> temporal_level = "a formula";
inline const x3::rule<struct unary_class, Mark> unary_level = "a formula";
inline const x3::rule<primary_class> primary = "a formula";

inline constexpr BinaryOpParser<implication_spellings> implication_op{};
inline constexpr BinaryOpParser<disjunction_spellings> disjunction_op{};
inline constexpr BinaryOpParser<xor_spellings> xor_op{};
inline constexpr BinaryOpParser<conjunction_spellings> conjunction_op{};
inline constexpr BinaryOpParser<temporal_spellings> temporal_op{};
inline constexpr PrefixOpParser prefix_op{};
inline constexpr AtomParser atom{};
inline constexpr ParenParser paren{};

inline const auto mark_operands = [](auto& ctx) {
  x3::_val(ctx) = state_of(ctx).operands().size();
};
inline const auto mark_ops = [](auto& ctx) { x3::_val(ctx) = state_of(ctx).ops().size(); };
inline const auto fold_right = [](auto& ctx) { state_of(ctx).fold_right(x3::_val(ctx)); };
inline const auto fold_or = [](auto& ctx) {
  state_of(ctx).fold_nary(Op::disjunction, x3::_val(ctx));
};
inline const auto fold_and = [](auto& ctx) {
  state_of(ctx).fold_nary(Op::conjunction, x3::_val(ctx));
};
inline const auto fold_xor = [](auto& ctx) { state_of(ctx).fold_left_pair(); };
inline const auto fold_prefix = [](auto& ctx) { state_of(ctx).fold_prefix(x3::_val(ctx)); };

// `->` `<->` (right assoc.) < `|` < `^` (left assoc.) < `&` < `U W R M` (right assoc.)
// < prefix `! X F G N`; `>` after every operator: a missing operand is an error there.
inline const auto formula_def = x3::eps[mark_operands] >> disjunction_level >>
                                *(implication_op > disjunction_level) >> x3::eps[fold_right];
inline const auto disjunction_level_def = x3::eps[mark_operands] >> xor_level >>
                                          *(disjunction_op > xor_level) >> x3::eps[fold_or];
inline const auto xor_level_def = conjunction_level >>
                                  *(xor_op > (conjunction_level >> x3::eps[fold_xor]));
inline const auto conjunction_level_def = x3::eps[mark_operands] >> temporal_level >>
                                          *(conjunction_op > temporal_level) >> x3::eps[fold_and];
inline const auto temporal_level_def = x3::eps[mark_operands] >> unary_level >>
                                       *(temporal_op > unary_level) >> x3::eps[fold_right];
inline const auto unary_level_def = (x3::eps[mark_ops] >> *prefix_op) >
                                    (primary >> x3::eps[fold_prefix]);
inline const auto primary_def = paren | atom;

BOOST_SPIRIT_DEFINE(formula, disjunction_level, xor_level, conjunction_level, temporal_level,
                    unary_level, primary)

template <class Ctx, class RCtx, class Attr>
bool ParenParser::parse(const char*& first, const char* const& last, const Ctx& ctx, RCtx& rctx,
                        Attr&) const {
  x3::skip_over(first, last, ctx);
  if (first == last || *first != '(') return false;
  ParseState& st = state_of(ctx);
  const std::size_t open = st.offset(first);
  const std::size_t limit = std::min(st.max_depth(), max_paren_nesting);
  if (st.open_parens().size() >= limit) {
    throw parse_errors::nested_too_deeply(st.text(), open, limit);
  }
  st.open_parens().push_back(open);
  ++first;
  if (!formula.parse(first, last, ctx, rctx, x3::unused)) return false;  // (it throws)
  x3::skip_over(first, last, ctx);
  if (first == last || *first != ')') {
    throw parse_errors::unclosed_parenthesis(st.text(), st.offset(first),
                                             describe_token(first, last), open);
  }
  ++first;
  st.open_parens().pop_back();
  return true;
}

}  // namespace tandem::ltl::detail::grammar
