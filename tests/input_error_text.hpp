// Test helper: what an InputError says, as one "file:line:col: message" string, so that a test
// asserts location and message in one comparison and a mismatch shows both.
#pragma once

#include <string>

#include "btcheck/diagnostics/diagnostics.hpp"

namespace btcheck::testing {

// Runs `f`; returns "file:line:col: message" of the InputError it throws, or "no InputError".
template <typename F>
std::string input_error_text(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return to_string(e.where()) + ": " + e.message();
  }
  return "no InputError";
}

}  // namespace btcheck::testing
