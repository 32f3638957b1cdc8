// BehaviorTree.CPP 4's script language: tokens, a precedence-climbing parser and the
// evaluator with SafeAny's type rules. Restated from BT.CPP's scripting sources; see
// docs/bt-semantics.md section 9 for every rule and message.
#include "btcheck/sim/script.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "btcheck/sim/problem.hpp"

namespace btcheck::sim {

// ---- values ----

std::string ScriptValue::as_text() const {
  switch (type) {
    case Type::integer:
      return std::to_string(integer);
    case Type::real:
      return fmt::format("{:f}", real);
    case Type::string:
      return text;
    case Type::empty:
      break;
  }
  return {};
}

std::string ScriptValue::shown() const {
  if (type == Type::string) return "'" + text + "'";
  if (type == Type::empty) return "empty";
  return as_text();
}

std::string_view ScriptValue::type_name() const {
  switch (type) {
    case Type::integer:
      return "long";
    case Type::real:
      return "double";
    case Type::string:
      return "std::string";
    case Type::empty:
      break;
  }
  return "empty";
}

bool ScriptValue::same(const ScriptValue& o) const {
  if (type != o.type) return false;
  switch (type) {
    case Type::integer:
      return integer == o.integer;
    case Type::real:
      return std::memcmp(&real, &o.real, sizeof real) == 0;
    case Type::string:
      return text == o.text;
    case Type::empty:
      break;
  }
  return true;
}

bool script_truth(const ScriptValue& v) {
  switch (v.type) {
    case ScriptValue::Type::empty:
      throw ScriptRuntimeError("Any::cast failed because it is empty");
    case ScriptValue::Type::integer:
    case ScriptValue::Type::real: {
      const double d = v.number();
      if (d != 0 && d != 1)
        throw ScriptRuntimeError(
            fmt::format("Implicit casting of {} to bool is not allowed", v.as_text()));
      return d == 1;
    }
    case ScriptValue::Type::string:
      break;
  }
  const std::string& t = v.text;
  if (t == "true" || t == "TRUE" || t == "True" || t == "1") return true;
  if (t == "false" || t == "FALSE" || t == "False" || t == "0") return false;
  throw ScriptRuntimeError(fmt::format("convertFromString(): invalid bool conversion of '{}'", t));
}

// ---- value table ----

ValueTable::~ValueTable() {
  for (auto& chunk : chunks_)
    delete[] chunk.load(std::memory_order_relaxed);
}

int32_t ValueTable::intern(const ScriptValue& value, const std::string* text) {
  std::string key(1, static_cast<char>(value.type));
  switch (value.type) {
    case ScriptValue::Type::integer:
      key.append(reinterpret_cast<const char*>(&value.integer), sizeof value.integer);
      break;
    case ScriptValue::Type::real:
      key.append(reinterpret_cast<const char*>(&value.real), sizeof value.real);
      break;
    case ScriptValue::Type::string:
      key += value.text;
      break;
    case ScriptValue::Type::empty:
      break;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = index_.find(key); it != index_.end()) return it->second;
  const int32_t id = size_.load(std::memory_order_relaxed);
  if (id >= kMaxValues) return -1;
  const std::size_t bytes = value.text.size() + (text ? text->size() : 0);
  if (text_bytes_ + bytes > kMaxTextBytes) return -1;
  text_bytes_ += bytes;
  const Place at = place(id);
  Entry* chunk = chunks_[at.chunk].load(std::memory_order_relaxed);
  if (!chunk) {
    chunk = new Entry[chunk_size(at.chunk)];
    chunks_[at.chunk].store(chunk, std::memory_order_release);
  }
  Entry& e = chunk[at.offset];
  e.value = value;
  e.text = text ? *text : value.as_text();
  e.object = value.is_string() && problem_ ? problem_->find_object(value.text) : -1;
  size_.store(id + 1, std::memory_order_release);
  index_.emplace(std::move(key), id);
  return id;
}

// ---- tokens ----

namespace {

enum class Tok : uint8_t {
  integer,
  real,
  string,
  boolean,
  identifier,
  plus,
  minus,
  star,
  slash,
  dotdot,
  amp,
  pipe,
  caret,
  tilde,
  bang,
  ampamp,
  pipepipe,
  eqeq,
  bangeq,
  less,
  greater,
  lesseq,
  greatereq,
  coloneq,
  eq,
  pluseq,
  minuseq,
  stareq,
  slasheq,
  question,
  colon,
  lparen,
  rparen,
  semicolon,
  error,
  end
};

struct Token {
  Tok type;
  std::string_view text;
  std::size_t pos;
};

bool ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '@';
}
bool ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool digit(char c) {
  return c >= '0' && c <= '9';
}

std::vector<Token> tokenize(std::string_view s) {
  std::vector<Token> out;
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    if (c == '\'') {
      const std::size_t close = s.find('\'', i + 1);
      if (close == std::string_view::npos) {
        out.push_back({Tok::error, s.substr(start), start});
        i = n;
      } else {
        out.push_back({Tok::string, s.substr(start + 1, close - start - 1), start});
        i = close + 1;
      }
      continue;
    }
    if (digit(c)) {
      bool real = false, bad = false;
      if (c == '0' && i + 1 < n && (s[i + 1] == 'x' || s[i + 1] == 'X')) {
        i += 2;
        if (i >= n || !std::isxdigit(static_cast<unsigned char>(s[i]))) bad = true;
        while (i < n && std::isxdigit(static_cast<unsigned char>(s[i])))
          ++i;
        if (i < n && (s[i] == '.' || ident_char(s[i]))) {
          bad = true;
          while (i < n && (ident_char(s[i]) || s[i] == '.'))
            ++i;
        }
      } else {
        while (i < n && digit(s[i]))
          ++i;
        if (i < n && s[i] == '.') {
          if (i + 1 < n && s[i + 1] == '.') {
            // "65.." is an integer and the concatenation operator
          } else if (i + 1 < n && digit(s[i + 1])) {
            real = true;
            ++i;
            while (i < n && digit(s[i]))
              ++i;
          } else {
            bad = true;
            ++i;
            while (i < n && (ident_char(s[i]) || s[i] == '.'))
              ++i;
          }
        }
        if (!bad && i < n && (s[i] == 'e' || s[i] == 'E')) {
          real = true;
          ++i;
          if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
          if (i >= n || !digit(s[i])) bad = true;
          while (i < n && digit(s[i]))
            ++i;
        }
        if (!bad && i < n && ident_start(s[i])) {
          bad = true;
          while (i < n && ident_char(s[i]))
            ++i;
        }
      }
      const std::string_view text = s.substr(start, i - start);
      out.push_back({bad ? Tok::error : (real ? Tok::real : Tok::integer), text, start});
      continue;
    }
    if (ident_start(c)) {
      ++i;
      while (i < n && ident_char(s[i]))
        ++i;
      const std::string_view text = s.substr(start, i - start);
      out.push_back(
          {text == "true" || text == "false" ? Tok::boolean : Tok::identifier, text, start});
      continue;
    }
    if (i + 1 < n) {
      static constexpr struct {
        char a, b;
        Tok type;
      } kTwo[] = {{'.', '.', Tok::dotdot},    {'&', '&', Tok::ampamp},  {'|', '|', Tok::pipepipe},
                  {'=', '=', Tok::eqeq},      {'!', '=', Tok::bangeq},  {'<', '=', Tok::lesseq},
                  {'>', '=', Tok::greatereq}, {':', '=', Tok::coloneq}, {'+', '=', Tok::pluseq},
                  {'-', '=', Tok::minuseq},   {'*', '=', Tok::stareq},  {'/', '=', Tok::slasheq}};
      bool matched = false;
      for (const auto& t : kTwo)
        if (c == t.a && s[i + 1] == t.b) {
          out.push_back({t.type, s.substr(start, 2), start});
          i += 2;
          matched = true;
          break;
        }
      if (matched) continue;
    }
    Tok type = Tok::error;
    switch (c) {
      case '+':
        type = Tok::plus;
        break;
      case '-':
        type = Tok::minus;
        break;
      case '*':
        type = Tok::star;
        break;
      case '/':
        type = Tok::slash;
        break;
      case '&':
        type = Tok::amp;
        break;
      case '|':
        type = Tok::pipe;
        break;
      case '^':
        type = Tok::caret;
        break;
      case '~':
        type = Tok::tilde;
        break;
      case '!':
        type = Tok::bang;
        break;
      case '<':
        type = Tok::less;
        break;
      case '>':
        type = Tok::greater;
        break;
      case '=':
        type = Tok::eq;
        break;
      case '?':
        type = Tok::question;
        break;
      case ':':
        type = Tok::colon;
        break;
      case '(':
        type = Tok::lparen;
        break;
      case ')':
        type = Tok::rparen;
        break;
      case ';':
        type = Tok::semicolon;
        break;
      default:
        break;
    }
    out.push_back({type, s.substr(start, 1), start});
    ++i;
  }
  out.push_back({Tok::end, {}, n});
  return out;
}

