// Reads LLM responses for the Code-BT linter (docs/codebt-response.md). Everything wrong with a
// response is a finding that feeds the next prompt, never an exception: the LLM wrote it.
//
// Text around the JSON (a markdown fence, prose) is blanked rather than cut: every byte outside
// the JSON becomes a space (a multi-byte character one space) and line breaks stay, so the
// located-JSON parser sees the answer at its own lines and columns and every location it
// reports is the response file's.
#include "btcheck/codebt/response.hpp"

#include <algorithm>
#include <cctype>
#include <memory>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "btcheck/codebt/api_library.hpp"
#include "btcheck/diagnostics/answer_format.hpp"
#include "codebt/code_rules.hpp"
#include "json/located_json.hpp"

namespace btcheck::codebt {

std::vector<std::string> ApiSelection::names() const {
  std::vector<std::string> out;
  for (const auto& c : conditions)
    out.push_back(c.name);
  for (const auto& a : actions)
    out.push_back(a.name);
  return out;
}

SourceLocation ExtractedCode::map_to_file(int code_line, int code_column) const {
  if (map_) return map_(code_line, code_column);
  return SourceLocation{file, code_line, code_column};
}

namespace {

using json::Json;
using json::Node;

const std::string kAnswerFormat{answer_format(AnswerKind::json_code).format};

bool ends_with_py(std::string_view name) {
  if (name.size() < 3) return false;
  std::string ext(name.substr(name.size() - 3));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".py";
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// A copy of `text` in which the bytes outside [begin, end) are blanked (see the file comment).
std::string blank_outside(std::string_view text, std::size_t begin, std::size_t end) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if ((i >= begin && i < end) || c == '\n') {
      out += c;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      out += ' ';  // one column per character; continuation bytes are dropped
    }
  }
  return out;
}

// A markdown code fence: the line "```info" and the content up to a closing "```" line.
struct Fence {
  std::size_t open = 0;           // offset of the opening backticks
  std::string info;               // "json", "python", "" ...
  std::size_t content_begin = 0;  // after the opening line's line break
  std::size_t content_end = 0;    // before the closing line (or the end of the text)
};

std::optional<Fence> find_fence(std::string_view text) {
  std::size_t line = 0;
  while (line < text.size()) {
    std::size_t start = line;
    while (start < text.size() && (text[start] == ' ' || text[start] == '\t'))
      ++start;
    const std::size_t eol = std::min(text.find('\n', line), text.size());
    if (text.substr(start, 3) == "```") {
      Fence fence;
      fence.open = start;
      std::string_view info = text.substr(start + 3, eol - start - 3);
      while (!info.empty() && is_space(info.back()))
        info.remove_suffix(1);
      while (!info.empty() && is_space(info.front()))
        info.remove_prefix(1);
      fence.info = std::string(info);
      fence.content_begin = std::min(eol + 1, text.size());
      fence.content_end = text.size();
      // The closing fence: the next line that is ``` alone (after spaces).
      for (std::size_t l = fence.content_begin; l < text.size();) {
        const std::size_t e = std::min(text.find('\n', l), text.size());
        std::string_view body = text.substr(l, e - l);
        while (!body.empty() && is_space(body.back()))
          body.remove_suffix(1);
        while (!body.empty() && is_space(body.front()))
          body.remove_prefix(1);
        if (body == "```") {
          fence.content_end = l;
          break;
        }
        l = e + 1;
      }
      return fence;
    }
    line = eol + 1;
  }
  return std::nullopt;
}

class ResponseReader {
 public:
  ResponseReader(std::string_view text, const std::string& file, const domain::Domain* domain)
      : raw_(text), domain_(domain) {
    out_.file = file;
    out_.is_json = true;
    out_.code_start = SourceLocation{file, 1, 1};
  }

  // The code's position mapping, once read() found a `code` string.
  const std::function<SourceLocation(int, int)>& code_map() const { return map_; }

  ExtractedCode read() {
    if (!locate_json()) return std::move(out_);
    std::optional<json::ParsedJson> parsed;
    try {
      parsed = json::parse_located_json(text_, out_.file);
    } catch (const InputError& e) {
      add(rules::invalid_json, e.where(), "the response is not valid JSON: " + e.message(),
          e.help().empty() ? kAnswerFormat : e.help() + "; " + kAnswerFormat);
      return std::move(out_);
    }
    const json::Walker walker(text_, out_.file, std::move(*parsed));
    walk(walker);
    return std::move(out_);
  }

