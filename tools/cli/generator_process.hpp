// A generation loop's generator as a process: `/bin/sh -c COMMAND`, the prompt on its stdin,
// the answer read from its stdout. The round is in its environment (BTCHECK_LOOP_ROUND,
// _PHASE, _STEP, _ATTEMPT), so a scripted generator can answer by round. A generator that
// fails, hangs past its time limit or writes more than the answer cap is an InputError.
#pragma once

#include <cstddef>
#include <string>

#include "btcheck/check/loop.hpp"

namespace btcheck::cli {

struct GeneratorProcessOptions {
  std::string command;
  double timeout_seconds = 600;
  std::size_t max_answer_bytes = std::size_t{1} << 20;
};

std::string run_generator(const GeneratorProcessOptions& options, const check::LoopRound& round);

}  // namespace btcheck::cli
