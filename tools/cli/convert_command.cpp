// `btcheck convert`: Code-BT code -> behaviour-tree XML, and tree XML -> Code-BT code.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "btcheck/codebt/code_writer.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/report/diagnostics_report.hpp"
#include "btcheck/tree/tree.hpp"
#include "cli/cli.hpp"
#include "cli/code_input.hpp"
#include "cli/domain_input.hpp"
#include "cli/output.hpp"

namespace btcheck::cli {
namespace {

struct ConvertArgs {
  std::string input;
  std::string domain;
  std::string output;
  std::string dialect = "v4";
  std::string to;  // "xml" or "python"; default by the input's kind
  std::vector<std::string> include_roots;
  CodeInputArgs code;
  domain::DomainOptions domain_options;
};

// The files every conversion reads besides what it loads: the input, domain and rounds.
RunInputs named_inputs(const ConvertArgs& args) {
  RunInputs inputs;
  for (const std::string& path : {args.input, args.domain, args.code.session})
    inputs.add(path);
  inputs.add(args.code.context);
  return inputs;
}

tree::Dialect dialect_named(const std::string& name) {
  if (name == "v3") return tree::Dialect::btcpp_v3;
  if (name == "besim") return tree::Dialect::besimulator;
  return tree::Dialect::btcpp_v4;
}

int convert_code_to_tree(const ConvertArgs& args) {
  const domain::Domain domain =
      load_code_domain(args.domain, args.code, args.input, args.domain_options);
  print_domain_warnings(domain, std::cerr);
  const codebt::CodeLintResult lint = lint_code_input(args.input, domain, args.code);
  if (!lint.tree) {
    // The code breaks rules: say which, as lint does, and write nothing.
    report::SourceMap sources(lint.sources.begin(), lint.sources.end());
    std::cerr << report::render_text(lint.findings, sources);
    std::cerr << "btcheck: error: not converted: the code has errors (see above)\n";
    return kExitNotGood;
  }
  if (!lint.findings.empty()) {
    report::SourceMap sources(lint.sources.begin(), lint.sources.end());
    std::cerr << report::render_text(lint.findings, sources);
  }
  RunInputs inputs = named_inputs(args);
  inputs.add(domain);
  write_result(args.output, tree::write_tree_xml(*lint.tree, dialect_named(args.dialect)), inputs);
  return kExitGood;
}

int convert_tree_to_code(const ConvertArgs& args) {
  std::optional<domain::Domain> domain;
  if (!args.domain.empty()) {
    domain = domain::load_domain(args.domain, args.domain_options);
    print_domain_warnings(*domain, std::cerr);
  }
  tree::ReadOptions read;
  read.include_roots = args.include_roots;
  const tree::TreeDocument document = tree::load_tree_file(args.input, read);
  codebt::CodeWriterOptions options;
  RunInputs inputs = named_inputs(args);
  inputs.add(document);
  if (domain) inputs.add(*domain);
  write_result(args.output, codebt::write_code(document, domain ? &*domain : nullptr, options),
               inputs);
  return kExitGood;
}

int run_convert(const ConvertArgs& args) {
  const bool code_input = is_code_input(args.input);
  const std::string to = !args.to.empty() ? args.to : (code_input ? "xml" : "python");
  if (code_input && to != "xml")
    throw InputError({"--to", 0, 0}, "Code-BT code converts to a tree: use --to xml");
  if (!code_input && to != "python")
    throw InputError({"--to", 0, 0}, "a tree converts to code: use --to python",
                     "to change a tree's dialect, convert it to Python and back");
  return code_input ? convert_code_to_tree(args) : convert_tree_to_code(args);
}

}  // namespace

Command add_convert_command(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* convert = app.add_subcommand(
      "convert", "convert Code-BT code to behaviour-tree XML, or a tree to Code-BT code");
  convert->add_option("input", args->input, "Code-BT code (.py or an LLM response), or tree XML")
      ->required();
  convert->add_option("--domain,-d", args->domain,
                      "API library (.json or .pddl): required for code; for a tree it orders "
                      "arguments by parameter");
  convert->add_option("--output,-o", args->output, "write here instead of stdout");
  convert->add_option("--dialect", args->dialect, "XML dialect of the tree written")
      ->check(CLI::IsMember({"v4", "v3", "besim"}));
  convert->add_option("--to", args->to, "what to write (default: the other kind of the input)")
      ->check(CLI::IsMember({"xml", "python"}));
  add_include_root_option(*convert, args->include_roots);
  add_domain_options(*convert, args->domain_options);
  add_code_input_options(*convert, args->code);
  return {convert, [args] { return run_convert(*args); }};
}

}  // namespace btcheck::cli
