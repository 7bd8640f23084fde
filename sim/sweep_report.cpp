#include "sim/sweep_report.hpp"

#include "spec/environment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sim/report.hpp"
#include "spec/environment.hpp"
#include "statecharts/charts.hpp"
#include "stats/binomial.hpp"

namespace forager::sim {

namespace {
// Linear interpolation between order statistics of a sorted sample.
double quantile_sorted(const std::vector<double>& v, double q) {
    if (v.empty()) return 0;
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}
} // namespace

Stats stats_of(std::vector<double> v) {
    Stats s;
    s.n = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const double n = static_cast<double>(v.size());
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
    s.median = quantile_sorted(v, 0.5);
    s.p90 = quantile_sorted(v, 0.9);
    if (v.size() > 1) {
        double ss = 0;
        for (double x : v) ss += (x - s.mean) * (x - s.mean);
        s.ci95 = 1.96 * std::sqrt(ss / (n - 1)) / std::sqrt(n);
    }
    return s;
}

std::pair<double, double> wilson95(int k, int n) {
    if (n <= 0) return {0, 0};
    const stats::Interval i = stats::wilson(k, n, 1.96);
    return {i.lo, i.hi};
}

namespace {
// One mission's per-row tick counts: each row that fired counts one mission.
void count_rows(SweepGroup& g, const nlohmann::json& rows) {
    if (!rows.is_array()) throw nlohmann::json::type_error::create(302, "rows is not an array", &rows);
    ++g.missions_with_rows;
    if (g.missions_fired.size() < rows.size()) g.missions_fired.resize(rows.size(), 0);
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].get<int>() > 0) ++g.missions_fired[i];
}
} // namespace

namespace {
// A mission's run-time monitors (its line's "broken": each monitor's first violation).
void count_broken(SweepGroup& g, const nlohmann::json& broken, bool complete) {
    if (!broken.is_array()) throw nlohmann::json::type_error::create(302, "broken is not an array", &broken);
    ++g.monitored;
    g.monitored_complete += complete;
    bool assumptions_held = true;
    std::set<std::string> seen;
    for (const auto& b : broken) {
        const std::string monitor = b.at("monitor").get<std::string>(), kind = b.at("kind").get<std::string>();
        if (!seen.insert(monitor).second) continue;
        MonitorTally& t = g.monitors[monitor];
        t.kind = kind;
        ++t.broken;
        t.broken_complete += complete;
        assumptions_held = assumptions_held && kind != "assumption";
    }
    g.all_held += assumptions_held;
    g.all_held_complete += assumptions_held && complete;
}

std::string name_of(const SweepGroup& g) {
    return g.chart + (g.scenario.empty() ? "" : " / " + g.scenario) + (g.strategy.empty() ? "" : " {" + g.strategy + "}") +
           (g.faults.empty() ? "" : " [" + g.faults + "]");
}

// One mission's line counted into its group.
void count_line(SweepGroup& g, const nlohmann::json& j) {
    ++g.missions;
    const int delivered = j["delivered"].get<int>(), objects = j["objects"].get<int>();
    g.delivered += delivered;
    g.objects += objects;
    bool failed = delivered < objects;
    std::set<std::string> kinds;
    for (const auto& f : j["failures"]) {
        kinds.insert(f.at("kind").get<std::string>());
        ++g.failures_of[f.at("kind").get<std::string>()];
    }
    for (const auto& k : kinds) {
        ++g.missions_with[k];
        failed = failed || k == "escaped" || k == "stuck" || k == "battery-stop";
    }
    if (!failed) ++g.complete;
    for (const auto& t : j["collection_s"]) g.collection_s.push_back(t.get<double>());
    if (j.contains("rows")) count_rows(g, j["rows"]);
    if (j.contains("broken")) count_broken(g, j["broken"], !failed);
}

// The line's group, made when it is the first of it.
SweepGroup& group_of(std::vector<SweepGroup>& groups, const nlohmann::json& j) {
    const std::string chart = j["chart"].get<std::string>();
    const std::string scenario = j.value("scenario", std::string());
    const std::string faults = j.value("faults", std::string());
    const std::string strategy = j.value("strategy", std::string());
    auto g = std::find_if(groups.begin(), groups.end(), [&](const SweepGroup& x) {
        return x.chart == chart && x.scenario == scenario && x.faults == faults && x.strategy == strategy;
    });
    if (g == groups.end()) g = groups.insert(groups.end(), SweepGroup{chart, scenario, faults, strategy, 0, 0, 0, 0, {}, {}, {}, 0, {}, 0, 0, 0, 0, {}});
    return *g;
}

// False when the line repeats a seed its group has counted (merge notes where).
bool first_of_its_seed(SweepMerge& merge, const SweepGroup& g, const nlohmann::json& j, const std::string& file,
                       const std::function<std::runtime_error(const std::string&)>& bad) {
    if (!j.contains("seed")) return true; // no seed: nothing to tell repeats by
    std::optional<ShardTag> tag;
    if (j.contains("shard") || j.contains("seeds")) {
        tag = parse_shard_tag(j.value("shard", std::string()), j.value("seeds", std::string()));
        if (!tag) throw bad("'shard' is not I/N with 'seeds' A-B");
    }
    nlohmann::json content = j;
    for (const char* key : {"wall_s", "shard", "seeds"}) content.erase(key);
    return note_seed(merge, name_of(g), j["seed"].get<std::uint64_t>(), file, tag, std::hash<std::string>{}(content.dump()));
}
} // namespace

