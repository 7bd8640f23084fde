#include "spec/requirements.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace forager::spec {
namespace {

// The three ways home (carrying, at night, on low battery), and the leaves of
// a way home that scan for the hive: the paper's "straight motion until the
// light sensor detects the black line, then ... Edge Following ... until the
// ultrasonic sensor reading value is smaller than 50 cm" (section 2), with
// fixed's Homing and FarFollow. A backoff, a turn or an Align is a maneuver:
// it runs to its end first (section 2: "backoff for three seconds followed by
// random motion to the left or right for one second").
#define RETURNS "(Return || Night/Return || BatteryLow/Return)"
#define SCANNING "(@Straight || @Homing || @EdgeFollow || @FarFollow)"
#define BACKING "(@Backoff || @Reverse)"
#define WANDERING "(Search/Wander || Search/Outward)"
// What ends a maneuver (or a scan) early in each mode, besides its own timer
// and sensors: low battery outside Battery Low, an object or the end of work
// time while searching, the object lost while carrying it.
#define MODE_GOES_ON "(!batt_low || BatteryLow) && (!obj || !Search) && (!work_over || !Search) && (obj || !Return)"

NotFor paper_lacks(const char* what) { return {"paper", what}; }

// A requirement of forager's change `change`: not for `paper` (why: `paper_reason`),
// nor for the charts before it (fixed-v1: changes 21 on; fixed-v2: 24 on).
std::vector<NotFor> forager_change(int change, const char* paper_reason) {
    static std::map<int, std::string> words; // "it predates change N", kept for the pointers
    const char* predates = words.emplace(change, "it predates change " + std::to_string(change)).first->second.c_str();
    std::vector<NotFor> out{paper_lacks(paper_reason)};
    if (change >= 24) out.push_back({"fixed-v2", predates});
    if (change >= 21) out.push_back({"fixed-v1", predates});
    return out;
}

const std::vector<Requirement> kRequirements = {
    // --- section 3's six rules ---
    {"search.wander", "paper §3, rule 1; §2, Wandering",
     "Mobile robots run the Wandering behavior to look for stuff objects. / The wandering behavior is executed when the "
     "light sensor does not detect any stuff object and when work time is not over.",
     "Search/Wander", "!obj && !edge && !touch && !work_over && !batt_low && !at_home", "Search/Wander", "go on wandering",
     {}},
    {"search.wander-after-avoid", "paper §2, Avoid Edge and Avoid Obstacle; Wandering",
     "... the mobile robot will backoff for three seconds followed by random motion to the left or right for one second. "
     "/ The wandering behavior is executed when the light sensor does not detect any stuff object and when work time is not over.",
     "Search && @Turn", "turn_done && !obj && !work_over && !batt_low && !(touch && !hive && !edge) && (!touch || !Search/Avoid) && "
     "(!edge || !(Search/AvoidEdges/Turn || Search/Avoid))", "Search/Wander", "wander again", {}},
    {"grasp.on-object", "paper §3, rule 2; docs/fixed-chart.md, changes 5 and 26 (not at home)",
     "When a stuff object is detected, the mobile robot runs the Grasp behavior where the Grasp behavior suppresses the "
     "Wandering behavior ...",
     "Search/Wander", "obj && !edge && !touch && !hive && !at_home && !work_over && !batt_low", "Grasp", "grasp it", {}},
    {"grasp.mid-maneuver", "paper §3, rule 2", "When a stuff object is detected, the mobile robot runs the Grasp behavior ...",
     "Search && (" BACKING " || @Turn)",
     "obj && !hive && !at_home && !work_over && !batt_low && !reverse_done && !backoff_done && !turn_done && (!touch || " BACKING
     ") && (!edge || Search/AvoidEdges/Reverse || Search/AvoidEdges/TurnOnLine)",
     "Grasp", "grasp it at once", {paper_lacks("its Avoid restarts on an edge or a touch before anything else (N2): changes 3 and 12 are forager's")}},
    {"grasp.then-return", "paper §3, rule 2",
     "... so that the mobile robot will stop searching for stuff objects and run the Edge Following behavior and Scan for "
     "Hive behavior.",
     "Grasp", "grip_done && obj && !batt_low", "Return", "be on the way home with it", {}},
    {"release.at-hive", "paper §3, rule 3; §2, Scan for Hive",
     "When the hive is detected, the mobile robot will run the Release behavior ...", "Return && " SCANNING, "hive && !batt_low",
     "Release", "release the object", {}},
    {"release.then-exit", "paper §3, rule 3; §4, Exit Home Strategy",
     "... further it will run the Wandering behavior to look for the next stuff object. / after the mobile robot put the "
     "stuff object in the home area, the mobile robot will make a backoff movement then turn left or right and continue "
     "with wandering random motion.",
     "Release", "grip_done && !work_over && !batt_low", "ExitHome", "leave home to search again", {}},
    {"release.then-rest", "paper §3, rule 5",
     "When the working time has reached five minutes, the mobile robot will ... return to the home area and rest for two minutes.",
     "Release", "grip_done && work_over && !batt_low", "Night", "stay home to rest", {}},
    {"exit.then-search", "paper §4, Exit Home Strategy; negotiator 4",
     "... the mobile robot will make a backoff movement then turn left or right and continue with wandering random motion.",
     "ExitHome && @Turn", "turn_done && !work_over && !batt_low", "Search || ExitHome/FollowOut",
     "search again (the paper's first exit: follow the line out first)", {}},
    {"exit.work-over-rests", "docs/fixed-chart.md, change 11",
     "ExitHome -> Night when work time ends during the exit.", "ExitHome && @Turn", "turn_done && work_over && !batt_low",
     "Night || ExitHome/FollowOut", "go back to rest", {paper_lacks("it wanders off and heads home from there: change 11 is forager's")}},
    {"search.avoid-edge", "paper §3, rule 4",
     "If in the search for stuff objects, the mobile robot hit the black line ..., then the mobile robot will run a "
     "behavior for Avoid Edge ..., suppressing the Wandering behavior.",
     WANDERING, "edge && !batt_low", "Search/AvoidEdges || Search/Avoid", "be avoiding the line", {}},
    {"search.avoid-obstacle", "paper §3, rule 4; docs/fixed-chart.md, change 17 (at home too)",
     "If in the search for stuff objects, the mobile robot hit ... the obstacle, then the mobile robot will run a behavior "
     "for ... Avoid Obstacle, suppressing the Wandering behavior.",
     WANDERING, "touch && !edge && !batt_low", "Search/AvoidObstacle || Search/Avoid", "be avoiding the obstacle", {}},
    {"night.return", "paper §3, rule 5",
     "When the working time has reached five minutes, the mobile robot will run the Edge Following behavior and Scan for "
     "Hive behavior suppressing the Wandering behavior to return to the home area ...",
     WANDERING, "work_over && !edge && !touch && !batt_low", "Night", "be on the way home to rest", {}},
    {"night.return-mid-maneuver", "paper §3, rule 5", "When the working time has reached five minutes, the mobile robot will ... "
     "return to the home area ...", "Search && (" BACKING " || @Turn)",
     "work_over && !batt_low && !reverse_done && !backoff_done && !turn_done && (!touch || " BACKING
     ") && (!edge || Search/AvoidEdges/Reverse || Search/AvoidEdges/TurnOnLine)",
     "Night", "head home at once", {paper_lacks("its Avoid restarts on an edge or a touch before anything else (N2): changes 3 and 12 are forager's")}},
    {"night.rest", "paper §3, rule 5; negotiator 8",
     "... to return to the home area and rest for two minutes.", "Night/Return && " SCANNING, "hive && work_over && !batt_low",
     "Night/Rest", "rest",
     {paper_lacks("its N8 as written rests where the hive is not detected (docs/paper-readings.md), against this rule")}},
    {"rest.then-work", "paper §2, Rest; negotiator 4",
     "The specified rest time is two minutes and the specified working time is five minutes.", "Night/Rest",
     "rest_over && !batt_low", "ExitHome || Search", "go back to work", {}},
    {"fixed.rest-exits-home", "docs/fixed-chart.md, change 11",
     "... after a rest, Night -> ExitHome (back out, turn, then search).", "Night/Rest", "rest_over && !batt_low", "ExitHome",
     "back out of home", {paper_lacks("it wanders off the hive after a rest: change 11 is forager's")}},
    {"battery.home", "paper §3, rule 6; §2",
     "When the battery is low, the mobile robot will run the Edge Following behavior and Scan for Hive behavior "
     "suppressing the Wandering behavior to return to the home area. / ... below 7,000 mV, the mobile robot must also "
     "return to the home area immediately.",
     "!BatteryLow && !" RETURNS, "batt_low", "BatteryLow", "head home on low battery", {}},
    {"battery.home-carrying", "paper §3, rule 6; §2; Table 1 (Battery Low is its own advanced behavior)",
     "... below 7,000 mV, the mobile robot must also return to the home area immediately.", "Return && " SCANNING,
     "batt_low && !edge && !far_edge && !touch && !run_over", "BatteryLow", "go home as on low battery", {}},
    {"battery.stop-at-hive", "paper §3, rule 6; §2, Rest and Battery Low",
     "In these two behaviors, the mobile robot ends the search process and return to the home area ...",
     "BatteryLow/Return && " SCANNING, "hive", "BatteryLow/Stopped", "stop at home", {}},

    // --- section 2: what each advanced behavior is made of, answered in each of its states ---
    {"return.follow-line", "paper §2, Scan for Hive; Collect Object and Return to Hive include Edge Following",
     "Mobile robot will make a straight motion until the light sensor detects the black line, then the mobile robot will "
     "do the Edge Following behavior ...",
     RETURNS " && (@Straight || @Homing)", "edge && !touch && !hive", "@EdgeFollow || @Align",
     "follow the line (fixed: align with it first)", {}},
    {"return.avoid-obstacle", "paper §2, Collect Object and Return to Hive include Avoid Obstacle; docs/fixed-chart.md, change 18",
     "Collect Object behavior is applied with Wandering, Edge Following, and Avoid Obstacle behaviors ... Return to Hive "
     "behavior is implemented with Edge Following, Rest, Avoid Obstacle, Scan for Hive, and Battery Low behaviors.",
     RETURNS " && " SCANNING, "touch && !near_hive", BACKING, "back off from the obstacle", {}},
    {"return.straight-after-avoid", "paper §2, Scan for Hive",
     "Mobile robot will make a straight motion until the light sensor detects the black line ...", RETURNS " && @Turn",
     "turn_done && !(touch && !hive && !edge)", "@Straight", "go straight for the line again", {}},
    {"return.turn-meets-obstacle", "docs/fixed-chart.md, change 4; paper §2, Collect Object includes Avoid Obstacle",
     "A new obstacle during the turn backs off again, inside Avoid.", RETURNS " && @Turn", "touch && !hive && !edge", BACKING,
     "back off from the obstacle again", {paper_lacks("its way home's Avoid turns on through a press: change 4 is forager's")}},
    {"avoid.backoff-then-turn", "paper §2, Avoid Edge and Avoid Obstacle",
     "... the mobile robot will backoff for three seconds followed by random motion to the left or right for one second.",
     BACKING " && !" RETURNS, "(backoff_done || reverse_done) && !batt_low", "@Turn", "turn", {}},
    {"return.backoff-then-turn", "paper §2, Avoid Edge and Avoid Obstacle; Return to Hive includes Avoid Obstacle",
     "... the mobile robot will backoff for three seconds followed by random motion to the left or right for one second.",
     RETURNS " && " BACKING, "backoff_done || reverse_done", "@Turn", "turn", {}},
    {"avoid.backoff-lasts", "paper §2, Avoid Edge and Avoid Obstacle",
     "... the mobile robot will backoff for three seconds ...", BACKING,
     "!backoff_done && !reverse_done && !edge && !hive && " MODE_GOES_ON, "same", "go on backing off", {}},
    {"avoid.turn-lasts", "paper §2, Avoid Edge and Avoid Obstacle; docs/fixed-chart.md, change 15 (Align, turn_s)",
     "... followed by random motion to the left or right for one second.", "@Turn || @Align",
     "!turn_done && !edge && !touch && !hive && " MODE_GOES_ON, "same", "go on turning", {}},
    {"return.scan-goes-on", "paper §2, Scan for Hive",
     "Mobile robot will make a straight motion until the light sensor detects the black line, then the mobile robot will "
     "do the Edge Following behavior until the ultrasonic sensor reading value is smaller than 50 cm ...",
     RETURNS " && " SCANNING, "!run_over && !edge && !far_edge && !touch && !hive && " MODE_GOES_ON, "same",
     "go on as it goes", {}},
    {"fixed.align-then-follow", "docs/fixed-chart.md, changes 15 and 25",
     "... turns left in place for 1 s (Return/Align ...) before edge following.", RETURNS " && @Align", "turn_done",
     "@EdgeFollow || @FarFollow", "follow the line", {paper_lacks("it follows the line at once: change 15 is forager's")}},
    {"grasp.takes-its-time", "paper §2, Grasp", "Further, the power motor C will be activated to move the gripper.", "Grasp",
     "!grip_done && !batt_low", "same", "go on closing the gripper", {}},
    {"release.takes-its-time", "paper §3, rule 3", "When the hive is detected, the mobile robot will run the Release behavior ...",
     "Release", "!grip_done && !batt_low", "same", "go on opening the gripper", {}},
    {"rest.lasts", "paper §2, Rest", "The specified rest time is two minutes ...", "Night/Rest", "!rest_over && !batt_low",
     "same", "go on resting", {}},
    {"search.turn-meets-line", "docs/fixed-chart.md, change 16; paper §3, rule 4",
     "In Avoid Edges, a turn that brings the line under the sensor backs off again.",
     "Search/AvoidEdges/Turn || Search/Avoid/Turn", "edge && !batt_low", "Search && " BACKING, "back off from the line again",
     {}},
    {"search.turn-meets-obstacle", "docs/fixed-chart.md, changes 4 and 12; paper §3, rule 4",
     "A new obstacle during the turn backs off again, inside Avoid ... only off the edge.", "Search && @Turn",
     "touch && !hive && !edge && !batt_low", "Search && " BACKING, "back off from the obstacle again", {}},

    // --- the negotiators' "when ... then ..." not stated above ---
    {"n2.stop-wandering", "paper §3, negotiator 2; docs/fixed-chart.md, changes 5 and 26",
     "Negotiator 2 will work when object is found, edge detected, obstacle detected, end of work time, or low battery "
     "detected, then mobile robot will stop wandering behavior.",
     "Search/Wander", "(obj && !hive && !at_home) || edge || touch || work_over || batt_low", "!Search/Wander",
     "stop wandering", {}},
    {"n6.object-lost", "paper §3, negotiator 6",
     "Negotiator 6 will run when the object has not found, work time is not over, or the low battery is not detected, the "
     "mobile robot will not run the Return to Hive behavior.",
     "Return && (" SCANNING " || @Align)",
     "!obj && !hive && !run_over && !turn_done && !work_over && !batt_low && (@Align || !edge && !far_edge && !touch)",
     "Search || Reopen", "give up the return and search (fixed: open the gripper first)", {}},

    // --- what docs/fixed-chart.md's changes promise ---
    {"fixed.touch-at-hive-turns-on", "docs/fixed-chart.md, change 1",
     "At home a touch is not the obstacle: every avoid on touch is guarded by obstacle = touch && !hive.",
     "(Search || " RETURNS ") && @Turn", "touch && hive && !edge", "!" BACKING, "not back off",
     {paper_lacks("its Avoid restarts on any touch (N2): the paper's home-area failure")}},
    {"fixed.exit-ignores-touch", "docs/fixed-chart.md, change 2", "Exit home does not restart on touch.", "ExitHome/Turn",
     "touch && !turn_done && !batt_low", "ExitHome/Turn", "go on turning out of home",
     {paper_lacks("its ExitHome restarts on touch (N7): the paper's home-area failure")}},
    {"fixed.edge-ends-obstacle-backoff", "docs/fixed-chart.md, change 3",
     "In Avoid Obstacle, an edge during the backoff ends it.", "(Search/AvoidObstacle || Return/AvoidObstacle || Night/Return/AvoidObstacle || BatteryLow/Return/AvoidObstacle) && " BACKING,
     "edge && (!batt_low || " RETURNS ")", "@Turn", "turn away instead",
     {paper_lacks("it has one Avoid, whose backoff an edge does not end: change 3 is forager's (the paper's second failure)")}},
    {"fixed.no-grasp-at-hive", "docs/fixed-chart.md, change 5; paper §4",
     "Grasp only away from home. / it can happen that the mobile robot detects and retrieves stuff objects that are "
     "already in the home area.",
     "Search", "obj && hive", "!Grasp", "leave it there",
     {paper_lacks("it grasps wherever it sees an object (section 4 reports the re-collections)")}},
    {"fixed.no-grasp-in-home-zone", "docs/fixed-chart.md, change 26", "... where dead reckoning puts the jaws within "
     "at_home_cm of the hive (at_home), the search grasps nothing ... and heads straight out.",
     "Search", "obj && at_home", "!Grasp", "leave it there",
     forager_change(26, "it has no dead reckoning: change 26 is forager's")},
    {"fixed.home-zone-left-wanders", "docs/fixed-chart.md, changes 26 and 29",
     "... and heads straight out (Search/Outward) ... answers the line and the obstacle as wandering does.",
     "Search/Outward", "!at_home && !edge && !touch && !work_over && !batt_low", "Search/Wander", "wander",
     forager_change(26, "it has no dead reckoning: change 26 is forager's")},
    {"fixed.obstacle-on-line-turns-on", "docs/fixed-chart.md, change 12",
     "In Avoid, Turn -> Backoff on an obstacle only off the edge.",
     "Search/AvoidObstacle/Turn || Search/AvoidEdges/TurnOnLine || " RETURNS " && @Turn",
     "touch && !hive && edge && !turn_done && " MODE_GOES_ON, "same", "go on turning",
     {paper_lacks("it has one Avoid, restarted by an edge or a touch alike: change 12 is forager's")}},
    {"fixed.lost-object-reopens", "docs/fixed-chart.md, changes 8 and 19",
     "A gripper opened away from the hive -- ... the object lost on the way home (change 8) -- opens in Reopen.",
     "Return && (" SCANNING " || @Align)",
     "!obj && !hive && !run_over && !turn_done && !work_over && !batt_low && (@Align || !edge && !far_edge && !touch)", "Reopen",
     "open the gripper again", {paper_lacks("it has no Reopen: change 19 is forager's")}},
    {"fixed.reopen-takes-its-time", "docs/fixed-chart.md, change 19", "... opens in Reopen (Phase Release, grip_done) ...",
     "Reopen", "!grip_done && !batt_low", "same", "go on opening the gripper", {paper_lacks("it has no Reopen: change 19 is forager's")}},
    {"fixed.home-zone-heads-out", "docs/fixed-chart.md, change 26", "... and heads straight out (Search/Outward).",
     "Search/Wander", "at_home && !edge && !touch && !work_over && !batt_low", "Search/Outward", "head out of the home zone",
     forager_change(26, "it has no dead reckoning: change 26 is forager's")},
    {"fixed.empty-grasp-reopens", "docs/fixed-chart.md, changes 7 and 19",
     "A gripper opened away from the hive -- closed on nothing -- opens in Reopen ... and goes straight back to Search.",
     "Grasp", "grip_done && !obj && !batt_low", "Reopen", "open the gripper again",
     {paper_lacks("its N5 returns home with an empty gripper: changes 7 and 19 are forager's")}},
    {"fixed.reopen-searches", "docs/fixed-chart.md, change 19", "... and goes straight back to Search, where it stands.",
     "Reopen", "grip_done && !batt_low", "Search", "search on from there", {paper_lacks("it has no Reopen: change 19 is forager's")}},
    {"fixed.press-near-hive-pushes-on", "docs/fixed-chart.md, change 18",
     "Near the hive a press pushes on to the hive, where the object is released.", RETURNS " && " SCANNING,
     "touch && near_hive && !hive && !edge && !far_edge && !run_over && (obj || work_over || batt_low)", SCANNING, "push on for the hive",
     {paper_lacks("it turns back on every press: change 18 is forager's")}},
    {"fixed.line-aligns-first", "docs/fixed-chart.md, change 15",
     "On the way home, the straight run meeting the line turns left in place for 1 s (Align) before edge following.",
     RETURNS " && (@Straight || @Homing)", "edge && !(touch && !near_hive) && !hive", "@Align", "align with the line",
     {paper_lacks("it follows the line at once: change 15 is forager's")}},
    {"fixed.turn-on-line-goes-on", "docs/fixed-chart.md, change 20",
     "In Avoid Edges, a backoff that ends with the line still under the sensor turns in TurnOnLine, which does not back "
     "off again on the line.",
     "Search/AvoidEdges/TurnOnLine", "edge && !turn_done && !obj && !work_over && !batt_low", "Search/AvoidEdges/TurnOnLine", "go on turning",
     {paper_lacks("it has no TurnOnLine: change 20 is forager's")}},
    {"fixed.blocked-run-turns-back", "docs/fixed-chart.md, change 21",
     "On the way home, a straight run that lasts straight_max_s without meeting the line is blocked: it turns back as "
     "from a press.",
     RETURNS " && @Straight", "run_over && !edge && !far_edge && !hive", BACKING, "turn back", forager_change(21, "its straight run home has no time limit: change 21 is forager's")},
    {"fixed.homing-lost-goes-straight", "docs/fixed-chart.md, change 24",
     "... a homing that lasts straight_max_s without the hive falls back to the straight run (lost_way).", RETURNS " && @Homing",
     "run_over && !edge && !far_edge && !(touch && !near_hive) && !hive", "@Straight", "go straight for the line",
     forager_change(24, "it has no dead reckoning: change 24 is forager's")},
    {"fixed.far-sensor-aligns", "docs/fixed-chart.md, change 25",
     "The line met on the way home is seen ... on the far floor sensor (far_edge) ... so the robot aligns before what it "
     "pushes reaches the line.",
     RETURNS " && (@Straight || @Homing)", "far_edge && !(touch && !near_hive) && !hive", "@Align", "align with the line",
     forager_change(25, "it has one floor sensor: change 25 is forager's")},
    {"fixed.crossing-turns-away", "docs/fixed-chart.md, change 27",
     "On the way home, the near floor sensor on the line while the far one follows it turns away again; at the hive the "
     "release goes first.",
     RETURNS " && @FarFollow", "edge && !(touch && !near_hive) && !hive", "@Align", "turn away from the line",
     forager_change(27, "it has one floor sensor: change 27 is forager's")},
};

#undef RETURNS
#undef SCANNING
#undef BACKING
#undef WANDERING
#undef MODE_GOES_ON

// Parsed once: the table's expressions are fixed text. A condition's
// valuations depend on the leaf only through its state atoms: one set per
// assignment of them, made on first use.
struct Parsed {
    BoolExpr scope, condition, response;
    std::vector<std::string> state_atoms; // of the condition, each once
    mutable std::mutex lock;
    mutable std::map<std::uint32_t, ValuationSet> upon; // [state atoms' values as bits]
};
const Parsed& parsed(const Requirement& r) {
    static const std::map<const Requirement*, std::unique_ptr<Parsed>> all = [] {
        std::map<const Requirement*, std::unique_ptr<Parsed>> m;
        for (const auto& q : kRequirements) {
            auto p = std::make_unique<Parsed>();
            p->scope = parse_bool_expr(q.scope);
            p->condition = parse_bool_expr(q.condition);
            p->response = parse_bool_expr(q.response);
            for (const auto& a : atoms(p->condition))
                if (!is_predicate(a) && std::find(p->state_atoms.begin(), p->state_atoms.end(), a) == p->state_atoms.end())
                    p->state_atoms.push_back(a);
            m.emplace(&q, std::move(p));
        }
        return m;
    }();
    return *all.at(&r);
}

bool path_in(const std::string& path, const std::string& atom) {
    return path == atom || (path.size() > atom.size() && path.compare(0, atom.size(), atom) == 0 && path[atom.size()] == '/');
}

} // namespace

