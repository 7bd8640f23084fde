#pragma once
// Factories for the two charts; each lives in its own translation unit because
// Boost.MSM tables are expensive to compile.
#include <memory>

#include "core/params.hpp"
#include "statecharts/chart.hpp"

namespace forager {
std::unique_ptr<Chart> make_paper_chart(ExitMode exit);
std::unique_ptr<Chart> make_fixed_chart(ExitMode exit);
} // namespace forager
