#include <stdexcept>

#include "statecharts/charts.hpp"

namespace forager {

const std::vector<std::string>& chart_names() {
    static const std::vector<std::string> names = {"paper", "fixed", "fixed-v2", "fixed-v1", "safe-stop"};
    return names;
}

std::unique_ptr<Chart> make_chart(std::string_view name, ExitMode exit) {
    if (name == "paper") return make_paper_chart(exit);
    if (name == "fixed") return make_fixed_chart(exit);
    if (name == "fixed-v2") return make_fixed_v2_chart(exit);
    if (name == "fixed-v1") return make_fixed_v1_chart(exit);
    if (name == "safe-stop") return make_safe_stop_chart();
    std::string known;
    for (const auto& n : chart_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown chart '" + std::string(name) + "' (known: " + known + ")");
}

} // namespace forager
