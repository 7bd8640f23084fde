#pragma once
// Every control tick's predicates (MissionResult::predicates), when
// MissionOptions::keep_predicates: the sequence the chart saw, for replaying a
// mission through the checker's model of the chart.
#include "sim/parts/part.hpp"

namespace forager::sim {

class PredicateLog : public MissionPart {
public:
    explicit PredicateLog(bool keep) : keep_(keep) {}
    void on_tick(const Tick& tick, MissionResult& res) override {
        if (keep_) res.predicates.push_back(tick.controller.predicates());
    }

private:
    bool keep_; // MissionOptions::keep_predicates
};

} // namespace forager::sim
