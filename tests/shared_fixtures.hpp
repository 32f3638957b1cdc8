// The read-only external fixtures beside the project (../shared/fixtures/external: trees and
// activities nobody here wrote). A clone alone has none, so the tests that read them skip, but
// never silently: each calls BTCHECK_REQUIRE_SHARED(), which records "<test> ran" or
// "<test> skipped" in the file named by $BTCHECK_SHARED_LOG. tools/test.sh prints the counts
// and fails when ../shared is present and any such test skipped.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace btcheck::testing {

inline std::filesystem::path shared_external() {
  return (std::filesystem::path(BTCHECK_SOURCE_DIR) / ".." / "shared" / "fixtures" / "external")
      .lexically_normal();
}

inline std::string shared_external(const std::string& name) {
  return (shared_external() / name).string();
}

// True when the external fixtures are present; records the outcome either way. One write() of
// one line per test, with O_APPEND: ctest runs tests in parallel processes.
inline bool shared_fixtures_present() {
  const bool present = std::filesystem::exists(shared_external());
  if (const char* log = std::getenv("BTCHECK_SHARED_LOG"); log != nullptr && *log != '\0') {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string line = std::string(info->test_suite_name()) + "." + info->name() +
                             (present ? " ran\n" : " skipped\n");
    const int fd = ::open(log, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd >= 0) {
      [[maybe_unused]] const auto wrote = ::write(fd, line.data(), line.size());
      ::close(fd);
    }
  }
  return present;
}

}  // namespace btcheck::testing

// Skips the test, counted, when ../shared is absent.
#define BTCHECK_REQUIRE_SHARED()                                                        \
  do {                                                                                  \
    if (!::btcheck::testing::shared_fixtures_present())                                 \
      GTEST_SKIP() << "needs ../shared/fixtures/external, which is absent (counted by " \
                      "tools/test.sh)";                                                 \
  } while (false)
