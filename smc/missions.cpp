#include "smc/missions.hpp"

#include <fstream>
#include <stdexcept>

#include "falsify/evaluate.hpp"
#include "falsify/trial.hpp"
#include "sim/report.hpp"
#include "sim/scenario.hpp"
#include "sim/sweep.hpp"

namespace forager::smc {

std::string scenario_label(const MissionSettings& s) { return s.space.empty() ? s.scenario : s.space; }

std::string point_label(const MissionSettings& s, const PointMission& m) {
    return s.space + (m.estimate ? " ce-is estimate" : " ce-is level " + std::to_string(m.stage + 1));
}

std::uint64_t point_key(const PointMission& m) { return (static_cast<std::uint64_t>(m.stage) << 32) + m.index; }

namespace {
// Whether a record is a mission of these settings (chart, duration, no faults or strategy of the command line).
bool same_study(const nlohmann::json& j, const MissionSettings& s) {
    return j.value("chart", std::string()) == s.chart && j.value("duration_s", -1.0) == s.query.horizon_s &&
           j.value("faults", std::string()).empty() && j.value("strategy", std::string()).empty();
}

void keep_point(const nlohmann::json& j, const MissionSettings& s, int line,
                std::map<std::pair<int, std::size_t>, std::pair<nlohmann::json, int>>& points) {
    const auto& m = j["smc"];
    if (!m.is_object() || m.value("seed", std::uint64_t{0}) != s.ce_seed) return;
    if (j.value("scenario", std::string()).rfind(s.space + " ce-is ", 0) != 0) return;
    points.emplace(std::make_pair(m.at("stage").get<int>(), m.at("index").get<std::size_t>()), std::make_pair(j, line));
}
} // namespace

MissionLog::MissionLog(const std::string& path, const MissionSettings& s) : path_(path) {
    if (path.empty()) return;
    sim::read_mission_lines(path, [&](const nlohmann::json& j, int line_no) {
        const auto where = path + ":" + std::to_string(line_no) + ": ";
        if (!j.contains("failures")) throw std::runtime_error(where + "not a mission record");
        if (!same_study(j, s)) return;
        try {
            if (j.contains("smc")) keep_point(j, s, line_no, points_);
            else if (j.value("scenario", std::string()) == scenario_label(s)) seeds_.emplace(j["seed"].get<std::uint64_t>(), j);
        } catch (const nlohmann::json::exception& e) {
            throw std::runtime_error(where + "a bad smc member (" + e.what() + ")");
        }
    });
}

const nlohmann::json* MissionLog::seed_record(std::uint64_t seed) const {
    const auto it = seeds_.find(seed);
    return it == seeds_.end() ? nullptr : &it->second;
}

const nlohmann::json* MissionLog::point_record(const PointMission& m) const {
    const auto it = points_.find({m.stage, m.index});
    if (it == points_.end()) return nullptr;
    const auto& smc = it->second.first["smc"];
    if (smc.value("estimate", false) != m.estimate || smc.at("u").get<std::vector<double>>() != m.u)
        throw std::runtime_error(path_ + ":" + std::to_string(it->second.second) +
                                 ": this ce-is mission was drawn at another point (the file is another run's, with other settings): use another --out");
    return &it->second.first;
}

void MissionLog::append(const nlohmann::json& record) {
    if (path_.empty()) return;
    std::ofstream out(path_, std::ios::binary | std::ios::app);
    out << record.dump() << "\n" << std::flush;
    if (!out) throw std::runtime_error("cannot write '" + path_ + "'");
    ++written_;
}

Outcome outcome_of(const Query& q, const nlohmann::json& record) {
    Outcome o;
    o.holds = path_holds(q, record);
    o.score = q.property.empty() ? 0 : event_margin(q, record);
    return o;
}

void FreshRecords::put(std::uint64_t key, nlohmann::json j) {
    std::lock_guard<std::mutex> lock(mu_);
    waiting_[key] = std::move(j);
}

nlohmann::json FreshRecords::take(std::uint64_t key) {
    std::lock_guard<std::mutex> lock(mu_);
    const auto it = waiting_.find(key);
    if (it == waiting_.end()) return nullptr;
    nlohmann::json j = std::move(it->second);
    waiting_.erase(it);
    return j;
}

MissionFn monte_carlo_missions(const MissionSettings& s, const MissionLog& log, FreshRecords& fresh) {
    return [&s, &log, &fresh](std::uint64_t seed) {
        if (const auto* rec = log.seed_record(seed)) return outcome_of(s.query, *rec);
        sim::SweepOptions o;
        o.chart = s.chart;
        o.scenario = s.scenario;
        o.space = s.space;
        o.duration_s = s.query.horizon_s;
        nlohmann::json rec = sim::sweep_record(o, seed);
        const Outcome out = outcome_of(s.query, rec);
        fresh.put(seed, std::move(rec));
        return out;
    };
}

PointFn point_missions(const MissionSettings& s, const sim::Space& space, const MissionLog& log, FreshRecords& fresh) {
    return [&s, &space, &log, &fresh](const PointMission& m) {
        if (const auto* rec = log.point_record(m)) return outcome_of(s.query, *rec);
        falsify::Candidate c;
        try {
            c = falsify::make_candidate(space, m.u, m.noise_seed, s.query.horizon_s);
        } catch (const sim::ScenarioError&) {
            return Outcome{false, false, 0};
        }
        falsify::RunSettings rs;
        rs.chart = s.chart;
        const falsify::Outcome run = falsify::evaluate(c.text, space.name, rs);
        if (!run.valid) return Outcome{false, false, 0};
        nlohmann::json rec = sim::report_json(run.result);
        rec["scenario"] = point_label(s, m);
        rec["duration_s"] = s.query.horizon_s;
        rec["faults"] = "";
        rec["strategy"] = "";
        rec["smc"] = {{"method", "ce-is"}, {"seed", s.ce_seed}, {"stage", m.stage}, {"index", m.index},
                      {"estimate", m.estimate}, {"u", m.u}, {"weight", m.weight}};
        const Outcome out = outcome_of(s.query, rec);
        fresh.put(point_key(m), std::move(rec));
        return out;
    };
}

} // namespace forager::smc
