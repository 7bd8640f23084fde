#include "sim/parts/row_coverage.hpp"

namespace forager::sim {

void RowCoverage::on_tick(const Tick& tick, MissionResult& res) {
    const int row = tick.controller.fired_row();
    if (row >= 0 && static_cast<std::size_t>(row) < res.rows_fired.size()) ++res.rows_fired[static_cast<std::size_t>(row)];
}

} // namespace forager::sim
