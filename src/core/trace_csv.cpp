#include "core/trace_csv.hpp"

#include <cstdio>

namespace forager {

const char* trace_csv_header() {
    return "t,x,y,heading,floor_light,gripper_light,ultrasonic_cm,touch,battery_mv,predicates,state,left,right,gripper,monitors\n";
}

const char* trace_csv_header_without_monitors() {
    return "t,x,y,heading,floor_light,gripper_light,ultrasonic_cm,touch,battery_mv,predicates,state,left,right,gripper\n";
}

void write_trace_row(std::ostream& out, const TraceRow& row) {
    char buf[160];
    if (row.pose)
        std::snprintf(buf, sizeof buf, "%.3f,%.4f,%.4f,%.4f,", row.t, row.pose->x, row.pose->y, row.pose->heading);
    else
        std::snprintf(buf, sizeof buf, "%.3f,,,,", row.t);
    out << buf;
    const Readings& r = row.readings;
    std::snprintf(buf, sizeof buf, "%.2f,%.2f,%.2f,%d,%.1f,", r.floor_light, r.gripper_light, r.ultrasonic_cm,
                  r.touch ? 1 : 0, r.battery_mv);
    out << buf << to_string(row.predicates) << ',' << row.state << ',' << row.command.left << ','
        << row.command.right << ',' << row.command.gripper << ',' << row.monitors << '\n';
}

} // namespace forager
