# libFuzzer over the scenario parser (added by sim/CMakeLists.txt when
# FORAGER_FUZZ is on). Configure a clang tree for it:
#   CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DFORAGER_FUZZ=ON
#   cmake --build build/fuzz --target scenario_fuzz
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_link_libraries(scenario_fuzz PRIVATE forager_scenario forager_warnings)
target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer-no-link,address)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address)