// ---- parser ----

struct SyntaxError {
  std::size_t position;
  std::string message;
};

constexpr int kAssignBP = 2, kTernaryBP = 4, kComparisonBP = 10, kPrefixBP = 20;
// btcheck's own bound (hostile input): BT.CPP recurses without one.
constexpr int kMaxNesting = 256;

int left_bp(Tok t) {
  switch (t) {
    case Tok::coloneq:
    case Tok::eq:
    case Tok::pluseq:
    case Tok::minuseq:
    case Tok::stareq:
    case Tok::slasheq:
      return kAssignBP;
    case Tok::question:
      return kTernaryBP;
    case Tok::pipepipe:
      return 6;
    case Tok::ampamp:
      return 8;
    case Tok::eqeq:
    case Tok::bangeq:
    case Tok::less:
    case Tok::greater:
    case Tok::lesseq:
    case Tok::greatereq:
      return kComparisonBP;
    case Tok::pipe:
    case Tok::caret:
      return 12;
    case Tok::amp:
      return 14;
    case Tok::plus:
    case Tok::minus:
    case Tok::dotdot:
      return 16;
    case Tok::star:
    case Tok::slash:
      return 18;
    default:
      return -1;
  }
}

int comparison_op(Tok t) {
  switch (t) {
    case Tok::eqeq:
      return Script::eq;
    case Tok::bangeq:
      return Script::ne;
    case Tok::less:
      return Script::lt;
    case Tok::greater:
      return Script::gt;
    case Tok::lesseq:
      return Script::le;
    case Tok::greatereq:
      return Script::ge;
    default:
      return -1;
  }
}

