#include "verify/mutate.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <set>
#include <thread>
#include <utility>

#include "spec/bool_expr.hpp"
#include "spec/valuation_set.hpp"
#include "verify/checks.hpp"
#include "verify/explore.hpp"
#include "verify/table_chart.hpp"

namespace forager::verify {
using spec::BoolExpr;
using spec::parse_bool_expr;
using spec::print;
namespace {

// --- the edited guards: every tree with one node replaced ---
struct Edit {
    BoolExpr guard;
    std::string what;
};
using Local = std::function<std::vector<Edit>(const BoolExpr&)>;

// Local edits of e itself, then of each descendant (not below a node for
// which `leaf` is true: a negated atom is one literal).
std::vector<Edit> one_edit(const BoolExpr& e, const Local& local, const std::function<bool(const BoolExpr&)>& leaf) {
    std::vector<Edit> out = local(e);
    if (leaf(e)) return out;
    for (std::size_t k = 0; k < e.kids.size(); ++k)
        for (Edit& inner : one_edit(e.kids[k], local, leaf)) {
            BoolExpr copy = e;
            copy.kids[k] = std::move(inner.guard);
            out.push_back({std::move(copy), std::move(inner.what)});
        }
    return out;
}

bool literal(const BoolExpr& e) {
    return e.op == BoolExpr::Op::atom || (e.op == BoolExpr::Op::negation && e.kids[0].op == BoolExpr::Op::atom);
}

std::vector<Edit> drops(const BoolExpr& whole) {
    auto local = [](const BoolExpr& e) {
        std::vector<Edit> out;
        if (e.op != BoolExpr::Op::conjunction) return out;
        for (std::size_t k = 0; k < e.kids.size(); ++k) {
            BoolExpr rest = e;
            rest.kids.erase(rest.kids.begin() + static_cast<std::ptrdiff_t>(k));
            if (rest.kids.size() == 1) rest = BoolExpr(rest.kids[0]);
            out.push_back({std::move(rest), "drop '" + print(e.kids[k]) + "'"});
        }
        return out;
    };
    std::vector<Edit> out = one_edit(whole, local, [](const BoolExpr&) { return false; });
    if (whole.op != BoolExpr::Op::conjunction) out.insert(out.begin(), Edit{BoolExpr{}, "drop the whole guard (true)"});
    return out;
}

std::vector<Edit> negations(const BoolExpr& whole) {
    auto local = [](const BoolExpr& e) {
        std::vector<Edit> out;
        if (e.op == BoolExpr::Op::atom) {
            BoolExpr n;
            n.op = BoolExpr::Op::negation;
            n.kids.push_back(e);
            out.push_back({std::move(n), "negate '" + e.atom + "'"});
        } else if (literal(e)) {
            out.push_back({e.kids[0], "negate '!" + e.kids[0].atom + "'"});
        }
        return out;
    };
    return one_edit(whole, local, literal);
}

std::vector<Edit> additions(const BoolExpr& whole) {
    std::vector<Edit> out;
    for (Pred p : kAllPreds)
        for (const bool negated : {false, true}) {
            BoolExpr atom;
            atom.op = BoolExpr::Op::atom;
            atom.atom = pred_name(p);
            if (negated) {
                BoolExpr n;
                n.op = BoolExpr::Op::negation;
                n.kids.push_back(atom);
                atom = n;
            }
            BoolExpr g = whole;
            if (g.op != BoolExpr::Op::conjunction) {
                BoolExpr c;
                c.op = BoolExpr::Op::conjunction;
                c.kids.push_back(std::move(g));
                g = std::move(c);
            }
            g.kids.push_back(atom);
            out.push_back({std::move(g), "add '&& " + print(atom) + "'"});
        }
    return out;
}

// --- the mutated tables ---
std::string row_name(const ChartGraph& g, int r) {
    const RowInfo& row = g.rows[static_cast<std::size_t>(r)];
    return "row " + std::to_string(r) + " " + g.states[static_cast<std::size_t>(row.source)].path + " -> " +
           g.states[static_cast<std::size_t>(row.target)].path + " '" + row.guard + "'";
}

void set_guard(ChartGraph& g, int r, const BoolExpr& e) {
    RowInfo& row = g.rows[static_cast<std::size_t>(r)];
    row.guard = row.guard_expanded = print(e);
    row.support = spec::support_of(e);
    const spec::ValuationSet set(e);
    auto table = std::make_shared<std::vector<bool>>(kValuations);
    for (unsigned v = 0; v < kValuations; ++v) (*table)[v] = set.contains(Predicates{static_cast<std::uint16_t>(v)});
    row.eval = GuardFn(std::move(table));
}

void delete_row(ChartGraph& g, int r) {
    g.rows.erase(g.rows.begin() + r);
    for (auto& s : g.states) {
        std::vector<int> kept;
        for (int x : s.rows)
            if (x != r) kept.push_back(x > r ? x - 1 : x);
        s.rows = std::move(kept);
    }
}

bool co_enabled(const RowInfo& a, const RowInfo& b) {
    for (unsigned v = 0; v < kValuations; ++v)
        if (a.eval(Predicates{static_cast<std::uint16_t>(v)}) && b.eval(Predicates{static_cast<std::uint16_t>(v)})) return true;
    return false;
}

using Sink = std::function<void(const std::string& what, const std::function<void(ChartGraph&)>& edit)>;

void guard_mutants(const ChartGraph& g, std::vector<Edit> (*edits)(const BoolExpr&), const Sink& add) {
    for (std::size_t r = 0; r < g.rows.size(); ++r) {
        const BoolExpr guard = parse_bool_expr(g.rows[r].guard_expanded);
        for (Edit& e : edits(guard)) {
            auto edited = std::make_shared<BoolExpr>(std::move(e.guard));
            add(row_name(g, static_cast<int>(r)) + ": " + e.what,
                [r, edited](ChartGraph& m) { set_guard(m, static_cast<int>(r), *edited); });
        }
    }
}

} // namespace

const std::vector<std::string>& mutation_operators() {
    static const std::vector<std::string> ops = {"delete-row", "drop-conjunct", "negate-literal", "add-conjunct", "retarget", "swap-rows"};
    return ops;
}

std::vector<Mutant> mutants_of(const ChartGraph& g, const std::vector<std::string>& ops) {
    std::vector<Mutant> out;
    std::string op;
    const Sink add = [&](const std::string& what, const std::function<void(ChartGraph&)>& edit) {
        if (!ops.empty() && std::find(ops.begin(), ops.end(), op) == ops.end()) return;
        auto m = std::make_shared<ChartGraph>(g);
        edit(*m);
        out.push_back({op, what, std::move(m)});
    };
    op = "delete-row";
    for (std::size_t r = 0; r < g.rows.size(); ++r)
        add(row_name(g, static_cast<int>(r)) + ": deleted", [r](ChartGraph& m) { delete_row(m, static_cast<int>(r)); });
    op = "drop-conjunct";
    guard_mutants(g, drops, add);
    op = "negate-literal";
    guard_mutants(g, negations, add);
    op = "add-conjunct";
    guard_mutants(g, additions, add);
    op = "retarget";
    for (std::size_t r = 0; r < g.rows.size(); ++r)
        for (int sibling : g.states[static_cast<std::size_t>(g.rows[r].machine)].children) {
            if (sibling == g.rows[r].target) continue;
            add(row_name(g, static_cast<int>(r)) + ": target " + g.states[static_cast<std::size_t>(sibling)].path,
                [r, sibling](ChartGraph& m) { m.rows[r].target = sibling; });
        }
    op = "swap-rows";
    for (std::size_t s = 0; s < g.states.size(); ++s) {
        const auto& table = g.states[s].rows;
        for (std::size_t i = 0; i < table.size(); ++i)
            for (std::size_t j = i + 1; j < table.size(); ++j) {
                const RowInfo& a = g.rows[static_cast<std::size_t>(table[i])];
                const RowInfo& b = g.rows[static_cast<std::size_t>(table[j])];
                if (a.source != b.source || !co_enabled(a, b)) continue;
                add(row_name(g, table[i]) + " and " + row_name(g, table[j]) + ": swapped",
                    [s, i, j](ChartGraph& m) { std::swap(m.states[s].rows[i], m.states[s].rows[j]); });
            }
    }
    return out;
}

namespace {

ActivePath path_of(const ChartGraph& g, int leaf) {
    ActivePath a;
    a.depth = g.states[static_cast<std::size_t>(leaf)].depth;
    for (int s = leaf; s > 0; s = g.states[static_cast<std::size_t>(s)].parent)
        a.state[static_cast<std::size_t>(g.states[static_cast<std::size_t>(s)].depth - 1)] = static_cast<std::int16_t>(s);
    return a;
}

} // namespace

// Every step of the chart's explored graph, taken by the mutant: the same
// row fired or not and the same leaf after. By induction on the steps the
// mutant then explores this very graph.
bool behaves_alike(const Graph& explored, const ChartGraph& mutant) {
    TableChart m(std::shared_ptr<const ChartGraph>(&mutant, [](const ChartGraph*) {}));
    for (const Edge& e : explored.edges) {
        m.set_active(path_of(mutant, explored.nodes[static_cast<std::size_t>(e.from)].leaf));
        const int row = m.step(e.v);
        if ((row >= 0) != (e.row >= 0) || m.active().leaf() != explored.nodes[static_cast<std::size_t>(e.to)].leaf) return false;
    }
    return true;
}

namespace {

std::set<std::string> violated(const Report& r) {
    std::set<std::string> out;
    for (const auto& c : r.checks)
        if (!c.holds()) out.insert(c.name);
    for (const auto& q : r.requirements)
        if (!q.holds()) out.insert(q.req->id);
    return out;
}

} // namespace

MutationRun mutate(const Chart& chart, int jobs, const std::vector<std::string>& ops) {
    const auto& known = mutation_operators();
    for (const auto& op : ops)
        if (std::find(known.begin(), known.end(), op) == known.end())
            throw std::invalid_argument("unknown mutation operator '" + op + "'");
    const auto t0 = std::chrono::steady_clock::now();
    MutationRun run;
    auto initial = chart.clone();
    initial->restart();
    const ChartGraph& g = initial->graph();
    run.chart = g.name;
    run.mutants = mutants_of(g, ops);
    run.results.resize(run.mutants.size());
    const std::set<std::string> broken = violated(check_chart(*initial));
    const ChartFacts facts(g);
    const Graph explored = explore(*initial, facts);

    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next++; i < run.mutants.size(); i = next++) {
            MutantResult& res = run.results[i];
            const TableChart m(run.mutants[i].graph);
            for (const auto& name : violated(check_chart(m)))
                if (!broken.count(name)) res.killed_by.push_back(name);
            res.fate = !res.killed_by.empty()                      ? Fate::killed
                       : behaves_alike(explored, *run.mutants[i].graph) ? Fate::equivalent
                                                                   : Fate::survived;
        }
    };
    std::vector<std::thread> pool;
    for (int k = 1; k < jobs; ++k) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return run;
}

} // namespace forager::verify
