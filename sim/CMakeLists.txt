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
  parts/assurance.cpp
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
  replay_data.cpp
  chart_svg.cpp
  trace_recording.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/replay_page_assets.hpp
  sweep_report.cpp
  sweep_merge.cpp)
# The replay page's script and style, kept as files of their own, embedded as
# string constants (cmake/embed_text.cmake) whenever they change.
set(replay_assets ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.js ${CMAKE_CURRENT_SOURCE_DIR}/replay_page.css)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/replay_page_assets.hpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/replay_page_assets.hpp
          "-DNAMES=kReplayPageJs|kReplayPageCss" "-DFILES=${CMAKE_CURRENT_SOURCE_DIR}/replay_page.js|${CMAKE_CURRENT_SOURCE_DIR}/replay_page.css"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${replay_assets} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  VERBATIM
  COMMENT "Embedding the replay page's script and style")
target_include_directories(forager_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(forager_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
target_link_libraries(forager_sim PUBLIC forager_stats forager_spec forager_scenario forager_charts forager_core box2d::box2d nlohmann_json::nlohmann_json Threads::Threads PRIVATE forager_warnings)

# libFuzzer over the scenario parser: a clang tree of its own (tests/fuzz/).
option(FORAGER_FUZZ "build tests/fuzz/scenario_fuzz (clang, libFuzzer + ASan)" OFF)
if(FORAGER_FUZZ)
  target_compile_options(forager_scenario PRIVATE -fsanitize=fuzzer-no-link,address)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/fuzz)
endif()