 private:
  void add(const Rule& rule, SourceLocation where, std::string message, std::string help) {
    out_.findings.push_back(rule.finding(std::move(where), std::move(message), std::move(help)));
  }

  SourceLocation at_offset(std::size_t offset) const {
    return location_of_offset(raw_, offset, out_.file);
  }

  // Finds the JSON object in the response and sets text_ to the response with everything
  // else blanked. False (with a finding) when there is none.
  bool locate_json() {
    std::size_t first = 0;
    if (raw_.substr(0, 3) == "\xEF\xBB\xBF") first = 3;
    while (first < raw_.size() && is_space(raw_[first]))
      ++first;
    if (first == raw_.size()) {
      add(rules::not_a_json_object, SourceLocation{out_.file, 1, 1}, "the response is empty",
          kAnswerFormat);
      return false;
    }
    std::size_t begin = first, end = raw_.size();
    if (raw_[first] == '[') {  // JSON, but not an object: walk() says what it is
      text_ = std::string(raw_);
      return true;
    }
    if (raw_[first] != '{') {
      if (const auto fence = find_fence(raw_)) {
        std::string_view content =
            raw_.substr(fence->content_begin, fence->content_end - fence->content_begin);
        const std::size_t brace = content.find_first_not_of(" \t\r\n");
        const bool python =
            fence->info == "python" || fence->info == "py" || fence->info == "python3";
        if (python || brace == std::string_view::npos || content[brace] != '{') {
          fenced_code(*fence, python);
          return false;
        }
        begin = fence->content_begin + brace;
        end = fence->content_end;
        add(rules::wrapper_removed, at_offset(fence->open),
            "the JSON answer was wrapped in a markdown code fence (```" + fence->info +
                "), which was removed",
            "answer with the bare JSON object only, without a ``` fence");
      } else {
        begin = raw_.find('{');
        if (begin == std::string_view::npos) {
          add(rules::not_a_json_object, at_offset(first),
              "the response is not a JSON object: it holds no `{`", kAnswerFormat);
          return false;
        }
        const SourceLocation object = at_offset(begin);
        add(rules::wrapper_removed, at_offset(first),
            "text before the JSON object was ignored (the object starts at " +
                std::to_string(object.line) + ":" + std::to_string(object.column) + ")",
            "answer with the JSON object only, without text around it");
      }
    }
    // Text after the object: up to the last `}` is JSON; what follows must be blank.
    const std::size_t last = raw_.substr(0, end).rfind('}');
    if (last != std::string_view::npos && last >= begin) {
      const std::size_t after = raw_.substr(0, end).find_first_not_of(" \t\r\n", last + 1);
      if (after != std::string_view::npos) {
        add(rules::wrapper_removed, at_offset(after), "text after the JSON object was ignored",
            "answer with the JSON object only, without text around it");
      }
      end = last + 1;
    }
    text_ = begin == 0 && end == raw_.size() ? std::string(raw_) : blank_outside(raw_, begin, end);
    return true;
  }

  // A fenced block that is not JSON: its code is taken (at its own lines, so the code's
  // positions are the file's) but the answer is not in the required format.
  void fenced_code(const Fence& fence, bool python) {
    const std::string shown = "```" + fence.info;
    if (!python) {
      add(rules::not_a_json_object, at_offset(fence.open),
          "the response is not a JSON object: it holds a " + shown + " block", kAnswerFormat);
      return;
    }
    out_.is_json = false;  // positions in the code are positions in the file
    out_.code = blank_outside(raw_, fence.content_begin, fence.content_end);
    add(rules::not_a_json_object, at_offset(fence.open),
        "the response is a " + shown +
            " code block, not a JSON object (its code was checked as it is)",
        kAnswerFormat);
  }

  void wrong_type(const json::Walker& w, const Node& node, const std::string& expected) {
    add(rules::wrong_type, w.at(node),
        "`" + node.label + "` must be " + expected + ", got " +
            std::string(json::type_name(*node.value)),
        kAnswerFormat);
  }

