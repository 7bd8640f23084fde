// libFuzzer target over the scenario parser: any bytes either parse or throw
// ScenarioError; nothing else may escape, crash or hang.
// Build: cmake --preset fuzz && cmake --build --preset fuzz
// Run:   build/fuzz/scenario_fuzz -max_total_time=600 build/fuzz/corpus scenarios/
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        forager::sim::parse_scenario(text, "fuzz.toml");
    } catch (const forager::sim::ScenarioError&) {
        // the expected way to refuse
    }
    return 0;
}
