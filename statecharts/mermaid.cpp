#include "statecharts/mermaid.hpp"

#include <algorithm>
#include <sstream>

namespace forager {
namespace {

// Mermaid ids are global to the diagram: a state is named by its path, '_'
// for '/' (two leaves called Backoff are different states).
std::string id(const StateInfo& s) {
    std::string out = s.path;
    std::replace(out.begin(), out.end(), '/', '_');
    return out;
}

// An edge label: Mermaid ends a statement at ';' and reads '#' as the start of
// an entity, so both are written as entities (#59; #35;).
std::string label(const std::string& guard) {
    std::string out;
    for (char c : guard) {
        if (c == ';') out += "#59;";
        else if (c == '#') out += "#35;";
        else out += c;
    }
    return out;
}

void write_state(std::ostringstream& o, const ChartGraph& g, int s, int indent) {
    const auto& st = g.states[static_cast<std::size_t>(s)];
    const std::string pad(static_cast<std::size_t>(indent) * 2, ' ');
    if (!st.composite) {
        o << pad << "state \"" << st.name << "\" as " << id(st) << "\n";
        return;
    }
    const bool root = s == 0;
    if (!root) o << pad << "state \"" << st.name << "\" as " << id(st) << " {\n";
    const std::string in = root ? pad : pad + "  ";
    o << in << "[*] --> " << id(g.states[static_cast<std::size_t>(st.initial_child)]) << "\n";
    for (int c : st.children) write_state(o, g, c, root ? indent : indent + 1);
    // A table's rows inside its composite: Mermaid places an edge's states
    // where they first appear.
    for (int r : st.rows) {
        const auto& row = g.rows[static_cast<std::size_t>(r)];
        o << in << id(g.states[static_cast<std::size_t>(row.source)]) << " --> "
          << id(g.states[static_cast<std::size_t>(row.target)]) << " : " << label(row.guard) << "\n";
    }
    if (!root) o << pad << "}\n";
}

} // namespace

std::string to_mermaid(const ChartGraph& g) {
    std::ostringstream o;
    o << "---\ntitle: forager chart '" << g.name << "' (generated from its Boost.MSM table by forager export)\n---\n"
      << "stateDiagram-v2\n";
    write_state(o, g, 0, 1);
    if (!g.named.empty()) {
        o << "  note right of " << id(g.states[static_cast<std::size_t>(g.states[0].initial_child)]) << "\n";
        for (const auto& n : g.named) o << "    " << n.name << " = " << label(n.expr) << "\n";
        o << "  end note\n";
    }
    return o.str();
}

} // namespace forager