int assignment_op(Tok t) {
  switch (t) {
    case Tok::coloneq:
      return Script::create;
    case Tok::eq:
      return Script::existing;
    case Tok::pluseq:
      return Script::add;
    case Tok::minuseq:
      return Script::subtract;
    case Tok::stareq:
      return Script::multiply;
    case Tok::slasheq:
      return Script::divide;
    default:
      return -1;
  }
}

int binary_op(Tok t) {
  switch (t) {
    case Tok::plus:
      return Script::plus;
    case Tok::minus:
      return Script::minus;
    case Tok::star:
      return Script::times;
    case Tok::slash:
      return Script::div;
    case Tok::dotdot:
      return Script::concat;
    case Tok::amp:
      return Script::bit_and;
    case Tok::pipe:
      return Script::bit_or;
    case Tok::caret:
      return Script::bit_xor;
    case Tok::ampamp:
      return Script::and_;
    case Tok::pipepipe:
      return Script::or_;
    default:
      return -1;
  }
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, Script& out) : tokens_(std::move(tokens)), s_(out) {}

  void all() {
    while (peek().type != Tok::end) {
      s_.statements_.push_back(expr(0));
      while (peek().type == Tok::semicolon)
        advance();
    }
  }

 private:
  const Token& peek() const { return tokens_[at_]; }
  const Token& advance() {
    const Token& t = tokens_[at_];
    if (t.type != Tok::end) ++at_;
    return t;
  }
  [[noreturn]] void fail(const Token& t, std::string message) const {
    throw SyntaxError{t.pos, std::move(message)};
  }
  void expect(Tok type, const char* what) {
    if (peek().type != type)
      fail(peek(),
           fmt::format("Parse error at position {}: {} (got '{}')", peek().pos, what, peek().text));
    advance();
  }
  // Also bounds the tree's height, which the evaluator recurses over: `1+1+...+1` is
  // parsed by a loop but evaluated recursively.
  int32_t add(Script::Node node) {
    int32_t height = 0;
    for (const int32_t child : {node.a, node.b, node.c})
      if (child >= 0) height = std::max(height, heights_[child]);
    if (node.op == Script::Op::comparison)
      for (int32_t i = 0; i <= node.count; ++i)
        height = std::max(height, heights_[s_.operands_[node.index + i]]);
    if (height + 1 > kMaxNesting)
      fail(peek(), fmt::format("Parse error at position {}: the script nests more than {} levels",
                               peek().pos, kMaxNesting));
    heights_.push_back(height + 1);
    s_.nodes_.push_back(node);
    return static_cast<int32_t>(s_.nodes_.size() - 1);
  }
  int32_t literal(ScriptValue v) {
    s_.literals_.push_back(std::move(v));
    return add({.op = Script::Op::literal, .index = static_cast<int32_t>(s_.literals_.size() - 1)});
  }
  int32_t name(std::string_view text) {
    int32_t index = -1;
    for (std::size_t i = 0; i < s_.names_.size(); ++i)
      if (s_.names_[i] == text) index = static_cast<int32_t>(i);
    if (index < 0) {
      s_.names_.emplace_back(text);
      index = static_cast<int32_t>(s_.names_.size() - 1);
    }
    return add({.op = Script::Op::name, .index = index});
  }

  struct Nesting {
    Parser& p;
    explicit Nesting(Parser& parser, const Token& at) : p(parser) {
      if (++p.depth_ > kMaxNesting)
        p.fail(at, fmt::format("Parse error at position {}: the script nests more than {} levels",
                               at.pos, kMaxNesting));
    }
    ~Nesting() { --p.depth_; }
  };

  int32_t prefix() {
    const Token& t = peek();
    switch (t.type) {
      case Tok::minus:
      case Tok::tilde:
      case Tok::bang: {
        advance();
        const int32_t operand = expr(kPrefixBP);
        return add({.op = Script::Op::unary, .sub = static_cast<uint8_t>(t.text[0]), .a = operand});
      }
      case Tok::lparen: {
        advance();
        const int32_t inner = expr(0);
        expect(Tok::rparen, "expected ')'");
        return inner;
      }
      case Tok::boolean:
        advance();
        return literal(ScriptValue::of_real(t.text == "true" ? 1.0 : 0.0));
      case Tok::integer: {
        advance();
        int64_t v = 0;  // from_chars leaves it 0 on overflow, as in BT.CPP
        const bool hex = t.text.size() > 2 && (t.text[1] == 'x' || t.text[1] == 'X');
        const char* first = t.text.data() + (hex ? 2 : 0);
        std::from_chars(first, t.text.data() + t.text.size(), v, hex ? 16 : 10);
        return literal(ScriptValue::of_integer(v));
      }
      case Tok::real: {
        advance();
        const std::string text(t.text);
        return literal(ScriptValue::of_real(std::strtod(text.c_str(), nullptr)));
      }
      case Tok::string:
        advance();
        return literal(ScriptValue::of_string(std::string(t.text)));
      case Tok::identifier:
        advance();
        return name(t.text);
      case Tok::error:
        fail(t, fmt::format("Invalid token '{}' at position {}", t.text, t.pos));
      default:
        fail(t, fmt::format("Expected operand at position {} (got '{}')", t.pos, t.text));
    }
  }

  int32_t expr(int min_bp) {
    Nesting nesting(*this, peek());
    int32_t left = prefix();
    for (;;) {
      const Tok type = peek().type;
      const int lbp = left_bp(type);
      if (lbp < 0 || lbp < min_bp) break;
      if (const int op = assignment_op(type); op >= 0) {
        advance();
        const int32_t right = expr(0);
        left = add(
            {.op = Script::Op::assignment, .sub = static_cast<uint8_t>(op), .a = left, .b = right});
        break;
      }
      if (type == Tok::question) {
        advance();
        const int32_t then = expr(0);
        expect(Tok::colon, "expected ':' in ternary expression");
        const int32_t otherwise = expr(kTernaryBP);
        left = add({.op = Script::Op::ternary, .a = left, .b = then, .c = otherwise});
        break;
      }
      if (comparison_op(type) >= 0) {
        std::vector<int32_t> operands{left};
        std::vector<uint8_t> ops;
        while (comparison_op(peek().type) >= 0) {
          ops.push_back(static_cast<uint8_t>(comparison_op(advance().type)));
          operands.push_back(expr(kComparisonBP + 1));
        }
        const auto index = static_cast<int32_t>(s_.operands_.size());
        s_.operands_.insert(s_.operands_.end(), operands.begin(), operands.end());
        // cmp_ops_ runs parallel to operands_ (one unused slot per comparison).
        s_.cmp_ops_.insert(s_.cmp_ops_.end(), ops.begin(), ops.end());
        s_.cmp_ops_.push_back(0);
        left = add({.op = Script::Op::comparison,
                    .index = index,
                    .count = static_cast<int32_t>(ops.size())});
        continue;
      }
      const Token& op = advance();
      const int32_t right = expr(lbp + 1);
      left = add({.op = Script::Op::binary,
                  .sub = static_cast<uint8_t>(binary_op(op.type)),
                  .a = left,
                  .b = right});
    }
    return left;
  }

  std::vector<Token> tokens_;
  std::size_t at_ = 0;
  int depth_ = 0;
  std::vector<int32_t> heights_;  // per node of s_.nodes_
  Script& s_;
};

