#include "verify/promela.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <regex>
#include <sstream>

#include "spec/invariants.hpp"
#include "verify/requirements.hpp"
#include "verify/model.hpp"

namespace forager::verify {
namespace {

std::string m(int c) { return "m" + std::to_string(c); }
std::string num(int v) { return std::to_string(v); }
std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
    return s;
}
// Appends `term` to the disjunction `s`.
void add_or(std::string& s, const std::string& term) { s += (s.empty() ? "" : " || ") + term; }

// "(x == 3 || x == 9)" over the leaves satisfying `pick`, or "false".
std::string set_macro(const ChartGraph& g, const std::function<bool(const StateInfo&)>& pick) {
    std::string s;
    for (std::size_t i = 1; i < g.states.size(); ++i)
        if (!g.states[i].composite && pick(g.states[i])) add_or(s, "x == " + num(static_cast<int>(i)));
    return s.empty() ? "false" : "(" + s + ")";
}

// Writes the model section by section, in file order (to_promela): the
// declarations, the macros, the chart's inlines, the environment's inline, the
// robot process (which writes the asserts in place), the ltl claims.
struct Writer {
    const ChartGraph& g;   // the chart written
    std::ostringstream o;  // the model so far

    const StateInfo& st(int i) const { return g.states[static_cast<std::size_t>(i)]; }
    std::string active(int c) const;
    // declarations and macros
    void declarations();
    void set_macros();
    void row_macros();
    // the chart's inlines
    void enter_inline(int c);
    void step_inline(int c);
    void leaf_of(int c, const std::string& indent);
    void chart_inlines();
    // the environment
    void choose_inputs();
    void remember();
    void freeze();
    // the robot process
    void robot();
    void tick_facts();
    void forget();
    // the claims
    void conflict_asserts();
    void invariant_asserts();
    void requirement_flags();
    void ltl_claims();
};

// The composite c is active: "m0 == 2 && m2 == 5" ("true" for the root).
std::string Writer::active(int c) const {
    std::string s;
    for (int a = c; a > 0; a = st(a).parent) s += (s.empty() ? "" : " && ") + m(st(a).parent) + " == " + num(a);
    return s.empty() ? "true" : s;
}

// --- declarations: the inputs, what the environment remembers, the chart's configuration ---
void Writer::declarations() {
    o << "/* forager: chart '" << g.name << "' as Promela, generated from its Boost.MSM transition table.\n"
      << "   States are numbered as in `forager summary`; rows as in the table (see verify/promela.hpp). */\n\n";
    o << "/* inputs: the predicate valuation of one tick */\n";
    for (Pred p : kAllPreds) o << "bool " << pred_name(p) << ";\n";
    o << "\n/* what the environment remembers (verify/model.hpp) */\n"
      << "bool e_batt, e_work, e_reset = true, e_fresh = true, e_elapsed, e_holding;\n"
      << "/* livelock: from some tick on the world is frozen */\n"
      << "bool frozen";
    for (Pred p : kSensors) o << ", f_" << pred_name(p);
    o << ";\n"
      << "/* the active child of each composite; the active leaf before and after a tick */\n";
    for (std::size_t c = 0; c < g.states.size(); ++c)
        if (g.states[c].composite) o << "byte " << m(static_cast<int>(c)) << ";\n";
    o << "byte leaf, before;\nshort fired;\n"
      << "/* what the last tick did, for the ltl formulas */\n"
      << "bool s_fair, s_time, s_hive_line, homing, dl_hold, l1_hold, l2_hold, fair_tick;\nbyte fc;\n"
      << "#ifdef CHECK_REQUIREMENTS\n/* per requirement: the last tick broke it (spec/requirements.cpp) */\nbool";
    for (std::size_t k = 0; k < requirements().size(); ++k) o << (k ? ", " : " ") << requirement_flag(requirements()[k].id);
    o << ";\n#endif\n\n";
}

// --- macros: the named guards, then sets of leaves (by phase, ways home, timer) and of rows (progress) ---
void Writer::set_macros() {
    o << "/* named guards */\n";
    for (const auto& n : g.named) o << "#define " << n.name << " (" << n.expr << ")\n";
    o << "\n/* leaves by phase, ways home, and the progress rows */\n";
    for (Phase ph : kAllPhases)
        o << "#define IS_" << upper(phase_name(ph)) << "(x) " << set_macro(g, [ph](const StateInfo& s) { return s.phase == ph; }) << "\n";
    o << "#define STILL(x) " << set_macro(g, [](const StateInfo& s) { return !wheels_turn(s.phase); }) << "\n";
    o << "#define FINDS_HIVE(x) " << set_macro(g, [](const StateInfo& s) { return !s.composite && finds_hive(s.phase); }) << "\n";
    const ChartFacts facts(g);
    o << "#define HOMING(x) "
      << set_macro(g, [&](const StateInfo& s) { return facts.heads_home[static_cast<std::size_t>(g.find_state(s.path))]; }) << "\n";
    o << "#define BATTERY_LOW(x) " << set_macro(g, [](const StateInfo& s) { return s.advanced == AdvancedBehavior::BatteryLow; }) << "\n";
    std::string progress;
    for (std::size_t r = 0; r < g.rows.size(); ++r)
        if (facts.progress[r]) add_or(progress, "x == " + num(static_cast<int>(r)));
    o << "#define PROGRESS(x) " << (progress.empty() ? "false" : "(" + progress + ")") << "\n";
    // Each timer and the leaves it runs in, from core's timer_of (the table sense() uses).
    std::string timed, timer_now;
    for (Pred t : kTimers) {
        const std::string leaves = set_macro(g, [t](const StateInfo& s) { return !s.composite && timer_of(s.phase) == t; });
        o << "#define TIMER_" << pred_name(t) << "(x) " << leaves << "\n";
        add_or(timed, std::string("TIMER_") + pred_name(t) + "(x)");
        add_or(timer_now, std::string("(TIMER_") + pred_name(t) + "(x) && " + pred_name(t) + ")");
    }
    o << "#define TIMED(x) (" << timed << ")\n"
      << "#define TIMER_NOW(x) (" << timer_now << ")\n";
}

// --- macros: whether the row that fired needed the edge ---
void Writer::row_macros() {
    // Row guards with edge forced false: did the edge cause the row?
    std::string noedge;
    const std::regex edge_word("\\bedge\\b");
    for (std::size_t r = 0; r < g.rows.size(); ++r)
        if (g.rows[r].support & bit(Pred::edge))
            add_or(noedge, "(fired == " + num(static_cast<int>(r)) + " && (" +
                               std::regex_replace(g.rows[r].guard_expanded, edge_word, "false") + "))");
    o << "#define FIRED_WITHOUT_EDGE (" << (noedge.empty() ? "false" : noedge) << ")\n\n";
}

// --- the chart: per composite an enter and a step inline, and find_leaf ---
void Writer::enter_inline(int c) {
    o << "inline enter" << c << "() {\n  " << m(c) << " = " << st(c).initial_child << ";\n";
    if (st(st(c).initial_child).composite) o << "  enter" << st(c).initial_child << "();\n";
    o << "}\n";
}

// MSM: the active submachine sees the tick first; only if no row fired
// inside it are this table's rows tried, the last row of a source first.
void Writer::step_inline(int c) {
    const auto& s = st(c);
    o << "inline step" << c << "() {\n";
    bool any_child = false;
    for (int k : s.children) any_child = any_child || st(k).composite;
    if (any_child) {
        o << "  if\n";
        for (int k : s.children)
            if (st(k).composite) o << "  :: " << m(c) << " == " << k << " -> step" << k << "()\n";
        o << "  :: else -> skip\n  fi;\n";
    }
    o << "  if\n  :: fired < 0 ->\n    if\n";
    for (int src : s.children) {
        const std::vector<int> rows = g.tried_rows(src); // MSM's order: the first whose guard holds fires
        if (rows.empty()) continue;
        o << "    :: " << m(c) << " == " << src << " ->\n";
        std::string indent = "      ";
        for (int r : rows) {
            const auto& row = g.rows[static_cast<std::size_t>(r)];
            o << indent << "if\n" << indent << ":: (" << row.guard << ") -> fired = " << r << "; " << m(c) << " = "
              << row.target << (st(row.target).composite ? "; enter" + num(row.target) + "()" : "") << "\n"
              << indent << ":: else ->\n";
            indent += "  ";
        }
        o << indent << "skip\n";
        for (std::size_t i = rows.size(); i-- > 0;) o << std::string(6 + 2 * i, ' ') << "fi\n";
    }
    o << "    :: else -> skip\n    fi\n  :: else -> skip\n  fi\n}\n";
}

// find_leaf's body: down the active children of c to the active leaf.
void Writer::leaf_of(int c, const std::string& indent) {
    o << indent << "if\n";
    for (int k : st(c).children) {
        o << indent << ":: " << m(c) << " == " << k << " ->";
        if (st(k).composite) {
            o << "\n";
            leaf_of(k, indent + "  ");
        } else {
            o << " leaf = " << k << "\n";
        }
    }
    o << indent << "fi\n";
}

// The root's enter0 after the inner ones, as the model always had it.
void Writer::chart_inlines() {
    for (std::size_t c = 1; c < g.states.size(); ++c)
        if (g.states[c].composite) enter_inline(static_cast<int>(c));
    enter_inline(0);
    // Inner machines first in the file: Promela inlines expand textually.
    for (std::size_t c = g.states.size(); c-- > 0;)
        if (g.states[c].composite) step_inline(static_cast<int>(c));
    o << "inline find_leaf() {\n";
    leaf_of(0, "  ");
    o << "}\n\n";
}

// --- the environment: one tick's inputs, and what it remembers after the tick ---
void Writer::choose_inputs() {
    o << "/* choose one tick's inputs, as verify/model.cpp admits them */\n"
      << "inline choose_inputs() {\n"
      << "  if\n  :: frozen ->";
    for (std::size_t i = 0; i < kSensors.size(); ++i)
        o << (i ? ";" : "") << " " << pred_name(kSensors[i]) << " = f_" << pred_name(kSensors[i]);
    o << "\n  :: else ->\n";
    for (std::size_t i = 0; i < kSensors.size(); ++i) {
        const std::string n = pred_name(kSensors[i]);
        if (kSensors[i] == Pred::near_hive)
            o << "    if :: hive -> near_hive = true :: else -> if :: near_hive = true :: near_hive = false fi fi";
        else
            o << "    if :: " << n << " = true :: " << n << " = false fi";
        o << (i + 1 < kSensors.size() ? ";" : "") << (kSensors[i] == Pred::near_hive ? " /* hive implies near_hive */" : "") << "\n";
    }
    o << "  fi;\n"
      << "  if\n  :: e_batt -> batt_low = true\n  :: else -> if :: !frozen -> batt_low = true :: batt_low = false fi\n  fi;\n"
      << "  if\n  :: e_work -> work_over = true\n  :: e_reset || frozen -> work_over = false\n"
      << "  :: else -> if :: work_over = true :: work_over = false fi\n  fi;\n"
      << "  /* the phase timers: all false, then the running one as the environment allows */\n ";
    for (Pred t : kTimers) o << " " << pred_name(t) << " = false;";
    o << "\n  if\n  :: e_fresh -> skip\n"
      << "  :: else ->\n    if\n";
    for (Pred t : kTimers) {
        const std::string n = pred_name(t);
        o << "    :: TIMER_" << n << "(leaf) -> if :: e_elapsed -> " << n << " = true :: else -> if :: " << n << " = true :: skip fi fi\n";
    }
    o << "    :: else -> skip\n    fi\n  fi\n}\n\n";
}

void Writer::remember() {
    o << "    /* what the environment remembers now */\n"
      << "    e_batt = batt_low;\n"
      << "    e_reset = fired >= 0 && IS_REST(before) && !IS_REST(leaf);\n"
      << "    e_work = work_over && !e_reset;\n"
      << "    e_elapsed = fired < 0 && TIMER_NOW(before);\n"
      << "    e_fresh = fired >= 0;\n"
      << "    if\n    :: fired >= 0 && IS_GRASP(before) -> e_holding = obj\n"
      << "    :: fired >= 0 && IS_RELEASE(before) -> e_holding = false\n"
      << "    :: else -> e_holding = e_holding && obj\n    fi;\n";
}

// Livelock's world: from any tick with the battery fine and work time not over
// the inputs may stay as they are for good.
void Writer::freeze() {
    o << "    /* the world may freeze from here on (battery fine, work time not over) */\n"
      << "    if\n    :: !frozen && !e_batt && !e_work -> frozen = true";
    for (Pred p : kSensors) o << "; f_" << pred_name(p) << " = " << pred_name(p);
    o << "\n    :: true -> skip\n    fi;\n";
}

// --- the robot process: one atomic tick per iteration ---
void Writer::robot() {
    o << "active proctype robot() {\n  enter0();\n  find_leaf();\n  do\n  :: atomic {\n"
      << "    choose_inputs();\n    before = leaf;\n";
    conflict_asserts();
    o << "    fired = -1;\n    step0();\n    find_leaf();\n";
    remember();
    tick_facts();
    invariant_asserts();
    requirement_flags();
    freeze();
    forget();
    o << "\n  };\n"
      << "  /* a trap is a frozen cycle of firing, non-progress rows: everything else is progress */\n"
      << "  if\n  :: !frozen || fired < 0 || PROGRESS(fired) -> progress: skip\n  :: else -> skip\n  fi\n  od\n}\n\n";
}

// What the tick did, for the ltl formulas and their fairness.
void Writer::tick_facts() {
    o << "    /* the tick, as the ltl formulas see it */\n"
      << "    s_fair = !(fired < 0 && TIMED(before) && !TIMER_NOW(before));\n"
      << "    s_time = work_over || (fired >= 0 && IS_REST(before));\n"
      << "    s_hive_line = FINDS_HIVE(before) && hive;\n"
      << "    homing = HOMING(leaf);\n"
      << "    dl_hold = fired < 0 && STILL(leaf) && !IS_STOPPED(leaf) && work_over && (!TIMED(leaf) || TIMER_NOW(leaf));\n"
      << "    l1_hold = e_holding && !IS_RELEASE(leaf) && obj && !batt_low;\n"
      << "    l2_hold = e_batt && !IS_STOPPED(leaf);\n"
      << "    /* fairness, GF s_fair && GF s_time && GF (!homing || s_hive_line), as one GF fair_tick */\n"
      << "    fair_tick = false;\n"
      << "    if :: fc == 0 && s_fair -> fc = 1 :: else -> skip fi;\n"
      << "    if :: fc == 1 && s_time -> fc = 2 :: else -> skip fi;\n"
      << "    if :: fc == 2 && (!homing || s_hive_line) -> fc = 0; fair_tick = true :: else -> skip fi;\n";
}

// The tick's inputs and the children of inactive submachines, cleared: fewer SPIN states.
void Writer::forget() {
    o << "    /* inputs live for one tick only: forget them (a smaller state space) */\n    ";
    for (Pred p : kAllPreds) o << pred_name(p) << " = false; ";
    o << "before = 0;\n";
    // An inactive submachine is entered afresh (no history), so its stale
    // child is forgotten too: one SPIN state per chart configuration.
    o << "   ";
    for (std::size_t c = 1; c < g.states.size(); ++c)
        if (g.states[c].composite)
            o << " if :: !(" << active(static_cast<int>(c)) << ") -> " << m(static_cast<int>(c)) << " = 0 :: else -> skip fi;";
}

// --- the claims: asserts behind -D switches, and the ltl formulas ---
// Conflict: two rows of one source in one active table both enabled.
void Writer::conflict_asserts() {
    o << "#ifdef " << promela_switch("conflict") << "\n";
    for (std::size_t c = 0; c < g.states.size(); ++c) {
        const auto& s = g.states[c];
        if (!s.composite) continue;
        for (std::size_t a = 0; a < s.rows.size(); ++a)
            for (std::size_t b = a + 1; b < s.rows.size(); ++b) {
                const auto& ra = g.rows[static_cast<std::size_t>(s.rows[a])];
                const auto& rb = g.rows[static_cast<std::size_t>(s.rows[b])];
                if (ra.source != rb.source) continue;
                o << "    assert(!(" << active(static_cast<int>(c)) << " && " << m(static_cast<int>(c)) << " == " << ra.source
                  << " && (" << ra.guard << ") && (" << rb.guard << ")));\n";
            }
    }
    o << "#endif\n";
}

void Writer::invariant_asserts() {
    o << "    /* invariants */\n";
    for (const spec::Invariant& inv : spec::invariants())
        o << "#ifdef " << promela_switch(inv.name) << "\n    assert(!(" << inv.promela << "));\n#endif\n";
}

// A requirement on one tick: the leaf before in its scope, the inputs
// satisfying its condition, the leaf after outside its response.
void Writer::requirement_flags() {
    o << "#ifdef CHECK_REQUIREMENTS\n";
    for (const Requirement& r : requirements()) {
        const BoolExpr scope = parse_bool_expr(r.scope), response = parse_bool_expr(r.response);
        const std::string in_scope = set_macro(g, [&](const StateInfo& s) { return in_set(scope, g, g.find_state(s.path)); });
        const std::string answers =
            remains(r) ? "" : set_macro(g, [&](const StateInfo& s) { return in_set(response, g, g.find_state(s.path)); });
        auto with = [](std::string set, const char* var) { return std::regex_replace(set, std::regex("\\bx\\b"), var); };
        // A state atom of the condition is read on the leaf before the tick.
        const std::string condition = print(parse_bool_expr(r.condition), [&](const std::string& atom) {
            if (is_predicate(atom)) return atom;
            return with(set_macro(g, [&](const StateInfo& s) { return state_atom_holds(atom, g, g.find_state(s.path)); }), "before");
        });
        const std::string stays = remains(r) ? "(leaf == before)" : with(answers, "leaf");
        o << "    " << requirement_flag(r.id) << " = " << with(in_scope, "before") << " && (" << condition << ") && !" << stays
          << ";\n";
    }
    o << "#ifdef CHECK_REQUIREMENT_ASSERTS\n";
    for (const Requirement& r : requirements()) o << "    assert(!" << requirement_flag(r.id) << ");\n";
    o << "#endif\n#endif\n";
}

void Writer::ltl_claims() {
    o << "ltl deadlock { ! <>[] dl_hold }\n"
      << "ltl live_grasp { []<> fair_tick -> ! <>[] l1_hold }\n"
      << "ltl live_battery { []<> fair_tick -> ! <>[] l2_hold }\n"
      << "#ifdef CHECK_REQUIREMENTS\n";
    for (const Requirement& r : requirements()) o << "ltl " << requirement_claim(r.id) << " { [] !" << requirement_flag(r.id) << " }\n";
    o << "#endif\n";
}

} // namespace

std::string promela_switch(const std::string& check_name) {
    std::string s = "CHECK_";
    for (char ch : check_name) s += ch == '.' || ch == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return s;
}

namespace {
std::string identifier(const char* prefix, const std::string& id) {
    std::string s = prefix;
    for (char ch : id) s += ch == '.' || ch == '-' ? '_' : ch;
    return s;
}
} // namespace

std::string requirement_claim(const std::string& id) { return identifier("req_", id); }
std::string requirement_flag(const std::string& id) { return identifier("rq_", id); }

std::string to_promela(const ChartGraph& g) {
    Writer w{g, {}};
    w.declarations();
    w.set_macros();
    w.row_macros();
    w.chart_inlines();
    w.choose_inputs();
    w.robot();
    w.ltl_claims();
    return w.o.str();
}

} // namespace forager::verify
