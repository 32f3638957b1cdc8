// Reading a dataset: JSONL (one row per line) or a JSON manifest (an array of rows), each row
// strictly checked against the row format of docs/score.md. A row's problem is kept with the
// row (it becomes an `error` record); only a file that is not a dataset at all throws.
#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "btcheck/diagnostics/files.hpp"
#include "btcheck/score/score.hpp"
#include "json/located_json.hpp"
#include "score/input_hash.hpp"

namespace btcheck::score {
namespace {

namespace fs = std::filesystem;
using json::Node;
using json::Walker;

constexpr int kMaxTicks = 100000000;  // as `btcheck simulate --max-ticks`

constexpr std::array<std::string_view, 6> kSourceKeys{"tree",     "code",      "response",
                                                      "tree_xml", "code_text", "response_text"};

SourceKind source_kind_of(std::string_view key) {
  if (key == "tree") return SourceKind::tree;
  if (key == "tree_xml") return SourceKind::tree_xml;
  if (key == "code") return SourceKind::code;
  if (key == "code_text") return SourceKind::code_text;
  if (key == "response") return SourceKind::response;
  return SourceKind::response_text;
}

bool is_inline(SourceKind kind) {
  return kind == SourceKind::tree_xml || kind == SourceKind::code_text ||
         kind == SourceKind::response_text;
}

bool is_code(SourceKind kind) {
  return kind != SourceKind::tree && kind != SourceKind::tree_xml;
}

std::vector<std::string> verdict_names() {
  std::vector<std::string> names;
  for (RowVerdict v : all_row_verdicts())
    names.emplace_back(to_string(v));
  return names;
}

// Reads one row. `line_offset` is added to every line (JSONL rows are parsed line by line).
class RowReader {
 public:
  RowReader(const Walker& walker, const fs::path& base, const std::string& dataset_file,
            int line_offset)
      : walker_(walker), base_(base), dataset_file_(dataset_file), line_offset_(line_offset) {}

  // Locations are the walker's (a JSONL line is parsed alone, so on its line 1) until shift()
  // moves them to the dataset file's line.
  SourceLocation shift(SourceLocation where) const {
    if (where.known()) where.line += line_offset_;
    return where;
  }

  // Fills `row` (whose id and where are set) from the object at `node`; throws InputError.
  void read(const Node& node, Row& row, bool id_required) const {
    const Walker::Object obj = walker_.object(
        node, "a row",
        {"id", "tree", "tree_xml", "code", "code_text", "response", "response_text", "session",
         "domain", "task", "vary", "oneof", "max_ticks", "expected", "why", "meta"});
    if (const auto id = obj.get("id")) {
      if (walker_.string(*id).empty()) walker_.fail(*id, "`id` must not be empty");
    } else if (id_required) {
      walker_.fail(node, "missing required key `id` in a row",
                   "every row of a manifest has a unique string `id`");
    }
    read_source(obj, row);
    if (const auto session = obj.get("session")) {
      if (!is_code(row.source_kind))
        walker_.fail(*session,
                     "`session` applies to Code-BT rows (`code`, `code_text`, `response`, "
                     "`response_text`), not to a tree");
      row.session = path_of(*session);
    }
    if (const auto domain = obj.get("domain")) row.domain = path_of(*domain);
    if (row.domain.empty() && row.session.empty())
      walker_.fail(node, "missing required key `domain` in a row",
                   "give the domain file (a Code-BT row may take it from its `session`)");
    row.task = path_of(walker_.require(obj, "task", "a row"));
    for (const Node& atom : walker_.optional_array(obj, "vary"))
      row.vary.push_back(domain::parse_ground_atom(walker_.entry_string(atom), text_start(atom)));
    for (const Node& group : walker_.optional_array(obj, "oneof"))
      row.oneof.push_back(
          domain::parse_ground_atom_list(walker_.entry_string(group), text_start(group)));
    if (obj.get("max_ticks")) {
      const int ticks = walker_.optional_count(obj, "max_ticks", 0);
      if (ticks < 1 || ticks > kMaxTicks)
        walker_.fail(*obj.get("max_ticks"),
                     fmt::format("`max_ticks` must be from 1 to {}", kMaxTicks));
      row.max_ticks = ticks;
    }
    if (const auto expected = obj.get("expected")) row.expected = read_expected(*expected);
    row.why = walker_.optional_string(obj, "why");
    if (const auto meta = obj.get("meta")) read_meta(*meta, row);
  }

