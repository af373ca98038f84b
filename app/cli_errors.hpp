#pragma once
// What a person reads when an option is wrong: one line naming the command, the option, what it
// takes and what it was given, then exit 2 (main.cpp). CLI11's own messages are kept where they
// read well; those that do not (a range printed with std::to_string, so CLI::PositiveNumber says
// "0.000000 to 17976931348623157...") are put in words.

#include <string>

namespace CLI {
class App;
class Error;
}  // namespace CLI

namespace keyscope::cli {

// "keyscope extract: --keys: expected a whole number 1 or more, found \"0\" (keyscope extract
// --help lists the options)". `root` is the app the parse ran on: the command named is the
// deepest one the arguments had reached. No newline at the end.
std::string one_line_failure(const CLI::App& root, const CLI::Error& error);

}  // namespace keyscope::cli
