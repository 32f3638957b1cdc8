// The equivalence law of the Code-BT converter: running a program as Python, with API stubs
// that return scripted booleans, calls the same APIs with the same arguments in the same order
// and returns the same result as ticking the converted tree once with the btcheck engine, in a
// world where each leaf returns that same scripted value. Property-tested over random programs
// (every pattern, `and`/`or`, subtask calls, queries) and scripts; a few exact cases pin the
// call order of known programs. Executing code happens only here, in tests, never in btcheck.
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "btcheck/domain/json.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/node_kind.hpp"
#include "btcheck/sim/runner.hpp"
#include "btcheck/tree/tree.hpp"
#include "codebt_test_support.hpp"

namespace btcheck::codebt {
namespace {

// --- the API library and its scripted world --------------------------------------------------

// APIs of arity 0, 1 and 2 of each kind, so that arguments bind to parameters by position.
struct ApiSpec {
  std::string name;
  bool is_action = false;
  std::vector<std::string> params;
};

const std::vector<ApiSpec>& apis() {
  static const std::vector<ApiSpec> list = {
      {"door_closed", false, {}}, {"sees", false, {"what"}}, {"is_on", false, {"what", "where"}},
      {"reset_arm", true, {}},    {"grasp", true, {"what"}}, {"put", true, {"what", "where"}},
  };
  return list;
}
constexpr int kConditions = 3;  // apis()[0..2] are conditions, [3..5] actions

const std::vector<std::string>& objects() {
  static const std::vector<std::string> list = {"cup", "plate", "table"};
  return list;
}

// What `locate(phrase)` answers: the object named by "the <object>".
std::string query_phrase(int object) {
  return "the " + objects()[static_cast<std::size_t>(object)];
}

// One predicate `ok-<api>` per API, with its parameters: a condition tests it and an action
// has it as its precondition and no effect. So each distinct call (API and arguments) has one
// ground atom, its scripted result, that no step of the run changes.
const domain::Domain& script_domain() {
  static const domain::Domain domain = [] {
    nlohmann::json d = {{"domain", "scripted"}, {"types", {{{"name", "item"}}}}};
    d["predicates"] = nlohmann::json::array();
    d["conditions"] = nlohmann::json::array();
    d["actions"] = nlohmann::json::array();
    for (const ApiSpec& api : apis()) {
      nlohmann::json params = nlohmann::json::array();
      std::string atom = "(ok-" + api.name;
      for (const std::string& p : api.params) {
        params.push_back({{"name", p}, {"type", "item"}});
        atom += " ?" + p;
      }
      atom += ")";
      d["predicates"].push_back({{"name", "ok-" + api.name}, {"params", params}});
      nlohmann::json entry = {{"name", api.name}, {"params", params}};
      if (api.is_action) {
        entry["precondition"] = atom;
        d["actions"].push_back(entry);
      } else {
        entry["formula"] = atom;
        d["conditions"].push_back(entry);
      }
    }
    nlohmann::json answers = nlohmann::json::object();
    for (std::size_t o = 0; o < objects().size(); ++o)
      answers[query_phrase(static_cast<int>(o))] = objects()[o];
    d["queries"] = {{{"name", "locate"},
                     {"params", {{{"name", "what"}}}},
                     {"returns", "item"},
                     {"answers", answers}}};
    return domain::parse_domain_json(d.dump(), "scripted.domain.json");
  }();
  return domain;
}

// A distinct call as both sides report it: "Action put(cup, table)".
std::string call_text(const ApiSpec& api, const std::vector<std::string>& args) {
  return fmt::format("{} {}({})", api.is_action ? "Action" : "Condition", api.name,
                     fmt::join(args, ", "));
}

// Every distinct call of the library, in a fixed order; a script gives each a result.
struct GroundCall {
  std::string text;  // call_text
  std::string atom;  // its `ok-` atom
};

const std::vector<GroundCall>& ground_calls() {
  static const std::vector<GroundCall> list = [] {
    std::vector<GroundCall> out;
    for (const ApiSpec& api : apis()) {
      std::vector<std::size_t> cursor(api.params.size(), 0);
      for (;;) {
        std::vector<std::string> args;
        for (std::size_t c : cursor)
          args.push_back(objects()[c]);
        const std::string atom =
            fmt::format("(ok-{}{}{})", api.name, args.empty() ? "" : " ", fmt::join(args, " "));
        out.push_back({call_text(api, args), atom});
        std::size_t i = 0;
        for (; i < cursor.size(); ++i) {
          if (++cursor[i] < objects().size()) break;
          cursor[i] = 0;
        }
        if (i == cursor.size()) break;
      }
    }
    return out;
  }();
  return list;
}

using Script = std::vector<bool>;  // per ground_calls() entry: the call succeeds

domain::Task script_task(const Script& script) {
  nlohmann::json t = {{"task", "scripted"}, {"domain", "scripted"}};
  t["objects"] = nlohmann::json::array();
  for (const std::string& o : objects())
    t["objects"].push_back({{"name", o}, {"type", "item"}});
  t["init"] = nlohmann::json::array();
  for (std::size_t i = 0; i < ground_calls().size(); ++i)
    if (script[i]) t["init"].push_back(ground_calls()[i].atom);
  return domain::parse_task_json(t.dump(), "scripted.task.json", script_domain());
}

std::string describe_script(const Script& script) {
  std::vector<std::string> succeeding;
  for (std::size_t i = 0; i < script.size(); ++i)
    if (script[i]) succeeding.push_back(ground_calls()[i].text);
  return succeeding.empty() ? "every call fails"
                            : "these calls succeed, all others fail: " +
                                  fmt::format("{}", fmt::join(succeeding, "; "));
}

// --- Code-BT programs ------------------------------------------------------------------------

struct Arg {
  int object = 0;
  bool by_query = false;  // `locate("the cup")` instead of `"cup"`
};

struct Call {
  bool is_function = false;
  int index = 0;  // into apis(), or the function called
  std::vector<Arg> args;
};

enum class Joiner { single, and_, or_ };

struct Test {
  bool negated = false;
  Joiner joiner = Joiner::single;
  std::vector<Call> calls;  // one for Joiner::single
};

// A block: `return <value>`, or an `if` in one of the four patterns whose other branch is the
// block `rest`:
//   0  if T: REST else: return False        2  if T: return True else: REST
//   1  if not T: REST else: return True     3  if not T: return False else: REST
struct Block {
  bool is_return = true;
  bool value = false;
  int pattern = 0;
  Test test;
  std::vector<Block> rest;  // exactly one when !is_return
};

struct Program {
  std::vector<Block> functions;  // function i is `step<i>`; the last is the main function
};

std::string function_name(int index) {
  return "step" + std::to_string(index);
}

// The constant a REST may be in each pattern (the other one is CB012: the test's result
// would be ignored).
bool allowed_return(int pattern) {
  return pattern == 0 || pattern == 3;
}

bool negated_pattern(int pattern) {
  return pattern == 1 || pattern == 3;
}

class CodeWriter {
 public:
  std::string program(const Program& p) {
    out_.str("");
    for (std::size_t f = 0; f < p.functions.size(); ++f) {
      out_ << "def " << function_name(static_cast<int>(f)) << "():\n";
      out_ << "    \"\"\"Subtask " << f << ".\"\"\"\n";
      block(p.functions[f], 1);
      out_ << "\n";
    }
    return out_.str();
  }

