# What the checker proves and the running robot is watched against: the
# environment's assumptions, the invariants, the requirements and the boolean
# expressions they are written in. Core only beneath, so forager-ev3 links it
# without the explorer.
add_library(forager_spec STATIC
  bool_expr.cpp
  valuation_set.cpp
  environment.cpp
  invariants.cpp
  requirements.cpp
  monitors.cpp)
target_include_directories(forager_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forager_spec PUBLIC forager_core PRIVATE forager_warnings)
