# forager falsify: the checker's physical counterpart. Searches spaces of
# scenarios (sim/space.hpp) for missions that violate a property, shrinks
# them and classifies them through the checker's model (verify/abstract_run.hpp).
add_library(forager_falsify STATIC
  property.cpp
  proposer.cpp
  evaluate.cpp
  trial.cpp
  shrink.cpp
  artifacts.cpp
  replay.cpp
  from_checker.cpp
  falsify.cpp
  shards.cpp)
target_include_directories(forager_falsify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forager_falsify PUBLIC forager_sim forager_verify forager_charts forager_core PRIVATE forager_warnings)