std::vector<SweepGroup> read_sweeps(const std::vector<std::string>& files, SweepMerge* merge) {
    std::vector<SweepGroup> groups;
    SweepMerge own;
    SweepMerge& m = merge ? *merge : own;
    for (const auto& file : files) {
        std::ifstream in(file);
        if (!in) throw std::runtime_error(file + ": cannot open");
        std::string line;
        int line_no = 0;
        while (std::getline(in, line)) {
            ++line_no;
            if (line.empty()) continue;
            const auto j = nlohmann::json::parse(line, nullptr, false);
            const std::function<std::runtime_error(const std::string&)> bad = [&](const std::string& why) {
                return std::runtime_error(file + ":" + std::to_string(line_no) + ": " + why);
            };
            if (j.is_discarded() || !j.is_object()) throw bad("not JSON");
            for (const char* key : {"chart", "delivered", "objects", "collection_s", "failures"})
                if (!j.contains(key)) throw bad(std::string("no '") + key + "'");
            try {
                SweepGroup& g = group_of(groups, j);
                if (first_of_its_seed(m, g, j, file, bad)) count_line(g, j);
            } catch (const nlohmann::json::exception&) {
                throw bad("a field has the wrong type");
            }
        }
    }
    return groups;
}

namespace {
// Missions that had a failure of `kind`, and how many failures of it there were (0 when none).
int missions_with(const SweepGroup& g, const char* kind) {
    const auto it = g.missions_with.find(kind);
    return it == g.missions_with.end() ? 0 : it->second;
}
long failures_of(const SweepGroup& g, const char* kind) {
    const auto it = g.failures_of.find(kind);
    return it == g.failures_of.end() ? 0 : it->second;
}
} // namespace

