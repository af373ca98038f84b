#include "cli_errors.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <regex>
#include <string_view>

namespace keyscope::cli {
namespace {

// The deepest command the arguments reached: `keyscope extract ...` fails in "extract".
const CLI::App& failing_command(const CLI::App& root) {
  const CLI::App* command = &root;
  while (!command->get_subcommands().empty()) command = command->get_subcommands().front();
  return *command;
}

// "keyscope extract": the root is always "keyscope" (CLI11 would name it by argv[0]'s path).
std::string command_words(const CLI::App& root, const CLI::App& command) {
  std::string words;
  for (const CLI::App* app = &command; app != &root && app != nullptr; app = app->get_parent())
    words.insert(0, " " + app->get_name());
  return "keyscope" + words;
}

// What the option `name` (as CLI11 names it in a message: "--keys", "FILE") takes, in words,
// from its type as --help shows it: "INT:POSITIVE" is "a whole number 1 or more".
// CLI::PositiveNumber and CLI::NonNegativeNumber are ranges over double whatever the option's
// type, and both print their low end as "0.000000": their names tell them apart.
struct Takes {
  bool whole = false;
  std::string bounds;  // " 1 or more"; empty when the type does not say
  std::string words() const { return (whole ? "a whole number" : "a number") + bounds; }
};
Takes what_it_takes(const CLI::App& command, const std::string& name) {
  const CLI::Option* option = command.get_option_no_throw(name);
  const std::string type = option != nullptr ? option->get_type_name() : std::string();
  Takes takes;
  takes.whole = type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0;
  if (type.find(":POSITIVE") != std::string::npos) takes.bounds = takes.whole ? " 1 or more" : " greater than 0";
  else if (type.find(":NONNEGATIVE") != std::string::npos) takes.bounds = " 0 or more";
  return takes;
}

std::string number_words(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

// CLI11 2.1's message for `error`, reworded where its own words are hard to read. A message of
// another shape is kept as CLI11 wrote it.
std::string readable_message(const CLI::App& command, const std::string& message) {
  std::smatch m;
  // CLI::Range (and PositiveNumber, NonNegativeNumber): "--keys: Value 0 not in range 0.000000 to 1797...".
  static const std::regex range(R"(^(\S+): Value (.*) not in range (\S+) to (\S+)$)");
  if (std::regex_match(message, m, range)) {
    Takes takes = what_it_takes(command, m[1]);
    if (takes.bounds.empty())  // a CLI::Range of the option's own: its bounds print as they are
      takes.bounds = " from " + number_words(std::strtod(m[3].str().c_str(), nullptr)) + " to " +
                     number_words(std::strtod(m[4].str().c_str(), nullptr));
    return m[1].str() + ": expected " + takes.words() + ", found " + quoted(m[2]);
  }
  // CLI::IsMember: "--method: nope not in {isodata,uniform,...}".
  static const std::regex member(R"(^(\S+): (.*) not in \{(.*)\}$)");
  if (std::regex_match(message, m, member))
    return m[1].str() + ": expected one of " + std::regex_replace(m[3].str(), std::regex(","), ", ") + ", found " +
           quoted(m[2]);
  // A value that is not of the option's type: "Could not convert: --frame = abc", or a whole
  // number too large for it.
  static const std::regex conversion(R"(^Could not convert: (\S+) = (.*)$)");
  if (std::regex_match(message, m, conversion)) {
    const Takes takes = what_it_takes(command, m[1]);
    std::string limit;
    if (takes.whole && std::regex_match(m[2].str(), std::regex(R"(^[+-]?[0-9]+$)")))
      limit = m[2].str()[0] == '-' ? " (at least " + std::to_string(std::numeric_limits<int>::min()) + ")"
                                   : " (at most " + std::to_string(std::numeric_limits<int>::max()) + ")";
    return m[1].str() + ": expected " + takes.words() + limit + ", found " + quoted(m[2]);
  }
  // An option with its value missing: "--keys: 1 required INT:POSITIVE missing".
  static const std::regex missing_value(R"(^(\S+): \d+ required \S+ missing$)");
  if (std::regex_match(message, m, missing_value)) return m[1].str() + ": the value is missing";
  // An option given twice: "--keys: At Most 1 required but received 2".
  static const std::regex twice(R"(^(\S+): At Most 1 required but received (\d+)$)");
  if (std::regex_match(message, m, twice)) return m[1].str() + ": given " + m[2].str() + " times, expected once";
  // "--max-error excludes --keys".
  static const std::regex excludes(R"(^(\S+) excludes (\S+)$)");
  if (std::regex_match(message, m, excludes)) return m[1].str() + " and " + m[2].str() + " do not go together";
  // "The following argument was not expected: --no-such-flag".
  static const std::regex extras(R"(^The following arguments? (?:was|were) not expected: (.*)$)");
  if (std::regex_match(message, m, extras)) return "unknown option or extra argument: " + m[1].str();
  return message;
}

}  // namespace

std::string one_line_failure(const CLI::App& root, const CLI::Error& error) {
  const CLI::App& command = failing_command(root);
  const std::string words = command_words(root, command);
  std::string message = readable_message(command, error.what());
  // One line whatever CLI11 wrote.
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return words + ": " + message + " (" + words + " --help lists the options)";
}

}  // namespace keyscope::cli
