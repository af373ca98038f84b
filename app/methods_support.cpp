#include "methods_support.hpp"

#include "analysis/errors.hpp"
#include "keyscope/extract/methods.hpp"

namespace keyscope::cli {

void add_key_choice_options(CLI::App& command, KeyChoice& choice) {
  std::vector<std::string> names;
  for (const extract::KeyMethod& method : extract::key_methods()) names.emplace_back(method.name);
  CLI::Option* method_option = command.add_option("--method", choice.method, "key-frame method (the registry's names)")
      ->check(CLI::IsMember(names))
      ->default_str("isodata");
  CLI::Option* keys_option =
      command.add_option("--keys", choice.keys, "key count for the fixed-count methods (default: the count ISODATA finds)")
          ->check(CLI::PositiveNumber);
  command.add_option("--max-error", choice.max_error,
                     "error budget instead of a method and count: the fewest keys whose largest joint position "
                     "error (1cm, 10mm, 0.02m) or largest rotation channel error (2deg) is within it (method "
                     "\"budget\" in the output)")
      ->check([](const std::string& text) {
        analysis::Tolerance t;
        return analysis::parse_tolerance(text, t)
                   ? std::string()
                   : "expected a positive number and cm, mm, m or deg, found \"" + text + "\"";
      })
      ->excludes(keys_option)
      ->excludes(method_option);
}

void apply_choice(analysis::Request& request, const KeyChoice& choice) {
  request.method = choice.method;
  request.keys = choice.keys;
  request.max_error.reset();
  if (choice.max_error.empty()) return;
  analysis::Tolerance tolerance;
  if (!analysis::parse_tolerance(choice.max_error, tolerance))
    throw analysis::InputError("--max-error " + choice.max_error + ": expected a positive number and cm, mm, m or deg");
  request.max_error = tolerance;
}

}  // namespace keyscope::cli
