#pragma once
// forager smc's queries, in UPPAAL SMC's form where it fits:
//   Pr[<=T](<> EVENT)            estimate the chance of EVENT within T seconds
//   Pr[<=T](<> EVENT) <= THETA   test it against THETA (also >=)
//   Pr[<=T]([] PROPERTY) >= THETA  the chance PROPERTY holds throughout
// T is each mission's simulated duration. An EVENT is a failure kind of the
// simulator's monitors (escaped, stuck, lost, ...), all_home (every object
// home) or home>=K (at least K objects home); a PROPERTY is a monitor's
// property (inside, no-stuck, ...), or !EVENT. Both are read from a
// mission's record (forager sweep's JSON line), so a mission read back from a
// file counts exactly as one just run.
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace forager::smc {

// A query that does not parse: "query 'TEXT': column C: what is wrong".
struct QueryError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

enum class Bound { None, AtMost, AtLeast }; // none: estimate; <= THETA; >= THETA

struct Query {
    std::string text;      // as given
    double horizon_s = 0;  // T: every mission runs this long
    bool always = false;   // [] (the path holds when the event never happens), else <>
    std::string event;     // the failure kind, "all_home" or "home>=K"
    int home_at_least = 0; // home>=K: K; all_home: 0
    std::string property;  // the monitor property whose margin measures the event ("" if none: all_home, re-collected, ...)
    Bound bound = Bound::None;
    double theta = 0;      // the bound's probability

    bool hypothesis() const { return bound != Bound::None; }
};

// Parses a query; throws QueryError naming the column at fault.
Query parse_query(const std::string& text);

// Whether the query's path formula holds in the mission `record` (a sweep line).
bool path_holds(const Query& q, const nlohmann::json& record);
// The event's margin in `record` (< 0 exactly when the event happened);
// throws std::invalid_argument when the event has no margin.
double event_margin(const Query& q, const nlohmann::json& record);

// The query as written back: "Pr[<=1560](<> escaped) <= 0.02".
std::string format_query(const Query& q);

} // namespace forager::smc
