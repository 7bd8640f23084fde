# The simulator: a Box2D arena and robot driven by the real Controller.
find_package(box2d REQUIRED)
add_library(forager_sim STATIC
  arena.cpp
  world.cpp
  mission.cpp
  report.cpp)
target_include_directories(forager_sim PUBLIC ${PROJECT_SOURCE_DIR})
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(forager_sim PUBLIC forager_charts forager_core box2d::box2d nlohmann_json::nlohmann_json PRIVATE forager_warnings)