// ---- evaluation ----

[[noreturn]] void error(std::string message);

constexpr std::size_t kMaxStringBytes = std::size_t{64} << 10;

// A string operator's result, refused past kMaxStringBytes: BehaviorTree.CPP would build it,
// but a doubling loop (`s += s`) would exhaust memory; the run ends with the reason.
ScriptValue joined(const std::string& left, const std::string& right) {
  if (left.size() + right.size() > kMaxStringBytes)
    error(
        fmt::format("a string of {} bytes, more than the simulator's limit of {} "
                    "(docs/limits.md)",
                    left.size() + right.size(), kMaxStringBytes));
  return ScriptValue::of_string(left + right);
}

[[noreturn]] void error(std::string message) {
  throw ScriptRuntimeError(std::move(message));
}

std::string not_initialized(const char* side, std::string_view op) {
  return fmt::format("The {} operand of the operator [{}] is not initialized", side, op);
}

constexpr std::string_view kBinaryText[] = {"+", "-", "*", "/", "..", "&", "|", "^", "&&", "||"};
constexpr std::string_view kCmpText[] = {"==", "!=", "<", ">", "<=", ">="};
constexpr std::string_view kAssignText[] = {":=", "=", "+=", "-=", "*=", "/="};

// SafeAny's cast<int64_t>(): an integer, or a real with no fractional part in range.
bool exact_integer(const ScriptValue& v, int64_t* out) {
  if (v.type == ScriptValue::Type::integer) {
    *out = v.integer;
    return true;
  }
  if (v.type != ScriptValue::Type::real) return false;
  if (!(v.real >= -9.2233720368547758e18 && v.real < 9.2233720368547758e18)) return false;
  if (std::trunc(v.real) != v.real) return false;
  *out = static_cast<int64_t>(v.real);
  return true;
}