 private:
  static std::string call(const Call& c) {
    if (c.is_function) return function_name(c.index) + "()";
    std::vector<std::string> args;
    for (const Arg& a : c.args)
      args.push_back(a.by_query ? fmt::format("locate(\"{}\")", query_phrase(a.object))
                                : fmt::format("\"{}\"", objects()[a.object]));
    return fmt::format("{}({})", apis()[c.index].name, fmt::join(args, ", "));
  }

  static std::string test(const Test& t) {
    std::vector<std::string> calls;
    for (const Call& c : t.calls)
      calls.push_back(call(c));
    const std::string joined =
        fmt::format("{}", fmt::join(calls, t.joiner == Joiner::and_ ? " and " : " or "));
    if (!t.negated) return joined;
    return t.joiner == Joiner::single ? "not " + joined : "not (" + joined + ")";
  }

  void line(int depth, const std::string& text) {
    out_ << std::string(static_cast<std::size_t>(depth) * 4, ' ') << text << "\n";
  }

  void block(const Block& b, int depth) {
    if (b.is_return) {
      line(depth, b.value ? "return True" : "return False");
      return;
    }
    const std::string t = test(b.test);
    const Block& rest = b.rest.at(0);
    switch (b.pattern) {
      case 0:
      case 1:
        line(depth, fmt::format("if {}:", t));
        block(rest, depth + 1);
        line(depth, "else:");
        line(depth + 1, b.pattern == 0 ? "return False" : "return True");
        break;
      default:
        line(depth, fmt::format("if {}:", t));
        line(depth + 1, b.pattern == 2 ? "return True" : "return False");
        line(depth, "else:");
        block(rest, depth + 1);
        break;
    }
  }

