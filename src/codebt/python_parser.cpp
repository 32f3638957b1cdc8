// Embedded CPython: start-up, parsing with PyCF_ONLY_AST, and conversion of Python's AST
// objects to the project's model.
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "btcheck/codebt/python.hpp"

namespace btcheck::codebt {
namespace {

// --- the interpreter -----------------------------------------------------------------------

void start_interpreter() {
  PyConfig config;
  PyConfig_InitIsolatedConfig(&config);
  config.site_import = 0;  // nothing beyond the core is needed to parse
  config.install_signal_handlers = 0;
  config.write_bytecode = 0;
  config.buffered_stdio = 0;
  PyStatus status = Py_InitializeFromConfig(&config);
  PyConfig_Clear(&config);
  if (PyStatus_Exception(status)) {
    throw std::runtime_error(fmt::format("cannot start the embedded Python interpreter: {}",
                                         status.err_msg != nullptr ? status.err_msg : "unknown"));
  }
  // Release the global lock taken by initialisation: every parse takes it with
  // PyGILState_Ensure, from whichever thread it runs on.
  PyEval_SaveThread();
}

void ensure_interpreter() {
  // CPython's state is per process; starting it is the one process-wide side effect here.
  static std::once_flag started;
  std::call_once(started, [] {
    if (!Py_IsInitialized()) start_interpreter();
  });
}

class GilLock {
 public:
  GilLock() : state_(PyGILState_Ensure()) {}
  ~GilLock() { PyGILState_Release(state_); }
  GilLock(const GilLock&) = delete;
  GilLock& operator=(const GilLock&) = delete;

 private:
  PyGILState_STATE state_;
};

// An owned reference.
class PyRef {
 public:
  PyRef() = default;
  explicit PyRef(PyObject* object) : object_(object) {}
  ~PyRef() { Py_XDECREF(object_); }
  PyRef(PyRef&& other) noexcept : object_(other.object_) { other.object_ = nullptr; }
  PyRef& operator=(PyRef&& other) noexcept {
    std::swap(object_, other.object_);
    return *this;
  }
  PyRef(const PyRef&) = delete;
  PyRef& operator=(const PyRef&) = delete;

  PyObject* get() const { return object_; }
  explicit operator bool() const { return object_ != nullptr; }

 private:
  PyObject* object_ = nullptr;
};

std::string utf8_of(PyObject* object) {
  if (object == nullptr || !PyUnicode_Check(object)) return {};
  Py_ssize_t size = 0;
  const char* data = PyUnicode_AsUTF8AndSize(object, &size);
  if (data == nullptr) {
    PyErr_Clear();  // a lone surrogate cannot be encoded; say what it was, not crash
    return "<unprintable>";
  }
  return std::string(data, static_cast<std::size_t>(size));
}

std::string repr_of(PyObject* object) {
  PyRef repr(PyObject_Repr(object));
  if (!repr) {
    PyErr_Clear();
    return "<unprintable>";
  }
  return utf8_of(repr.get());
}

// The exception being handled, as "Type: message".
std::string describe_pending_exception() {
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* traceback = nullptr;
  PyErr_Fetch(&type, &value, &traceback);
  PyErr_NormalizeException(&type, &value, &traceback);
  PyRef type_ref(type), value_ref(value), traceback_ref(traceback);
  std::string name = type != nullptr ? reinterpret_cast<PyTypeObject*>(type)->tp_name : "error";
  PyRef text(value != nullptr ? PyObject_Str(value) : nullptr);
  if (!text) PyErr_Clear();
  std::string message = text ? utf8_of(text.get()) : std::string();
  return message.empty() ? name : name + ": " + message;
}

// --- positions -----------------------------------------------------------------------------

// Byte offsets of line starts, to turn Python's UTF-8 byte columns into characters.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }

  // 1-based character column of the 0-based byte column `byte_column` on 1-based `line`.
  int character_column(int line, long byte_column) const {
    if (line < 1 || static_cast<std::size_t>(line) > starts_.size() || byte_column < 0)
      return static_cast<int>(byte_column) + 1;
    const std::size_t start = starts_[static_cast<std::size_t>(line) - 1];
    const std::size_t end = std::min(text_.size(), start + static_cast<std::size_t>(byte_column));
    int characters = 0;
    for (std::size_t i = start; i < end; ++i)
      if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++characters;
    return characters + 1;
  }

  std::string_view line_text(int line) const {
    if (line < 1 || static_cast<std::size_t>(line) > starts_.size()) return {};
    const std::size_t start = starts_[static_cast<std::size_t>(line) - 1];
    std::size_t end = text_.find('\n', start);
    if (end == std::string_view::npos) end = text_.size();
    return text_.substr(start, end - start);
  }

