#pragma once
// The robustness part of the report page (docs/robustness.md, "On the report page"): a
// table per room, the violation probability per room as a bar chart (with the Monte Carlo
// interval), and a fan chart of contamination over the period.
#include <string>

#include "recur/report/pictures.h"
#include "recur/report/robustness_view.h"

namespace recur::report {

/// Per room, the probability that each of its requirements (CT, UT, omegaC) is violated within
/// one period, as grouped bars; Monte Carlo estimates carry their 99 % interval as error bars.
/// Files robustness-violation.{csv,gp,svg,png}.
Picture violation_chart(const RobustnessView& v, const std::string& dir);

/// How many rooms the fan chart shows at most: those most likely to reach their threshold.
inline constexpr size_t kFanRooms = 6;

/// A panel per room (the kFanRooms rooms most likely to reach their threshold within one
/// period, ties by expected worst contamination): its contamination over steps 0..T of period
/// 1, the 5-95 % and 25-75 % bands shaded, the median and the mean as lines, the threshold
/// dashed. Files robustness-fan.{csv,gp,svg,png}.
Picture fan_chart(const RobustnessView& v, const std::string& dir);

/// The section's text: the method and a table per room (probabilities, expected worst, slack).
std::string robustness_table_html(const RobustnessView& v);

}  // namespace recur::report