  void walk(const json::Walker& w) {
    const Node root = w.root();
    if (!root.value->is_object()) {
      add(rules::not_a_json_object, w.at(root),
          "the response must be a JSON object, got " + std::string(json::type_name(*root.value)),
          kAnswerFormat);
      return;
    }
    static const std::vector<std::string> kKeys = {"code", "function", "explanation", "conditions",
                                                   "actions"};
    std::optional<Node> code, conditions, actions;
    w.for_each_child(root, [&](const Node& member) {
      const std::string& key = member.label;
      if (key == "code") {
        code = member;
      } else if (key == "function" || key == "explanation") {
        if (!member.value->is_string()) {
          wrong_type(w, member, "a string");
        } else if (key == "function") {
          out_.function = member.value->get<std::string>();
          out_.function_where = w.at(member);
          ++out_.function_where.column;  // the name's first character, after the quote
        }
      } else if (key == "conditions") {
        conditions = member;
      } else if (key == "actions") {
        actions = member;
      } else {
        add(rules::unknown_key, w.key_of(member),
            "unknown key `" + key + "` in the response" + did_you_mean(key, kKeys),
            "allowed keys: code, function, explanation, conditions, actions; unknown keys "
            "are ignored");
      }
    });
    if (conditions || actions) read_selection(w, root, conditions, actions);
    if (code) {
      read_code(w, *code);
    } else if (!conditions && !actions) {
      add(rules::missing_key, w.at(root),
          "missing key `code`: the response must hold the Python code in `code`", kAnswerFormat);
    }
  }

  void read_code(const json::Walker& w, const Node& node) {
    if (!node.value->is_string()) {
      wrong_type(w, node, "a string (the Python code, with \\n between lines)");
      return;
    }
    out_.code = node.value->get<std::string>();
    auto embedded = std::make_shared<const json::EmbeddedText>(w.embedded(node, out_.code));
    out_.code_start = embedded->start();
    map_ = [embedded](int line, int column) {
      const SourceLocation& start = embedded->start();
      // The code's line 1 begins at the string's first character; a later line k is what the
      // fragment-parser convention calls line start.line + k - 1, column from 1.
      SourceLocation reported{
          start.file, start.line + std::max(line, 1) - 1,
          line <= 1 ? start.column + std::max(column, 1) - 1 : std::max(column, 1)};
      return embedded->map(reported);
    };
    if (out_.code.find_first_not_of(" \t\r\n") == std::string::npos) {
      add(rules::missing_key, w.at(node), "`code` is empty: it must hold the Python code",
          kAnswerFormat);
      return;
    }
    strip_inner_fence(w, node);
  }

  // ```python ... ``` inside the `code` string: the fence lines are blanked (line breaks kept).
  void strip_inner_fence(const json::Walker& w, const Node& node) {
    std::string& code = out_.code;
    const std::size_t first = code.find_first_not_of(" \t\r\n");
    if (code.compare(first, 3, "```") != 0) return;
    const std::size_t eol = std::min(code.find('\n', first), code.size());
    const std::string info = code.substr(first + 3, eol - first - 3);
    std::fill(code.begin() + static_cast<std::ptrdiff_t>(first),
              code.begin() + static_cast<std::ptrdiff_t>(eol), ' ');
    std::size_t last = code.find_last_not_of(" \t\r\n");
    if (last != std::string::npos && last >= 2 && last > eol &&
        code.compare(last - 2, 3, "```") == 0) {
      std::fill(code.begin() + static_cast<std::ptrdiff_t>(last - 2),
                code.begin() + static_cast<std::ptrdiff_t>(last + 1), ' ');
    }
    // Blanked characters are ASCII spaces over ASCII backticks: columns do not move.
    add(rules::wrapper_removed, w.at(node),
        "the code in `code` was wrapped in a markdown code fence (```" + info +
            "), which was removed",
        "put the bare Python code in `code`, without a ``` fence");
  }

  void read_selection(const json::Walker& w, const Node& root,
                      const std::optional<Node>& conditions, const std::optional<Node>& actions) {
    ApiSelection selection;
    std::vector<ApiFunction> library;
    if (domain_ != nullptr) library = api_functions(*domain_);
    std::set<std::string> seen;
    const auto read_list = [&](const std::optional<Node>& list, ApiKind kind,
                               std::vector<SelectedApi>& into) {
      const char* const key = kind == ApiKind::condition ? "conditions" : "actions";
      if (!list) {
        add(rules::missing_key, w.at(root),
            std::string("missing key `") + key + "` in the API selection (it has `" +
                (kind == ApiKind::condition ? "actions" : "conditions") + "`)",
            "give both lists, e.g. {\"conditions\": [\"is_holding\"], \"actions\": []}");
        return;
      }
      if (!list->value->is_array()) {
        wrong_type(w, *list, "an array of API names");
        return;
      }
      w.for_each_child(*list, [&](const Node& entry) {
        if (!entry.value->is_string()) {
          add(rules::wrong_type, w.at(entry),
              std::string("each entry of `") + key + "` must be a string (an API name), got " +
                  std::string(json::type_name(*entry.value)),
              kAnswerFormat);
          return;
        }
        SelectedApi api{entry.value->get<std::string>(), w.at(entry)};
        if (!resolve(api, kind, key, library)) return;
        if (!seen.insert(std::string(key) + ":" + api.name).second) {
          add(rules::api_selected_twice, api.where,
              "`" + api.name + "` is listed twice in `" + key + "`", "list each API once");
          return;
        }
        into.push_back(std::move(api));
      });
    };
    read_list(conditions, ApiKind::condition, selection.conditions);
    read_list(actions, ApiKind::action, selection.actions);
    out_.selection = std::move(selection);
  }

