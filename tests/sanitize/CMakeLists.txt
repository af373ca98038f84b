# Sanitizer build only (-DKEYSCOPE_SANITIZE=ON, scripts/test.sh): proof that the LeakSanitizer
# suppressions (lsan.supp) hide Mesa's leaks and none of ours. leak_probe renders through OSMesa.
if(NOT KEYSCOPE_SANITIZE OR NOT TARGET keyscope_render)
  return()
endif()

add_executable(leak_probe leak_probe.cpp)
target_link_libraries(leak_probe PRIVATE keyscope_render keyscope_warnings)

# Each test states its own options: the leak report must come whatever the caller's ASAN_OPTIONS
# say, and exit with a status, not abort (ctest counts a signal as a failure even with WILL_FAIL).
set(asan "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0")
set(suppressions "suppressions=${KEYSCOPE_LSAN_SUPPRESSIONS}")
# Mesa's own leaks are suppressed: a clean run passes (exit 0, no report).
add_test(NAME sanitizer_suppresses_only_mesa COMMAND leak_probe)
set_tests_properties(sanitizer_suppresses_only_mesa PROPERTIES
  ENVIRONMENT "${asan};LSAN_OPTIONS=${suppressions}" FAIL_REGULAR_EXPRESSION "LeakSanitizer")
# ...and they are real: without the suppressions the same run reports leaks in libOSMesa.
add_test(NAME sanitizer_reports_mesa_without_suppressions COMMAND leak_probe)
set_tests_properties(sanitizer_reports_mesa_without_suppressions PROPERTIES
  ENVIRONMENT "${asan};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/no_suppressions.supp"
  PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks.*libOSMesa\\.so")
# A leak in our code, in the same process as Mesa's, is still reported with the suppressions
# on (its size and the leaking function), and the run fails.
add_test(NAME sanitizer_finds_our_leak COMMAND leak_probe --leak)
set_tests_properties(sanitizer_finds_our_leak PROPERTIES
  ENVIRONMENT "${asan};LSAN_OPTIONS=${suppressions}"
  PASS_REGULAR_EXPRESSION "Direct leak of 4242 byte\\(s\\) in 1 object\\(s\\) allocated from:[^\n]*\n[^\n]*\n[^\n]*deliberate_leak")
# ...and fails its run (the exit status, where the test above looks at the report).
add_test(NAME sanitizer_fails_on_our_leak COMMAND leak_probe --leak)
set_tests_properties(sanitizer_fails_on_our_leak PROPERTIES
  ENVIRONMENT "${asan};LSAN_OPTIONS=${suppressions}" WILL_FAIL TRUE)
