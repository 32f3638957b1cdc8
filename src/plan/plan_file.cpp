#include "btcheck/plan/plan_file.hpp"

#include <cctype>
#include <string_view>

#include <fmt/format.h>

namespace btcheck::plan {

std::string WrittenStep::text() const {
  std::string out = "(" + action;
  for (const auto& arg : args)
    out += " " + arg;
  return out + ")";
}

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// One line of a plan file, with columns in code points.
class LineReader {
 public:
  LineReader(std::string_view line, const std::string& file, int number)
      : line_(line), file_(&file), number_(number) {}

  void skip_space() {
    while (pos_ < line_.size() && is_space(line_[pos_]))
      advance();
  }
  bool done() {
    skip_space();
    return pos_ == line_.size() || line_[pos_] == ';';
  }
  char peek() const { return pos_ < line_.size() ? line_[pos_] : '\0'; }
  SourceLocation here() const { return {*file_, number_, column_}; }
  void advance() {
    if ((static_cast<unsigned char>(line_[pos_]) & 0xC0) != 0x80) ++column_;
    ++pos_;
  }
  // A name: up to a space, a parenthesis, a comment or the end.
  std::string word() {
    const std::size_t begin = pos_;
    while (pos_ < line_.size() && !is_space(line_[pos_]) && line_[pos_] != '(' &&
           line_[pos_] != ')' && line_[pos_] != ';')
      advance();
    return std::string(line_.substr(begin, pos_ - begin));
  }
  // `12:` or `0.000:` (a step number or a start time); false, consuming nothing, otherwise.
  bool step_number() {
    std::size_t end = pos_;
    while (end < line_.size() &&
           (std::isdigit(static_cast<unsigned char>(line_[end])) || line_[end] == '.'))
      ++end;
    if (end == pos_) return false;
    std::size_t colon = end;
    while (colon < line_.size() && is_space(line_[colon]))
      ++colon;
    if (colon == line_.size() || line_[colon] != ':') return false;
    while (pos_ <= colon)
      advance();
    return true;
  }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(here(), message); }
  std::string shown_rest() const {
    std::string rest(line_.substr(pos_, 40));
    return "`" + rest + (line_.size() - pos_ > 40 ? "...`" : "`");
  }

 private:
  std::string_view line_;
  const std::string* file_;
  int number_;
  std::size_t pos_ = 0;
  int column_ = 1;
};

// `(name arg ...)`, then an optional `[duration]`.
WrittenStep parenthesised_step(LineReader& in) {
  WrittenStep step;
  step.where = in.here();
  in.advance();  // `(`
  in.skip_space();
  step.action = in.word();
  if (step.action.empty()) in.fail("expected an action name after `(`");
  while (true) {
    in.skip_space();
    if (in.peek() == ')') {
      in.advance();
      break;
    }
    if (in.peek() == '\0' || in.peek() == ';')
      in.fail("this step is not closed: expected `)` (a step is one line, e.g. `(pick cube a)`)");
    if (in.peek() == '(') in.fail("expected an object name or `)`, found `(`");
    step.arg_where.push_back(in.here());
    step.args.push_back(in.word());
  }
  in.skip_space();
  if (in.peek() == '[') {  // a temporal plan's duration
    while (in.peek() != '\0' && in.peek() != ']')
      in.advance();
    if (in.peek() != ']') in.fail("the duration is not closed: expected `]`");
    in.advance();
  }
  return step;
}

// FF's `PICK CUBE A` after the step number: words to the end of the line.
WrittenStep bare_step(LineReader& in) {
  WrittenStep step;
  in.skip_space();
  step.where = in.here();
  step.action = in.word();
  if (step.action.empty()) in.fail("expected an action name after the step number");
  while (!in.done()) {
    step.arg_where.push_back(in.here());
    step.args.push_back(in.word());
    if (step.args.back().empty()) in.fail("unexpected " + in.shown_rest() + " in a step");
  }
  return step;
}

bool lower_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

// FF's output: some line starts `step` and a step number.
bool is_ff_output(std::string_view text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first != std::string_view::npos && line.size() - first > 4 &&
        lower_equal(line.substr(first, 4), "step") && is_space(line[first + 4]))
      return true;
    start = end + 1;
  }
  return false;
}

}  // namespace

std::vector<WrittenStep> read_plan(const std::string& text, const std::string& file_name) {
  const bool ff = is_ff_output(text);
  std::vector<WrittenStep> steps;
  std::size_t start = 0;
  int number = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    LineReader in(std::string_view(text).substr(start, end - start), file_name, ++number);
    start = end + 1;
    if (ff) {
      // FF writes `step    0: A B` and then `        1: C D`; its other lines are not steps.
      in.skip_space();
      LineReader probe = in;
      const std::string first = probe.word();
      if (lower_equal(first, "step")) in = probe;
      in.skip_space();
      if (!in.step_number()) continue;
      steps.push_back(bare_step(in));
    } else {
      while (!in.done()) {
        in.step_number();
        in.skip_space();
        if (in.peek() != '(') {
          in.fail("expected a plan step such as `(pick cube a)`, found " + in.shown_rest());
        }
        steps.push_back(parenthesised_step(in));
      }
    }
    if (steps.size() > kMaxPlanSteps) {
      throw InputError({file_name, number, 1},
                       fmt::format("the plan has more than {} steps; btcheck does not read "
                                   "longer plans",
                                   kMaxPlanSteps));
    }
    if (end == text.size()) break;
  }
  return steps;
}

std::string format_plan_ipc(const PlanResult& result) {
  std::string out;
  for (const auto& step : result.steps)
    out += step.text + "\n";
  out += fmt::format("; cost {}\n", result.cost);
  return out;
}

}  // namespace btcheck::plan
