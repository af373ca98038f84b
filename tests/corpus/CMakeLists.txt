# The malformed-input corpus (valid/, invalid/, manifest.json; see make_corpus.py), the stated
# limits, and writes that never leave half a file.
keyscope_add_test(test_corpus SOURCES test_corpus.cpp
  LIBS keyscope_motion nlohmann_json::nlohmann_json)
keyscope_add_test(test_limits SOURCES test_limits.cpp LIBS keyscope_motion)
keyscope_add_test(test_nothing_lost SOURCES test_nothing_lost.cpp LIBS keyscope_motion)
keyscope_add_test(test_degenerate SOURCES test_degenerate.cpp LIBS keyscope_extract)
# The extraction fuzzer's seeds and crashes, decoded by the fuzz target's own decoder.
keyscope_add_test(test_fuzz_crashes SOURCES test_fuzz_crashes.cpp LIBS keyscope_extract)
keyscope_add_test(test_cli_bad_input SOURCES test_cli_bad_input.cpp
  LIBS keyscope_motion nlohmann_json::nlohmann_json)
add_dependencies(test_cli_bad_input keyscope)
