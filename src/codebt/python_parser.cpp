// Embedded CPython: parsing with PyCF_ONLY_AST, and conversion of Python's AST
// objects to the project's model.
#include "codebt/code_rules.hpp"
#include "codebt/embedded_python.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "btcheck/codebt/python.hpp"
#include "codebt/source_encoding.hpp"
#include "codebt/text_lines.hpp"

namespace btcheck::codebt {
namespace {

using embedded::attribute;
using embedded::ensure_interpreter;
using embedded::GcPause;
using embedded::GilLock;
using embedded::is_bool;
using embedded::is_ellipsis;
using embedded::is_float;
using embedded::is_true;
using embedded::long_attribute;
using embedded::none;
using embedded::PendingException;
using embedded::py;
using embedded::PyRef;
using embedded::repr_of;
using embedded::utf8_of;

// --- AST conversion ------------------------------------------------------------------------

// CPython's class name of an AST node: "FunctionDef", "Call", ...
std::string kind_of(PyObject* node) {
  std::string name = Py_TYPE(node)->tp_name;
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

// Which statement lists a statement node holds, by its class. Asking a node for a field it does
// not have raises an AttributeError, and one raised per statement was a third of a parse.
struct StatementLists {
  bool body = false;
  bool orelse = false;
  bool try_parts = false;  // finalbody, handlers
  bool cases = false;
};

StatementLists statement_lists(const std::string& kind) {
  StatementLists lists;
  const auto is = [&](std::initializer_list<std::string_view> kinds) {
    return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
  };
  lists.try_parts = is({"Try", "TryStar"});
  lists.orelse = lists.try_parts || is({"For", "AsyncFor", "While", "If"});
  lists.body =
      lists.orelse || is({"FunctionDef", "AsyncFunctionDef", "ClassDef", "With", "AsyncWith"});
  lists.cases = kind == "Match";
  return lists;
}

class AstConverter {
 public:
  AstConverter(const TextLines& lines, int max_depth) : lines_(lines), max_depth_(max_depth) {}

  // The first node nested deeper than the limit, when there is one.
  const std::optional<Span>& too_deep() const { return too_deep_; }
  // Whether the code has a statement that is, or may hold, a block CPython's compiler counts
  // (a loop, `with`, `try`, or a `match`, whose cases are not converted).
  bool has_blocks() const { return has_blocks_; }

  Module module(PyObject* tree, const std::string& file) {
    Module result;
    result.file = file;
    result.body = statements(tree, "body");
    return result;
  }

 private:
  Span span_of(PyObject* node) const {
    Span span;
    span.line = static_cast<int>(long_attribute(node, "lineno", 0));
    span.column = lines_.character_column(span.line, long_attribute(node, "col_offset", 0));
    span.end_line = static_cast<int>(long_attribute(node, "end_lineno", span.line));
    span.end_column =
        lines_.character_column(span.end_line, long_attribute(node, "end_col_offset", 0));
    return span;
  }

  PyRef field(PyObject* node, const char* name) { return attribute(node, name); }

  // The elements of a list field, each converted by `convert`.
  template <typename T, typename Convert>
  std::vector<T> converted_list(PyObject* node, const char* name, Convert convert) {
    std::vector<T> out;
    PyRef list = field(node, name);
    if (!list || !PyList_Check(list.get())) return out;
    const Py_ssize_t size = PyList_GET_SIZE(list.get());
    out.reserve(static_cast<std::size_t>(size));
    for (Py_ssize_t i = 0; i < size; ++i)
      out.push_back(convert(PyList_GET_ITEM(list.get(), i)));
    return out;
  }

  std::vector<Stmt> statements(PyObject* node, const char* name) {
    return converted_list<Stmt>(node, name, [this](PyObject* item) { return statement(item); });
  }

  std::vector<Expr> expressions(PyObject* node, const char* name) {
    return converted_list<Expr>(node, name, [this](PyObject* item) { return expression(item); });
  }

  std::size_t list_size(PyObject* node, const char* name) {
    PyRef list = field(node, name);
    return list && PyList_Check(list.get()) ? static_cast<std::size_t>(PyList_GET_SIZE(list.get()))
                                            : 0;
  }

  struct DepthGuard {
    AstConverter& converter;
    explicit DepthGuard(AstConverter& c) : converter(c) { ++converter.depth_; }
    ~DepthGuard() { --converter.depth_; }
    bool exceeded(const Span& span) const {
      if (converter.depth_ <= converter.max_depth_) return false;
      if (!converter.too_deep_) converter.too_deep_ = span;
      return true;
    }
  };

  Stmt statement(PyObject* node) {
    Stmt stmt;
    stmt.python_kind = kind_of(node);
    stmt.span = span_of(node);
    DepthGuard guard(*this);
    if (guard.exceeded(stmt.span)) return stmt;
    const std::string& kind = stmt.python_kind;
    if (kind == "FunctionDef" || kind == "AsyncFunctionDef") {
      stmt.kind = Stmt::Kind::function_def;
      stmt.is_async = kind == "AsyncFunctionDef";
      stmt.name = utf8_of(field(node, "name").get());
      stmt.name_span = name_span(stmt);
      stmt.decorator_count = static_cast<int>(list_size(node, "decorator_list"));
      PyRef returns = field(node, "returns");
      stmt.has_return_annotation = returns && returns.get() != none();
      if (PyRef arguments = field(node, "args")) collect_parameters(arguments.get(), stmt.params);
      stmt.body = statements(node, "body");
    } else if (kind == "If") {
      stmt.kind = Stmt::Kind::if_stmt;
      if (PyRef test = field(node, "test")) {
        stmt.value = expression(test.get());
        stmt.has_value = true;
      }
      stmt.body = statements(node, "body");
      stmt.orelse = statements(node, "orelse");
      // Python's AST writes `elif` as an If inside orelse; only its position tells them apart:
      // an `elif` starts in the parent's column, a nested `if` under `else:` is indented.
      if (stmt.orelse.size() == 1 && stmt.orelse[0].kind == Stmt::Kind::if_stmt &&
          stmt.orelse[0].span.column == stmt.span.column &&
          starts_with_keyword(stmt.orelse[0].span, "elif")) {
        stmt.orelse[0].is_elif = true;
      }
      if (!stmt.orelse.empty() && !stmt.orelse[0].is_elif) stmt.else_span = find_else(stmt);
    } else if (kind == "Return") {
      stmt.kind = Stmt::Kind::return_stmt;
      PyRef value = field(node, "value");
      if (value && value.get() != none()) {
        stmt.value = expression(value.get());
        stmt.has_value = true;
      }
    } else if (kind == "Expr") {
      stmt.kind = Stmt::Kind::expr_stmt;
      if (PyRef value = field(node, "value")) {
        stmt.value = expression(value.get());
        stmt.has_value = true;
      }
    } else {
      // Kept so that rules can name it; compound statements keep their bodies so that the
      // code inside them is still checked.
      stmt.kind = Stmt::Kind::other;
      static const std::set<std::string, std::less<>> kBlocks = {
          "For", "AsyncFor", "While", "With", "AsyncWith", "Try", "TryStar", "Match"};
      has_blocks_ = has_blocks_ || kBlocks.count(kind) != 0;
      const StatementLists lists = statement_lists(kind);
      if (lists.body) stmt.body = statements(node, "body");
      if (lists.orelse) stmt.orelse = statements(node, "orelse");
      // A while loop's test, so that the help can give the if-else that replaces it.
      if (kind == "While")
        if (PyRef test = field(node, "test")) {
          stmt.value = expression(test.get());
          stmt.has_value = true;
        }
    }
    return stmt;
  }

  void collect_parameters(PyObject* arguments, std::vector<std::string>& out) {
    for (const char* list_name : {"posonlyargs", "args", "kwonlyargs"}) {
      PyRef list = field(arguments, list_name);
      if (!list || !PyList_Check(list.get())) continue;
      for (Py_ssize_t i = 0; i < PyList_GET_SIZE(list.get()); ++i)
        out.push_back(utf8_of(field(PyList_GET_ITEM(list.get(), i), "arg").get()));
    }
    for (const char* single : {"vararg", "kwarg"}) {
      PyRef arg = field(arguments, single);
      if (arg && arg.get() != none()) out.push_back(utf8_of(field(arg.get(), "arg").get()));
    }
  }

  bool starts_with_keyword(const Span& span, std::string_view keyword) const {
    const std::string_view text = lines_.line_text(span.line);
    // Columns are characters; everything before an `elif` keyword is indentation (ASCII).
    const std::size_t at = static_cast<std::size_t>(span.column - 1);
    return at <= text.size() && text.substr(at, keyword.size()) == keyword;
  }

  // The function's name follows `def` (or `async def`) on its first line; it is searched after
  // the keyword, since a name like `f` or `e` also occurs inside `def`.
  Span name_span(const Stmt& def) const {
    Span span{def.span.line, def.span.column, def.span.line, def.span.column};
    const std::string_view text = lines_.line_text(def.span.line);
    const std::size_t keyword = text.find(
        "def", lines_.offset_of(def.span.line, def.span.column) - lines_.line_start(def.span.line));
    const std::size_t at =
        keyword == std::string_view::npos ? keyword : text.find(def.name, keyword + 3);
    if (at != std::string_view::npos) {
      span.column = lines_.character_column(def.span.line, static_cast<long>(at));
      span.end_column =
          lines_.character_column(def.span.line, static_cast<long>(at + def.name.size()));
    }
    return span;
  }

  // The `else` keyword lies between the end of the body and the start of orelse; Python's AST
  // does not record it. Comments are skipped (a `# else` is not the keyword).
  Span find_else(const Stmt& stmt) const {
    const int first = stmt.body.empty() ? stmt.span.line : stmt.body.back().span.end_line;
    const int last = stmt.orelse.front().span.line;
    for (int line = first; line <= last && line >= 1; ++line) {
      const std::string_view text = lines_.line_text(line);
      std::size_t from = 0;
      if (line == first && !stmt.body.empty()) {
        // Skip the body's last statement, which ends on this line.
        from = lines_.offset_of(line, stmt.body.back().span.end_column) - lines_.line_start(line);
      }
      const std::size_t comment = text.find('#', from);
      const std::string_view searchable =
          text.substr(from, comment == std::string_view::npos ? text.npos : comment - from);
      const std::size_t at = searchable.find("else");
      if (at != std::string_view::npos) {
        const long byte = static_cast<long>(from + at);
        return {line, lines_.character_column(line, byte), line,
                lines_.character_column(line, byte + 4)};
      }
    }
    return {};
  }

  Expr expression(PyObject* node) {
    Expr expr;
    expr.python_kind = kind_of(node);
    expr.span = span_of(node);
    DepthGuard guard(*this);
    if (guard.exceeded(expr.span)) return expr;
    const std::string& kind = expr.python_kind;
    if (kind == "Call") {
      expr.kind = Expr::Kind::call;
      if (PyRef callee = field(node, "func")) expr.operands.push_back(expression(callee.get()));
      expr.name = dotted_name(expr.operands.empty() ? Expr{} : expr.operands.front());
      expr.args = expressions(node, "args");
      expr.keywords = keywords(node);
    } else if (kind == "Name") {
      expr.kind = Expr::Kind::name;
      expr.name = utf8_of(field(node, "id").get());
    } else if (kind == "Attribute") {
      expr.kind = Expr::Kind::attribute;
      expr.name = utf8_of(field(node, "attr").get());
      if (PyRef value = field(node, "value")) expr.operands.push_back(expression(value.get()));
    } else if (kind == "Constant") {
      expr.kind = Expr::Kind::constant;
      constant(node, expr);
    } else if (kind == "Starred") {
      expr.kind = Expr::Kind::starred;
      if (PyRef value = field(node, "value")) expr.operands.push_back(expression(value.get()));
    } else if (kind == "UnaryOp" && operator_kind(node, "op") == "Not") {
      expr.kind = Expr::Kind::not_op;
      if (PyRef operand = field(node, "operand"))
        expr.operands.push_back(expression(operand.get()));
    } else if (kind == "BoolOp") {
      expr.kind = operator_kind(node, "op") == "And" ? Expr::Kind::and_op : Expr::Kind::or_op;
      expr.operands = expressions(node, "values");
    } else {
      expr.kind = Expr::Kind::other;
      if (kind == "Compare") compare(node, expr);
    }
    return expr;
  }

  // `left op right ...`: the operands in order, and the operators' class names (Eq, IsNot, ...).
  void compare(PyObject* node, Expr& expr) {
    if (PyRef left = field(node, "left")) expr.operands.push_back(expression(left.get()));
    for (Expr& right : expressions(node, "comparators"))
      expr.operands.push_back(std::move(right));
    PyRef ops = field(node, "ops");
    if (!ops || !PyList_Check(ops.get())) return;
    for (Py_ssize_t i = 0; i < PyList_GET_SIZE(ops.get()); ++i)
      expr.compare_ops.push_back(kind_of(PyList_GET_ITEM(ops.get(), i)));
  }

  std::string operator_kind(PyObject* node, const char* name) {
    PyRef op = field(node, name);
    return op ? kind_of(op.get()) : std::string();
  }

  static std::string dotted_name(const Expr& callee) {
    if (callee.kind == Expr::Kind::name) return callee.name;
    if (callee.kind == Expr::Kind::attribute && !callee.operands.empty()) {
      const std::string base = dotted_name(callee.operands.front());
      return base.empty() ? std::string() : base + "." + callee.name;
    }
    return {};
  }

  std::vector<Expr> keywords(PyObject* call) {
    std::vector<Expr> out;
    PyRef list = field(call, "keywords");
    if (!list || !PyList_Check(list.get())) return out;
    for (Py_ssize_t i = 0; i < PyList_GET_SIZE(list.get()); ++i) {
      PyObject* keyword = PyList_GET_ITEM(list.get(), i);
      Expr expr;
      expr.kind = Expr::Kind::keyword;
      expr.python_kind = "keyword";
      expr.span = span_of(keyword);
      PyRef arg = field(keyword, "arg");
      if (arg && arg.get() != none()) expr.name = utf8_of(arg.get());
      if (PyRef value = field(keyword, "value")) expr.operands.push_back(expression(value.get()));
      out.push_back(std::move(expr));
    }
    return out;
  }

  void constant(PyObject* node, Expr& expr) {
    PyRef value = field(node, "value");
    if (!value) return;
    PyObject* v = value.get();
    expr.literal_text = repr_of(v);
    if (v == none()) {
      expr.constant = Expr::Constant::none_value;
    } else if (is_bool(v)) {
      expr.constant = Expr::Constant::boolean;
      expr.bool_value = is_true(v);
    } else if (PyLong_Check(v)) {
      expr.constant = Expr::Constant::integer;
    } else if (is_float(v)) {
      expr.constant = Expr::Constant::floating;
    } else if (PyUnicode_Check(v)) {
      expr.constant = Expr::Constant::string;
      expr.string_value = utf8_of(v);
    } else if (PyBytes_Check(v)) {
      expr.constant = Expr::Constant::bytes;
    } else if (is_ellipsis(v)) {
      expr.constant = Expr::Constant::ellipsis;
    }
  }

  const TextLines& lines_;
  int max_depth_;
  int depth_ = 0;
  std::optional<Span> too_deep_;
  bool has_blocks_ = false;
};

Diagnostic syntax_finding(const std::string& file, int line, int column, int end_line,
                          int end_column, std::string message) {
  Diagnostic finding = rules::python_syntax_error.finding(
      {file, std::max(line, 1), std::max(column, 1)}, std::move(message),
      "Python cannot parse this code; fix the syntax (the rest is checked after that)");
  if (end_line >= finding.begin.line && end_column > 0 &&
      (end_line > finding.begin.line || end_column > finding.begin.column))
    finding.end = {file, end_line, end_column};
  return finding;
}

// The SyntaxError being handled, as a finding at its line and column. The parser's offsets
// count characters from 1 (Python 3.10+); the compiler's count UTF-8 bytes from 1, and
// `compiler_lines` (the text compiled) turns them into characters.
Diagnostic syntax_error_finding(const std::string& file,
                                const TextLines* compiler_lines = nullptr) {
  const PendingException error;
  PyObject* value = error.value.get();
  PyRef message(value != nullptr ? py().PyObject_GetAttrString(value, "msg") : nullptr);
  if (!message) py().PyErr_Clear();
  std::string text = message ? utf8_of(message.get()) : std::string("invalid syntax");
  const auto number = [value](const char* name, long fallback) {
    return static_cast<int>(value != nullptr ? long_attribute(value, name, fallback) : fallback);
  };
  const int line = number("lineno", 1);
  int column = number("offset", 1);
  const int end_line = number("end_lineno", 0);
  int end_column = number("end_offset", 0);
  if (compiler_lines != nullptr) {
    column = compiler_lines->character_column(line, column - 1);
    if (end_column > 0) end_column = compiler_lines->character_column(end_line, end_column - 1);
  }
  return syntax_finding(file, line, column, end_line, end_column, std::move(text));
}

// The file name Python is given. Not the real one: for an error in a file input, CPython 3.11
// reopens the file of that name to quote the line, and counts the error's column in what it
// read there, which is another text for a response, a decoded file or a file that has changed
// (and would block on a FIFO). A name no file can have makes it use the text parsed.
const char* const kPythonFileName = "";

PyCompilerFlags compiler_flags(int flags) {
  PyCompilerFlags out = _PyCompilerFlags_INIT;
  // The text is UTF-8 already (read_code decoded it): its cookie must not apply twice.
  out.cf_flags = flags | PyCF_IGNORE_COOKIE;
  return out;
}

// --- where Python gives up -----------------------------------------------------------------

// Where Python gives up on a text (an exception other than SyntaxError: MemoryError when its
// parser's stack is full, RecursionError when the AST is too deep to build), since it says no
// place itself. Prefixes of the text are parsed, bisecting: first over lines, then over the
// characters of the line found. A prefix that ends inside a construct is a SyntaxError and says
// nothing (AST depth is only measured on what parses), so the search steps forward to the next
// prefix that tells. The bytes parsed are capped (four times the text, and 4 MiB): past the cap,
// the place found so far, which does make Python give up, is the answer, less precise but never
// slow.
class GiveUpSearch {
 public:
  GiveUpSearch(const std::string& text, const TextLines& lines)
      : text_(text), lines_(lines), budget_(4 * text.size() + (std::size_t{4} << 20)) {}

  // Line and column (characters, from 1) of the first prefix found that makes Python give up.
  std::pair<int, int> locate() {
    // The last line is empty when the text ends with a line break: it cannot be the place.
    const std::size_t last =
        lines_.line_count() -
        (lines_.line_count() > 1 && lines_.line_text(static_cast<int>(lines_.line_count())).empty()
             ? 1
             : 0);
    const int line = static_cast<int>(first_giving_up(0, last, [&](std::size_t n) {
      return lines_.line_start(static_cast<int>(n) + 1);  // the first n lines
    }));
    const std::size_t characters = static_cast<std::size_t>(lines_.character_column(
                                       line, static_cast<long>(lines_.line_text(line).size()))) -
                                   1;
    if (characters == 0 ||
        probe(lines_.line_start(line) + lines_.line_text(line).size()) != Outcome::gives_up)
      return {line, 1};  // only with its line break
    const std::size_t column = first_giving_up(0, characters, [&](std::size_t n) {
      return lines_.offset_of(line, static_cast<int>(n) + 1);  // n characters of the line
    });
    return {line, static_cast<int>(column)};
  }

 private:
  enum class Outcome { fine, gives_up, incomplete };

  Outcome probe(std::size_t end) {
    budget_ -= std::min(budget_, end);
    const std::string prefix = text_.substr(0, end);
    PyCompilerFlags flags = compiler_flags(PyCF_ONLY_AST);
    PyRef tree(
        py().Py_CompileStringExFlags(prefix.c_str(), kPythonFileName, Py_file_input, &flags, 0));
    if (tree) return Outcome::fine;
    const bool syntax_error = py().PyErr_ExceptionMatches(*py().PyExc_SyntaxError);
    py().PyErr_Clear();
    return syntax_error ? Outcome::incomplete : Outcome::gives_up;
  }

  // The smallest n in (good, bad] whose prefix (end_of(n)) gives up, found by bisection, given
  // that `good`'s does not and `bad`'s does. A probe that says nothing is followed by probes
  // further on, at growing steps (a construct can span many lines, all of whose prefixes say
  // nothing); when none of them tells before the upper end, the upper end comes down to it.
  template <typename EndOf>
  std::size_t first_giving_up(std::size_t good, std::size_t bad, EndOf end_of) {
    std::size_t limit = bad;  // the search goes on in (good, limit)
    while (limit - good > 1 && budget_ > 0) {
      const std::size_t mid = good + (limit - good) / 2;
      std::size_t at = mid;
      Outcome outcome = probe(end_of(at));
      for (std::size_t step = 1; outcome == Outcome::incomplete && at + step < limit && budget_ > 0;
           step *= 2) {
        at += step;
        outcome = probe(end_of(at));
      }
      if (outcome == Outcome::gives_up) {
        bad = limit = at;
      } else if (outcome == Outcome::fine) {
        good = at;
      } else {
        limit = mid;
      }
    }
    return bad;
  }

  const std::string& text_;
  const TextLines& lines_;
  std::size_t budget_;  // bytes the probes may still parse
};

// --- blocks CPython's compiler counts ------------------------------------------------------

// CPython's compiler allows 20 nested blocks (CO_MAXBLOCKS).
constexpr int kMaxCompilerBlocks = 20;

// An upper bound of how deeply the statements of `list` nest the blocks CPython's compiler counts
// against that limit: one per loop, one per item of a `with`, up to three for a `try` (finally,
// except, the handler); a function or class body is compiled on its own and starts from 0.
int block_nesting_bound(PyObject* list, int depth = 0) {
  if (list == nullptr || !PyList_Check(list)) return 0;
  // Statements nest at most ~100 deep in code Python parses (indentation), but `elif` chains
  // nest in orelse without indenting: past this, the bound is simply "too many".
  if (depth > 1000) return kMaxCompilerBlocks + 1;
  int deepest = 0;
  for (Py_ssize_t i = 0; i < PyList_GET_SIZE(list); ++i) {
    PyObject* stmt = PyList_GET_ITEM(list, i);
    const std::string kind = kind_of(stmt);
    const StatementLists lists = statement_lists(kind);
    const auto nesting = [depth](PyObject* node, const char* name) {
      return block_nesting_bound(attribute(node, name).get(), depth + 1);
    };
    int inner = 0;
    if (lists.body) inner = std::max(inner, nesting(stmt, "body"));
    if (lists.orelse) inner = std::max(inner, nesting(stmt, "orelse"));
    const auto clauses_nesting = [&](const char* name) {  // except handlers, match cases
      const PyRef clauses = attribute(stmt, name);
      int deepest_clause = 0;
      if (clauses && PyList_Check(clauses.get()))
        for (Py_ssize_t c = 0; c < PyList_GET_SIZE(clauses.get()); ++c)
          deepest_clause =
              std::max(deepest_clause, nesting(PyList_GET_ITEM(clauses.get(), c), "body"));
      return deepest_clause;
    };
    if (lists.try_parts)
      inner = std::max({inner, nesting(stmt, "finalbody"), clauses_nesting("handlers")});
    if (lists.cases) inner = std::max(inner, clauses_nesting("cases"));
    int own = 0;
    if (kind == "For" || kind == "AsyncFor" || kind == "While") {
      own = 1;
    } else if (kind == "With" || kind == "AsyncWith") {
      const PyRef items = attribute(stmt, "items");
      own = items && PyList_Check(items.get()) ? static_cast<int>(PyList_GET_SIZE(items.get())) : 1;
    } else if (kind == "Try" || kind == "TryStar") {
      own = 3;
    }
    const bool new_unit = kind == "FunctionDef" || kind == "AsyncFunctionDef" || kind == "ClassDef";
    deepest = std::max(deepest, new_unit ? inner : own + inner);
  }
  return deepest;
}

// Parsing alone (PyCF_ONLY_AST) never says "too many statically nested blocks": CPython's
// compiler does. When the bound allows it, the code is compiled to bytecode (nothing runs), and
// if that is the error the compiler reports, it is the finding, where Python places it (the
// block). Another compile-time error reported first (`break` outside a loop) hides it; the
// Code-BT rules report those constructs themselves.
std::optional<Diagnostic> nested_blocks_error(const std::string& text, PyObject* tree,
                                              const TextLines& lines, const std::string& file) {
  if (block_nesting_bound(attribute(tree, "body").get()) <= kMaxCompilerBlocks) return std::nullopt;
  PyCompilerFlags flags = compiler_flags(0);
  PyRef code(py().Py_CompileStringExFlags(text.c_str(), kPythonFileName, Py_file_input, &flags, 0));
  if (code) return std::nullopt;
  if (!py().PyErr_ExceptionMatches(*py().PyExc_SyntaxError)) {
    py().PyErr_Clear();
    return std::nullopt;
  }
  Diagnostic finding = syntax_error_finding(file, &lines);
  if (finding.message != "too many statically nested blocks") return std::nullopt;
  return finding;
}

// The finding for a failed parse, with the exception still pending.
Diagnostic parse_failure(const std::string& text, const TextLines& lines, const std::string& file) {
  if (py().PyErr_ExceptionMatches(*py().PyExc_SyntaxError)) return syntax_error_finding(file);
  // RecursionError, MemoryError: Python gave up, without a place; it is still about this code.
  const std::string what = PendingException().describe();
  py().PyErr_Clear();
  const auto [line, column] = GiveUpSearch(text, lines).locate();
  Diagnostic finding = syntax_finding(
      file, line, column, 0, 0,
      fmt::format("Python could not parse the code: {} (it nests too deeply here for Python's "
                  "parser)",
                  what));
  finding.help = "split the deep expression or statement chain into subtask functions";
  return finding;
}

// Loads and starts Python for the code of `file`: without libpython, Code-BT input cannot be read,
// which the user fixes by installing it (exit 2, naming the file that needed it).
void ensure_interpreter_for(const std::string& file) {
  try {
    ensure_interpreter();
  } catch (const embedded::PythonUnavailable& e) {
    throw InputError({file, 0, 0}, e.what(), embedded::PythonUnavailable::help());
  }
}

}  // namespace

void start_python() {
  ensure_interpreter();
}

ParseResult parse_python(std::string_view code, const std::string& file_name,
                         const ParseLimits& limits, CodeOrigin origin) {
  ensure_interpreter_for(file_name);
  ParseResult result;
  if (code.size() > limits.max_bytes) {
    result.text = displayable_utf8(code);  // still quoted by the finding
    result.syntax_error =
        syntax_finding(file_name, 1, 1, 0, 0,
                       fmt::format("the code is {} bytes long; the limit is {} bytes", code.size(),
                                   limits.max_bytes));
    return result;
  }
  DecodedCode decoded = decode_code(code, file_name, origin);
  result.text = std::move(decoded.text);
  if (decoded.error) {
    result.syntax_error = std::move(decoded.error);
    return result;
  }
  const std::string& text = decoded.parse ? *decoded.parse : result.text;
  const TextLines lines(text);
  GilLock lock;
  const GcPause no_collections;  // until the AST below is freed (it is destroyed first)
  PyCompilerFlags flags = compiler_flags(PyCF_ONLY_AST);
  PyRef tree(py().Py_CompileStringExFlags(text.c_str(), kPythonFileName, Py_file_input, &flags, 0));
  if (!tree) {
    result.syntax_error = parse_failure(text, lines, file_name);
    return result;
  }
  AstConverter converter(lines, limits.max_depth);
  Module module = converter.module(tree.get(), file_name);
  if (const std::optional<Span>& deep = converter.too_deep()) {
    result.syntax_error = syntax_finding(
        file_name, deep->line, deep->column, deep->end_line, deep->end_column,
        fmt::format("the code nests deeper than {} levels; simplify it", limits.max_depth));
    return result;
  }
  if (auto blocks = converter.has_blocks() ? nested_blocks_error(text, tree.get(), lines, file_name)
                                           : std::nullopt) {
    result.syntax_error = std::move(blocks);
    return result;
  }
  result.module = std::move(module);
  return result;
}

}  // namespace btcheck::codebt
