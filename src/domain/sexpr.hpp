// The s-expression layer shared by the PDDL and BDDL readers: a streaming lexer that bounds
// nesting depth, refuses NUL bytes and control characters and reports file:line:col (columns
// in code points), the input-size cap, and the grammar helpers both recursive-descent parsers
// stand on (expect a `(`, a symbol, a closing `)`, typed lists `a b - t`). Private to
// src/domain.
#pragma once

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "domain/text.hpp"

namespace btcheck::domain::sexpr {

inline constexpr int kMaxDepth = 500;
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;  // 64 MiB

// The root type in canonical spelling; other type names stay as written (see the file comment).
inline std::string canonical_type(std::string_view name) {
  return lower_ascii(name) == "object" ? std::string("object") : std::string(name);
}

// Editors on some systems start UTF-8 files with a byte-order mark; it is not content and does
// not take a column.
inline std::string_view without_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

inline void check_input_size(std::string_view text, const SourceLocation& where,
                             std::string_view format) {
  if (text.size() > kMaxInputBytes) {
    throw InputError(
        SourceLocation{where.file, 0, 0},
        "input is larger than 64 MiB; btcheck does not read " + std::string(format) + " that big");
  }
}

struct Token {
  enum class Kind { lparen, rparen, symbol, end };
  Kind kind = Kind::end;
  std::string_view text;
  int line = 0;
  int column = 0;

  bool is(Kind k) const { return kind == k; }
};

// Quotes a token for a message; long symbols are cut so that a hostile 10 MB name does not
// end up in the message.
inline std::string show(const Token& t) {
  switch (t.kind) {
    case Token::Kind::lparen:
      return "`(`";
    case Token::Kind::rparen:
      return "`)`";
    case Token::Kind::end:
      return "the end of the input";
    case Token::Kind::symbol:
      break;
  }
  constexpr std::size_t kShown = 40;
  if (t.text.size() <= kShown) return "`" + std::string(t.text) + "`";
  std::size_t cut = kShown;
  while (cut > 0 && (static_cast<unsigned char>(t.text[cut]) & 0xC0) == 0x80)
    --cut;
  return "`" + std::string(t.text.substr(0, cut)) + "...`";
}

class Lexer {
 public:
  Lexer(std::string_view text, const SourceLocation& start)
      : text_(text),
        file_(start.file),
        known_(start.known()),
        line_(start.known() ? start.line : 1),
        column_(start.column > 0 ? start.column : 1) {}

  const Token& peek() {
    if (!has_peeked_) {
      peeked_ = scan();
      has_peeked_ = true;
    }
    return peeked_;
  }

  // Consumes a token and keeps the stack of open parentheses, which bounds the nesting depth
  // of everything the parser builds and lets unbalanced input be reported where it opens.
  Token next() {
    Token t = peek();
    has_peeked_ = false;
    if (t.is(Token::Kind::lparen)) {
      if (static_cast<int>(open_.size()) >= kMaxDepth) {
        throw InputError(location(t), "nesting deeper than " + std::to_string(kMaxDepth) +
                                          " levels; btcheck refuses such input");
      }
      open_.push_back(t);
    } else if (t.is(Token::Kind::rparen)) {
      if (open_.empty()) {
        throw InputError(location(t), "unbalanced parentheses: this `)` has no matching `(`");
      }
      open_.pop_back();
    }
    return t;
  }

  bool inside_parentheses() const { return !open_.empty(); }
  const Token& innermost_open() const { return open_.back(); }

  SourceLocation location(const Token& t) const {
    return known_ ? SourceLocation{file_, t.line, t.column} : SourceLocation{file_, 0, 0};
  }

 private:
  void advance() {
    const unsigned char c = static_cast<unsigned char>(text_[pos_++]);
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else if ((c & 0xC0) != 0x80) {  // columns count code points, not UTF-8 bytes
      ++column_;
    }
  }

  static bool is_space(unsigned char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }

  // NUL bytes are refused because other tools on the path (editors, C APIs) silently stop at
  // them; other control characters cannot be part of a PDDL name.
  void check_byte(unsigned char c, bool in_comment) const {
    if (c == 0) {
      throw InputError(here(), "NUL byte in the input");
    }
    if (!in_comment && ((c < 0x20 && !is_space(c)) || c == 0x7F)) {
      char code[8];
      std::snprintf(code, sizeof code, "%02X", static_cast<unsigned>(c));
      throw InputError(here(), std::string("unexpected control character U+00") + code);
    }
  }

  SourceLocation here() const {
    return known_ ? SourceLocation{file_, line_, column_} : SourceLocation{file_, 0, 0};
  }