// SafeAny's cast<bool>() of a number: 0 or 1 only.
bool number_to_bool(const ScriptValue& v, bool* out) {
  const double d = v.number();
  if (d != 0 && d != 1) return false;
  *out = d == 1;
  return true;
}

// SafeAny's cast<double>() of a string: std::stod, which reads a numeric prefix.
double string_to_double(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double d = std::strtod(begin, &end);
  if (end == begin) error(fmt::format("String ['{}'] cannot be converted to a number", text));
  return d;
}

// StringToDouble of operators.hpp: "true"/"false" (and registered enums, none here) first.
double string_as_number(const ScriptValue& v) {
  if (v.text == "true") return 1;
  if (v.text == "false") return 0;
  return string_to_double(v.text);
}

template <typename T>
bool compare(const T& l, const T& r, uint8_t op) {
  const auto same = [&] {
    if constexpr (std::is_same_v<T, double>)
      return std::abs(l - r) <= static_cast<double>(std::numeric_limits<float>::epsilon());
    else
      return l == r;
  };
  switch (op) {
    case Script::eq:
      return same();
    case Script::ne:
      return !same();
    case Script::lt:
      return l < r;
    case Script::gt:
      return l > r;
    case Script::le:
      return l <= r;
    case Script::ge:
      return l >= r;
    default:
      return false;
  }
}

