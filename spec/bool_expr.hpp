#pragma once
// A boolean expression read from text, in the C syntax the charts print their
// guards in (!, &&, ||, parentheses, true, false). One grammar serves three
// vocabularies: a row's guard (ChartGraph's guard_expanded, which `forager
// mutate` edits), a requirement's condition (predicate names) and a
// requirement's scope and response (state paths, spec/requirements.hpp).
// The caller says what an atom means.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace forager::spec {

struct BoolExpr {
    enum class Op : std::uint8_t { atom, constant, negation, conjunction, disjunction };
    Op op = Op::constant;
    bool value = true;          // constant
    std::string atom;           // atom: the word as written ("edge", "Search/AvoidEdges", "@Turn")
    std::vector<BoolExpr> kids; // negation: one; conjunction, disjunction: two or more, as written
};

// Throws std::invalid_argument naming the column and what was expected.
BoolExpr parse_bool_expr(std::string_view text);

// C syntax with the charts' parentheses (statecharts/guard_expr.hpp): a
// conjunction inside a disjunction is parenthesised, so print(parse(g)) == g
// for every guard the charts print.
std::string print(const BoolExpr& e);
// The same, each atom written as `atom(name)` says (the Promela export's state sets).
std::string print(const BoolExpr& e, const std::function<std::string(const std::string&)>& atom);

// The value under `atom_value(const std::string&) -> bool`.
template <class F>
bool eval(const BoolExpr& e, const F& atom_value) {
    switch (e.op) {
    case BoolExpr::Op::atom: return atom_value(e.atom);
    case BoolExpr::Op::constant: return e.value;
    case BoolExpr::Op::negation: return !eval(e.kids[0], atom_value);
    case BoolExpr::Op::conjunction:
        for (const auto& k : e.kids)
            if (!eval(k, atom_value)) return false;
        return true;
    case BoolExpr::Op::disjunction:
        for (const auto& k : e.kids)
            if (eval(k, atom_value)) return true;
        return false;
    }
    return false;
}

// Every atom, in order of appearance (repeats kept).
std::vector<std::string> atoms(const BoolExpr& e);

} // namespace forager::spec