std::string format_sweeps(const std::vector<SweepGroup>& groups) {
    std::ostringstream o;
    char buf[256];
    for (const auto& g : groups) {
        const auto [lo, hi] = wilson95(g.complete, g.missions);
        const Stats s = stats_of(g.collection_s);
        o << name_of(g) << ": " << g.missions << " missions\n";
        std::snprintf(buf, sizeof buf, "  complete (all objects home, no escape/stuck/battery stop): %.1f%% [95%% CI %.1f-%.1f%%]\n",
                      100.0 * g.complete / std::max(1, g.missions), 100 * lo, 100 * hi);
        o << buf;
        std::snprintf(buf, sizeof buf, "  delivered %ld of %ld objects (%.1f%%)\n", g.delivered, g.objects,
                      100.0 * static_cast<double>(g.delivered) / static_cast<double>(std::max(1L, g.objects)));
        o << buf;
        std::snprintf(buf, sizeof buf,
                      "  per-object time: mean %.0f s +- %.0f (95%% CI), median %.0f s, p90 %.0f s, n = %zu   (paper, Table 2: mean %.0f s, n = 9)\n",
                      s.mean, s.ci95, s.median, s.p90, s.n, kPaperAverage);
        o << buf;
        const auto count = [&g](const char* kind) { return failures_of(g, kind); };
        std::snprintf(buf, sizeof buf, "  objects that ended over the line: %ld of %ld (%.1f%%); re-collections: %.2f per mission\n",
                      count("lost"), g.objects, 100.0 * static_cast<double>(count("lost")) / static_cast<double>(std::max(1L, g.objects)),
                      static_cast<double>(count("re-collected")) / std::max(1, g.missions));
        o << buf;
        o << "  failures:";
        if (g.missions_with.empty()) o << " none";
        for (const auto& [kind, n] : g.missions_with) {
            std::snprintf(buf, sizeof buf, " %s %.1f%% of missions;", kind.c_str(), 100.0 * n / g.missions);
            o << buf;
        }
        o << "\n" << format_row_coverage(g);
    }
    return o.str();
}

namespace {
// "Search/Wander -> Grasp [obj]" for each row of the group's chart, or nothing
// when the chart is not known here or has another number of rows.
std::vector<std::string> row_names(const SweepGroup& g) {
    std::unique_ptr<Chart> chart;
    try {
        const bool edge = g.strategy.find("exit-home=edge-follow") != std::string::npos;
        chart = make_chart(g.chart, edge ? ExitMode::EdgeFollow : ExitMode::BackoffTurn);
    } catch (const std::invalid_argument&) {
        return {};
    }
    const ChartGraph& graph = chart->graph();
    if (graph.rows.size() != g.missions_fired.size()) return {};
    std::vector<std::string> names;
    for (const RowInfo& row : graph.rows) {
        const auto path = [&](int s) { return graph.states[static_cast<std::size_t>(s)].path; };
        names.push_back(path(row.source) + " -> " + path(row.target) + " [" + row.guard + "]");
    }
    return names;
}
} // namespace

std::string format_row_coverage(const SweepGroup& g) {
    std::ostringstream o;
    if (g.missions_with_rows == 0) return "  rows: no per-row counts in these lines\n";
    const std::vector<std::string> names = row_names(g);
    o << "  rows fired (missions of " << g.missions_with_rows << "):\n";
    std::string never;
    char buf[48];
    for (std::size_t i = 0; i < g.missions_fired.size(); ++i) {
        std::snprintf(buf, sizeof buf, "    %3zu %6d  ", i, g.missions_fired[i]);
        o << buf << (names.empty() ? "" : names[i]) << "\n";
        if (g.missions_fired[i] == 0) never += (never.empty() ? "" : ", ") + std::to_string(i);
    }
    o << "  " << (never.empty() ? "every row fired" : "rows no mission fired: " + never) << "\n";
    return o.str();
}

namespace {
// "12.3% (10.1-14.8)": k of n with Wilson's 95% interval.
std::string rate(long k, long n) {
    const auto [lo, hi] = wilson95(static_cast<int>(k), static_cast<int>(n));
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f%% (%.1f-%.1f)", 100.0 * static_cast<double>(k) / static_cast<double>(std::max(1L, n)),
                  100 * lo, 100 * hi);
    return buf;
}
} // namespace

