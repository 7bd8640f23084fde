#include "verify/requirements.hpp"

namespace forager::verify {
namespace {

// One finding per leaf in scope: the first explored step from it that breaks r.
std::vector<Finding> violations(const Requirement& r, const spec::ResolvedRequirement& x, const ChartFacts& f, const Graph& g) {
    std::vector<Finding> out;
    std::vector<bool> reported(f.g.states.size());
    for (const Node& n : g.nodes) {
        const auto from = static_cast<std::size_t>(n.leaf);
        if (!x.scope[from] || reported[from]) continue;
        for (std::uint32_t ei = n.first_edge; ei < n.end_edge && !reported[from]; ++ei) {
            const Edge& e = g.edges[ei];
            const auto to = static_cast<std::size_t>(g.nodes[static_cast<std::size_t>(e.to)].leaf);
            if (!x.broken(n.leaf, e.v, static_cast<int>(to))) continue;
            reported[from] = true;
            Finding fd;
            fd.summary = "in " + f.path(static_cast<int>(from)) + " under {" + to_string(e.v) + "} the robot went to " +
                         f.path(static_cast<int>(to)) + (x.remains ? std::string(", not staying there") : ", not " + std::string(r.response));
            fd.trace = path_to(g, e.from);
            append(fd.trace, g, e);
            out.push_back(fd);
        }
    }
    return out;
}
} // namespace

std::vector<RequirementResult> check_requirements(const ChartFacts& f, const Graph& g) {
    std::vector<RequirementResult> out;
    for (const auto& r : requirements()) {
        RequirementResult res;
        res.req = &r;
        res.check = {r.id, fret_sentence(r), {}};
        res.not_applicable = not_applicable(r, f.g.name);
        const spec::ResolvedRequirement x = spec::resolve(r, f.g);
        res.scope_leaves = x.leaves;
        if (!res.not_applicable) res.check.findings = violations(r, x, f, g);
        out.push_back(std::move(res));
    }
    return out;
}

} // namespace forager::verify
