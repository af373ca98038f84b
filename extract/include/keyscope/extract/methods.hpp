#pragma once
// Key-selection methods by name: "isodata" (the paper), "uniform" and "saliency" (its baselines).
// Every method has the same shape, so the CLI, the viewer and batch runs pick one by name. To add
// a method: write a function of this shape and add one row to the table in src/methods.cpp.

#include <span>
#include <string_view>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::extract {

// key_count <= 0 asks for the method's own count (ISODATA: what it finds; the others: the paper's
// floor(N/25) + 2). A method that cannot honour a count (ISODATA) ignores it.
using KeyMethodFunction = base::KeySet (*)(const base::MotionData& motion, const Settings& settings, int key_count);

struct KeyMethod {
  std::string_view name;
  std::string_view description;
  bool honours_key_count;  // returns exactly the asked count (clamped to [min(2, N), N])
  KeyMethodFunction select;
};

std::span<const KeyMethod> key_methods();
const KeyMethod* find_key_method(std::string_view name);  // nullptr when unknown
// Throws std::invalid_argument for an unknown name (listing the known ones).
base::KeySet select_keys(std::string_view name, const base::MotionData& motion, const Settings& settings,
                   int key_count);

// The method's keys holding every `pinned` frame (forced keys; in any order, duplicates allowed;
// the caller refuses frames outside the clip). A method that forces_pins keeps them as
// constraints of its search: "optimal" is then the exact optimum among the key sets that hold
// them, at the asked count (raised to the pins and the two ends when below). Every other method
// returns its own keys with the pins added, so it may return more keys than asked.
base::KeySet select_keys(std::string_view name, const base::MotionData& motion, const Settings& settings,
                         int key_count, const base::KeySet& pinned);
bool forces_pins(std::string_view name);

// Sorted union of a key set and pinned frames (in any order, duplicates allowed).
base::KeySet with_pins(const base::KeySet& keys, const base::KeySet& pinned);

// The count a baseline takes for key_count <= 0, clamped to the clip: K + 2.
int default_key_count(const base::MotionData& motion, const Settings& settings, int key_count);

}  // namespace keyscope::extract
