#include "sim/recording.hpp"

#include <algorithm>

namespace forager::sim {

int Recording::state_index(const std::string& path) {
    const auto it = std::find(states.begin(), states.end(), path);
    if (it != states.end()) return static_cast<int>(it - states.begin());
    states.push_back(path);
    return static_cast<int>(states.size() - 1);
}

std::string top_state(const std::string& path) { return path.substr(0, path.find('/')); }

} // namespace forager::sim
