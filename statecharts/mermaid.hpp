#pragma once
// Mermaid stateDiagram-v2 of a chart, generated from its ChartGraph: each
// submachine a composite state with its initial state ([*] -->), each row an
// edge labelled with its guard as written in the table. Code hosts render it
// in Markdown (README.md, docs/architecture.md).
#include <string>

#include "core/chart.hpp"

namespace forager {

std::string to_mermaid(const ChartGraph& g);

} // namespace forager