  // Finds the selected name in the library (as the domain writes it, or as its Python
  // identifier) and checks its kind. False, with a finding, when it cannot be selected.
  bool resolve(SelectedApi& api, ApiKind kind, const char* key,
               const std::vector<ApiFunction>& library) {
    if (domain_ == nullptr) return true;
    // A PDDL action and predicate may share a name: the list's kind is preferred.
    const ApiFunction* found = nullptr;
    for (int pass = 0; pass < 4 && found == nullptr; ++pass) {
      for (const auto& f : library) {
        const bool same_name =
            pass < 2 ? f.name == api.name : python_identifier(f.name) == api.name;
        if (same_name && (pass % 2 == 1 || f.kind == kind)) {
          found = &f;
          break;
        }
      }
    }
    if (found == nullptr) {
      std::vector<std::string> names;
      for (const auto& f : library)
        if (f.kind == kind) names.push_back(python_identifier(f.name));
      std::string suggestion = did_you_mean(api.name, names);
      if (suggestion.empty()) {
        for (const auto& f : library)
          names.push_back(python_identifier(f.name));
        suggestion = did_you_mean(api.name, names);
      }
      add(rules::unknown_selected_api, api.where,
          "`" + api.name + "` is not an API of domain `" + domain_->name + "`" + suggestion,
          std::string("choose ") + key + " from the API library, named exactly as it lists them");
      return false;
    }
    if (found->kind != kind) {
      const std::string shown = python_identifier(found->name);
      if (found->kind == ApiKind::query) {
        add(rules::selected_api_wrong_kind, api.where,
            "`" + shown + "` is a query, not " +
                (kind == ApiKind::condition ? "a condition check" : "an action execution"),
            "queries are not selected: leave them out of `conditions` and `actions`");
      } else {
        const bool is_action = found->kind == ApiKind::action;
        add(rules::selected_api_wrong_kind, api.where,
            "`" + shown + "` is " + (is_action ? "an action execution" : "a condition check") +
                ", not " + (is_action ? "a condition check" : "an action execution"),
            std::string("list it under `") + (is_action ? "actions" : "conditions") + "`");
      }
      return false;
    }
    api.name = found->name;
    return true;
  }

  std::string_view raw_;
  std::string text_;                             // raw_ with everything outside the JSON blanked
  std::function<SourceLocation(int, int)> map_;  // for ExtractedCode::map_to_file
  const domain::Domain* domain_;
  ExtractedCode out_;
};

}  // namespace

ExtractedCode extract_code(std::string_view text, const std::string& file_name,
                           const domain::Domain* domain) {
  if (ends_with_py(file_name)) {
    ExtractedCode out;
    out.file = file_name;
    out.code = std::string(text);
    out.code_start = SourceLocation{file_name, 1, 1};
    return out;
  }
  ResponseReader reader(text, file_name, domain);
  ExtractedCode out = reader.read();
  out.map_ = reader.code_map();
  return out;
}

bool is_selection_task_finding(const Diagnostic& finding) {
  return finding.rule_id == rules::selection_cannot_reach_goal.code;
}

Diagnostic selection_cannot_reach_goal(const ApiSelection& selection, const std::string& file,
                                       const std::vector<std::string>& missing) {
  SourceLocation where{file, 1, 1};
  if (!selection.actions.empty()) where = selection.actions.front().where;
  std::vector<std::string> names;
  for (const std::string& action : missing)
    names.push_back(fmt::format("`{}`", python_identifier(action)));
  return rules::selection_cannot_reach_goal.finding(
      where,
      fmt::format("with only the selected actions the task's goal cannot be reached; a plan "
                  "also needs {}",
                  fmt::join(names, ", ")),
      fmt::format("add {} to `actions`", fmt::join(names, ", ")));
}

}  // namespace btcheck::codebt
