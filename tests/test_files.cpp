// The capped reader and the atomic writer (btcheck/diagnostics/files.hpp).
#include "btcheck/diagnostics/files.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

namespace btcheck {
namespace {

namespace fs = std::filesystem;

class FilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("btcheck_files_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string put(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.message();
    }
    return "(no error)";
  }

  fs::path dir_;
};

InputFileOptions options_with(std::function<void(InputFileOptions&)> set) {
  InputFileOptions options;
  set(options);
  return options;
}

TEST_F(FilesTest, ReadsARegularFileWhole) {
  const std::string big(200'000, 'x');
  EXPECT_EQ(read_input_file(put("a.txt", big)), big);
  EXPECT_EQ(read_input_file(put("empty.txt", "")), "");
}

TEST_F(FilesTest, RefusesMissingFilesDirectoriesAndOversizedFiles) {
  EXPECT_EQ(message_of([&] { read_input_file((dir_ / "nope").string()); }),
            "cannot open `" + (dir_ / "nope").string() + "`: No such file or directory");
  EXPECT_EQ(message_of([&] {
              read_input_file(dir_.string(),
                              options_with([](InputFileOptions& o) { o.what = "a tree file"; }));
            }),
            "`" + dir_.string() + "` is a directory, not a tree file");
  const std::string path = put("big.txt", std::string(1025, 'x'));
  EXPECT_EQ(message_of([&] {
              read_input_file(path, options_with([](InputFileOptions& o) { o.max_bytes = 1024; }));
            }),
            "`" + path + "` is larger than 1024 bytes, the input size limit");
  EXPECT_EQ(read_input_file(put("exact.txt", std::string(1024, 'y')),
                            options_with([](InputFileOptions& o) { o.max_bytes = 1024; }))
                .size(),
            1024u);
}

TEST_F(FilesTest, EndlessDevicesStopAtTheCap) {
  // /dev/zero's stat says nothing about its size; the cap still holds.
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(message_of([] {
              read_input_file("/dev/zero",
                              options_with([](InputFileOptions& o) { o.max_bytes = 1 << 20; }));
            }),
            "`/dev/zero` does not end: more than 1 MiB read from a pipe or device, the input "
            "size limit");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(FilesTest, ASilentFifoTimesOut) {
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A writer that opens the FIFO and never writes.
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    if (fd >= 0) ::close(fd);
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(message_of([&] {
              read_input_file(fifo,
                              options_with([](InputFileOptions& o) { o.idle_timeout_ms = 300; }));
            }),
            "`" + fifo +
                "` gave no data for 300 ms; btcheck does not wait for pipes or devices "
                "that fall silent");
  writer.join();
}

TEST_F(FilesTest, AFifoWithAWriterIsRead) {
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo) << "(define (domain d))"; });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(read_input_file(fifo), "(define (domain d))");
  writer.join();
}

TEST_F(FilesTest, ErrorsAreBlamedWhereAsked) {
  try {
    read_input_file((dir_ / "nope").string(), options_with([](InputFileOptions& o) {
                      o.blame = {"tree.xml", 3, 5};
                    }));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(to_string(e.where()), "tree.xml:3:5");
  }
}

TEST_F(FilesTest, OutputOverAnInputIsRefusedWhateverTheSpelling) {
  const std::string input = put("tree.xml", "<root/>");
  const std::string other_spelling = (dir_ / "." / "tree.xml").string();
  const std::string link = (dir_ / "link.xml").string();
  const std::string hard = (dir_ / "hard.xml").string();
  fs::create_symlink(input, link);
  fs::create_hard_link(input, hard);
  for (const std::string& out : {input, other_spelling, link, hard}) {
    EXPECT_NE(message_of([&] { write_output_file(out, "x", {input}); }), "(no error)") << out;
    EXPECT_EQ(slurp(input), "<root/>") << out;
  }
  EXPECT_EQ(message_of([&] { write_output_file(input, "x", {input}, "-o"); }),
            "-o `" + input + "` would overwrite an input: it is an input of this run");
  EXPECT_EQ(message_of([&] { write_output_file(hard, "x", {input}); }),
            "--output `" + hard + "` would overwrite an input: it is the same file as `" + input +
                "`, an input of this run");
  // A new file, and a device, are fine.
  write_output_file((dir_ / "new.xml").string(), "new", {input});
  EXPECT_EQ(slurp((dir_ / "new.xml").string()), "new");
  write_output_file("/dev/null", "gone", {input, "/dev/null"});
}

TEST_F(FilesTest, TheTargetIsUntouchedUntilCommitAndAnAbandonedWriteLeavesNothing) {
  const std::string out = put("out.txt", "old");
  {
    AtomicOutputFile file(out);
    file.write(std::string(100'000, 'n'));
    file.flush();
    EXPECT_EQ(slurp(out), "old");
  }  // not committed
  EXPECT_EQ(slurp(out), "old");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_))
    ++entries;
  EXPECT_EQ(entries, 1u);  // no temporary left behind
  AtomicOutputFile file(out);
  file.write("new");
  file.commit();
  EXPECT_EQ(slurp(out), "new");
}

TEST_F(FilesTest, ASymbolicLinkTargetIsFollowedAndPermissionsKept) {
  const std::string real = put("real.txt", "old");
  ::chmod(real.c_str(), 0640);
  const std::string link = (dir_ / "link.txt").string();
  fs::create_symlink(real, link);
  write_output_file(link, "new", {});
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp(real), "new");
  struct stat status {};
  ASSERT_EQ(::stat(real.c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 0777, 0640u);
}

TEST_F(FilesTest, ADanglingSymbolicLinkCreatesTheFileItNames) {
  const std::string link = (dir_ / "link.txt").string();
  fs::create_symlink(dir_ / "made.txt", link);
  write_output_file(link, "made", {});
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(slurp((dir_ / "made.txt").string()), "made");
}

TEST_F(FilesTest, ANewFileGetsTheUmaskedDefaultMode) {
  const mode_t old = ::umask(027);
  write_output_file((dir_ / "new.txt").string(), "x", {});
  ::umask(old);
  struct stat status {};
  ASSERT_EQ(::stat((dir_ / "new.txt").string().c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 0777, 0640u);
}

TEST_F(FilesTest, AFullDiskIsAnError) {
  EXPECT_EQ(message_of([] { write_output_file("/dev/full", std::string(10, 'x'), {}); }),
            "cannot write `/dev/full`: No space left on device");
  EXPECT_EQ(message_of([&] {
              write_output_file((dir_ / "no" / "such" / "dir.txt").string(), "x", {});
            }).rfind("cannot write `", 0),
            0u);
}

}  // namespace
}  // namespace btcheck
