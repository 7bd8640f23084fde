// The fault injection options of forager sim and forager sweep.
#include <cmath>
#include <cstdlib>
#include <regex>

#include "cli/commands.hpp"
#include "sim/mission.hpp"

namespace forager::cli {

void add_fault_options(CLI::App& app, sim::Faults& f) {
    // CLI11's number checks let NaN through: every fault value must be finite.
    const auto finite = CLI::Validator(
        [](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            return end != text.c_str() && *end == '\0' && std::isfinite(v) ? "" : "must be a finite number";
        },
        "NUMBER");
    app.add_option("--noise", f.noise_scale, "fault: multiply the light and ultrasonic noise by K")
        ->check(finite)->check(CLI::Range(0.0, 1000.0))->group("Faults");
    app.add_option("--drop", f.drop_rate, "fault: chance P that a tick sees the previous readings again")
        ->check(finite)->check(CLI::Range(0.0, 1.0))->group("Faults");
    app.add_option_function<std::string>(
           "--touch-stuck",
           [&f](const std::string& v) {
               static const std::regex range(R"(^([0-9]+(\.[0-9]+)?)-([0-9]+(\.[0-9]+)?)$)");
               std::smatch m;
               if (!std::regex_match(v, m, range) || std::stod(m[1]) > std::stod(m[3]))
                   throw CLI::ValidationError("--touch-stuck", "'" + v + "' is not A-B seconds with A <= B");
               f.touch_stuck_from_s = std::stod(m[1]);
               f.touch_stuck_to_s = std::stod(m[3]);
           },
           "fault: the touch sensor reads pressed from A to B seconds")
        ->group("Faults");
    app.add_option("--imbalance", f.motor_imbalance, "fault: the right wheel gets (1 - F) of its power")
        ->check(finite)->check(CLI::Range(-1.0, 1.0))->group("Faults");
    app.add_option("--battery", f.battery_start_mv, "fault: start the battery at MV millivolts")
        ->check(finite)->check(CLI::Range(1.0, 10000.0))->group("Faults");
}

} // namespace forager::cli