  Token scan() {
    while (pos_ < text_.size()) {
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      check_byte(c, false);
      if (is_space(c)) {
        advance();
      } else if (c == ';') {
        while (pos_ < text_.size() && text_[pos_] != '\n') {
          check_byte(static_cast<unsigned char>(text_[pos_]), true);
          advance();
        }
      } else {
        break;
      }
    }
    Token t;
    t.line = line_;
    t.column = column_;
    if (pos_ == text_.size()) return t;
    const char c = text_[pos_];
    if (c == '(' || c == ')') {
      t.kind = c == '(' ? Token::Kind::lparen : Token::Kind::rparen;
      t.text = text_.substr(pos_, 1);
      advance();
      return t;
    }
    const std::size_t begin = pos_;
    while (pos_ < text_.size()) {
      const unsigned char d = static_cast<unsigned char>(text_[pos_]);
      if (is_space(d) || d == '(' || d == ')' || d == ';') break;
      check_byte(d, false);
      advance();
    }
    t.kind = Token::Kind::symbol;
    t.text = text_.substr(begin, pos_ - begin);
    return t;
  }

  std::string_view text_;
  std::string file_;
  bool known_;
  std::size_t pos_ = 0;
  int line_;
  int column_;
  Token peeked_;
  bool has_peeked_ = false;
  std::vector<Token> open_;
};

struct TypedName {
  std::string name;  // variables without '?'
  std::string type;
  SourceLocation where;
};

// The grammar helpers of a recursive-descent parser over the lexer; errors are InputErrors at
// the offending token.
class SexprParser {
 public:
  SexprParser(std::string_view text, const SourceLocation& start) : lex_(text, start) {}

  void expect_end(std::string_view after) {
    const Token t = lex_.next();
    if (!t.is(Token::Kind::end)) fail(t, "unexpected " + show(t) + " after " + std::string(after));
  }

 protected:
  [[noreturn]] void fail(const Token& t, const std::string& message) const {
    throw InputError(lex_.location(t), message);
  }

  // A ground atom of an initial state, after its `(` and predicate name: object names up to
  // `)`. `on_argument(token, index)` sees each argument (the BDDL reader learns rooms so).
  template <typename OnArgument>
  GroundAtom ground_atom_after(const Token& open, const Token& head, OnArgument&& on_argument) {
    if (head.text[0] == '?')
      fail(head, "expected a predicate name, found the variable " + show(head));
    GroundAtom atom;
    atom.predicate = std::string(head.text);
    atom.where = lex_.location(open);
    while (true) {
      const Token t = lex_.next();
      if (t.is(Token::Kind::rparen)) break;
      if (t.is(Token::Kind::lparen)) fail(t, "expected an object name or `)`, found `(`");
      if (!t.is(Token::Kind::symbol)) unexpected(t, "an object name or `)`");
      if (t.text[0] == '?') fail(t, "variables are not allowed in `:init`, found " + show(t));
      on_argument(t, atom.args.size());
      atom.args.emplace_back(t.text);
    }
    return atom;
  }
  GroundAtom ground_atom_after(const Token& open, const Token& head) {
    return ground_atom_after(open, head, [](const Token&, std::size_t) {});
  }

  // `t` is not what the grammar wants here. At the end of the input that means a `(` was
  // never closed, which is reported where it was opened.
  [[noreturn]] void unexpected(const Token& t, std::string_view expected) const {
    if (t.is(Token::Kind::end)) {
      if (lex_.inside_parentheses()) {
        throw InputError(lex_.location(lex_.innermost_open()),
                         "unbalanced parentheses: this `(` is never closed");
      }
      fail(t, "unexpected end of input; expected " + std::string(expected));
    }
    fail(t, "expected " + std::string(expected) + ", found " + show(t));
  }

  Token expect_lparen(std::string_view expected) {
    const Token t = lex_.next();
    if (!t.is(Token::Kind::lparen)) unexpected(t, expected);
    return t;
  }

  Token expect_symbol(std::string_view expected) {
    const Token t = lex_.next();
    if (!t.is(Token::Kind::symbol)) unexpected(t, expected);
    return t;
  }

  // Closes the construct opened at some `(`; `too_many` says what is wrong when something
  // else follows instead.
  void close(std::string_view too_many) {
    const Token t = lex_.next();
    if (t.is(Token::Kind::rparen)) return;
    if (t.is(Token::Kind::end)) unexpected(t, "`)`");
    fail(t, std::string(too_many) + "; found " + show(t) + " instead of `)`");
  }

  bool at_rparen() { return lex_.peek().is(Token::Kind::rparen); }