  std::ostringstream out_;
};

std::string python_code(const Program& p) {
  return CodeWriter().program(p);
}

// How rapidcheck shows a counterexample (found by argument-dependent lookup).
void showValue(const Program& p, std::ostream& os) {
  os << "\n" << python_code(p);
}

// --- generators --------------------------------------------------------------------------------
// Choices shrink towards 0: a return, pattern 0, a condition with no parameters, a literal
// argument, a single test, one function. The number of functions and the nesting depth grow
// with rapidcheck's size (small programs first); the other choices are uniform at every size.

// One of 0 .. n-1, uniformly whatever the size (rapidcheck's inRange narrows with the size).
rc::Gen<int> choice(int n) {
  return rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, n));
}

rc::Gen<bool> coin() {
  return rc::gen::map(choice(2), [](int c) { return c == 1; });
}

struct GenerationLimits {
  bool and_or = false;
  int max_functions = 4;
  int max_depth = 6;  // nested ifs in a function body
};

rc::Gen<Call> gen_call(int callable_functions, bool allow_action) {
  return rc::gen::exec([=] {
    Call c;
    // 0: condition, 1: function (if any), 2: action (if allowed)
    const int kinds = 1 + (callable_functions > 0 ? 1 : 0) + (allow_action ? 1 : 0);
    int kind = *choice(kinds);
    if (kind == 1 && callable_functions == 0) kind = 2;
    if (kind == 1) {
      c.is_function = true;
      c.index = *choice(callable_functions);
      return c;
    }
    c.index = *choice(kConditions) + (kind == 2 ? kConditions : 0);
    for (std::size_t p = 0; p < apis()[c.index].params.size(); ++p) {
      Arg a;
      a.object = *choice(static_cast<int>(objects().size()));
      a.by_query = *choice(4) == 3;
      c.args.push_back(a);
    }
    return c;
  });
}

// `allow_action`: false where the linter warns (CB017: `if not act(): <more steps>` runs its
// steps when an action fails), so that every generated program lints clean.
rc::Gen<Test> gen_test(bool negated, int callable_functions, bool allow_action, bool and_or) {
  return rc::gen::exec([=] {
    Test t;
    const int joiner = and_or ? *choice(6) : 0;  // 4: and, 5: or
    t.joiner = joiner < 4 ? Joiner::single : joiner == 4 ? Joiner::and_ : Joiner::or_;
    t.negated = negated;
    const int count = t.joiner == Joiner::single ? 1 : 2 + *choice(2);
    // A negated `and`/`or` is a composite node: the linter's action warning does not apply.
    const bool actions = allow_action || t.joiner != Joiner::single;
    for (int i = 0; i < count; ++i)
      t.calls.push_back(*gen_call(callable_functions, actions));
    return t;
  });
}

