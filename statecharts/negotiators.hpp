#pragma once
// The paper's eight negotiators (section 3) as named guard expressions, each
// beside the sentence it encodes. `paper` keeps the literal text; `fixed`
// holds forager's reading where the text contradicts the paper's own intent
// (docs/paper-readings.md lists every such choice and its consequence).
#include "statecharts/guard_expr.hpp"

namespace forager::negotiators {
using namespace forager::expr;

struct N1 {
    static constexpr const char* name = "N1";
    static constexpr const char* sentence =
        "First negotiator is activated when no object has been found, no edge detected, no "
        "obstacle detected, work time is not over, and low battery has not been detected, then "
        "the mobile robot will do a Wandering behavior.";
    using expr = all<no<obj>, no<edge>, no<touch>, no<work_over>, no<batt_low>>;
};

struct N2 {
    static constexpr const char* name = "N2";
    static constexpr const char* sentence =
        "Negotiator 2 will work when object is found, edge detected, obstacle detected, end of "
        "work time, or low battery detected, then mobile robot will stop wandering behavior.";
    using expr = any<obj, edge, touch, work_over, batt_low>;
};

struct N3 {
    static constexpr const char* name = "N3";
    static constexpr const char* sentence =
        "Negotiator 3 is used when the object is found, work time is over, or a low battery is "
        "detected, then the mobile robot will run the Edge Following behavior and Scan for Hive "
        "to return to the home area.";
    using expr = any<obj, work_over, batt_low>;
};

struct N7 {
    static constexpr const char* name = "N7";
    static constexpr const char* sentence =
        "Negotiator 7 is conducted when the ultrasonic sensor detects a hive and the working time "
        "is not over, then the mobile robot will run a Backoff and Turn behavior to go out from "
        "the home area for finding the next stuff object or when touch sensor detects a collision "
        "with the obstacle the mobile robot will run the Backoff and Turn behavior.";
    using expr = any<all<hive, no<work_over>>, touch>;
};

namespace paper {
// Literal: the three negations are joined by "or".
struct N4 {
    static constexpr const char* name = "N4";
    static constexpr const char* sentence =
        "Negotiator 4 will be activated when the object has not found, work time is not over, or "
        "the low battery is not detected, the mobile robot will run the Wandering behavior.";
    using expr = any<no<obj>, no<work_over>, no<batt_low>>;
};

// Literal: "work time is not over" where N3 says "is over".
struct N5 {
    static constexpr const char* name = "N5";
    static constexpr const char* sentence =
        "Negotiator 5 is implemented when the object is found, work time is not over, or a low "
        "battery is detected, then the mobile robot will run the Edge Following behavior and Scan "
        "for Hive behavior to return to the home area.";
    using expr = any<obj, no<work_over>, batt_low>;
};

// Literal: the three negations are joined by "or".
struct N6 {
    static constexpr const char* name = "N6";
    static constexpr const char* sentence =
        "Negotiator 6 will run when the object has not found, work time is not over, or the low "
        "battery is not detected, the mobile robot will not run the Return to Hive behavior.";
    using expr = any<no<obj>, no<work_over>, no<batt_low>>;
};

// Literal: rests when the hive is *not* detected.
struct N8 {
    static constexpr const char* name = "N8";
    static constexpr const char* sentence =
        "Negotiator 8 will function when the ultrasonic sensor does not detect a hive, the working "
        "time is over, and touch sensor does not detect a collision with the obstacle then the "
        "mobile robot will run the Rest behavior.";
    using expr = all<no<hive>, work_over, no<touch>>;
};
} // namespace paper

namespace fixed {
// forager's readings: the paper's intent, as its bullet list in section 3 states it.
struct N4 {
    static constexpr const char* name = "N4fix";
    static constexpr const char* sentence =
        "N4 with \"and\", out of the home area: wander again when work time is not over and the "
        "battery is not low. An object seen at home is a delivered one, so it does not hold the "
        "robot back.";
    using expr = all<no<work_over>, no<batt_low>>;
};

struct N5 {
    static constexpr const char* name = "N5fix";
    static constexpr const char* sentence =
        "N5 as N3: go home when the object is found, work time is over, or the battery is low.";
    using expr = any<obj, work_over, batt_low>;
};

struct N6 {
    static constexpr const char* name = "N6fix";
    static constexpr const char* sentence =
        "N6 with \"and\": give up returning only when no object is held, work time is not over "
        "and the battery is not low.";
    using expr = all<no<obj>, no<work_over>, no<batt_low>>;
};

struct N7 {
    static constexpr const char* name = "N7fix";
    static constexpr const char* sentence =
        "N7 after a release: back off and turn out of the home area when work time is not over. "
        "A pressed bumper in the home area is the delivered objects, so it neither starts nor "
        "restarts the backoff (the paper's home-area failure).";
    using expr = no<work_over>;
};

struct N8 {
    static constexpr const char* name = "N8fix";
    static constexpr const char* sentence =
        "N8 at the hive: rest when the hive is detected and work time is over; a pressed bumper "
        "in the home area is the delivered objects, not the obstacle, so it does not prevent rest.";
    using expr = all<hive, work_over>;
};
} // namespace fixed

} // namespace forager::negotiators