 private:
  std::string path_of(const Node& node) const {
    const std::string path = walker_.string(node);
    if (path.empty()) walker_.fail(node, "`" + node.label + "` must not be empty");
    return (base_ / path).lexically_normal().string();
  }

  // Where an atom string's text starts (after its quote), for the atom parser's locations.
  SourceLocation text_start(const Node& node) const {
    SourceLocation where = walker_.at(node);
    ++where.column;
    return where;
  }

  void read_source(const Walker::Object& obj, Row& row) const {
    std::optional<Node> source;
    for (std::string_view key : kSourceKeys) {
      const auto member = obj.get(key);
      if (!member) continue;
      if (source)
        throw InputError(walker_.key_of(*member),
                         fmt::format("a row has one tree source; this one has both `{}` and `{}`",
                                     source->label, member->label));
      source = member;
    }
    if (!source)
      walker_.fail(obj.self(),
                   "a row needs one tree source: `tree`, `tree_xml`, `code`, `code_text`, "
                   "`response` or `response_text`");
    row.source_kind = source_kind_of(source->label);
    if (is_inline(row.source_kind)) {
      row.source = walker_.string(*source);
      if (row.source.empty()) walker_.fail(*source, "`" + source->label + "` must not be empty");
      // Findings in inline text name the dataset row; the extension tells the Code-BT linter
      // raw Python (.py) from a response (.json).
      const char* extension = row.source_kind == SourceKind::tree_xml    ? ".xml"
                              : row.source_kind == SourceKind::code_text ? ".py"
                                                                         : ".json";
      row.source_name = fmt::format("{}[{}]{}", dataset_file_, row.id, extension);
      return;
    }
    row.source = path_of(*source);
    row.source_name = row.source;
    if (row.source_kind == SourceKind::code && fs::path(row.source).extension() != ".py")
      walker_.fail(*source, "`code` names a Python file (.py)",
                   "for an LLM response (JSON holding the code) use `response`");
  }

  std::string verdict_of(const Node& node) const {
    const std::string name = walker_.string(node);
    if (!row_verdict_from_string(name))
      walker_.fail(node, "unknown verdict `" + name + "`" + did_you_mean(name, verdict_names()),
                   "verdicts: good, bad_logic, unreachable, stuck, lint_error, error");
    return name;
  }

  Expected read_expected(const Node& node) const {
    Expected expected;
    if (node.value->is_string()) {
      expected.verdict = *row_verdict_from_string(verdict_of(node));
      return expected;
    }
    if (!node.value->is_object())
      walker_.fail(node, "`expected` must be a verdict string or an object {\"verdict\": ...}");
    const Walker::Object obj =
        walker_.object(node, "`expected`", {"verdict", "counts", "reason_contains"});
    expected.verdict =
        *row_verdict_from_string(verdict_of(walker_.require(obj, "verdict", "`expected`")));
    const bool simulated =
        expected.verdict != RowVerdict::error && expected.verdict != RowVerdict::lint_error;
    if (const auto counts = obj.get("counts")) {
      if (!simulated)
        walker_.fail(*counts, fmt::format("`counts` do not apply to an expected `{}` (the row "
                                          "is not simulated)",
                                          to_string(expected.verdict)));
      const Walker::Object c =
          walker_.object(*counts, "`counts`", {"good", "bad_logic", "unreachable", "stuck"});
      std::array<uint64_t, sim::kVerdictCount> values{};
      for (sim::Verdict v : sim_verdicts_in_report_order()) {
        const std::string_view name = sim::to_string(v);
        walker_.require(c, name, "`counts`");
        values[static_cast<std::size_t>(v)] =
            static_cast<uint64_t>(walker_.optional_count(c, name, 0));
      }
      expected.counts = values;
    }
    if (const auto reason = obj.get("reason_contains")) {
      if (!simulated)
        walker_.fail(*reason, fmt::format("`reason_contains` does not apply to an expected `{}`",
                                          to_string(expected.verdict)));
      expected.reason_contains = walker_.string(*reason);
    }
    return expected;
  }

