#include "cli/code_input.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include "btcheck/codebt/code_options.hpp"
#include "btcheck/domain/load.hpp"

namespace btcheck::cli {

void add_code_input_options(CLI::App& command, CodeInputArgs& args) {
  command.add_option("--context", args.context,
                     "Code-BT: earlier rounds (.py or responses), oldest first; the code may call "
                     "their functions");
  command.add_option("--session", args.session,
                     "Code-BT: a session file {\"rounds\": [...], \"domain\": ...} listing earlier "
                     "rounds");
  command.add_flag("--allow-and-or", args.allow_and_or,
                   "Code-BT: allow `and` / `or` of calls in an if test (Sequence / Fallback)");
  command.add_option("--main", args.main_function,
                     "Code-BT: the function that is the main tree (default: the last one)");
  command.add_option("--selection", args.selection,
                     "Code-BT: phase 1's answer ({\"conditions\": [...], \"actions\": [...]}); "
                     "the code may call only the APIs it selected");
}

bool is_code_input(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext != ".xml";
}

domain::Domain load_code_domain(const std::string& domain_path, const CodeInputArgs& args,
                                const std::string& input, const domain::DomainOptions& options) {
  if (!domain_path.empty()) return domain::load_domain(domain_path, options);
  if (!args.session.empty()) {
    const codebt::Session session = codebt::load_session(args.session);
    if (!session.domain.empty()) return domain::load_domain(session.domain, options);
  }
  throw InputError({input, 0, 0}, "Code-BT code is checked against an API library: give --domain",
                   "e.g. --domain domain.json (a PDDL domain works too)");
}

std::vector<codebt::CodeFile> code_rounds(const std::string& path, const CodeInputArgs& args) {
  std::vector<std::string> earlier;
  if (!args.session.empty()) earlier = codebt::load_session(args.session).rounds;
  earlier.insert(earlier.end(), args.context.begin(), args.context.end());
  std::vector<codebt::CodeFile> rounds;
  for (const std::string& file : earlier)
    rounds.push_back(codebt::read_code_file(file));
  rounds.push_back(codebt::read_code_file(path));
  return rounds;
}

codebt::CodeLintOptions code_lint_options(const CodeInputArgs& args, const domain::Domain& domain) {
  return codebt::code_lint_options(args.allow_and_or, args.main_function, args.selection, domain);
}

codebt::CodeLintResult lint_code_input(const std::string& path, const domain::Domain& domain,
                                       const CodeInputArgs& args, const domain::Task* task) {
  const std::vector<codebt::CodeFile> rounds = code_rounds(path, args);
  codebt::CodeLintOptions options = code_lint_options(args, domain);
  options.program.task = task;
  return codebt::lint_code(rounds, domain, options);
}

}  // namespace btcheck::cli
