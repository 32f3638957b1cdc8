// A row's input_hash: what its record depends on (the row, where it is, the options that change
// records, every file it reads), hashed, so that --resume keeps a record only while all of that
// is as it was. Each distinct file is read once per run, however many rows name it.
#include <algorithm>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "btcheck/codebt/lint.hpp"
#include "btcheck/diagnostics/files.hpp"
#include "btcheck/domain/bddl.hpp"
#include "btcheck/domain/json.hpp"
#include "btcheck/score/score.hpp"
#include "score/input_hash.hpp"

namespace btcheck::score {
namespace {

namespace fs = std::filesystem;

// Changed whenever what goes into the hash changes, or what a record holds (2: `quality`), so
// that records keyed or made the old way are scored again rather than matched by accident.
constexpr std::string_view kRecipe = "btcheck score input_hash 2";

// What a file's content means for the hash: a plain file, or one that names further files.
enum class FileRole : uint8_t { plain, session, task };

// One file as the hash sees it: a digest of its content (or of why it cannot be read) and the
// files it names in turn.
struct FileFacts {
  std::string digest;
  std::vector<std::string> names;  // a session's rounds; a task overlay's BDDL activity
  std::string session_domain;      // the domain a session names ("" when none)
};

void add_session_names(const std::string& path, FileFacts& facts) {
  try {
    codebt::Session session = codebt::load_session(path);
    facts.names = std::move(session.rounds);
    facts.session_domain = std::move(session.domain);
  } catch (const InputError&) {
    // The row's record is then this session's error; the session's own digest covers it.
  }
}

void add_overlay_names(const std::string& text, const std::string& path, FileFacts& facts) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') return;  // not a JSON task
  try {
    if (const auto overlay = domain::parse_bddl_overlay_json(text, path))
      facts.names.push_back(fs::path(overlay->bddl_path).lexically_normal().string());
  } catch (const InputError&) {
    // As for a session: the task's digest covers what its error says.
  }
}

FileFacts read_facts(const std::string& path, FileRole role) {
  FileFacts facts;
  std::error_code ec;
  // Only regular files are read: the scorer refuses anything else, and reading a pipe here
  // would take the bytes it is waiting for.
  if (!fs::is_regular_file(path, ec)) {
    facts.digest = fs::exists(path, ec) ? "(not a regular file)" : "(no such file)";
    return facts;
  }
  std::string text;
  try {
    text = read_input_file(path);
  } catch (const InputError& e) {
    facts.digest = "(unreadable) " + e.message();
    return facts;
  }
  facts.digest = InputHash().add(text).hex();
  if (role == FileRole::session) add_session_names(path, facts);
  if (role == FileRole::task) add_overlay_names(text, path, facts);
  return facts;
}

class FileDigests {
 public:
  const FileFacts& facts(const std::string& path, FileRole role) {
    const auto [it, inserted] = cache_.try_emplace({path, role});
    if (inserted) it->second = read_facts(path, role);
    return it->second;
  }

 private:
  std::map<std::pair<std::string, FileRole>, FileFacts> cache_;
};

// Hashes the files of one row and lists them in `files`.
class RowFiles {
 public:
  RowFiles(FileDigests& digests, InputHash& hash, std::vector<std::string>& files)
      : digests_(digests), hash_(hash), files_(files) {}

  const FileFacts& add(std::string_view label, const std::string& path, FileRole role) {
    const FileFacts& facts = digests_.facts(path, role);
    hash_.add(label).add(path).add(facts.digest);
    files_.push_back(path);
    return facts;
  }

 private:
  FileDigests& digests_;
  InputHash& hash_;
  std::vector<std::string>& files_;
};

bool names_a_file(SourceKind kind) {
  return kind == SourceKind::tree || kind == SourceKind::code || kind == SourceKind::response;
}

void add_row_files(const Row& row, RowFiles& files) {
  if (names_a_file(row.source_kind)) files.add("source", row.source, FileRole::plain);
  std::string domain = row.domain;
  if (!row.session.empty()) {
    const FileFacts& session = files.add("session", row.session, FileRole::session);
    for (const std::string& round : session.names)
      files.add("round", round, FileRole::plain);
    if (domain.empty()) domain = session.session_domain;
  }
  if (!domain.empty()) files.add("domain", domain, FileRole::plain);
  const FileFacts& task = files.add("task", row.task, FileRole::task);
  for (const std::string& activity : task.names)
    files.add("activity", activity, FileRole::plain);
}

}  // namespace

std::vector<std::string> hash_inputs(Dataset& dataset, const ScoreOptions& options) {
  FileDigests digests;
  std::vector<std::string> files{dataset.file};
  for (DatasetRow& entry : dataset.rows) {
    InputHash hash;
    hash.add(kRecipe)
        .add_number(static_cast<std::uint64_t>(options.max_ticks))
        .add_number(options.max_states)
        .add_number(options.lint_trees ? 1 : 0)
        .add_number(options.single_initial_state ? 1 : 0);
    hash.add(dataset.file).add(to_string(entry.row.where)).add_number(entry.text_hash);
    hash.add(entry.error.value_or(""));
    if (!entry.error) {
      RowFiles row_files(digests, hash, files);
      add_row_files(entry.row, row_files);
    }
    entry.input_hash = hash.hex();
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

}  // namespace btcheck::score