const std::vector<Requirement>& requirements() { return kRequirements; }

bool remains(const Requirement& r) { return std::string(r.response) == "same"; }

std::string fret_sentence(const Requirement& r) {
    return std::string("In ") + r.scope + ", upon " + r.condition + ", the robot shall immediately " + r.gloss + " (" + r.response + ").";
}

std::string formal_meaning(const Requirement& r) {
    return std::string("G((") + r.scope + ") && (" + r.condition + ") -> X (" + r.response + "))";
}

const char* not_applicable(const Requirement& r, const std::string& chart) {
    // The run-time fallback forages not at all: no rule of the paper's applies,
    // and its checks (stopped for good, nothing reachable else) are the generic ones.
    if (chart == "safe-stop") return "the fallback of docs/assurance.md does not forage: it stops, for good";
    for (const auto& n : r.not_for)
        if (chart == n.chart) return n.reason;
    return nullptr;
}

bool state_atom_holds(const std::string& atom, const ChartGraph& g, int s) {
    const StateInfo& st = g.states[static_cast<std::size_t>(s)];
    if (atom[0] != '@') return path_in(st.path, atom);
    for (Phase p : kAllPhases)
        if (atom.compare(1, std::string::npos, phase_name(p)) == 0) return st.phase == p && !st.composite;
    throw std::invalid_argument("unknown phase '" + atom.substr(1) + "' in a state set");
}