// Any::copyInto(dst): what `=` and the compound assignments store into an entry that holds
// a value already.
ScriptValue copy_into(const ScriptValue& value, const ScriptValue& dst, const std::string& key) {
  const auto refuse = [&] {
    error(
        fmt::format("Error assigning a value to entry [{}] with type [{}]. \nThe right operand "
                    "has type [{}] and can't be converted to [{}]",
                    key, dst.type_name(), value.type_name(), dst.type_name()));
  };
  if (value.type == dst.type) return value;
  if (value.is_number() && dst.is_number()) {
    if (dst.type == ScriptValue::Type::real) return ScriptValue::of_real(value.number());
    int64_t i = 0;
    if (!exact_integer(value, &i)) refuse();
    return ScriptValue::of_integer(i);
  }
  refuse();
  return {};
}

}  // namespace

std::variant<Script, ScriptSyntaxError> Script::parse(std::string_view text) {
  Script script;
  try {
    Parser parser(tokenize(text), script);
    parser.all();
  } catch (const SyntaxError& e) {
    return ScriptSyntaxError{e.position, e.message};
  }
  if (script.statements_.empty()) return ScriptSyntaxError{0, "Empty Script"};
  return script;
}

ScriptValue Script::run(ScriptEnvironment& env) const {
  ScriptValue last;
  for (const int32_t s : statements_)
    last = eval(s, env);
  return last;
}

