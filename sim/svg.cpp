#include "sim/svg.hpp"

#include <cstdio>
#include <sstream>

namespace forager::sim {
namespace {
constexpr double kScale = 40;  // pixels per decimetre
constexpr double kMargin = 40; // around the line

struct Canvas {
    double w, h, ox, oy;
    double px(double x) const { return ox + x * kScale; }
    double py(double y) const { return oy - y * kScale; }
};

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f", v);
    return b;
}

// Every top-level state of either chart, in the legend's order.
struct StateColour {
    const char* state;
    const char* colour;
};
constexpr StateColour kStateColours[] = {
    {"Search", "#1f77b4"},   {"Grasp", "#ff7f0e"}, {"Return", "#2ca02c"},     {"Release", "#d62728"},
    {"Reopen", "#bcbd22"},   {"ExitHome", "#9467bd"}, {"Night", "#8c564b"}, {"BatteryLow", "#e377c2"}};

void svg_box(std::ostringstream& o, const Canvas& c, const Box& b, const char* fill) {
    o << "<rect x=\"" << num(c.px(b.center.x - b.half_w)) << "\" y=\"" << num(c.py(b.center.y + b.half_h)) << "\" width=\""
      << num(2 * b.half_w * kScale) << "\" height=\"" << num(2 * b.half_h * kScale) << "\" fill=\"" << fill << "\"/>\n";
}

// The outside, the area (white inside the black line, drawn on its centre),
// home, the hive, the obstacles and where the objects started.
void svg_arena(std::ostringstream& o, const Canvas& c, const Arena& a) {
    const int grey = static_cast<int>(a.outside_light / 100 * 255);
    o << "<rect width=\"100%\" height=\"100%\" fill=\"rgb(" << grey << ',' << grey << ',' << grey << ")\"/>\n";
    o << "<rect x=\"" << num(c.px(-a.width / 2)) << "\" y=\"" << num(c.py(a.height / 2)) << "\" width=\"" << num(a.width * kScale)
      << "\" height=\"" << num(a.height * kScale) << "\" rx=\"" << num(a.corner_radius * kScale)
      << "\" fill=\"white\" stroke=\"black\" stroke-width=\"" << num(a.line_width * kScale) << "\"/>\n";
    o << "<circle cx=\"" << num(c.px(a.hive.center.x)) << "\" cy=\"" << num(c.py(a.hive.center.y)) << "\" r=\""
      << num(a.home_radius * kScale) << "\" fill=\"#f5deb3\" fill-opacity=\"0.35\" stroke=\"#c8a060\" stroke-dasharray=\"4 4\"/>\n";
    svg_box(o, c, a.hive, "#8b5a2b");
    for (const Box& b : a.obstacles) svg_box(o, c, b, "#555555");
    for (const Vec& p : a.objects)
        o << "<circle cx=\"" << num(c.px(p.x)) << "\" cy=\"" << num(c.py(p.y)) << "\" r=\"" << num(a.object_radius * kScale)
          << "\" fill=\"none\" stroke=\"#999\" stroke-width=\"1.5\"/>\n";
}

// The path, one polyline per stretch in one top-level state, each reaching
// the first point of the next so the line has no gaps.
void svg_path(std::ostringstream& o, const Canvas& c, const Recording& rec) {
    const auto top_at = [&](std::size_t k) { return top_state(rec.states[static_cast<std::size_t>(rec.frames[k].state)]); };
    std::size_t i = 0;
    while (i < rec.frames.size()) {
        if (!rec.frames[i].has_pose) {
            ++i;
            continue;
        }
        const std::string top = top_at(i);
        o << "<polyline fill=\"none\" stroke=\"" << state_colour(top) << "\" stroke-width=\"2\" stroke-opacity=\"0.8\" points=\"";
        std::size_t j = i;
        for (; j < rec.frames.size() && top_at(j) == top; ++j)
            o << num(c.px(rec.frames[j].x)) << ',' << num(c.py(rec.frames[j].y)) << ' ';
        if (j < rec.frames.size()) o << num(c.px(rec.frames[j].x)) << ',' << num(c.py(rec.frames[j].y));
        o << "\"/>\n";
        i = j;
    }
}

// The objects where they ended: the last frame's positions.
void svg_objects_at_end(std::ostringstream& o, const Canvas& c, const Recording& rec) {
    if (rec.frames.empty() || rec.objects.empty()) return;
    const Arena& a = rec.arena;
    const std::size_t n = a.objects.size(), base = (rec.frames.size() - 1) * n * 2;
    for (std::size_t k = 0; k < n && base + 2 * k + 1 < rec.objects.size(); ++k)
        o << "<circle cx=\"" << num(c.px(rec.objects[base + 2 * k])) << "\" cy=\"" << num(c.py(rec.objects[base + 2 * k + 1]))
          << "\" r=\"" << num(a.object_radius * kScale) << "\" fill=\"#ff7f0e\" stroke=\"#a04000\"/>\n";
}

// Grasps as dots, releases as squares, a run-time monitor's violation as a
// small purple diamond (named on hover: the replay page lists them), anything
// else (a failure) as a red cross with its name.
void svg_events(std::ostringstream& o, const Canvas& c, const Recording& rec) {
    for (const Event& e : rec.events) {
        const double x = c.px(e.x), y = c.py(e.y);
        if (e.kind == "grasp") {
            o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"4\" fill=\"#ff7f0e\" stroke=\"black\"><title>grasp at "
              << num(e.t) << " s</title></circle>\n";
        } else if (e.kind == "release") {
            o << "<rect x=\"" << num(x - 4) << "\" y=\"" << num(y - 4) << "\" width=\"8\" height=\"8\" fill=\"#d62728\" stroke=\"black\"><title>release at "
              << num(e.t) << " s</title></rect>\n";
        } else if (is_monitor_event(e.kind)) {
            o << "<path d=\"M" << num(x) << " " << num(y - 5) << " l5 5 l-5 5 l-5 -5 z\" fill=\"#7b2fbe\"><title>" << e.kind << " at "
              << num(e.t) << " s</title></path>\n";
        } else {
            o << "<g stroke=\"red\" stroke-width=\"3\"><line x1=\"" << num(x - 7) << "\" y1=\"" << num(y - 7) << "\" x2=\"" << num(x + 7)
              << "\" y2=\"" << num(y + 7) << "\"/><line x1=\"" << num(x - 7) << "\" y1=\"" << num(y + 7) << "\" x2=\"" << num(x + 7)
              << "\" y2=\"" << num(y - 7) << "\"/></g><text x=\"" << num(x + 9) << "\" y=\"" << num(y - 9) << "\" fill=\"red\">"
              << e.kind << " " << num(e.t) << " s</text>\n";
        }
    }
}

// Legend: the top-level states this mission was in.
void svg_legend(std::ostringstream& o, const Canvas& c, const Recording& rec) {
    double lx = 10;
    const double ly = c.h - 18;
    for (const StateColour& sc : kStateColours) {
        bool seen = false;
        for (const std::string& path : rec.states) seen = seen || top_state(path) == sc.state;
        if (!seen) continue;
        o << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly - 9) << "\" width=\"18\" height=\"4\" fill=\"" << sc.colour
          << "\"/><text x=\"" << num(lx + 22) << "\" y=\"" << num(ly - 4) << "\">" << sc.state << "</text>\n";
        lx += 95;
    }
}
} // namespace

const char* state_colour(const std::string& top) {
    for (const StateColour& sc : kStateColours)
        if (top == sc.state) return sc.colour;
    return "#7f7f7f";
}

std::string mission_svg(const Recording& rec) {
    const Arena& a = rec.arena;
    const Canvas c{a.width * kScale + 2 * kMargin, a.height * kScale + 2 * kMargin + 40, kMargin + a.width / 2 * kScale,
                   kMargin + a.height / 2 * kScale};
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(c.w) << "\" height=\"" << num(c.h) << "\" viewBox=\"0 0 "
      << num(c.w) << ' ' << num(c.h) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    svg_arena(o, c, a);
    svg_path(o, c, rec);
    svg_objects_at_end(o, c, rec);
    svg_events(o, c, rec);
    svg_legend(o, c, rec);
    o << "<text x=\"10\" y=\"16\">" << rec.title << "</text>\n</svg>\n";
    return o.str();
}

} // namespace forager::sim