// A block of function `function`; `forced` is the value a `return` must have here (a REST),
// or -1 for a function body (either).
rc::Gen<Block> gen_block(int function, int depth, int forced, const GenerationLimits& limits) {
  return rc::gen::exec([=] {
    Block b;
    if (depth == 0 || *choice(5) == 0) {
      b.is_return = true;
      b.value = forced >= 0 ? forced == 1 : *coin();
      return b;
    }
    b.is_return = false;
    b.pattern = *choice(4);
    b.rest.push_back(*gen_block(function, depth - 1, allowed_return(b.pattern) ? 1 : 0, limits));
    const bool rest_is_steps = !b.rest[0].is_return;
    b.test = *gen_test(negated_pattern(b.pattern), function, !(b.pattern == 1 && rest_is_steps),
                       limits.and_or);
    return b;
  });
}

void collect_callees(const Block& b, std::vector<bool>& called) {
  if (b.is_return) return;
  for (const Call& c : b.test.calls)
    if (c.is_function) called[static_cast<std::size_t>(c.index)] = true;
  collect_callees(b.rest[0], called);
}

// Every function but the main one must be called (else CB024 warns): an unused function is
// made the test of a new outermost `if` in the function after it.
void call_every_function(Program& p, const std::vector<int>& wrap_patterns) {
  for (std::size_t f = 0; f + 1 < p.functions.size(); ++f) {
    std::vector<bool> called(p.functions.size(), false);
    for (std::size_t g = f + 1; g < p.functions.size(); ++g)
      collect_callees(p.functions[g], called);
    if (called[f]) continue;
    Block& caller = p.functions[f + 1];
    Block wrapped;
    wrapped.is_return = false;
    wrapped.pattern = wrap_patterns[f];
    // A REST that is a return must be the pattern's constant: switch to the pattern of the
    // same branch shape whose constant it is (0 <-> 2, 1 <-> 3).
    if (caller.is_return && caller.value != allowed_return(wrapped.pattern)) wrapped.pattern ^= 2;
    Call call;
    call.is_function = true;
    call.index = static_cast<int>(f);
    wrapped.test.negated = negated_pattern(wrapped.pattern);
    wrapped.test.calls.push_back(call);
    wrapped.rest.push_back(std::move(caller));
    caller = std::move(wrapped);
  }
}

rc::Gen<Program> gen_program(const GenerationLimits& limits) {
  return rc::gen::exec([=] {
    Program p;
    const int count = *rc::gen::inRange(1, limits.max_functions + 1);
    for (int f = 0; f < count; ++f)
      p.functions.push_back(*gen_block(f, *rc::gen::inRange(0, limits.max_depth + 1), -1, limits));
    std::vector<int> wrap_patterns;
    for (int f = 0; f + 1 < count; ++f)
      wrap_patterns.push_back(*choice(4));
    call_every_function(p, wrap_patterns);
    return p;
  });
}

rc::Gen<Script> gen_script() {
  return rc::gen::container<Script>(ground_calls().size(), coin());
}

// --- running the code as Python ----------------------------------------------------------------

struct Trace {
  std::vector<std::string> calls;  // call_text of each API call, in order
  std::string result;              // "True" / "False": what Python returned, or the root's status
  std::string error;               // what went wrong, if anything did
};

// Stubs record each call and answer from the script; queries answer as the domain does.
constexpr const char* kStubPrelude = R"py(
def make_stub(kind, name, script, calls):
    def stub(*args):
        call = kind + " " + name + "(" + ", ".join(args) + ")"
        calls.append(call)
        return script[call]
    return stub

def make_query(answers):
    def query(what):
        return answers.get(what, what)
    return query
)py";