  void read_meta(const Node& node, Row& row) const {
    if (!node.value->is_object())
      walker_.fail(
          node, "`meta` must be a JSON object, got " + std::string(json::type_name(*node.value)));
    walker_.for_each_child(node, [&](const Node& member) {
      const json::Json& value = *member.value;
      if (!value.is_string() && !value.is_number() && !value.is_boolean())
        walker_.fail(member, fmt::format("`meta` values are strings, numbers or booleans; `{}` "
                                         "is {}",
                                         member.label, json::type_name(value)));
      row.meta[member.label] = value;
    });
  }

  const Walker& walker_;
  const fs::path& base_;
  const std::string& dataset_file_;
  int line_offset_;
};

// The id as written, when the row is an object with a string id (kept for error rows).
std::optional<std::string> written_id(const json::Json& value) {
  if (!value.is_object()) return std::nullopt;
  const auto it = value.find("id");
  if (it == value.end() || !it->is_string() || it->get<std::string>().empty()) return std::nullopt;
  return it->get<std::string>();
}

void read_row(const Walker& walker, const Node& node, const RowReader& reader,
              std::string default_id, bool id_required, DatasetRow& out) {
  out.row.id = written_id(*node.value).value_or(std::move(default_id));
  out.row.where = reader.shift(walker.at(node));
  try {
    reader.read(node, out.row, id_required);
  } catch (const InputError& e) {
    out.error = error_text(InputError(reader.shift(e.where()), e.message(), e.help()));
    return;
  }
  for (domain::GroundAtom& atom : out.row.vary)
    atom.where = reader.shift(atom.where);
  for (auto& group : out.row.oneof)
    for (domain::GroundAtom& atom : group)
      atom.where = reader.shift(atom.where);
}

void mark_duplicate_ids(Dataset& dataset) {
  std::map<std::string, SourceLocation> first;
  for (DatasetRow& entry : dataset.rows) {
    const auto [it, inserted] = first.emplace(entry.row.id, entry.row.where);
    if (inserted || entry.error) continue;
    entry.error = fmt::format("{}: duplicate id `{}` (first at line {})",
                              to_string(entry.row.where), entry.row.id, it->second.line);
  }
}

// One past the `}` closing the object that opens at text[begin], or npos when it does not close.
// Braces inside strings do not count; escapes inside strings are skipped.
std::size_t object_end(std::string_view text, std::size_t begin) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = begin; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}' && --depth == 0) {
      return i + 1;
    }
  }
  return std::string_view::npos;
}

// JSONL whose objects are each spread over several lines (`jq .` output, an editor's
// formatting) would give an error for every line of every object; it gets one message instead.
// Only when the first line is not JSON by itself and the whole text is a sequence of objects.
void refuse_pretty_printed(std::string_view text, const std::string& file) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  const std::size_t first_line_end = std::min(text.find('\n', first), text.size());
  if (json::Json::accept(text.substr(first, first_line_end - first))) return;
  std::size_t objects = 0;
  std::size_t first_end = 0;
  for (std::size_t at = first; at != std::string_view::npos;
       at = text.find_first_not_of(" \t\r\n", at)) {
    if (text[at] != '{') return;
    const std::size_t end = object_end(text, at);
    if (end == std::string_view::npos || !json::Json::accept(text.substr(at, end - at))) return;
    if (objects++ == 0) first_end = end;
    at = end;
  }
  if (first_end <= first_line_end) return;  // the first object is on one line: another error
  const SourceLocation start = location_of_offset(text, first, file);
  const int last_line = location_of_offset(text, first_end - 1, file).line;
  const std::string what =
      objects == 1
          ? "one JSON object spread over"
          : fmt::format("{} JSON objects spread over several lines each, the first over", objects);
  throw InputError(start,
                   fmt::format("`{}` holds {} lines {} to {}, not JSON Lines (one row object "
                               "per line)",
                               file, what, start.line, last_line),
                   "write each row on one line (`jq -c . FILE` does), or make the file a "
                   "manifest: a JSON array of rows");
}

