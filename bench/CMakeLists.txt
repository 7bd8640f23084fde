# Benchmarks print figures; they are not tests (docs/verification.md quotes them).
add_executable(check_bench check_bench.cpp)
target_link_libraries(check_bench PRIVATE forager_verify forager_charts forager_warnings)
add_dependencies(check_bench forager)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE forager_sim forager_warnings)

add_executable(falsify_bench falsify_bench.cpp)
target_compile_definitions(falsify_bench PRIVATE FORAGER_SPACES="${PROJECT_SOURCE_DIR}/spaces")
target_link_libraries(falsify_bench PRIVATE forager_falsify forager_warnings)
