// Reading inputs and writing outputs, for every module and command: one capped reader (no input,
// however it is spelled — a pipe, /dev/zero, a 100 GB file — can take unbounded time or memory)
// and one atomic writer (an output never replaces an input, and a failed write never leaves a
// half-written file or exit 0). Errors are InputError (exit 2) naming the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck {

// The size cap most inputs share (trees, domains, tasks, code, responses); datasets have their
// own (docs/limits.md lists every limit).
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{64} << 20;

struct InputFileOptions {
  // What the file is, with its article, for messages: "`x` is a directory, not a tree file".
  std::string_view what = "an input file";
  std::size_t max_bytes = kDefaultMaxInputBytes;
  // A pipe, FIFO or device that gives no byte for this long is refused (it may never end).
  int idle_timeout_ms = 30'000;
  // Where an error is reported; unknown: the file itself (`path` with no line).
  SourceLocation blame;
  // How messages name the file (an include's spelling in the tree); empty: `path`.
  std::string_view display;
};

// The whole content of `path`. Reads through one descriptor in chunks, never more than
// max_bytes + 1 bytes whatever stat says (files grow; /proc files report size 0; devices and
// pipes have none), so memory and time are bounded by the cap. Refuses directories, missing
// files, files over the cap, and non-regular files that exceed the cap or fall silent.
std::string read_input_file(const std::string& path, const InputFileOptions& options = {});

// Which file a path names, after symbolic links: two spellings, a link or a hard link of one
// file have the same identity.
struct FileIdentity {
  std::uint64_t device = 0;
  std::uint64_t inode = 0;
  friend bool operator==(const FileIdentity&, const FileIdentity&) = default;
};
std::optional<FileIdentity> identity_of(const std::string& path);

// Refuses (InputError at `path`) writing `output` when it is the same file as any of `inputs`.
// Inputs that do not exist are ignored; so is an output that does not exist yet.
void refuse_output_over_input(const std::string& output, const std::vector<std::string>& inputs,
                              std::string_view option = "--output");

// An output file written atomically: the bytes go to a temporary file in the target's folder,
// which commit() flushes to disk, closes and renames over the target. Until then the target is
// untouched; destroying an uncommitted file removes the temporary. Targets that are not regular
// files (/dev/null, /dev/stdout, a FIFO) are written directly, since renaming over a device
// would replace it. A symbolic link target is followed: the file it names is replaced, not the
// link. Every error (open, write, flush, close, rename) is an InputError naming the file.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;
  ~AtomicOutputFile();

  void write(std::string_view bytes);
  void flush();  // to the kernel (for progress others may read); not a commit
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;       // as given, for messages
  std::string target_;     // after symbolic links
  std::string temporary_;  // empty when writing the target directly
  int fd_ = -1;
  bool committed_ = false;
  std::string buffer_;
};

// Writes `content` to `path` as one AtomicOutputFile, after refuse_output_over_input.
void write_output_file(const std::string& path, std::string_view content,
                       const std::vector<std::string>& inputs,
                       std::string_view option = "--output");

// Writes to standard output and checks that it arrived (a closed pipe or a full disk is an
// error, not exit 0). finish_stdout() flushes and reports a pending error; call it before exit.
void write_stdout(std::string_view bytes);
void finish_stdout();

}  // namespace btcheck
