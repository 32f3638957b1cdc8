// BehaviorTree.CPP 4's script language (the `Script`, `ScriptCondition` and `Precondition`
// nodes and the pre/post attributes `_skipIf` ... `_post`): its tokens, its precedence, its
// values and its type rules, as docs/bt-semantics.md section 9 restates them from
// BehaviorTree.CPP's src/scripting/ (tokenizer, script_parser.cpp) and
// include/behaviortree_cpp/scripting/operators.hpp. Also the table of typed values that
// blackboard slots hold (value ids in a run's configuration).
#pragma once

#include <atomic>
#include <bit>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

namespace btcheck::sim {

class GroundProblem;

// A value as a script sees it (BT.CPP's SafeAny): an integer (int64), a real (double) or a
// string; `empty` is an entry that exists without a value. Booleans are numbers (true is 1.0).
struct ScriptValue {
  enum class Type : uint8_t { empty, integer, real, string };
  Type type = Type::empty;
  int64_t integer = 0;
  double real = 0;
  std::string text;

  static ScriptValue of_integer(int64_t v) { return {Type::integer, v, 0, {}}; }
  static ScriptValue of_real(double v) { return {Type::real, 0, v, {}}; }
  static ScriptValue of_string(std::string v) { return {Type::string, 0, 0, std::move(v)}; }

  bool empty() const { return type == Type::empty; }
  bool is_number() const { return type == Type::integer || type == Type::real; }
  bool is_string() const { return type == Type::string; }
  double number() const { return type == Type::integer ? static_cast<double>(integer) : real; }
  // SafeAny's cast<std::string>(): the string, an integer in decimal, a real as "%f".
  std::string as_text() const;
  // For messages: 'text', 3, 1.500000, or "empty".
  std::string shown() const;
  // The C++ type BT.CPP would report ("long", "double", "std::string").
  std::string_view type_name() const;
  // Same type and same payload (bitwise for reals): what the value table interns by.
  bool same(const ScriptValue& other) const;
};

// A script that does not parse: BT.CPP's message and the offset in the script's text.
struct ScriptSyntaxError {
  std::size_t position = 0;
  std::string message;
};

// Thrown by Script::run where BT.CPP's evaluation throws (a RuntimeError): the reason.
class ScriptRuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a running script reads and writes: the blackboard entries it names, by their index
// in Script::names().
class ScriptEnvironment {
 public:
  virtual ~ScriptEnvironment() = default;
  // False when the entry does not exist; else *value is its value (empty: it has none).
  virtual bool read(int32_t name, ScriptValue* value) = 0;
  // Creates the entry if needed; may throw ScriptRuntimeError (e.g. a full value table).
  virtual void write(int32_t name, const ScriptValue& value) = 0;
};

class Script {
 public:
  // Parses `text` with BT.CPP 4's grammar; an empty script is an error ("Empty Script"), as
  // ParseScript says.
  static std::variant<Script, ScriptSyntaxError> parse(std::string_view text);

  // The blackboard entries the script names (identifiers, `@key` for the root's), in order of
  // first appearance.
  const std::vector<std::string>& names() const { return names_; }
  // Runs every statement; the value of the last one. Throws ScriptRuntimeError.
  ScriptValue run(ScriptEnvironment& env) const;

  // The AST, flat (public for the parser and evaluator in script.cpp).
  enum class Op : uint8_t {
    literal,     // literals_[index]
    name,        // names_[index]
    unary,       // sub: '-', '~', '!'; a
    binary,      // sub: BinaryOp; a, b
    comparison,  // operands_[index .. index+count], cmp_ops_[index .. index+count-1]
    ternary,     // a ? b : c
    assignment,  // sub: AssignOp; a (should be a name), b
  };
  enum BinaryOp : uint8_t { plus, minus, times, div, concat, bit_and, bit_or, bit_xor, and_, or_ };
  enum CmpOp : uint8_t { eq, ne, lt, gt, le, ge };
  enum AssignOp : uint8_t { create, existing, add, subtract, multiply, divide };
  struct Node {
    Op op = Op::literal;
    uint8_t sub = 0;
    int32_t a = -1, b = -1, c = -1;
    int32_t index = -1, count = 0;
  };
  std::vector<Node> nodes_;
  std::vector<int32_t> statements_;
  std::vector<ScriptValue> literals_;
  std::vector<std::string> names_;
  std::vector<int32_t> operands_;
  std::vector<uint8_t> cmp_ops_;

 private:
  ScriptValue eval(int32_t node, ScriptEnvironment& env) const;
};

// SafeAny's cast<bool>() of a script's result (ScriptCondition, the pre-conditions,
// Precondition's `if`): 0 and 1 for numbers, true/false/1/0 for strings. Throws otherwise.
bool script_truth(const ScriptValue& value);

// Every value a blackboard slot of a run holds, interned: a configuration stores value ids,
// so equal blackboards are equal words and memoisation and stuck detection stay exact. Ids
// are handed out in first-come order; values created while a run ticks (a script's
// arithmetic) are added then, from any exploration thread (adding takes a lock, reading an
// existing id takes none).
class ValueTable {
 public:
  struct Entry {
    ScriptValue value;
    std::string text;     // as_text(): what Switch compares, what reports show
    int32_t object = -1;  // the task object a string names, else -1
  };
  explicit ValueTable(const GroundProblem* problem) : problem_(problem) {}
  ~ValueTable();
  ValueTable(const ValueTable&) = delete;
  ValueTable& operator=(const ValueTable&) = delete;

  // The id of `value`, adding it if new; -1 when the table is full (kMaxValues).
  // `text`, when given, is what a new entry shows (a task's number as written, "0.50").
  int32_t intern(const ScriptValue& value, const std::string* text = nullptr);
  int32_t intern_text(const std::string& text) { return intern(ScriptValue::of_string(text)); }
  const Entry& at(int32_t id) const {
    const auto [chunk, offset] = place(id);
    return chunks_[chunk].load(std::memory_order_acquire)[offset];
  }
  int32_t size() const { return size_.load(std::memory_order_acquire); }

  static constexpr int32_t kMaxValues = 1 << 24;
  // The bytes of all strings in the table: with kMaxStringBytes per string, what a run can
  // make the simulator hold (an `s += s` loop would otherwise grow without end).
  static constexpr std::size_t kMaxTextBytes = std::size_t{256} << 20;

 private:
  // Chunks that double in size, so a small table is small: chunk 0 holds ids 0..255, chunk
  // k >= 1 the ids from 2^(k+7) to 2^(k+8)-1. Entries never move once added.
  static constexpr int kFirstBits = 8;
  static constexpr int kChunks = 24 - kFirstBits + 1;
  struct Place {
    int chunk;
    uint32_t offset;
  };
  static Place place(int32_t id) {
    const auto u = static_cast<uint32_t>(id);
    const int bits = std::bit_width(u);
    if (bits <= kFirstBits) return {0, u};
    return {bits - kFirstBits, u - (uint32_t{1} << (bits - 1))};
  }
  static uint32_t chunk_size(int chunk) {
    return chunk == 0 ? uint32_t{1} << kFirstBits : uint32_t{1} << (chunk + kFirstBits - 1);
  }

  const GroundProblem* problem_;
  std::mutex mutex_;
  std::atomic<Entry*> chunks_[kChunks] = {};
  std::atomic<int32_t> size_{0};
  std::unordered_map<std::string, int32_t> index_;  // key: type tag + payload bytes
  std::size_t text_bytes_ = 0;                      // under mutex_
};

}  // namespace btcheck::sim
