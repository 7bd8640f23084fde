#include "falsify/property.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace forager::falsify {
namespace {
// Whether state `s` is `ancestor` or lies inside it.
bool within(const ChartGraph& g, int s, int ancestor) {
    for (; s >= 0; s = g.states[static_cast<std::size_t>(s)].parent)
        if (s == ancestor) return true;
    return false;
}

Property parse_one(const std::string& name, const ChartGraph& g) {
    const auto& known = sim::property_names();
    if (std::find(known.begin(), known.end(), name) != known.end()) return {name, -1};
    if (name.rfind("cover:", 0) == 0) {
        const std::string digits = name.substr(6);
        const bool number = !digits.empty() && digits.size() < 6 &&
                            std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
        const int row = number ? std::stoi(digits) : -1;
        if (row < 0 || row >= static_cast<int>(g.rows.size()))
            throw std::invalid_argument("--property: '" + name + "': chart '" + g.name + "' has rows 0.." +
                                        std::to_string(g.rows.size() - 1));
        return {name, row};
    }
    std::string all;
    for (const auto& k : known) all += k + ", ";
    throw std::invalid_argument("--property: unknown property '" + name + "' (known: " + all + "cover:ROW)");
}
} // namespace

std::vector<Property> parse_properties(const std::string& list, const ChartGraph& g) {
    std::vector<Property> out;
    std::stringstream in(list);
    for (std::string name; std::getline(in, name, ',');) out.push_back(parse_one(name, g));
    if (out.empty()) throw std::invalid_argument("--property: no property given");
    return out;
}

double property_margin(const Property& p, const sim::MissionResult& r, const ChartGraph& g) {
    if (p.row < 0) {
        const sim::Margin* m = r.margin(p.name);
        if (m == nullptr) throw std::logic_error("no margin for property '" + p.name + "'");
        return m->value;
    }
    if (static_cast<std::size_t>(p.row) < r.rows_fired.size() && r.rows_fired[static_cast<std::size_t>(p.row)] > 0) return -1;
    const int source = g.rows[static_cast<std::size_t>(p.row)].source;
    long entries = 0;
    for (std::size_t i = 0; i < r.rows_fired.size() && i < g.rows.size(); ++i)
        if (within(g, g.rows[i].target, source)) entries += r.rows_fired[i];
    return 1.0 / (1.0 + static_cast<double>(entries));
}

sim::Margin property_detail(const Property& p, const sim::MissionResult& r, const ChartGraph& g) {
    if (p.row < 0) return *r.margin(p.name);
    sim::Margin m;
    m.property = p.name;
    m.value = property_margin(p, r, g);
    m.t = r.sim_s;
    const auto& row = g.rows[static_cast<std::size_t>(p.row)];
    m.why = "row " + std::to_string(p.row) + " (" + g.states[static_cast<std::size_t>(row.source)].path + " --[" + row.guard +
            "]--> " + g.states[static_cast<std::size_t>(row.target)].path + ")" + (m.value < 0 ? " fired" : " never fired");
    return m;
}

} // namespace forager::falsify