class PyObjectRef {
 public:
  explicit PyObjectRef(PyObject* object = nullptr) : object_(object) {}
  ~PyObjectRef() { Py_XDECREF(object_); }
  PyObjectRef(const PyObjectRef&) = delete;
  PyObjectRef& operator=(const PyObjectRef&) = delete;
  PyObject* get() const { return object_; }
  explicit operator bool() const { return object_ != nullptr; }

 private:
  PyObject* object_;
};

// The pending Python exception as text, cleared.
std::string python_error() {
  PyObject *type = nullptr, *value = nullptr, *traceback = nullptr;
  PyErr_Fetch(&type, &value, &traceback);
  PyErr_NormalizeException(&type, &value, &traceback);
  std::string text = "unknown Python error";
  if (value != nullptr) {
    PyObjectRef repr(PyObject_Repr(value));
    if (repr) {
      const char* utf8 = PyUnicode_AsUTF8(repr.get());
      if (utf8 != nullptr) text = utf8;
    }
  }
  Py_XDECREF(type);
  Py_XDECREF(value);
  Py_XDECREF(traceback);
  PyErr_Clear();
  return text;
}

Trace run_as_python(const std::string& code, const std::string& main, const Script& script) {
  start_python();
  const PyGILState_STATE gil = PyGILState_Ensure();
  Trace run;
  {  // every reference is released before the lock
    PyObjectRef globals(PyDict_New());
    [&] {
      auto failed = [&](const std::string& what) { run.error = what + ": " + python_error(); };
      PyObjectRef helpers(PyDict_New());
      PyDict_SetItemString(helpers.get(), "__builtins__", PyEval_GetBuiltins());
      PyObjectRef prelude(PyRun_String(kStubPrelude, Py_file_input, helpers.get(), helpers.get()));
      if (!prelude) return failed("stub prelude");
      PyObjectRef calls(PyList_New(0));
      PyObjectRef answers_by_call(PyDict_New());
      for (std::size_t i = 0; i < ground_calls().size(); ++i)
        PyDict_SetItemString(answers_by_call.get(), ground_calls()[i].text.c_str(),
                             script[i] ? Py_True : Py_False);
      PyDict_SetItemString(globals.get(), "__builtins__", PyEval_GetBuiltins());
      PyObject* make_stub = PyDict_GetItemString(helpers.get(), "make_stub");  // borrowed
      for (const ApiSpec& api : apis()) {
        PyObjectRef stub(
            PyObject_CallFunction(make_stub, "ssOO", api.is_action ? "Action" : "Condition",
                                  api.name.c_str(), answers_by_call.get(), calls.get()));
        if (!stub) return failed("stub " + api.name);
        PyDict_SetItemString(globals.get(), api.name.c_str(), stub.get());
      }
      PyObjectRef query_answers(PyDict_New());
      for (std::size_t o = 0; o < objects().size(); ++o) {
        PyObjectRef answer(PyUnicode_FromString(objects()[o].c_str()));
        PyDict_SetItemString(query_answers.get(), query_phrase(static_cast<int>(o)).c_str(),
                             answer.get());
      }
      PyObjectRef locate(PyObject_CallFunction(PyDict_GetItemString(helpers.get(), "make_query"),
                                               "O", query_answers.get()));
      if (!locate) return failed("query stub");
      PyDict_SetItemString(globals.get(), "locate", locate.get());

      PyObjectRef module(PyRun_String(code.c_str(), Py_file_input, globals.get(), globals.get()));
      if (!module) return failed("defining the functions");
      PyObject* function = PyDict_GetItemString(globals.get(), main.c_str());  // borrowed
      if (function == nullptr) {
        run.error = "no function " + main;
        return;
      }
      PyObjectRef result(PyObject_CallNoArgs(function));
      if (!result) return failed("calling " + main);
      if (!PyBool_Check(result.get())) {
        run.error = main + " returned a non-bool";
        return;
      }
      run.result = result.get() == Py_True ? "True" : "False";
      for (Py_ssize_t i = 0; i < PyList_Size(calls.get()); ++i)
        run.calls.push_back(PyUnicode_AsUTF8(PyList_GetItem(calls.get(), i)));
    }();
    // The functions refer to their globals: clearing them breaks the cycle now, not at the
    // next garbage collection.
    PyDict_Clear(globals.get());
  }
  PyGILState_Release(gil);
  return run;
}

