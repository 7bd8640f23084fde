#include "verify/trace.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace forager::verify {

Trace path_to(const Graph& g, int node) {
    std::vector<int> edges;
    for (int n = node; g.nodes[static_cast<std::size_t>(n)].parent_edge >= 0;) {
        const int e = g.nodes[static_cast<std::size_t>(n)].parent_edge;
        edges.push_back(e);
        n = g.edges[static_cast<std::size_t>(e)].from;
    }
    Trace t;
    for (auto it = edges.rbegin(); it != edges.rend(); ++it) append(t, g, g.edges[static_cast<std::size_t>(*it)]);
    return t;
}

void append(Trace& t, const Graph& g, const Edge& e) {
    t.steps.push_back({e.v, e.row, g.nodes[static_cast<std::size_t>(e.to)].leaf});
}

namespace {
std::string changes(Predicates before, Predicates now, bool first) {
    std::string s;
    for (Pred p : kAllPreds) {
        if (first) {
            if (now[p]) s += (s.empty() ? "" : " ") + std::string(pred_name(p));
        } else if (before[p] != now[p]) {
            s += (s.empty() ? "" : " ") + std::string(now[p] ? "+" : "-") + pred_name(p);
        }
    }
    if (s.empty()) s = first ? "(nothing)" : "(same)";
    return s;
}
const std::string& path_of(const ChartGraph& g, int s) { return g.states[static_cast<std::size_t>(s)].path; }
} // namespace

std::string format(const Trace& t, const ChartGraph& g, int initial_leaf) {
    std::ostringstream o;
    int at = initial_leaf;
    Predicates prev;
    std::size_t width = 0;
    for (const auto& s : t.steps) width = std::max(width, path_of(g, s.leaf).size());
    width = std::max(width, path_of(g, initial_leaf).size());
    for (std::size_t i = 0; i < t.steps.size(); ++i) {
        const auto& s = t.steps[i];
        if (static_cast<int>(i) == t.cycle_start) o << "      -- cycle: from here the steps repeat forever --\n";
        std::string state = path_of(g, at);
        state.resize(width, ' ');
        o << "  " << (i + 1 < 10 ? " " : "") << i + 1 << "  " << state << "  " << changes(prev, s.v, i == 0);
        if (s.row >= 0) {
            const auto& r = g.rows[static_cast<std::size_t>(s.row)];
            o << "  --[" << r.guard << "]-->  " << path_of(g, s.leaf);
        } else {
            o << "  (no row fires)";
        }
        o << "\n";
        prev = s.v;
        at = s.leaf;
    }
    return o.str();
}

nlohmann::json to_json(const Trace& t, const ChartGraph& g, const std::string& check, const std::string& summary) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : t.steps) {
        nlohmann::json inputs = nlohmann::json::array();
        for (Pred p : kAllPreds)
            if (s.v[p]) inputs.push_back(pred_name(p));
        nlohmann::json step = {{"inputs", inputs}, {"row", s.row}, {"state", path_of(g, s.leaf)}};
        if (s.row >= 0) {
            const auto& r = g.rows[static_cast<std::size_t>(s.row)];
            step["guard"] = r.guard;
            step["negotiator"] = r.negotiator;
        }
        steps.push_back(step);
    }
    return {{"forager_trace", 1}, {"chart", g.name}, {"check", check}, {"summary", summary},
            {"steps", steps},     {"cycle_start", t.cycle_start}};
}

Trace trace_from_json(const nlohmann::json& j, const ChartGraph& g) {
    if (!j.is_object() || !j.contains("forager_trace")) throw std::runtime_error("not a forager trace (no 'forager_trace' key)");
    if (j.value("chart", "") != g.name)
        throw std::runtime_error("trace is for chart '" + j.value("chart", "?") + "', not '" + g.name + "'");
    Trace t;
    t.cycle_start = j.value("cycle_start", -1);
    const auto& steps = j.at("steps");
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const auto& s = steps[i];
        const std::string where = "step " + std::to_string(i + 1);
        TraceStep step;
        for (const auto& name : s.at("inputs")) {
            bool known = false;
            for (Pred p : kAllPreds)
                if (name.get<std::string>() == pred_name(p)) {
                    step.v.set(p);
                    known = true;
                }
            if (!known) throw std::runtime_error(where + ": unknown input '" + name.get<std::string>() + "'");
        }
        step.row = s.at("row").get<int>();
        if (step.row >= static_cast<int>(g.rows.size())) throw std::runtime_error(where + ": no row " + std::to_string(step.row));
        step.leaf = g.find_state(s.at("state").get<std::string>());
        if (step.leaf < 0) throw std::runtime_error(where + ": unknown state '" + s.at("state").get<std::string>() + "'");
        t.steps.push_back(step);
    }
    return t;
}

std::string replay(const Trace& t, Chart& chart) {
    chart.restart();
    const ChartGraph& g = chart.graph();
    // A lasso's cycle is fed twice: it must come back to where it started.
    std::vector<std::size_t> order(t.steps.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (t.cycle_start >= 0)
        for (std::size_t i = static_cast<std::size_t>(t.cycle_start); i < t.steps.size(); ++i) order.push_back(i);
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        const auto& s = t.steps[i];
        const int row = chart.step(s.v);
        const int leaf = chart.active().leaf();
        if (row != s.row || leaf != s.leaf) {
            std::ostringstream o;
            o << "step " << i + 1 << ": expected row " << s.row << " to " << path_of(g, s.leaf) << ", got row " << row
              << " to " << path_of(g, leaf);
            return o.str();
        }
    }
    return "";
}

} // namespace forager::verify
