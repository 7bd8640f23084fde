# The charts: each in its own translation unit (Boost.MSM is slow to compile).
add_library(forager_charts STATIC
  registry.cpp
  paper_chart.cpp
  fixed_chart.cpp
  fixed_v1_chart.cpp
  fixed_v2_chart.cpp
  safe_stop_chart.cpp
  dot.cpp
  scxml.cpp
  mermaid.cpp)
target_include_directories(forager_charts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forager_charts PUBLIC forager_core Boost::headers PRIVATE forager_warnings)