ScriptValue Script::eval(int32_t index, ScriptEnvironment& env) const {
  const Node& n = nodes_[index];
  switch (n.op) {
    case Op::literal:
      return literals_[n.index];
    case Op::name: {
      ScriptValue v;
      if (!env.read(n.index, &v)) error("Variable not found: " + names_[n.index]);
      return v;
    }
    case Op::unary: {
      const ScriptValue v = eval(n.a, env);
      if (v.is_string()) error("Invalid operator for std::string");
      if (!v.is_number()) error("ExprUnaryArithmetic: undefined");
      const double d = v.number();
      if (n.sub == '-') return ScriptValue::of_real(-d);
      if (n.sub == '!') return ScriptValue::of_real(d != 0 ? 0.0 : 1.0);
      if (!(d >= -9.2233720368547758e18 && d < 9.2233720368547758e18))
        error("Number out of range for bitwise operation");
      return ScriptValue::of_real(static_cast<double>(~static_cast<int64_t>(d)));
    }
    case Op::binary: {
      const ScriptValue l = eval(n.a, env);
      const ScriptValue r = eval(n.b, env);
      const std::string_view op = kBinaryText[n.sub];
      if (l.empty()) error(not_initialized("left", op));
      if (r.empty()) error(not_initialized("right", op));
      if (l.is_number() && r.is_number()) {
        const double lv = l.number(), rv = r.number();
        switch (n.sub) {
          case plus:
            return ScriptValue::of_real(lv + rv);
          case minus:
            return ScriptValue::of_real(lv - rv);
          case times:
            return ScriptValue::of_real(lv * rv);
          case div:
            return ScriptValue::of_real(lv / rv);
          case bit_and:
          case bit_or:
          case bit_xor: {
            int64_t li = 0, ri = 0;
            if (!exact_integer(l, &li) || !exact_integer(r, &ri))
              error("Binary operators are not allowed if one of the operands is not an integer");
            const int64_t x = n.sub == bit_and  ? (li & ri)
                              : n.sub == bit_or ? (li | ri)
                                                : (li ^ ri);
            return ScriptValue::of_real(static_cast<double>(x));
          }
          case and_:
          case or_: {
            bool lb = false, rb = false;
            if (!number_to_bool(l, &lb) || !number_to_bool(r, &rb))
              error(
                  "Logic operators are not allowed if one of the operands is not castable to "
                  "bool");
            return ScriptValue::of_real((n.sub == and_ ? (lb && rb) : (lb || rb)) ? 1.0 : 0.0);
          }
          default:
            return {};  // `..` of two numbers: BT.CPP falls through and returns an empty value
        }
      }
      if (l.is_string() && r.is_string() && n.sub == plus) return joined(l.text, r.text);
      if (n.sub == concat && (l.is_string() || r.is_string()))
        return joined(l.as_text(), r.as_text());
      error("Operation not permitted");
    }
    case Op::comparison: {
      ScriptValue l = eval(operands_[n.index], env);
      for (int32_t i = 0; i < n.count; ++i) {
        ScriptValue r = eval(operands_[n.index + i + 1], env);
        const uint8_t op = cmp_ops_[n.index + i];
        if (l.empty()) error(not_initialized("left", kCmpText[op]));
        if (r.empty()) error(not_initialized("right", kCmpText[op]));
        bool holds;
        if (l.is_number() && r.is_number())
          holds = compare(l.number(), r.number(), op);
        else if (l.is_string() && r.is_string())
          holds = compare(l.text, r.text, op);
        else if (l.is_string())
          holds = compare(string_as_number(l), r.number(), op);
        else
          holds = compare(l.number(), string_as_number(r), op);
        if (!holds) return ScriptValue::of_real(0.0);
        l = std::move(r);
      }
      return ScriptValue::of_real(1.0);
    }
    case Op::ternary: {
      const ScriptValue c = eval(n.a, env);
      bool holds;
      if (c.is_string() && !c.text.empty())
        holds = true;
      else if (c.is_string())
        holds = string_to_double(c.text) != 0;
      else if (c.is_number())
        holds = c.number() != 0;
      else
        error("Any::cast failed because it is empty");
      return eval(holds ? n.b : n.c, env);
    }
    case Op::assignment: {
      const Node& target = nodes_[n.a];
      if (target.op != Op::name) error("Assignment left operand not a blackboard entry");
      const std::string& key = names_[target.index];
      const std::string_view op = kAssignText[n.sub];
      ScriptValue dst;
      if (!env.read(target.index, &dst) && n.sub != create)
        error(
            fmt::format("The blackboard entry [{}] doesn't exist, yet.\nIf you want to create a "
                        "new one, use the operator [:=] instead of [=]",
                        key));
      const ScriptValue value = eval(n.b, env);
      if (value.empty()) error(not_initialized("right", op));
      ScriptValue stored;
      if (n.sub == create || n.sub == existing) {
        if (dst.empty()) {
          stored = value;
        } else if (value.is_string() && !dst.is_string()) {
          // No converter for a script's entry: a number entry takes the string's number.
          stored = ScriptValue::of_real(string_as_number(value));
        } else {
          stored = copy_into(value, dst, key);
        }
      } else {
        if (dst.empty()) error(not_initialized("left", op));
        ScriptValue temp;
        if (value.is_number()) {
          if (!dst.is_number())
            error("This Assignment operator can't be used with a non-numeric type");
          const double lv = dst.number(), rv = value.number();
          temp = ScriptValue::of_real(n.sub == add        ? lv + rv
                                      : n.sub == subtract ? lv - rv
                                      : n.sub == multiply ? lv * rv
                                                          : lv / rv);
        } else if (value.is_string()) {
          if (n.sub != add) error("Operator not supported for strings");
          temp = joined(dst.as_text(), value.text);
        }
        stored = copy_into(temp, dst, key);
      }
      env.write(target.index, stored);
      return stored;
    }
  }
  return {};
}

}  // namespace btcheck::sim
