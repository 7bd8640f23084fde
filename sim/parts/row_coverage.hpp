#pragma once
// Physical row coverage: on how many control ticks each row of the chart
// fired (MissionResult::rows_fired). The checker says every row can fire;
// sweeps say which rows do (forager report).
#include "sim/parts/part.hpp"

namespace forager::sim {

class RowCoverage : public MissionPart {
public:
    RowCoverage(std::size_t rows, MissionResult& res) { res.rows_fired.assign(rows, 0); }
    void on_tick(const Tick& tick, MissionResult& res) override;
};

} // namespace forager::sim