// --- ticking the converted tree ----------------------------------------------------------------

Trace run_as_tree(const tree::TreeDocument& document, const Script& script) {
  const domain::Task task = script_task(script);
  sim::GroundProblem problem(script_domain(), task);
  const sim::NodeKindRegistry registry = sim::NodeKindRegistry::builtin();
  const sim::CompiledTree compiled = sim::compile_tree(document, problem, registry);
  sim::TickRunner runner(compiled);
  const sim::Status status = runner.tick_once();
  Trace run;
  if (status == sim::Status::success)
    run.result = "True";
  else if (status == sim::Status::failure)
    run.result = "False";
  else
    run.error = fmt::format("the root returned {} after one tick", static_cast<int>(status));
  // Leaves return in the tick that ticks them (no action has a duration): their order of
  // return is their order of tick.
  for (const auto& returned : runner.returned()) {
    const sim::NodeInfo& info = compiled.info[static_cast<std::size_t>(returned.node)];
    // The ground call's label (`put(cup, table)`): the node's own shows the code's spelling.
    if (info.is_action || info.is_condition)
      run.calls.push_back(fmt::format("{} {}", info.is_action ? "Action" : "Condition",
                                      info.is_action ? problem.actions()[info.ground].label
                                                     : problem.conditions()[info.ground].label));
  }
  return run;
}

// --- the law ---------------------------------------------------------------------------------

struct Converted {
  std::vector<std::string> findings;  // "CB012@4: message"
  std::optional<tree::TreeDocument> tree;
};

Converted convert(const std::string& code, bool and_or) {
  ProgramOptions options;
  options.allow_and_or = and_or;
  const domain::Task task = script_task(Script(ground_calls().size(), false));
  options.task = &task;
  testing::Checked checked =
      testing::check_code(std::vector<std::string>{code}, options, script_domain());
  Converted out;
  for (const Diagnostic& d : report::sorted_findings(checked.findings))
    out.findings.push_back(fmt::format("{}@{}: {}", d.rule_id, d.begin.line, d.message));
  out.tree = std::move(checked.tree);
  return out;
}

// Empty when the law holds; otherwise what differs, with the code and the script.
std::string equivalence_failure(const std::string& code, int functions, const Script& script,
                                bool and_or) {
  const Converted converted = convert(code, and_or);
  std::ostringstream why;
  if (!converted.findings.empty() || !converted.tree) {
    why << "valid code does not lint clean:\n";
    for (const std::string& f : converted.findings)
      why << "  " << f << "\n";
  } else {
    const Trace python = run_as_python(code, function_name(functions - 1), script);
    const Trace tree = run_as_tree(*converted.tree, script);
    if (!python.error.empty() || !tree.error.empty() || python.result != tree.result ||
        python.calls != tree.calls) {
      why << "Python and the tree differ\n"
          << "Python: " << (python.error.empty() ? python.result : python.error) << " after "
          << fmt::format("[{}]", fmt::join(python.calls, "; ")) << "\n"
          << "tree:   " << (tree.error.empty() ? tree.result : tree.error) << " after "
          << fmt::format("[{}]", fmt::join(tree.calls, "; ")) << "\n"
          << tree::write_tree_xml(*converted.tree, tree::Dialect::btcpp_v4);
    }
  }
  if (why.str().empty()) return {};
  why << "code" << (and_or ? " (and/or allowed)" : "") << ":\n"
      << code << "script: " << describe_script(script) << "\n";
  return why.str();
}