std::string format_goal_table(const std::vector<SweepGroup>& groups) {
    std::ostringstream o;
    o << "| chart / scenario | missions | objects home | all home | per object | escaped | stuck | objects over the line | "
         "re-collections / mission |\n";
    o << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : groups) {
        const Stats s = stats_of(g.collection_s);
        const auto count = [&g](const char* k) { return failures_of(g, k); };
        char time[64], recol[32];
        std::snprintf(time, sizeof time, "%.0f s (+-%.0f)", s.mean, s.ci95);
        std::snprintf(recol, sizeof recol, "%.2f", static_cast<double>(count("re-collected")) / std::max(1, g.missions));
        o << "| " << name_of(g) << " | " << g.missions << " | " << rate(g.delivered, g.objects) << " | "
          << rate(g.complete, g.missions) << " | " << time << " | " << rate(missions_with(g, "escaped"), g.missions) << " | "
          << rate(missions_with(g, "stuck"), g.missions) << " | " << rate(count("lost"), g.objects) << " | " << recol << " |\n";
    }
    return o.str();
}

namespace {
// One row of the assurance table: what held, in how many missions, and how they ended.
struct AssuranceRow {
    std::string name;
    int held = 0, held_complete = 0, broken = 0, broken_complete = 0;
};

// The assumptions the checker relies on that have a monitor, every one of
// them together, in assumptions() order; then the invariants and
// requirements some mission broke.
std::vector<AssuranceRow> assurance_rows(const SweepGroup& g, std::vector<AssuranceRow>& chart_own) {
    std::vector<AssuranceRow> rows;
    for (const auto& a : spec::assumptions()) {
        if (std::string(a.name) == "sensors-free") continue; // constrains nothing: no monitor
        const auto it = g.monitors.find(a.name);
        const MonitorTally t = it == g.monitors.end() ? MonitorTally{} : it->second;
        rows.push_back({a.name, g.monitored - t.broken, g.monitored_complete - t.broken_complete, t.broken, t.broken_complete});
    }
    rows.push_back({"every assumption", g.all_held, g.all_held_complete, g.monitored - g.all_held,
                    g.monitored_complete - g.all_held_complete});
    for (const auto& [name, t] : g.monitors)
        if (t.kind != "assumption")
            chart_own.push_back({name, g.monitored - t.broken, g.monitored_complete - t.broken_complete, t.broken, t.broken_complete});
    return rows;
}

std::string complete_of(int complete, int n) { return n == 0 ? std::string("-") : rate(complete, n); }
} // namespace

std::string format_assurance(const std::vector<SweepGroup>& groups) {
    std::ostringstream o;
    char buf[256];
    for (const auto& g : groups) {
        o << name_of(g) << ": run-time monitors over " << g.monitored << " of " << g.missions << " missions (docs/assurance.md)\n";
        if (g.monitored == 0) continue;
        std::vector<AssuranceRow> own;
        const auto rows = assurance_rows(g, own);
        std::snprintf(buf, sizeof buf, "  %-18s %-24s %-28s %s\n", "assumption", "held throughout", "of those, complete",
                      "when broken, complete");
        o << buf;
        for (const auto& r : rows) {
            std::snprintf(buf, sizeof buf, "  %-18s %-24s %-28s %s\n", r.name.c_str(), rate(r.held, g.monitored).c_str(),
                          complete_of(r.held_complete, r.held).c_str(), complete_of(r.broken_complete, r.broken).c_str());
            o << buf;
        }
        o << "  the chart's own invariants and requirements broken:";
        if (own.empty()) o << " none";
        for (const auto& r : own) o << " " << r.name << " in " << rate(r.broken, g.monitored) << ";";
        o << "\n";
    }
    return o.str();
}

