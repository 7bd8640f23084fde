#pragma once
// Reads a ChartGraph off a compiled Boost.MSM machine (states, submachines,
// rows, guards) and wraps the machine behind the Chart interface. Everything
// drawn, checked or exported about a chart comes from here.
#include <algorithm>
#include <boost/mpl/for_each.hpp>
#include <boost/mpl/size.hpp>
#include <boost/type_traits/add_pointer.hpp>
#include <string>
#include <type_traits>

#include "core/chart.hpp"
#include "statecharts/msm_rows.hpp"

namespace forager::msm_reflect {

namespace mpl = boost::mpl;
namespace back = boost::msm::back;

template <class M> using state_set = typename back::generate_state_set<typename M::stt>::type;
template <class M, class S> inline constexpr int state_id = back::get_state_id<typename M::stt, S>::value;
template <class S> inline constexpr bool is_composite = back::is_composite_state<S>::value;

template <class S, class = void> struct phase_of { static constexpr Phase value = Phase::Wander; };
template <class S> struct phase_of<S, std::void_t<decltype(S::phase)>> { static constexpr Phase value = S::phase; };
template <class S, class = void> struct heads_home : std::false_type {};
template <class S> struct heads_home<S, std::void_t<decltype(S::heads_home)>> : std::bool_constant<S::heads_home> {};
template <class S, class = void> struct delivers : std::false_type {};
template <class S> struct delivers<S, std::void_t<decltype(S::delivers)>> : std::bool_constant<S::delivers> {};
template <class S, class = void> struct has_mission : std::false_type {};
template <class S> struct has_mission<S, std::void_t<decltype(S::advanced)>> : std::true_type {};

template <class M>
void read_machine(ChartGraph& g, int self);

template <class M, class S>
int add_state(ChartGraph& g, int parent) {
    StateInfo s;
    s.name = S::name;
    s.parent = parent;
    s.depth = g.states[static_cast<std::size_t>(parent)].depth + 1;
    const std::string& pp = g.states[static_cast<std::size_t>(parent)].path;
    s.path = pp.empty() ? s.name : pp + "/" + s.name;
    s.composite = is_composite<S>;
    s.phase = phase_of<S>::value;
    s.heads_home = heads_home<S>::value;
    s.delivers = delivers<S>::value;
    // A top-level state names its advanced behavior; everything inside it
    // belongs to that behavior (Return is Collect Object at the top level but
    // Return to Hive inside Night).
    if constexpr (has_mission<S>::value) {
        if (s.depth == 1) s.advanced = S::advanced;
    }
    if (s.depth > 1) s.advanced = g.states[static_cast<std::size_t>(parent)].advanced;
    g.states.push_back(s);
    return static_cast<int>(g.states.size()) - 1;
}

template <class E>
void add_named(ChartGraph& g) {
    E::each_named([&](auto* n) {
        using N = std::remove_pointer_t<decltype(n)>;
        for (const auto& k : g.named)
            if (k.name == N::name) return;
        g.named.push_back({N::name, N::sentence, expr::to_string<typename N::expr>(expr::Style::named),
                           N::expr::support, &N::expr::eval});
    });
}

template <class M>
void read_machine(ChartGraph& g, int self) {
    constexpr int n = mpl::size<state_set<M>>::value;
    g.states[static_cast<std::size_t>(self)].children.assign(n, -1);
    // States in MSM id order, so indices and drawings are stable.
    for (int want = 0; want < n; ++want) {
        mpl::for_each<state_set<M>, boost::add_pointer<mpl::_1>>([&](auto* p) {
            using S = std::remove_pointer_t<decltype(p)>;
            if (state_id<M, S> != want) return;
            const int idx = add_state<M, S>(g, self);
            g.states[static_cast<std::size_t>(self)].children[static_cast<std::size_t>(want)] = idx;
            if constexpr (is_composite<S>) read_machine<S>(g, idx);
        });
    }
    const auto& kids = g.states[static_cast<std::size_t>(self)].children;
    g.states[static_cast<std::size_t>(self)].initial_child =
        kids[static_cast<std::size_t>(state_id<M, typename M::initial_state>)];

    int position = 0;
    mpl::for_each<typename M::transition_table, boost::add_pointer<mpl::_1>>([&](auto* r) {
        using R = std::remove_pointer_t<decltype(r)>;
        using E = typename R::Guard::guard_expr;
        const auto& children = g.states[static_cast<std::size_t>(self)].children;
        RowInfo row;
        row.machine = self;
        row.position = position++;
        row.source = children[static_cast<std::size_t>(state_id<M, typename R::Source>)];
        row.target = children[static_cast<std::size_t>(state_id<M, typename R::Target>)];
        row.negotiator = expr::first_named<E>::value;
        row.guard = expr::to_string<E>(expr::Style::named);
        row.guard_expanded = expr::to_string<E>(expr::Style::expanded);
        row.support = E::support;
        row.eval = &E::eval;
        msm_rows::row_position<M, typename R::Source, typename R::Target, E> = row.position;
        g.states[static_cast<std::size_t>(self)].rows.push_back(static_cast<int>(g.rows.size()));
        g.rows.push_back(row);
        add_named<E>(g);
    });
}

template <class Top>
ChartGraph read_graph(const char* name) {
    ChartGraph g;
    g.name = name;
    StateInfo root;
    root.name = name;
    root.composite = true;
    g.states.push_back(root);
    read_machine<Top>(g, 0);
    std::sort(g.named.begin(), g.named.end(), [](const NamedInfo& a, const NamedInfo& b) { return a.name < b.name; });
    return g;
}

// Fills the active path; if `fired` names a row, returns its index in g.rows.
template <class M>
int read_active(const M& m, const ChartGraph& g, int self, ActivePath& out, const msm_rows::FiredRow& fired) {
    int row = -1;
    if (fired.machine == static_cast<const void*>(&m))
        row = g.states[static_cast<std::size_t>(self)].rows[static_cast<std::size_t>(fired.position)];
    const int id = m.current_state()[0];
    const int idx = g.states[static_cast<std::size_t>(self)].children[static_cast<std::size_t>(id)];
    out.state[static_cast<std::size_t>(out.depth++)] = static_cast<std::int16_t>(idx);
    mpl::for_each<state_set<M>, boost::add_pointer<mpl::_1>>([&](auto* p) {
        using S = std::remove_pointer_t<decltype(p)>;
        if constexpr (is_composite<S>)
            if (state_id<M, S> == id) {
                const int inner = read_active(m.template get_state<const S&>(), g, idx, out, fired);
                if (inner >= 0) row = inner;
            }
    });
    return row;
}

// A compiled chart behind the Chart interface.
template <class Top>
class MsmChart final : public Chart {
public:
    explicit MsmChart(const ChartGraph& g) : graph_(&g) { machine_.start(); }
    const ChartGraph& graph() const override { return *graph_; }
    std::unique_ptr<Chart> clone() const override { return std::make_unique<MsmChart>(*this); }
    void copy_from(const Chart& other) override {
        machine_ = static_cast<const MsmChart&>(other).machine_;
    }
    void restart() override {
        machine_ = Top();
        machine_.start();
    }
    int step(Predicates p) override {
        msm_rows::FiredRow fired;
        machine_.process_event(msm_rows::Tick{p, &fired});
        if (fired.machine == nullptr) return -1;
        // The machine that fired is still active: find it on the active path.
        ActivePath a;
        return read_active(machine_, *graph_, 0, a, fired);
    }
    ActivePath active() const override {
        ActivePath a;
        read_active(machine_, *graph_, 0, a, msm_rows::FiredRow{});
        return a;
    }

private:
    const ChartGraph* graph_;
    Top machine_;
};

// A new instance of the chart compiled from `Top`; its graph is read off the
// table once per chart type (and per strategy the type encodes).
template <class Top>
std::unique_ptr<Chart> make_instance(const char* name) {
    static const ChartGraph graph = read_graph<Top>(name);
    return std::make_unique<MsmChart<Top>>(graph);
}

} // namespace forager::msm_reflect