bool in_set(const BoolExpr& set, const ChartGraph& g, int s) {
    return eval(set, [&](const std::string& atom) { return state_atom_holds(atom, g, s); });
}

bool is_predicate(const std::string& atom) {
    return std::any_of(kAllPreds.begin(), kAllPreds.end(), [&](Pred p) { return atom == pred_name(p); });
}

namespace {
// The condition with each state atom replaced by its value on `leaf`.
BoolExpr bound(const BoolExpr& e, const ChartGraph& g, int leaf) {
    if (e.op == BoolExpr::Op::atom && !is_predicate(e.atom)) {
        BoolExpr c;
        c.op = BoolExpr::Op::constant;
        c.value = state_atom_holds(e.atom, g, leaf);
        return c;
    }
    BoolExpr out = e;
    for (auto& k : out.kids) k = bound(k, g, leaf);
    return out;
}

const ValuationSet& upon(const Parsed& p, const ChartGraph& g, int leaf) {
    std::uint32_t key = 0;
    for (std::size_t i = 0; i < p.state_atoms.size(); ++i)
        key |= static_cast<std::uint32_t>(state_atom_holds(p.state_atoms[i], g, leaf)) << i;
    std::lock_guard<std::mutex> hold(p.lock);
    auto it = p.upon.find(key);
    if (it == p.upon.end()) it = p.upon.emplace(key, ValuationSet(bound(p.condition, g, leaf))).first;
    return it->second;
}
} // namespace

bool holds_under(const BoolExpr& condition, const ChartGraph& g, int leaf, Predicates v) {
    return ValuationSet(bound(condition, g, leaf)).contains(v);
}

ResolvedRequirement resolve(const Requirement& r, const ChartGraph& g) {
    const Parsed& p = parsed(r);
    ResolvedRequirement x{std::vector<bool>(g.states.size()), std::vector<bool>(g.states.size()),
                          std::vector<const ValuationSet*>(g.states.size(), nullptr), 0, remains(r)};
    for (std::size_t s = 1; s < g.states.size(); ++s) {
        x.scope[s] = !g.states[s].composite && in_set(p.scope, g, static_cast<int>(s));
        x.response[s] = !x.remains && in_set(p.response, g, static_cast<int>(s));
        if (x.scope[s]) x.upon[s] = &upon(p, g, static_cast<int>(s));
        x.leaves += x.scope[s];
    }
    return x;
}

} // namespace forager::spec