std::string format_assurance_markdown(const std::vector<SweepGroup>& groups) {
    std::ostringstream o;
    o << "| chart / scenario | missions | assumption | held throughout | of those, complete | when broken, complete |\n";
    o << "|---|---|---|---|---|---|\n";
    for (const auto& g : groups) {
        if (g.monitored == 0) continue;
        std::vector<AssuranceRow> own;
        for (const auto& r : assurance_rows(g, own))
            o << "| " << name_of(g) << " | " << g.monitored << " | " << r.name << " | " << rate(r.held, g.monitored) << " | "
              << complete_of(r.held_complete, r.held) << " | " << complete_of(r.broken_complete, r.broken) << " |\n";
        for (const auto& r : own)
            o << "| " << name_of(g) << " | " << g.monitored << " | (chart) " << r.name << " | " << rate(r.held, g.monitored)
              << " | " << complete_of(r.held_complete, r.held) << " | " << complete_of(r.broken_complete, r.broken) << " |\n";
    }
    return o.str();
}

std::string format_sweeps_markdown(const std::vector<SweepGroup>& groups) {
    std::ostringstream o;
    char buf[320];
    o << "| chart / scenario | missions | complete (95% CI) | delivered | mean time (95% CI) | median | p90 | escaped | stuck | re-collected |\n";
    o << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : groups) {
        const auto [lo, hi] = wilson95(g.complete, g.missions);
        const Stats s = stats_of(g.collection_s);
        const auto pct = [&g](const char* k) { return 100.0 * missions_with(g, k) / std::max(1, g.missions); };
        std::snprintf(buf, sizeof buf, "| %s | %d | %.0f%% (%.0f-%.0f%%) | %.0f%% | %.0f s (+-%.0f) | %.0f s | %.0f s | %.0f%% | %.0f%% | %.0f%% |\n",
                      name_of(g).c_str(), g.missions, 100.0 * g.complete / std::max(1, g.missions), 100 * lo, 100 * hi,
                      100.0 * static_cast<double>(g.delivered) / static_cast<double>(std::max(1L, g.objects)), s.mean, s.ci95,
                      s.median, s.p90, pct("escaped"), pct("stuck"), pct("re-collected"));
        o << buf;
    }
    std::snprintf(buf, sizeof buf, "| paper, Table 2 | 1 | - | 9 of 9 | %.0f s | - | - | - | - | - |\n", kPaperAverage);
    o << buf;
    return o.str();
}

namespace {
double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return quantile_sorted(v, q);
}

// The failure kinds the picture draws, each with its colour.
const char* const kKinds[] = {"escaped", "stuck", "re-collected", "battery-stop"};
const char* const kKindColours[] = {"#d62728", "#9467bd", "#ff7f0e", "#8c564b"};

// One box: a group's per-object times, or the paper's.
using TimeBox = std::pair<std::string, std::vector<double>>;

// Where the picture puts things: the time axis on the left, the failure bars on its right.
struct SweepLayout {
    double top = 60;                                  // the time axis ends here (s)
    double row = 46;                                  // one box's row, in pixels
    double left = 220, plot_w = 360;                  // the time axis
    double bars_x = left + plot_w + 60, bars_w = 200; // the failure bars
    double height = 0;                                // the whole picture
    double x_of(double s) const { return left + plot_w * std::min(s, top) / top; }
};

// The axis reaches the slowest box's p90, rounded up to 100 s; a row per box.
SweepLayout layout_of(const std::vector<TimeBox>& boxes) {
    SweepLayout l;
    for (const auto& [name, v] : boxes) l.top = std::max(l.top, quantile(v, 0.9));
    l.top = std::ceil(l.top / 100) * 100;
    l.height = 60 + l.row * static_cast<double>(boxes.size()) + 40;
    return l;
}

// The <svg> element, both titles and the time axis's five grid lines.
void svg_head(std::ostringstream& o, const SweepLayout& l) {
    char b[512];
    std::snprintf(b, sizeof b,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"12\">\n"
                  "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
                  "<text x=\"%.0f\" y=\"20\">time per object (s): box p25-p75, line median, whiskers p10-p90, dot mean</text>\n"
                  "<text x=\"%.0f\" y=\"20\">missions with each failure</text>\n",
                  l.bars_x + l.bars_w + 40, l.height, l.left, l.bars_x);
    o << b;
    for (int k = 0; k <= 4; ++k) {
        const double s = l.top * k / 4, x = l.x_of(s);
        std::snprintf(b, sizeof b,
                      "<line x1=\"%.1f\" y1=\"36\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"#ddd\"/><text x=\"%.1f\" y=\"%.0f\" text-anchor=\"middle\">%.0f</text>\n",
                      x, x, l.height - 30, x, l.height - 14, s);
        o << b;
    }
}