// Cases per property: BTCHECK_EQUIVALENCE_CASES, else 250. The seed is fixed unless RC_PARAMS
// gives one, so a failure in CI reproduces; RC_PARAMS="seed=N" explores other programs.
template <typename Property>
void check_property(Property property) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(info->test_suite_name()) + "/" + info->name();
  metadata.description = info->name();
  rc::detail::TestParams params;
  if (std::getenv("RC_PARAMS") != nullptr) {
    params = rc::detail::configuration().testParams;
  } else {
    params.seed = 20250611;
    params.maxSuccess = 250;
  }
  if (const char* cases = std::getenv("BTCHECK_EQUIVALENCE_CASES"))
    params.maxSuccess = std::max(1, std::atoi(cases));
  const auto result = rc::detail::checkTestable(property, metadata, params);
  if (!result.template is<rc::detail::SuccessResult>()) {
    std::ostringstream message;
    rc::detail::printResultMessage(result, message);
    ADD_FAILURE() << "seed " << params.seed << "\n" << message.str();
  }
}

void expect_equivalence(bool and_or) {
  GenerationLimits limits;
  limits.and_or = and_or;
  check_property([limits] {
    const Program program = *gen_program(limits);
    const Script script = *gen_script();
    const std::string code = python_code(program);
    const std::string failure = equivalence_failure(
        code, static_cast<int>(program.functions.size()), script, limits.and_or);
    if (!failure.empty()) RC_FAIL(failure);
  });
}

TEST(CodeBtEquivalence, PythonAndTheConvertedTreeCallTheSameApisAndAgree) {
  expect_equivalence(/*and_or=*/false);
}

TEST(CodeBtEquivalence, AlsoWithAndOrTests) {
  expect_equivalence(/*and_or=*/true);
}

// --- exact cases -------------------------------------------------------------------------------

Script script_of(const std::vector<std::string>& succeeding) {
  Script script(ground_calls().size(), false);
  for (const std::string& call : succeeding) {
    bool found = false;
    for (std::size_t i = 0; i < ground_calls().size(); ++i)
      if (ground_calls()[i].text == call) script[i] = found = true;
    EXPECT_TRUE(found) << call;
  }
  return script;
}

// Both sides' calls and result, after asserting that they agree.
Trace agreed_run(const std::string& code, const std::string& main, const Script& script,
                 bool and_or = false) {
  const Converted converted = convert(code, and_or);
  EXPECT_EQ(converted.findings, std::vector<std::string>{});
  if (!converted.tree) return {};
  const Trace python = run_as_python(code, main, script);
  const Trace tree = run_as_tree(*converted.tree, script);
  EXPECT_EQ(python.error, "");
  EXPECT_EQ(tree.error, "");
  EXPECT_EQ(python.calls, tree.calls);
  EXPECT_EQ(python.result, tree.result);
  return python;
}

// The issue's example in this library: a fallback guard inside a subtask, then a sequence.
const std::string kFetchThenPut = R"py(def fetch():
    """Hold the cup."""
    if not sees("cup"):
        if reset_arm():
            if grasp(locate("the cup")):
                return True
            else:
                return False
        else:
            return False
    else:
        return True

def serve():
    """Put the cup on the table."""
    if fetch():
        if put("cup", "table"):
            return True
        else:
            return False
    else:
        return False
)py";

TEST(CodeBtEquivalence, GuardSatisfiedSkipsTheFetch) {
  const Trace run = agreed_run(kFetchThenPut, "serve",
                               script_of({"Condition sees(cup)", "Action put(cup, table)"}));
  EXPECT_EQ(run.calls, (std::vector<std::string>{"Condition sees(cup)", "Action put(cup, table)"}));
  EXPECT_EQ(run.result, "True");
}

TEST(CodeBtEquivalence, FetchRunsItsStepsAndStopsAtTheFirstFailure) {
  const Trace run = agreed_run(kFetchThenPut, "serve", script_of({"Action reset_arm()"}));
  EXPECT_EQ(run.calls, (std::vector<std::string>{"Condition sees(cup)", "Action reset_arm()",
                                                 "Action grasp(cup)"}));
  EXPECT_EQ(run.result, "False");
}

