#include "sim/sweep_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sim/report.hpp"

namespace forager::sim {

Stats stats_of(std::vector<double> v) {
    Stats s;
    s.n = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const double n = static_cast<double>(v.size());
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
    const auto at = [&](double q) { // linear interpolation between order statistics
        const double pos = q * (n - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const std::size_t hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
    };
    s.median = at(0.5);
    s.p90 = at(0.9);
    if (v.size() > 1) {
        double ss = 0;
        for (double x : v) ss += (x - s.mean) * (x - s.mean);
        s.ci95 = 1.96 * std::sqrt(ss / (n - 1)) / std::sqrt(n);
    }
    return s;
}

std::pair<double, double> wilson95(int k, int n) {
    if (n <= 0) return {0, 0};
    const double z = 1.96, nn = n, p = k / nn;
    const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
    const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<SweepGroup> read_sweeps(const std::vector<std::string>& files) {
    std::vector<SweepGroup> groups;
    for (const auto& file : files) {
        std::ifstream in(file);
        if (!in) throw std::runtime_error(file + ": cannot open");
        std::string line;
        int line_no = 0;
        while (std::getline(in, line)) {
            ++line_no;
            if (line.empty()) continue;
            const auto j = nlohmann::json::parse(line, nullptr, false);
            const auto bad = [&](const std::string& why) { return std::runtime_error(file + ":" + std::to_string(line_no) + ": " + why); };
            if (j.is_discarded() || !j.is_object()) throw bad("not JSON");
            for (const char* key : {"chart", "delivered", "objects", "collection_s", "failures"})
                if (!j.contains(key)) throw bad(std::string("no '") + key + "'");
            try {
                const std::string chart = j["chart"].get<std::string>();
                const std::string scenario = j.value("scenario", std::string());
                const std::string faults = j.value("faults", std::string());
                const std::string strategy = j.value("strategy", std::string());
                auto g = std::find_if(groups.begin(), groups.end(), [&](const SweepGroup& x) {
                    return x.chart == chart && x.scenario == scenario && x.faults == faults && x.strategy == strategy;
                });
                if (g == groups.end())
                    g = groups.insert(groups.end(), SweepGroup{chart, scenario, faults, strategy, 0, 0, 0, 0, {}, {}});
                ++g->missions;
                const int delivered = j["delivered"].get<int>(), objects = j["objects"].get<int>();
                g->delivered += delivered;
                g->objects += objects;
                bool failed = delivered < objects;
                std::set<std::string> kinds;
                for (const auto& f : j["failures"]) kinds.insert(f.at("kind").get<std::string>());
                for (const auto& k : kinds) {
                    ++g->missions_with[k];
                    failed = failed || k == "escaped" || k == "stuck" || k == "battery-stop";
                }
                if (!failed) ++g->complete;
                for (const auto& t : j["collection_s"]) g->collection_s.push_back(t.get<double>());
            } catch (const nlohmann::json::exception&) {
                throw bad("a field has the wrong type");
            }
        }
    }
    return groups;
}

namespace {
std::string name_of(const SweepGroup& g) {
    return g.chart + (g.scenario.empty() ? "" : " / " + g.scenario) + (g.strategy.empty() ? "" : " {" + g.strategy + "}") +
           (g.faults.empty() ? "" : " [" + g.faults + "]");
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
        o << "  failures:";
        if (g.missions_with.empty()) o << " none";
        for (const auto& [kind, n] : g.missions_with) {
            std::snprintf(buf, sizeof buf, " %s %.1f%% of missions;", kind.c_str(), 100.0 * n / g.missions);
            o << buf;
        }
        o << "\n";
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
        const auto pct = [&](const char* k) {
            const auto it = g.missions_with.find(k);
            return 100.0 * (it == g.missions_with.end() ? 0 : it->second) / std::max(1, g.missions);
        };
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

} // namespace forager::sim
