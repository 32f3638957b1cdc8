// find_lint_config / read_lint_config (lint_config.hpp).
#include "cli/lint_config.hpp"

#include <cpptoml.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "btcheck/diagnostics/diagnostics.hpp"
#include "btcheck/diagnostics/files.hpp"

namespace btcheck::cli {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& known_keys() {
  static const std::vector<std::string> keys{"select",  "ignore",          "exclude",   "model",
                                             "fail-on", "fail-on-verdict", "blackboard"};
  return keys;
}

// The line of `key = ...` in the text (for messages; cpptoml does not keep places), or 0.
int line_of_key(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, key.size(), key) != 0) continue;
    const std::size_t after = line.find_first_not_of(" \t", start + key.size());
    if (after != std::string::npos && line[after] == '=') return n;
  }
  return 0;
}

std::string text_of(const std::string& path) {
  InputFileOptions read;
  read.what = "a configuration file";
  read.max_bytes = 1 << 20;
  return read_input_file(path, read);
}

std::shared_ptr<cpptoml::table> parsed(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  try {
    return cpptoml::parser(in).parse();
  } catch (const cpptoml::parse_exception& e) {
    std::string message = e.what();
    int line = 0;
    if (const std::size_t at = message.rfind(" at line "); at != std::string::npos) {
      line = std::atoi(message.c_str() + at + 9);
      message.erase(at);
    }
    throw InputError({path, line, 0}, "not valid TOML: " + message);
  }
}

// The btcheck table of a pyproject.toml ([tool.btcheck]), or nullptr.
std::shared_ptr<cpptoml::table> tool_table(const std::shared_ptr<cpptoml::table>& root) {
  const auto tool = root->get_table("tool");
  return tool ? tool->get_table("btcheck") : nullptr;
}

bool is_pyproject(const std::string& path) {
  return fs::path(path).filename() == "pyproject.toml";
}

// A path of the configuration, relative to its folder, as seen from the working directory.
std::string from_config_folder(const std::string& config, const std::string& path) {
  if (fs::path(path).is_absolute()) return path;
  const fs::path folder = fs::path(config).parent_path();
  return (folder / path).lexically_normal().generic_string();
}

// How messages name a file found upward: relative to the working directory when it is at or
// below it, else absolute.
std::string shown(const fs::path& path) {
  std::error_code ec;
  const fs::path relative = fs::relative(path, fs::current_path(), ec);
  if (ec || relative.empty() || *relative.begin() == "..") return path.string();
  return relative.string();
}

}  // namespace

std::optional<std::string> find_lint_config(const std::string& start) {
  std::error_code ec;
  fs::path folder = fs::absolute(start, ec).lexically_normal();
  if (ec) return std::nullopt;
  for (;;) {
    const fs::path own = folder / "btcheck.toml";
    if (fs::is_regular_file(own, ec)) return shown(own);
    const fs::path pyproject = folder / "pyproject.toml";
    if (fs::is_regular_file(pyproject, ec)) {
      const std::string path = shown(pyproject);
      // A pyproject.toml without [tool.btcheck] is some other tool's: keep looking (without
      // parsing it: its TOML is not btcheck's to judge).
      const std::string text = text_of(path);
      if (text.find("tool.btcheck") != std::string::npos && tool_table(parsed(text, path)))
        return path;
    }
    if (!folder.has_parent_path() || folder.parent_path() == folder) return std::nullopt;
    folder = folder.parent_path();
  }
}

LintConfig read_lint_config(const std::string& path) {
  const std::string text = text_of(path);
  std::shared_ptr<cpptoml::table> table = parsed(text, path);
  if (is_pyproject(path)) {
    table = tool_table(table);
    if (!table)
      throw InputError({path, 0, 0}, "`" + path + "` has no [tool.btcheck] table",
                       "put the settings under [tool.btcheck], or in a btcheck.toml");
  }
  LintConfig config;
  config.file = path;
  auto fail = [&](const std::string& key, const std::string& message) {
    throw InputError({path, line_of_key(text, key), 0}, message);
  };
  for (const auto& [key, value] : *table)
    if (std::find(known_keys().begin(), known_keys().end(), key) == known_keys().end())
      fail(key,
           "unknown setting `" + key + "`" + did_you_mean(key, known_keys()) +
               " (settings: select, ignore, exclude, model, fail-on, fail-on-verdict, blackboard)");
  // A list of strings, or one string.
  auto strings = [&](const std::string& key) {
    std::vector<std::string> out;
    if (!table->contains(key)) return out;
    if (const auto one = table->get_as<std::string>(key)) return std::vector<std::string>{*one};
    const auto array = table->get_array(key);
    const auto list =
        array ? array->get_array_of<std::string>() : cpptoml::option<std::vector<std::string>>();
    if (!list) fail(key, "`" + key + "` must be a list of strings");
    return *list;
  };
  config.select = strings("select");
  config.blackboard = strings("blackboard");
  config.ignore = strings("ignore");
  for (const std::string& glob : strings("exclude"))
    config.exclude.push_back(from_config_folder(path, glob));
  for (const std::string& model : strings("model"))
    config.models.push_back(from_config_folder(path, model));
  if (table->contains("fail-on")) {
    const auto value = table->get_as<std::string>("fail-on");
    if (!value || (*value != "error" && *value != "warning" && *value != "note"))
      fail("fail-on", "`fail-on` must be \"error\", \"warning\" or \"note\"");
    config.fail_on = *value;
  }
  if (table->contains("fail-on-verdict")) {
    const auto value = table->get_as<bool>("fail-on-verdict");
    if (!value) fail("fail-on-verdict", "`fail-on-verdict` must be true or false");
    config.fail_on_verdict = *value;
  }
  return config;
}

}  // namespace btcheck::cli