  // `a b - t c` / `?x ?y - t ?z`, up to and including the closing `)`. Untyped names are
  // `object`.
  // `allow_either`: a type may be `(either t1 t2 ...)`, returned as the text "(either t1 t2)"
  // (see is_either_type); the reader that allows it resolves it.
  std::vector<TypedName> typed_list(bool variables, std::string_view what,
                                    bool allow_either = false) {
    std::vector<TypedName> out;
    std::size_t untyped_from = 0;
    const std::string expected_name =
        variables ? std::string("a variable such as `?x`") : std::string("a name");
    while (true) {
      const Token t = lex_.next();
      if (t.is(Token::Kind::rparen)) break;
      if (!t.is(Token::Kind::symbol)) {
        unexpected(t, expected_name + ", `- type` or `)` in " + std::string(what));
      }
      if (t.text == "-") {
        if (untyped_from == out.size()) {
          fail(t, "`-` must follow the names it gives a type to, in " + std::string(what));
        }
        const Token type = lex_.next();
        std::string type_name;
        if (type.is(Token::Kind::lparen) && lex_.peek().is(Token::Kind::symbol) &&
            lower_ascii(lex_.peek().text) == "either") {
          if (!allow_either) {
            fail(type, "`either` types are not supported in " + std::string(what) +
                           "; declare a common supertype instead");
          }
          type_name = either_type(type);
        } else {
          if (!type.is(Token::Kind::symbol) || type.text == "-" || type.text[0] == '?') {
            unexpected(type, "a type name after `-`");
          }
          type_name = canonical_type(type.text);
        }
        for (std::size_t i = untyped_from; i < out.size(); ++i)
          out[i].type = type_name;
        untyped_from = out.size();
        continue;
      }
      TypedName item{std::string(t.text), "object", lex_.location(t)};
      if (variables) {
        if (t.text[0] != '?') fail(t, "expected " + expected_name + ", found " + show(t));
        if (t.text.size() == 1) fail(t, "a variable needs a name after `?`");
        item.name.erase(0, 1);
      } else if (t.text[0] == '?') {
        fail(t, "expected a name, found the variable " + show(t) + " in " + std::string(what));
      }
      out.push_back(std::move(item));
    }
    return out;
  }

  // After `(either`'s `(`: the member types up to `)`, as "(either t1 t2 ...)".
  std::string either_type(const Token& open) {
    lex_.next();  // `either`
    std::string text = "(either";
    int members = 0;
    while (true) {
      const Token t = lex_.next();
      if (t.is(Token::Kind::rparen)) break;
      if (!t.is(Token::Kind::symbol) || t.text == "-" || t.text[0] == '?')
        unexpected(t, "a type name or `)` in `either`");
      text += " " + canonical_type(t.text);
      ++members;
    }
    if (members == 0) fail(open, "`either` needs at least one type");
    return text + ")";
  }

  std::vector<Parameter> parameters(std::string_view what, bool allow_either = false) {
    std::vector<Parameter> out;
    for (auto& v : typed_list(true, what, allow_either)) {
      out.push_back({std::move(v.name), std::move(v.type), std::move(v.where)});
    }
    return out;
  }

  // Reads `(define (KIND NAME)` and returns the location of the define's `(` and the name;
  // `other` is the sibling kind (domain/problem), named when it is found instead.
  std::pair<SourceLocation, std::string> header(std::string_view kind, std::string_view other) {
    const Token open = expect_lparen("`(define (" + std::string(kind) + " NAME) ...)`");
    const Token define = expect_symbol("`define`");
    if (lower_ascii(define.text) != "define")
      fail(define, "expected `define`, found " + show(define));
    expect_lparen("`(" + std::string(kind) + " NAME)`");
    const Token k = expect_symbol("`" + std::string(kind) + "`");
    const std::string kw = lower_ascii(k.text);
    if (kw == other) {
      fail(k, "this is a PDDL " + std::string(other) + ", but a " + std::string(kind) +
                  " is expected here");
    }
    if (kw != kind) fail(k, "expected `" + std::string(kind) + "`, found " + show(k));
    const Token name = expect_symbol("the " + std::string(kind) + "'s name");
    close("`(" + std::string(kind) + " NAME)` takes one name");
    return {lex_.location(open), std::string(name.text)};
  }

  // The problem's sections: reads the next `(:KEYWORD` and returns the keyword in lower case,
  // or nothing at the problem's closing `)`. An unknown or repeated keyword is an error;
  // `refuse(key, keyword)` may fail first on keywords the format knows but does not support.
  template <typename Refuse>
  std::optional<std::string> problem_section(const std::vector<std::string>& sections,
                                             std::map<std::string, SourceLocation>& seen,
                                             std::string_view format, Refuse&& refuse) {
    const Token open = lex_.next();
    if (open.is(Token::Kind::rparen)) return std::nullopt;
    if (!open.is(Token::Kind::lparen)) {
      unexpected(open, "`(` to start a section such as `(:init ...)`, or `)` to end the problem");
    }
    const Token key = expect_symbol("a section keyword such as `:init`");
    std::string kw = lower_ascii(key.text);
    refuse(key, kw);
    if (std::find(sections.begin(), sections.end(), kw) == sections.end()) {
      fail(key, "unknown " + std::string(format) + "problem section " + show(key) +
                    did_you_mean(kw, sections));
    }
    if (auto [it, fresh] = seen.emplace(kw, lex_.location(key)); !fresh) {
      fail(key, "duplicate " + show(key) + " section; the first is at " + to_string(it->second));
    }
    return kw;
  }

  Lexer lex_;
};

}  // namespace btcheck::domain::sexpr