// The symmetric patterns: `if f(): return True else: REST` tries REST only when f fails;
// `if not f(): return False else: REST` goes on only when f succeeds.
TEST(CodeBtEquivalence, SymmetricPatternsTryTheRestOnFailureAndGuardOnSuccess) {
  const std::string code = R"py(def main():
    """Clear the table or give up."""
    if door_closed():
        return True
    else:
        if not is_on("plate", "table"):
            return False
        else:
            if grasp("plate"):
                return True
            else:
                return False
)py";
  Trace run = agreed_run(code, "main", script_of({"Condition is_on(plate, table)"}));
  EXPECT_EQ(run.calls,
            (std::vector<std::string>{"Condition door_closed()", "Condition is_on(plate, table)",
                                      "Action grasp(plate)"}));
  EXPECT_EQ(run.result, "False");
  run = agreed_run(code, "main", script_of({"Condition door_closed()"}));
  EXPECT_EQ(run.calls, (std::vector<std::string>{"Condition door_closed()"}));
  EXPECT_EQ(run.result, "True");
}

// `a() and b()` is Sequence(a, b), `a() or b()` Fallback(a, b): both short-circuit alike.
TEST(CodeBtEquivalence, AndOrShortCircuitLikeSequenceAndFallback) {
  const std::string code = R"py(def main():
    """Pick something up."""
    if sees("cup") and grasp("cup"):
        return True
    else:
        if not (sees("plate") or reset_arm()):
            return False
        else:
            if grasp("plate"):
                return True
            else:
                return False
)py";
  const Trace run = agreed_run(code, "main", script_of({"Action reset_arm()"}), /*and_or=*/true);
  EXPECT_EQ(run.calls, (std::vector<std::string>{"Condition sees(cup)", "Condition sees(plate)",
                                                 "Action reset_arm()", "Action grasp(plate)"}));
  EXPECT_EQ(run.result, "False");
}

// The generator is checked too: every pattern and kind of call occurs in what it makes, and
// at full size it makes programs with every number of functions and deep nesting.
TEST(CodeBtEquivalence, GeneratorCoversEveryPatternAndCallKind) {
  GenerationLimits limits;
  limits.and_or = true;
  std::set<std::string> seen;
  int deepest = 0;
  std::set<std::size_t> function_counts;
  const auto programs = rc::gen::container<std::vector<Program>>(200, gen_program(limits))(
      rc::Random(7), rc::kNominalSize);
  std::function<void(const Block&, int)> visit = [&](const Block& b, int depth) {
    deepest = std::max(deepest, depth);
    if (b.is_return) {
      seen.insert(b.value ? "return True" : "return False");
      return;
    }
    seen.insert("pattern " + std::to_string(b.pattern));
    seen.insert(b.test.joiner == Joiner::single ? "single"
                : b.test.joiner == Joiner::and_ ? "and"
                                                : "or");
    for (const Call& c : b.test.calls) {
      seen.insert(c.is_function ? "function" : apis()[c.index].is_action ? "action" : "condition");
      for (const Arg& a : c.args)
        seen.insert(a.by_query ? "query" : "literal");
    }
    visit(b.rest[0], depth + 1);
  };
  for (const Program& p : programs.value()) {
    function_counts.insert(p.functions.size());
    for (const Block& b : p.functions)
      visit(b, 0);
  }
  EXPECT_EQ(seen, (std::set<std::string>{"return True", "return False", "pattern 0", "pattern 1",
                                         "pattern 2", "pattern 3", "single", "and", "or",
                                         "function", "action", "condition", "query", "literal"}));
  EXPECT_EQ(function_counts, (std::set<std::size_t>{1, 2, 3, 4}));
  EXPECT_GE(deepest, limits.max_depth);
}

}  // namespace
}  // namespace btcheck::codebt
