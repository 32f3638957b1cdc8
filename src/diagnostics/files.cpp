#include "btcheck/diagnostics/files.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace btcheck {

namespace fs = std::filesystem;

namespace {

std::string ticked(std::string_view s) {
  return "`" + std::string(s) + "`";
}

std::string error_text(int error) {
  return std::strerror(error);
}

// Closes a descriptor on every path out of a function.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string size_text(std::size_t bytes) {
  if (bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::string duration_text(int ms) {
  if (ms % 1000 == 0) return std::to_string(ms / 1000) + " s";
  return std::to_string(ms) + " ms";
}

// Waits until `fd` (a pipe or device, opened non-blocking) has data or its writer is gone;
// false when it stayed silent for the whole timeout.
bool wait_readable(int fd, int timeout_ms) {
  pollfd one{fd, POLLIN, 0};
  for (;;) {
    const int ready = ::poll(&one, 1, timeout_ms);
    if (ready > 0) return true;
    if (ready == 0) return false;
    if (errno != EINTR) return true;  // let read() report the error
  }
}

}  // namespace

std::string read_input_file(const std::string& path, const InputFileOptions& options) {
  const SourceLocation where =
      options.blame.file.empty() ? SourceLocation{path, 0, 0} : options.blame;
  const auto fail = [&](const std::string& message) { throw InputError(where, message); };
  const std::string shown = options.display.empty() ? path : std::string(options.display);
  // Non-blocking, so that opening a FIFO nobody writes to does not wait forever.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  if (fd.get() < 0) {
    fail("cannot open " + ticked(shown) + ": " + error_text(errno));
  }
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0)
    fail("cannot read " + ticked(shown) + ": " + error_text(errno));
  if (S_ISDIR(status.st_mode))
    fail(ticked(shown) + " is a directory, not " + std::string(options.what));
  const bool regular = S_ISREG(status.st_mode);
  if (regular) {
    // Blocking reads for regular files (O_NONBLOCK has no effect on them, but be explicit).
    const int flags = ::fcntl(fd.get(), F_GETFL);
    if (flags >= 0) ::fcntl(fd.get(), F_SETFL, flags & ~O_NONBLOCK);
  }
  std::string text;
  std::vector<char> chunk(std::size_t{1} << 16);
  for (;;) {
    // A pipe or device is polled before every read: a FIFO whose writer has not connected yet
    // reads as "end of file" without it, and one that never writes would block for ever.
    if (!regular && !wait_readable(fd.get(), options.idle_timeout_ms))
      fail(ticked(shown) + " gave no data for " + duration_text(options.idle_timeout_ms) +
           "; btcheck does not wait for pipes or devices that fall silent");
    const std::size_t room = options.max_bytes + 1 - text.size();
    const ssize_t got = ::read(fd.get(), chunk.data(), std::min(chunk.size(), room));
    if (got > 0) {
      text.append(chunk.data(), static_cast<std::size_t>(got));
      if (text.size() > options.max_bytes) {
        if (regular)
          fail(ticked(shown) + " is larger than " + size_text(options.max_bytes) +
               ", the input size limit");
        fail(ticked(shown) + " does not end: more than " + size_text(options.max_bytes) +
             " read from a pipe or device, the input size limit");
      }
      continue;
    }
    if (got == 0) break;
    if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
    fail("cannot read " + ticked(shown) + ": " + error_text(errno));
  }
  return text;
}

std::optional<FileIdentity> identity_of(const std::string& path) {
  struct stat status {};
  if (path.empty() || ::stat(path.c_str(), &status) != 0) return std::nullopt;
  return FileIdentity{static_cast<std::uint64_t>(status.st_dev),
                      static_cast<std::uint64_t>(status.st_ino)};
}

void refuse_output_over_input(const std::string& output, const std::vector<std::string>& inputs,
                              std::string_view option) {
  const auto out = identity_of(output);
  if (!out) return;
  struct stat status {};
  // Devices and pipes (/dev/null, /dev/stdout into a pipe) are never "the same file as an input"
  // in the sense that matters: writing to them destroys nothing.
  if (::stat(output.c_str(), &status) == 0 && !S_ISREG(status.st_mode)) return;
  for (const std::string& input : inputs) {
    if (identity_of(input) != out) continue;
    const std::string what =
        input == output ? "it is an input of this run"
                        : "it is the same file as " + ticked(input) + ", an input of this run";
    throw InputError(
        {output, 0, 0},
        std::string(option) + " " + ticked(output) + " would overwrite an input: " + what,
        "write the output to a new file");
  }
}

