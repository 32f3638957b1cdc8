// Shared by the libFuzzer targets (docs/testing.md, "Fuzzing"): what counts as a finding.
//
// An input btcheck cannot use must end in an InputError, which the CLI prints as
// `file:line:col: error: message` and exits 2 with. Anything else that leaves a reader — another
// exception type (std::out_of_range, nlohmann::json::exception ...), a crash, a sanitizer
// report, a timeout or unbounded memory — is a finding. Other exceptions are reported here with
// their type and message, then the process aborts so that libFuzzer saves the input.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <string_view>
#include <typeinfo>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck::fuzz {

// The input as text.
inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void finding(std::string_view what) {
  std::fprintf(stderr, "btcheck fuzz finding: %.*s\n", static_cast<int>(what.size()), what.data());
  std::fflush(stderr);
  std::abort();
}

// Runs `body`; an InputError is the expected outcome for unusable input (its message must not
// be empty), anything else that is thrown is a finding.
template <typename Body>
bool expect_input_error(Body&& body) {
  try {
    body();
    return true;
  } catch (const InputError& e) {
    if (e.message().empty()) finding("an InputError without a message");
    return false;
  } catch (const std::exception& e) {
    finding(std::string("an exception that is no InputError escaped: ") + typeid(e).name() + ": " +
            e.what());
  } catch (...) {
    finding("an exception that is no std::exception escaped");
  }
}

// A domain file of the repository (`path` relative to its top), read once (load_domain: the
// format from the extension). Targets read it in LLVMFuzzerInitialize, outside the runs.
inline const domain::Domain& repository_domain(const std::string& path) {
  static std::map<std::string, domain::Domain> read;
  auto found = read.find(path);
  if (found == read.end())
    found = read.emplace(path, domain::load_domain(BTCHECK_SOURCE_DIR "/" + path)).first;
  return found->second;
}

}  // namespace btcheck::fuzz
