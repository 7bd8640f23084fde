#include "sim/report.hpp"

#include <cstdio>
#include <numeric>
#include <sstream>

namespace forager::sim {

std::string format_report(const MissionResult& r) {
    std::ostringstream o;
    char buf[160];
    o << "forager sim: chart '" << r.chart << "', seed " << r.seed << "\n";
    o << "  object   this run   paper (Table 2)\n";
    const std::size_t rows = std::max<std::size_t>(r.collection_s.size(), 9);
    for (std::size_t i = 0; i < rows; ++i) {
        const std::string ours = i < r.collection_s.size() ? std::to_string(static_cast<int>(r.collection_s[i] + 0.5)) + " s" : "-";
        const std::string paper = i < 9 ? std::to_string(static_cast<int>(kPaperTable2[i])) + " s" : "";
        std::snprintf(buf, sizeof buf, "  %6zu   %8s   %15s\n", i + 1, ours.c_str(), paper.c_str());
        o << buf;
    }
    const double mean = r.collection_s.empty() ? 0
                                               : std::accumulate(r.collection_s.begin(), r.collection_s.end(), 0.0) /
                                                     static_cast<double>(r.collection_s.size());
    std::snprintf(buf, sizeof buf, "  average  %8s   %13.0f s\n",
                  r.collection_s.empty() ? "-" : (std::to_string(static_cast<int>(mean + 0.5)) + " s").c_str(), kPaperAverage);
    o << buf;
    o << "delivered " << r.delivered << " of " << r.objects << " objects in " << static_cast<int>(r.sim_s + 0.5)
      << " s; work cycles " << r.work_cycles << ", rests " << r.rests << ", distance "
      << static_cast<int>(r.distance_dm * 10 + 0.5) << " cm\n";
    o << "time in each top-level state:";
    for (const auto& [state, s] : r.time_in) o << " " << state << " " << static_cast<int>(s + 0.5) << " s;";
    o << "\nfailures: ";
    if (r.failures.empty()) o << "none";
    for (std::size_t i = 0; i < r.failures.size(); ++i) {
        const auto& f = r.failures[i];
        std::snprintf(buf, sizeof buf, "%s%s at %.1f s (%.1f, %.1f) dm", i ? "; " : "", f.kind.c_str(), f.t, f.x, f.y);
        o << buf;
        if (!f.why.empty()) o << " [" << f.why << "]";
    }
    o << "\nrun-time monitors (docs/assurance.md): ";
    if (r.broken.empty()) o << "none fired";
    for (std::size_t i = 0; i < r.broken.size(); ++i) {
        const auto& b = r.broken[i];
        std::snprintf(buf, sizeof buf, "%s%s (%s) at %.2f s", i ? "; " : "", b.monitor.c_str(), b.kind.c_str(), b.t);
        o << buf << ": " << b.what;
    }
    o << "\nmargins:";
    for (const auto& m : r.margins) {
        std::snprintf(buf, sizeof buf, " %s=%.3f", m.property.c_str(), m.value);
        o << buf;
    }
    std::snprintf(buf, sizeof buf, "\nsimulated %.0f s in %.3f s of wall time: %.0fx real time\n", r.sim_s, r.wall_s,
                  r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0);
    o << buf;
    return o.str();
}

nlohmann::json report_json(const MissionResult& r) {
    nlohmann::json failures = nlohmann::json::array();
    for (const auto& f : r.failures) failures.push_back({{"kind", f.kind}, {"t", f.t}, {"x_dm", f.x}, {"y_dm", f.y}, {"why", f.why}});
    nlohmann::json broken = nlohmann::json::array();
    for (const auto& b : r.broken) broken.push_back({{"monitor", b.monitor}, {"kind", b.kind}, {"t", b.t}, {"what", b.what}});
    nlohmann::json margins = nlohmann::json::object();
    for (const auto& m : r.margins) margins[m.property] = m.value;
    return {{"margins", margins}, {"rows", r.rows_fired}, {"chart", r.chart},         {"seed", r.seed},           {"collection_s", r.collection_s},
            {"delivered", r.delivered}, {"objects", r.objects},     {"work_cycles", r.work_cycles},
            {"rests", r.rests},         {"distance_dm", r.distance_dm}, {"time_in_s", r.time_in},
            {"failures", failures},     {"broken", broken},         {"sim_s", r.sim_s},         {"wall_s", r.wall_s}};
}

} // namespace forager::sim
