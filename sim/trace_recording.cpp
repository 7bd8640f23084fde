#include "sim/trace_recording.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/trace_csv.hpp"

namespace forager::sim {
namespace {

// One CSV row's fields as a frame (state left for the caller). Throws
// std::logic_error (std::stod's) on a field that is not a number.
Frame frame_of(const std::vector<std::string>& c) {
    Frame f;
    f.t = std::stod(c[0]);
    f.has_pose = !c[1].empty();
    if (f.has_pose) {
        f.x = std::stod(c[1]);
        f.y = std::stod(c[2]);
        f.heading = std::stod(c[3]);
    }
    f.floor_light = std::stod(c[4]);
    f.gripper_light = std::stod(c[5]);
    f.ultrasonic_cm = std::stod(c[6]);
    f.touch = c[7] == "1";
    f.battery_mv = std::stod(c[8]);
    f.left = std::stoi(c[11]);
    f.right = std::stoi(c[12]);
    f.gripper = std::stoi(c[13]);
    return f;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (!line.empty() && line.back() == ',') c.emplace_back(); // getline drops an empty last field
    return c;
}

} // namespace

Predicates predicates_from_string(const std::string& names) {
    Predicates p;
    if (names == "-") return p;
    std::stringstream ss(names);
    for (std::string name; ss >> name;) {
        bool known = false;
        for (Pred q : kAllPreds)
            if (name == pred_name(q)) {
                p.set(q);
                known = true;
            }
        if (!known) throw std::runtime_error("unknown predicate '" + name + "'");
    }
    return p;
}

Recording recording_from_trace(const std::string& csv_path, Chart& chart) {
    std::ifstream in(csv_path);
    if (!in) throw std::runtime_error(csv_path + ": cannot open");
    std::string line;
    if (!std::getline(in, line) || (line + "\n" != trace_csv_header() && line + "\n" != trace_csv_header_without_monitors()))
        throw std::runtime_error(csv_path + ":1: not a forager trace (header differs)");
    const std::size_t columns = line + "\n" == trace_csv_header() ? 15 : 14;
    bool fallen_back = false; // forager-ev3 switched to its fallback: the states are the fallback's from here
    Recording rec;
    rec.has_arena = false;
    rec.title = "forager replay " + csv_path;
    chart.restart();
    for (int line_no = 2; std::getline(in, line); ++line_no) {
        const std::string where = csv_path + ":" + std::to_string(line_no) + ": ";
        const std::vector<std::string> c = fields(line);
        if (c.size() != columns)
            throw std::runtime_error(where + "expected " + std::to_string(columns) + " fields, found " + std::to_string(c.size()));
        Frame f;
        try {
            f = frame_of(c);
            f.predicates = predicates_from_string(c[9]);
        } catch (const std::logic_error&) {
            throw std::runtime_error(where + "a field is not a number");
        } catch (const std::runtime_error& e) {
            throw std::runtime_error(where + e.what());
        }
        // The chart fed this tick's predicates must land where the trace did
        // (until the brick switched to its fallback, whose state it records
        // from the tick it switched on).
        std::vector<std::string> monitors;
        if (columns == 15) {
            std::stringstream names(c[14]);
            for (std::string name; names >> name;) monitors.push_back(name);
        }
        fallen_back = fallen_back || std::find(monitors.begin(), monitors.end(), "fallback") != monitors.end();
        if (!fallen_back) {
            const int row = chart.step(f.predicates);
            f.fired = row >= 0;
            f.row = row >= 0 ? row : (rec.frames.empty() ? -1 : rec.frames.back().row);
        } else {
            f.row = rec.frames.empty() ? -1 : rec.frames.back().row;
        }
        if (!fallen_back && chart.active_path() != c[10])
            throw std::runtime_error(where + "chart '" + chart.graph().name + "' reaches " + chart.active_path() + ", the trace has " +
                                     c[10] + " (recorded with another chart? try --chart)");
        for (const auto& name : monitors)
            rec.events.push_back({f.t, f.x, f.y, name == "fallback" ? name : monitor_event(name)});
        f.state = rec.state_index(c[10]);
        rec.frames.push_back(f);
    }
    if (rec.frames.empty()) throw std::runtime_error(csv_path + ":2: no tick after the header (an empty trace has nothing to replay)");
    return rec;
}

} // namespace forager::sim
