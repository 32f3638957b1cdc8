// Where a run's records go and how an earlier output is taken up again: reading it back
// (--resume), deciding which of its records still hold, and the record stream, which never
// writes the output file in place (docs/score.md, "Output files and resume").
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "btcheck/diagnostics/files.hpp"
#include "btcheck/score/score.hpp"
#include "json/located_json.hpp"

namespace btcheck::score {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

bool is_record(const Json& record) {
  return record.is_object() && record.contains("id") && record["id"].is_string() &&
         record.contains("verdict") && record["verdict"].is_string() &&
         row_verdict_from_string(record["verdict"].get<std::string>()) &&
         (!record.contains("meta") || record["meta"].is_object()) &&
         (!record.contains("match") || record["match"].is_null() || record["match"].is_boolean());
}

// The input_hash of an earlier record; "" for one written before records had it.
std::string input_hash_of(const Json& record) {
  const auto hash = record.find("input_hash");
  return hash != record.end() && hash->is_string() ? hash->get<std::string>() : std::string();
}

std::string joined_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines)
    text += line + '\n';
  return text;
}

}  // namespace

PriorOutput read_prior_output(const std::string& path) {
  PriorOutput prior;
  std::error_code ec;
  if (!fs::exists(path, ec)) return prior;
  InputFileOptions options;
  options.what = "an output file";
  options.max_bytes = kMaxDatasetBytes;  // records hold what the rows held, and more
  const std::string text = read_input_file(path, options);
  std::size_t begin = 0;
  int line_number = 0;
  for (std::size_t end = text.find('\n'); end != std::string::npos;
       begin = end + 1, end = text.find('\n', begin)) {
    ++line_number;
    const std::string line = text.substr(begin, end - begin);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    json::ParsedJson parsed;
    try {
      parsed = json::parse_located_json(line, path);
    } catch (const InputError& e) {  // the line is parsed alone: its errors are on its line 1
      throw InputError({path, line_number, e.where().column},
                       e.message() + "; refusing to resume into this file", e.help());
    }
    if (!is_record(parsed.root))
      throw InputError({path, line_number, 1},
                       "not a `btcheck score` record (an object with `id` and `verdict`); "
                       "refusing to resume into this file",
                       "give --output a new file, or leave out --resume to overwrite it");
    prior.records.push_back(std::move(parsed.root));
  }
  prior.complete_bytes = begin;
  return prior;
}

ResumePlan plan_resume(const Dataset& dataset, std::vector<Json> records) {
  ResumePlan plan;
  plan.kept.resize(dataset.rows.size());
  std::map<std::pair<std::string, std::string>, std::size_t> row_of;  // (id, input_hash) → row
  std::set<std::string> ids;
  for (std::size_t i = 0; i < dataset.rows.size(); ++i) {
    const DatasetRow& entry = dataset.rows[i];
    row_of.emplace(std::pair{entry.row.id, entry.input_hash}, i);
    ids.insert(entry.row.id);
  }
  std::set<std::string> stale;  // ids of the dataset whose earlier record no longer holds
  for (Json& record : records) {
    if (!is_record(record)) continue;  // read_prior_output lets none through; others may
    const std::string id = record["id"].get<std::string>();
    const std::string hash = input_hash_of(record);
    const auto row = hash.empty() ? row_of.end() : row_of.find({id, hash});
    if (row != row_of.end() && !plan.kept[row->second]) {
      plan.kept[row->second] = std::move(record);
    } else if (ids.contains(id)) {
      stale.insert(id);
    } else {
      plan.dropped.push_back(id);
    }
  }
  for (std::size_t i = 0; i < dataset.rows.size(); ++i) {
    const std::string& id = dataset.rows[i].row.id;
    if (!plan.kept[i] && stale.erase(id) > 0) plan.changed.push_back(id);
  }
  return plan;
}

// ------------------------------------------------------------------------------------------
// RecordOutput

RecordOutput::RecordOutput(std::string path) : path_(std::move(path)) {
  if (path_.empty()) return;
  if (path_ == "-") {
    kind_ = Kind::standard_output;
    return;
  }
  std::error_code ec;
  const fs::file_status status = fs::status(path_, ec);
  // Checked now, not when the run is done: a run must not be wasted on an output it cannot
  // write.
  if (fs::is_directory(status))
    throw InputError({path_, 0, 0}, fmt::format("cannot write `{}`: it is a directory", path_));
  // A device or a pipe cannot be replaced by a rename; it is written straight through.
  kind_ = fs::exists(status) && !fs::is_regular_file(status) ? Kind::stream : Kind::file;
}

RecordOutput::~RecordOutput() {
  if (partial_fd_ >= 0) ::close(partial_fd_);
}

std::string RecordOutput::partial_path_of(const std::string& path) {
  return path + ".partial";
}

std::vector<std::string> RecordOutput::written_files() const {
  if (kind_ == Kind::file) return {path_, partial_path_of(path_)};
  if (kind_ == Kind::stream) return {path_};
  return {};
}

std::string RecordOutput::resume_source() const {
  std::error_code ec;
  const std::string partial = partial_path_of(path_);
  return fs::exists(partial, ec) ? partial : path_;
}

void RecordOutput::start(const std::vector<std::string>& kept) {
  switch (kind_) {
    case Kind::none:
      return;
    case Kind::standard_output:
      write_stdout(joined_lines(kept));
      finish_stdout();
      return;
    case Kind::stream:
      stream_ = std::make_unique<AtomicOutputFile>(path_);
      stream_->write(joined_lines(kept));
      stream_->flush();
      return;
    case Kind::file:
      break;
  }
  const std::string partial = partial_path_of(path_);
  // Replaced whole, not truncated: killed while this is written, the earlier partial file
  // (and every record in it) is still there.
  write_output_file(partial, joined_lines(kept), {}, "--output");
  partial_fd_ = ::open(partial.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOCTTY);
  if (partial_fd_ < 0)
    throw InputError({partial, 0, 0},
                     fmt::format("cannot write `{}`: {}", partial, std::strerror(errno)));
}

void RecordOutput::write_partial(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t wrote = ::write(partial_fd_, bytes.data(), bytes.size());
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      const std::string partial = partial_path_of(path_);
      throw InputError({partial, 0, 0}, fmt::format("cannot write `{}`: {}", partial,
                                                    std::strerror(wrote < 0 ? errno : EIO)));
    }
    bytes.remove_prefix(static_cast<std::size_t>(wrote));
  }
}

void RecordOutput::append(const std::string& line) {
  // Each record reaches the kernel before the next row's: a killed run loses no finished row.
  switch (kind_) {
    case Kind::none:
      return;
    case Kind::standard_output:
      write_stdout(line + '\n');
      finish_stdout();
      return;
    case Kind::stream:
      stream_->write(line + '\n');
      stream_->flush();
      return;
    case Kind::file:
      write_partial(line + '\n');
      return;
  }
}

void RecordOutput::finish(const std::vector<std::string>& lines) {
  switch (kind_) {
    case Kind::none:
      return;
    case Kind::standard_output:
      finish_stdout();
      return;
    case Kind::stream:
      stream_->commit();
      return;
    case Kind::file:
      break;
  }
  AtomicOutputFile out(path_);
  for (const std::string& line : lines) {
    out.write(line);
    out.write("\n");
  }
  out.commit();
  ::close(partial_fd_);
  partial_fd_ = -1;
  // Left behind (the folder refused it), the partial file only holds the records just
  // written, so a later --resume from it comes to the same output.
  std::error_code ec;
  fs::remove(partial_path_of(path_), ec);
}

}  // namespace btcheck::score