void parse_manifest(const std::string& text, Dataset& dataset, const fs::path& base) {
  Walker walker(text, dataset.file, json::parse_located_json(text, dataset.file));
  const Node root = walker.root();
  if (!root.value->is_array()) walker.fail(root, "a manifest is a JSON array of rows");
  const RowReader reader(walker, base, dataset.file, 0);
  std::size_t index = 0;
  walker.for_each_child(root, [&](const Node& element) {
    ++index;
    DatasetRow& entry = dataset.rows.emplace_back();
    read_row(walker, element, reader, fmt::format("row {}", index), true, entry);
    // The row's JSON rather than its bytes: a manifest row has no text of its own, and the
    // dump is as exact (key order kept; strings were checked as UTF-8 by the parser).
    entry.text_hash =
        InputHash()
            .add(element.value->dump(-1, ' ', false, json::Json::error_handler_t::replace))
            .value();
  });
}

void parse_jsonl(const std::string& text, Dataset& dataset) {
  refuse_pretty_printed(text, dataset.file);
  for (const DatasetLine& line : jsonl_lines(text))
    dataset.rows.push_back(parse_dataset_line(dataset.file, line));
}

}  // namespace

Dataset parse_dataset(const std::string& text, const std::string& file) {
  Dataset dataset;
  dataset.file = file;
  const fs::path base = fs::path(file).parent_path();
  // A UTF-8 byte order mark may start the file (the first line's columns then count it).
  const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  const std::string_view body = bom ? std::string_view(text).substr(3) : std::string_view(text);
  const std::size_t first = body.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    throw InputError({file, 1, 1},
                     fmt::format("`{}` is empty: a dataset has at least one row", file));
  if (body[first] == '[') {
    dataset.format = Dataset::Format::manifest;
    parse_manifest(std::string(body), dataset, base);
  } else if (body[first] == '{') {
    dataset.format = Dataset::Format::jsonl;
    parse_jsonl(std::string(body), dataset);
  } else {
    throw InputError(location_of_offset(body, first, file),
                     "not a dataset: expected JSON Lines (one row object per line) or a JSON "
                     "array of rows",
                     "see docs/score.md for the row format");
  }
  if (dataset.rows.empty()) throw InputError({file, 1, 1}, fmt::format("`{}` holds no rows", file));
  mark_duplicate_ids(dataset);
  return dataset;
}

std::vector<DatasetLine> jsonl_lines(std::string_view text) {
  std::vector<DatasetLine> lines;
  std::size_t begin = 0;
  int line_number = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    ++line_number;
    std::string line(text.substr(begin, end - begin));
    begin = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    lines.push_back({line_number, std::move(line)});
  }
  return lines;
}

DatasetRow parse_dataset_line(const std::string& file, const DatasetLine& line) {
  DatasetRow entry;
  entry.text_hash = InputHash().add(line.text).value();
  const std::string default_id = fmt::format("line {}", line.number);
  const fs::path base = fs::path(file).parent_path();  // paths in the row are relative to it
  try {
    Walker walker(line.text, file, json::parse_located_json(line.text, file));
    const RowReader reader(walker, base, file, line.number - 1);
    read_row(walker, walker.root(), reader, default_id, false, entry);
  } catch (const InputError& e) {  // the line is not JSON
    entry.row.id = default_id;
    entry.row.where = {file, line.number, 1};
    SourceLocation where = e.where();
    where.line = line.number;
    entry.error = error_text(InputError(where, e.message(), e.help()));
  }
  return entry;
}

Dataset load_dataset(const std::string& path) {
  InputFileOptions options;
  options.what = "a dataset";
  options.max_bytes = kMaxDatasetBytes;
  return parse_dataset(read_input_file(path, options), path);
}

}  // namespace btcheck::score
