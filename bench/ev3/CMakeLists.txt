# The controller's cost on the brick's CPU: built for ARM only, measured under
# qemu-arm by bench/ev3/measure.sh (figures in docs/ev3.md).
add_executable(forager-ev3-bench tick_bench.cpp)
target_link_libraries(forager-ev3-bench PRIVATE forager_charts forager_spec forager_core forager_warnings)