  std::size_t line_count() const { return starts_.size(); }

 private:
  std::string_view text_;
  std::vector<std::size_t> starts_;
};

long long_attribute(PyObject* node, const char* name, long fallback) {
  PyRef value(PyObject_GetAttrString(node, name));
  if (!value || value.get() == Py_None) {
    PyErr_Clear();
    return fallback;
  }
  const long result = PyLong_AsLong(value.get());
  if (result == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    return fallback;
  }
  return result;
}

// --- AST conversion ------------------------------------------------------------------------

class AstConverter {
 public:
  AstConverter(const LineIndex& lines, int max_depth) : lines_(lines), max_depth_(max_depth) {}

  bool too_deep() const { return too_deep_; }

  Module module(PyObject* tree, const std::string& file) {
    Module result;
    result.file = file;
    result.body = statements(tree, "body");
    return result;
  }

 private:
  static std::string kind_of(PyObject* node) {
    std::string name = Py_TYPE(node)->tp_name;
    const auto dot = name.rfind('.');
    return dot == std::string::npos ? name : name.substr(dot + 1);
  }

  Span span_of(PyObject* node) const {
    Span span;
    span.line = static_cast<int>(long_attribute(node, "lineno", 0));
    span.column = lines_.character_column(span.line, long_attribute(node, "col_offset", 0));
    span.end_line = static_cast<int>(long_attribute(node, "end_lineno", span.line));
    span.end_column =
        lines_.character_column(span.end_line, long_attribute(node, "end_col_offset", 0));
    return span;
  }

  PyRef field(PyObject* node, const char* name) {
    PyRef value(PyObject_GetAttrString(node, name));
    if (!value) PyErr_Clear();
    return value;
  }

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
    bool exceeded() const {
      if (converter.depth_ <= converter.max_depth_) return false;
      converter.too_deep_ = true;
      return true;
    }
  };

  Stmt statement(PyObject* node) {
    Stmt stmt;
    stmt.python_kind = kind_of(node);
    stmt.span = span_of(node);
    DepthGuard guard(*this);
    if (guard.exceeded()) return stmt;
    const std::string& kind = stmt.python_kind;
    if (kind == "FunctionDef" || kind == "AsyncFunctionDef") {
      stmt.kind = Stmt::Kind::function_def;
      stmt.is_async = kind == "AsyncFunctionDef";
      stmt.name = utf8_of(field(node, "name").get());
      stmt.name_span = name_span(stmt);
      stmt.decorator_count = static_cast<int>(list_size(node, "decorator_list"));
      PyRef returns = field(node, "returns");
      stmt.has_return_annotation = returns && returns.get() != Py_None;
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
      if (value && value.get() != Py_None) {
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
      stmt.body = statements(node, "body");
      stmt.orelse = statements(node, "orelse");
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
      if (arg && arg.get() != Py_None) out.push_back(utf8_of(field(arg.get(), "arg").get()));
    }
  }

  bool starts_with_keyword(const Span& span, std::string_view keyword) const {
    const std::string_view text = lines_.line_text(span.line);
    // Columns are characters; everything before an `elif` keyword is indentation (ASCII).
    const std::size_t at = static_cast<std::size_t>(span.column - 1);
    return at <= text.size() && text.substr(at, keyword.size()) == keyword;
  }

  // The function's name follows `def ` (or `async def `) on its first line.
  Span name_span(const Stmt& def) const {
    Span span{def.span.line, def.span.column, def.span.line, def.span.column};
    const std::string_view text = lines_.line_text(def.span.line);
    const std::size_t at = text.find(def.name);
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
        const int end_char = stmt.body.back().span.end_column;
        from = byte_of_character(text, end_char);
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

  static std::size_t byte_of_character(std::string_view text, int character_column) {
    int seen = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;
      if (seen == character_column) return i;
      ++seen;
    }
    return text.size();
  }

  Expr expression(PyObject* node) {
    Expr expr;
    expr.python_kind = kind_of(node);
    expr.span = span_of(node);
    DepthGuard guard(*this);
    if (guard.exceeded()) return expr;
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
    }
    return expr;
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
      if (arg && arg.get() != Py_None) expr.name = utf8_of(arg.get());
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
    if (v == Py_None) {
      expr.constant = Expr::Constant::none_value;
    } else if (PyBool_Check(v)) {
      expr.constant = Expr::Constant::boolean;
      expr.bool_value = v == Py_True;
    } else if (PyLong_Check(v)) {
      expr.constant = Expr::Constant::integer;
    } else if (PyFloat_Check(v)) {
      expr.constant = Expr::Constant::floating;
    } else if (PyUnicode_Check(v)) {
      expr.constant = Expr::Constant::string;
      expr.string_value = utf8_of(v);
    } else if (PyBytes_Check(v)) {
      expr.constant = Expr::Constant::bytes;
    } else if (v == Py_Ellipsis) {
      expr.constant = Expr::Constant::ellipsis;
    }
  }