// ------------------------------------------------------------------------------------------------
// AtomicOutputFile

namespace {

// A name in `folder` for the temporary file, unlikely to exist (open's O_EXCL makes sure).
std::string temporary_name(const fs::path& folder, const fs::path& target, unsigned attempt) {
  const auto stamp =
      static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
  return (folder / ("." + target.filename().string() + ".btcheck-" + std::to_string(::getpid()) +
                    "-" + std::to_string(stamp % 1000000007ULL) + "-" + std::to_string(attempt)))
      .string();
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)) {
  const auto fail = [&](const std::string& message) { throw InputError({path_, 0, 0}, message); };
  if (path_.empty()) fail("an empty output path");
  target_ = path_;
  struct stat status {};
  // Replace the file a link names (existing or not), never the link itself. Links are followed
  // one by one, since weakly_canonical stops at a link whose target does not exist yet.
  for (int hops = 0; ::lstat(target_.c_str(), &status) == 0 && S_ISLNK(status.st_mode); ++hops) {
    std::error_code ec;
    const fs::path next = fs::read_symlink(target_, ec);
    if (ec || hops == 40) fail("cannot write " + ticked(path_) + ": too many symbolic links");
    target_ = (next.is_absolute() ? next : fs::path(target_).parent_path() / next).string();
  }
  const bool exists = ::stat(target_.c_str(), &status) == 0;
  if (exists && S_ISDIR(status.st_mode))
    fail("cannot write " + ticked(path_) + ": it is a directory");
  if (exists && !S_ISREG(status.st_mode)) {  // a device or a pipe: write straight into it
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (fd_ < 0) fail("cannot open " + ticked(path_) + " for writing: " + error_text(errno));
    return;
  }
  fs::path folder = fs::path(target_).parent_path();
  if (folder.empty()) folder = ".";
  // Created with 0666: the kernel applies the umask, as for any new file (no umask() call,
  // which would change it for the whole process).
  for (unsigned attempt = 0; fd_ < 0; ++attempt) {
    temporary_ = temporary_name(folder, target_, attempt);
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY, 0666);
    if (fd_ >= 0) break;
    if (errno != EEXIST || attempt > 100) {
      const int error = errno;
      temporary_.clear();
      fail("cannot write " + ticked(path_) + ": cannot create a file in " +
           ticked(folder.string()) + ": " + error_text(error));
    }
  }
  // A replaced file keeps its permissions.
  if (exists) ::fchmod(fd_, status.st_mode & 07777);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
}

void AtomicOutputFile::write(std::string_view bytes) {
  buffer_.append(bytes);
  if (buffer_.size() >= (std::size_t{1} << 16)) flush();
}

void AtomicOutputFile::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t wrote = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (wrote < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      buffer_.clear();
      throw InputError({path_, 0, 0}, "cannot write " + ticked(path_) + ": " + error_text(error));
    }
    done += static_cast<std::size_t>(wrote);
  }
  buffer_.clear();
}

void AtomicOutputFile::commit() {
  if (committed_) return;
  flush();
  const auto fail = [&](const std::string& what, int error) {
    throw InputError({path_, 0, 0},
                     "cannot write " + ticked(path_) + ": " + what + error_text(error));
  };
  if (!temporary_.empty() && ::fsync(fd_) != 0) fail("", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("", errno);
  if (!temporary_.empty() && ::rename(temporary_.c_str(), target_.c_str()) != 0)
    fail("cannot rename the finished file into place: ", errno);
  committed_ = true;
}

void write_output_file(const std::string& path, std::string_view content,
                       const std::vector<std::string>& inputs, std::string_view option) {
  refuse_output_over_input(path, inputs, option);
  AtomicOutputFile out(path);
  out.write(content);
  out.commit();
}

// ------------------------------------------------------------------------------------------------
// Standard output

void write_stdout(std::string_view bytes) {
  std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void finish_stdout() {
  errno = 0;
  std::cout.flush();
  int error = std::cout ? 0 : (errno != 0 ? errno : EIO);
  if (error == 0 && std::fflush(stdout) != 0) error = errno != 0 ? errno : EIO;
  if (error == 0 && std::ferror(stdout) != 0) error = EIO;
  if (error == 0) return;
  std::cout.clear();
  throw InputError({"<stdout>", 0, 0}, "cannot write the output: " + error_text(error));
}

}  // namespace btcheck
