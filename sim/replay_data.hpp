#pragma once
// The replay page's data, as compact as the page's script can undo: every
// series quantized to integers and packed (deltas or runs, whichever is
// shorter), states as chart indices, predicates as bitmasks, objects only when
// they move. The page's decode (sim/replay_page.js, unpack) is its inverse.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/chart.hpp"
#include "core/params.hpp"
#include "sim/recording.hpp"

namespace forager::sim {

// {"k": "d"|"r"|"dr", "q": q, "v": [...]}: `v` holds the series times q,
// rounded, as deltas ("d"), as runs [value, count] ("r") or as runs of deltas
// ("dr"); the shortest wins, the first of equals.
nlohmann::json pack(const std::vector<std::int64_t>& series, int q);

// Everything the page draws: the recording, the chart's states and rows, the
// events on the timeline (the recording's and each rest begun), and the
// thresholds of `params` on the plots. Throws std::runtime_error for a
// recorded state that `chart` has not.
nlohmann::json replay_data(const Recording& rec, const ChartGraph& chart, const Params& params);

} // namespace forager::sim
