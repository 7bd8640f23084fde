#include "core/chart.hpp"

namespace forager {

int ChartGraph::find_state(std::string_view path) const {
    for (std::size_t i = 0; i < states.size(); ++i)
        if (states[i].path == path) return static_cast<int>(i);
    return -1;
}

} // namespace forager
