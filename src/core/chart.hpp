#pragma once
// The interface of a compiled statechart: what the controller runs, what the
// checker explores and what every drawing and export describes. Core owns it
// and statecharts/ implements it (as Box2D owns b2ContactListener): the
// ChartGraph is read off a Boost.MSM transition table (statecharts/msm_reflect.hpp),
// never written by hand.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/params.hpp"
#include "core/phase.hpp"
#include "core/predicates.hpp"

namespace forager {

struct StateInfo {
    std::string name;          // "EdgeFollow"
    std::string path;          // "Night/Return/EdgeFollow" ("" for the root)
    int parent = -1;           // index of the enclosing state; -1 for the root
    int depth = 0;             // 0 root, 1 top-level, ...
    bool composite = false;    // has its own transition table (a submachine)
    int initial_child = -1;    // composite: where entering it starts
    std::vector<int> children; // composite: child index by MSM state id
    std::vector<int> rows;     // composite: its table, as indices into ChartGraph::rows
    Phase phase = Phase::Wander;              // leaf: what it does
    AdvancedBehavior advanced = AdvancedBehavior::Search; // the advanced behavior (Table 1) it belongs to
    bool heads_home = false;                  // a way home (Scan for Hive): Return
    bool delivers = false;                    // leaf: the release at the hive (not a gripper opened elsewhere)
};

// A row's guard as a function of one valuation: the compiled expression's
// eval, or a table of its value at every valuation (the edited rows of
// `forager mutate`, verify/mutate.hpp).
class GuardFn {
public:
    GuardFn() = default;
    GuardFn(bool (*fn)(Predicates)) : fn_(fn) {} // NOLINT(google-explicit-constructor): a compiled guard is a GuardFn
    explicit GuardFn(std::shared_ptr<const std::vector<bool>> table) : table_(std::move(table)) {}
    bool operator()(Predicates v) const { return fn_ != nullptr ? fn_(v) : (*table_)[v.bits]; }
    bool empty() const { return fn_ == nullptr && table_ == nullptr; }

private:
    bool (*fn_)(Predicates) = nullptr;
    std::shared_ptr<const std::vector<bool>> table_; // [valuation bits]
};

struct RowInfo {
    int machine = 0;             // the composite whose table holds the row (0 = root)
    int position = 0;            // row number within that table
    int source = -1;             // state indices
    int target = -1;
    std::string negotiator;      // the negotiator it is attributed to ("" for sequencing)
    std::string guard;           // as written in the table, e.g. "N3 && obj"
    std::string guard_expanded;  // every name replaced by its definition
    std::uint16_t support = 0;   // predicates the guard reads
    GuardFn eval;
};

struct NamedInfo {
    std::string name;     // "N3"
    std::string sentence; // the paper's words (or forager's reading)
    std::string expr;     // "obj || work_over || batt_low"
    std::uint16_t support = 0;
    bool (*eval)(Predicates) = nullptr;
};

struct ChartGraph {
    std::string name;                // "paper", "fixed"
    std::vector<StateInfo> states;   // [0] is the root (the chart itself)
    std::vector<RowInfo> rows;
    std::vector<NamedInfo> named;    // named expressions used by the rows, first use first
    int find_state(std::string_view path) const; // -1 if none
    // The rows leaving `source`, in the order Boost.MSM tries them when the tick
    // reaches its table: the table's last row first, and the first whose guard
    // holds fires (an active submachine's own table goes before its parent's).
    // The one statement of MSM's priority that the exports copy (SCXML, Promela).
    std::vector<int> tried_rows(int source) const;
};

// The active states from the top level down to the leaf (root excluded).
inline constexpr int kMaxDepth = 6;
struct ActivePath {
    std::array<std::int16_t, kMaxDepth> state{};
    int depth = 0;
    int leaf() const { return state[static_cast<std::size_t>(depth - 1)]; }
    int top() const { return state[0]; }
    friend bool operator==(const ActivePath& a, const ActivePath& b) {
        if (a.depth != b.depth) return false;
        for (int i = 0; i < a.depth; ++i)
            if (a.state[static_cast<std::size_t>(i)] != b.state[static_cast<std::size_t>(i)]) return false;
        return true;
    }
};

class Chart {
public:
    virtual ~Chart() = default;
    virtual const ChartGraph& graph() const = 0;
    virtual std::unique_ptr<Chart> clone() const = 0;
    // Becomes a copy of `other`, which must be the same chart (no allocation:
    // the checker's inner loop).
    virtual void copy_from(const Chart& other) = 0;
    // Back to the initial configuration.
    virtual void restart() = 0;
    // Feeds one valuation of the predicates (one control tick). Returns the
    // index in graph().rows of the row that fired, or -1 if none did.
    virtual int step(Predicates p) = 0;
    virtual ActivePath active() const = 0;

    std::string active_path() const { return graph().states[static_cast<std::size_t>(active().leaf())].path; }
};

} // namespace forager