  const LineIndex& lines_;
  int max_depth_;
  int depth_ = 0;
  bool too_deep_ = false;
};

Diagnostic syntax_finding(const std::string& file, int line, int column, int end_line,
                          int end_column, std::string message) {
  Diagnostic finding;
  finding.rule_id = std::string(kSyntaxErrorRule);
  finding.severity = Severity::error;
  finding.message = std::move(message);
  finding.begin = {file, std::max(line, 1), std::max(column, 1)};
  if (end_line >= finding.begin.line && end_column > 0 &&
      (end_line > finding.begin.line || end_column > finding.begin.column))
    finding.end = {file, end_line, end_column};
  finding.help = "Python cannot parse this code; fix the syntax (the rest is checked after that)";
  return finding;
}

// The SyntaxError being handled, as a finding at its line and column.
Diagnostic syntax_error_finding(const std::string& file) {
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* traceback = nullptr;
  PyErr_Fetch(&type, &value, &traceback);
  PyErr_NormalizeException(&type, &value, &traceback);
  PyRef type_ref(type), value_ref(value), traceback_ref(traceback);
  PyRef message(value != nullptr ? PyObject_GetAttrString(value, "msg") : nullptr);
  if (!message) PyErr_Clear();
  std::string text = message ? utf8_of(message.get()) : std::string("invalid syntax");
  // SyntaxError's offsets count characters from 1 (Python 3.10+); line 0 (e.g. a bad coding
  // cookie) becomes line 1.
  const int line = static_cast<int>(value != nullptr ? long_attribute(value, "lineno", 1) : 1);
  const int column = static_cast<int>(value != nullptr ? long_attribute(value, "offset", 1) : 1);
  const int end_line =
      static_cast<int>(value != nullptr ? long_attribute(value, "end_lineno", 0) : 0);
  const int end_column =
      static_cast<int>(value != nullptr ? long_attribute(value, "end_offset", 0) : 0);
  return syntax_finding(file, line, column, end_line, end_column, std::move(text));
}

}  // namespace

void start_python() {
  ensure_interpreter();
}

ParseResult parse_python(std::string_view code, const std::string& file_name,
                         const ParseLimits& limits) {
  ParseResult result;
  if (code.size() > limits.max_bytes) {
    result.syntax_error =
        syntax_finding(file_name, 1, 1, 0, 0,
                       fmt::format("the code is {} bytes long; the limit is {} bytes", code.size(),
                                   limits.max_bytes));
    return result;
  }
  // CPython stops at a NUL byte and parses only what precedes it: refuse it here, at its place.
  if (const std::size_t nul = code.find('\0'); nul != std::string_view::npos) {
    const SourceLocation where = location_of_offset(code, nul, file_name);
    result.syntax_error = syntax_finding(file_name, where.line, where.column, 0, 0,
                                         "source code cannot contain null bytes");
    return result;
  }
  ensure_interpreter();
  const std::string source(code);
  const LineIndex lines(source);
  GilLock lock;
  PyCompilerFlags flags = _PyCompilerFlags_INIT;
  flags.cf_flags = PyCF_ONLY_AST | PyCF_IGNORE_COOKIE;
  PyRef tree(Py_CompileStringExFlags(source.c_str(), file_name.c_str(), Py_file_input, &flags, 0));
  if (!tree) {
    if (PyErr_ExceptionMatches(PyExc_SyntaxError)) {
      result.syntax_error = syntax_error_finding(file_name);
    } else {
      // RecursionError, MemoryError, ...: Python gave up; it is still about this code.
      result.syntax_error = syntax_finding(
          file_name, 1, 1, 0, 0,
          fmt::format("Python could not parse the code: {}", describe_pending_exception()));
    }
    PyErr_Clear();
    return result;
  }
  AstConverter converter(lines, limits.max_depth);
  Module module = converter.module(tree.get(), file_name);
  if (converter.too_deep()) {
    result.syntax_error = syntax_finding(
        file_name, 1, 1, 0, 0,
        fmt::format("the code nests deeper than {} levels; simplify it", limits.max_depth));
    return result;
  }
  result.module = std::move(module);
  return result;
}

}  // namespace btcheck::codebt