// A row's label, then its box and whiskers (none for an empty sample).
void svg_time_box(std::ostringstream& o, const SweepLayout& l, const TimeBox& box, double y, const char* colour) {
    const auto& [name, v] = box;
    char b[512];
    std::snprintf(b, sizeof b, "<text x=\"%.0f\" y=\"%.1f\" text-anchor=\"end\">%s (n=%zu)</text>\n", l.left - 8, y + 14,
                  name.c_str(), v.size());
    o << b;
    if (v.empty()) return;
    const double p10 = quantile(v, 0.1), p25 = quantile(v, 0.25), p50 = quantile(v, 0.5), p75 = quantile(v, 0.75),
                 p90 = quantile(v, 0.9), mean = stats_of(v).mean;
    std::snprintf(b, sizeof b,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"/>"
                  "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"20\" fill=\"%s\" fill-opacity=\"0.35\" stroke=\"%s\"/>"
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"2\"/>"
                  "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"black\"/>\n",
                  l.x_of(p10), y + 10, l.x_of(p90), y + 10, colour, l.x_of(p25), y, std::max(1.0, l.x_of(p75) - l.x_of(p25)),
                  colour, colour, l.x_of(p50), y, l.x_of(p50), y + 20, l.x_of(mean), y + 10);
    o << b;
}

// A group's share of missions with each failure kind, one thin bar each.
void svg_failure_bars(std::ostringstream& o, const SweepLayout& l, const SweepGroup& g, double y) {
    char b[512];
    for (int k = 0; k < 4; ++k) {
        const double share = static_cast<double>(missions_with(g, kKinds[k])) / std::max(1, g.missions);
        std::snprintf(b, sizeof b,
                      "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"9\" fill=\"%s\"><title>%s %.0f%%</title></rect>\n",
                      l.bars_x, y + static_cast<double>(k) * 10 - 2, l.bars_w * share, kKindColours[k], kKinds[k], 100 * share);
        o << b;
    }
}

// The failure kinds' colours, along the bottom under the bars.
void svg_legend(std::ostringstream& o, const SweepLayout& l) {
    char b[512];
    double lx = l.bars_x;
    for (int k = 0; k < 4; ++k) {
        std::snprintf(b, sizeof b, "<rect x=\"%.0f\" y=\"%.0f\" width=\"10\" height=\"10\" fill=\"%s\"/><text x=\"%.0f\" y=\"%.0f\">%s</text>\n",
                      lx, l.height - 24, kKindColours[k], lx + 13, l.height - 15, kKinds[k]);
        o << b;
        lx += 20 + 7.0 * static_cast<double>(std::string(kKinds[k]).size());
    }
}
} // namespace

std::string format_sweeps_svg(const std::vector<SweepGroup>& groups) {
    // Left: per-object time, one box per group and the paper's; right: failure bars.
    std::vector<TimeBox> boxes;
    for (const auto& g : groups) boxes.push_back({name_of(g), g.collection_s});
    boxes.push_back({"paper, Table 2", std::vector<double>(std::begin(kPaperTable2), std::end(kPaperTable2))});
    const SweepLayout l = layout_of(boxes);
    std::ostringstream o;
    svg_head(o, l);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const double y = 50 + l.row * static_cast<double>(i);
        const bool paper = i + 1 == boxes.size();
        svg_time_box(o, l, boxes[i], y, paper ? "#999999" : "#1f77b4");
        if (!paper) svg_failure_bars(o, l, groups[i], y); // the paper reports no failures
    }
    svg_legend(o, l);
    o << "</svg>\n";
    return o.str();
}

} // namespace forager::sim
