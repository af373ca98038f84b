# The keyscope executable: the CLI, the window, the panels. Links every layer below it.
add_executable(keyscope
  main.cpp
)
target_link_libraries(keyscope PRIVATE keyscope_motion keyscope_extract CLI11::CLI11
  nlohmann_json::nlohmann_json keyscope_warnings)
install(TARGETS keyscope RUNTIME DESTINATION bin)
