#pragma once
// The vocabulary of forager's Boost.MSM tables: one event (a control tick
// carrying the predicate valuation), guards that are guard expressions, and a
// row alias Go<Source, Target, Guard> so a table reads like the diagram.
#ifndef BOOST_ALLOW_DEPRECATED_HEADERS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#endif
#ifndef BOOST_BIND_GLOBAL_PLACEHOLDERS
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#endif
#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>
#include <type_traits>

#include "core/phase.hpp"
#include "statecharts/guard_expr.hpp"

namespace forager::msm_rows {

// Which row fired: the machine object whose table holds it (a submachine type
// can be used in several places, so the type alone does not say which) and
// the row's position in that table.
struct FiredRow {
    const void* machine = nullptr;
    int position = -1;
};

struct Tick {
    Predicates p;
    FiredRow* fired;
};

template <class E>
struct If {
    using guard_expr = E;
    template <class Evt, class Fsm, class S, class T>
    bool operator()(const Evt& e, Fsm& /*fsm*/, S& /*src*/, T& /*tgt*/) const {
        return E::eval(e.p);
    }
};

// Position of the row (S -> T, guard E) in the table of machine type Fsm; set
// when the chart's graph is read off the table.
template <class Fsm, class S, class T, class E>
inline int row_position = -1;

template <class E>
struct Fired {
    template <class Evt, class Fsm, class S, class T>
    void operator()(const Evt& e, Fsm& fsm, S& /*src*/, T& /*tgt*/) const {
        e.fired->machine = &fsm;
        e.fired->position = row_position<Fsm, std::decay_t<S>, std::decay_t<T>, E>;
    }
};

template <class Source, class Target, class Guard>
using Go = boost::msm::front::Row<Source, Tick, Target, Fired<Guard>, If<Guard>>;

// Base of every (sub)machine front-end: a tick no row accepts is not an error.
template <class Derived>
struct Machine : boost::msm::front::state_machine_def<Derived> {
    template <class Fsm, class Event>
    void no_transition(const Event& /*e*/, Fsm& /*fsm*/, int /*state*/) {}
};

template <Phase P>
struct Leaf : boost::msm::front::state<> {
    static constexpr Phase phase = P;
};

template <class Front>
using Sub = boost::msm::back::state_machine<Front>;

} // namespace forager::msm_rows
