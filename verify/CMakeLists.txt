# The checker: explores any Chart (core/chart.hpp) and checks it; exports Promela.
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
add_library(forager_verify STATIC
  model.cpp
  explore.cpp
  trace.cpp
  checks.cpp
  report.cpp
  requirements.cpp
  table_chart.cpp
  mutate.cpp
  abstract_run.cpp
  promela.cpp)
target_include_directories(forager_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forager_verify PUBLIC forager_core forager_spec nlohmann_json::nlohmann_json PRIVATE Threads::Threads forager_warnings)
