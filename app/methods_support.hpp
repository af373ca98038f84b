#pragma once
// What `keyscope extract`, `batch` and `reduce` share: choosing the key-frames of a clip by a
// registry method at a count, or by an error budget (`--max-error 1cm`, `--max-error 2deg`: the
// fewest keys whose reconstruction stays within the tolerance; analysis::budget_keys).

#include <CLI/CLI.hpp>

#include <string>

#include "analysis/request.hpp"

namespace keyscope::cli {

// The defaults are `keyscope extract`'s: ISODATA at its own count; another method at the count
// ISODATA finds for the clip (with the same settings) unless --keys says otherwise.
struct KeyChoice {
  std::string method = "isodata";
  int keys = 0;           // 0: ISODATA's count for the clip
  std::string max_error;  // empty: method and count decide
};

// --method, --keys, --max-error (with --help text and checked values).
void add_key_choice_options(CLI::App& command, KeyChoice& choice);

// The choice into the request: method and count, or the budget. Throws analysis::InputError for
// a tolerance that does not parse.
void apply_choice(analysis::Request& request, const KeyChoice& choice);

}  // namespace keyscope::cli
