#pragma once
// The errors of the analysis core. Each carries a message a person reads at a glance that names
// the file (and line, where there is one) and what was expected. The core never ends the program:
// the `cmd_*.cpp` files turn these into exit codes (main.cpp: InputError is 2, OutputError 1),
// the viewer shows the message and keeps what it had.

#include <stdexcept>

namespace keyscope::analysis {

// Bad input: a BVH file or a weights file that does not read, settings that do not validate, an
// unknown method, a method that refuses the clip.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output that could not be written (the old file, if any, is left whole).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace keyscope::analysis
