# The simulator: a Box2D arena and robot driven by the real Controller.
find_package(box2d REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The arena and the scenario files, without Box2D: what the fuzzer needs.
add_library(forager_scenario STATIC
  arena.cpp
  scenario.cpp
  space.cpp
  scenario_writer.cpp)
target_include_directories(forager_scenario PUBLIC ${PROJECT_SOURCE_DIR})
# Header-only use of core (Params, Rng); the link puts src/ on the include path.
target_link_libraries(forager_scenario PUBLIC forager_core PRIVATE tomlplusplus::tomlplusplus forager_warnings)

add_library(forager_sim STATIC
  world.cpp
  mission.cpp
  parts/part.cpp
  parts/faults.cpp
  parts/recorder.cpp
  parts/trace_writer.cpp
  parts/work_cycles.cpp
  parts/odometry.cpp
  parts/deliveries.cpp
  parts/row_coverage.cpp
  monitors/escaped.cpp
  monitors/battery_stop.cpp
  monitors/recollected.cpp
  monitors/stuck.cpp
  monitors/no_loss.cpp
  monitors/delivers.cpp
  monitors/released_at_home.cpp
  monitors/battery_home.cpp
  report.cpp
  sweep.cpp
  recording.cpp
  svg.cpp
  replay_html.cpp
  sweep_report.cpp
  sweep_merge.cpp)
target_include_directories(forager_sim PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(forager_sim PUBLIC forager_scenario forager_charts forager_core box2d::box2d nlohmann_json::nlohmann_json Threads::Threads PRIVATE forager_warnings)

# libFuzzer over the scenario parser: a clang tree of its own (tests/fuzz/).
option(FORAGER_FUZZ "build tests/fuzz/scenario_fuzz (clang, libFuzzer + ASan)" OFF)
if(FORAGER_FUZZ)
  target_compile_options(forager_scenario PRIVATE -fsanitize=fuzzer-no-link,address)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/fuzz)
endif()
