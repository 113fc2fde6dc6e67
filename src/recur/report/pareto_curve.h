#pragma once
// The picture of a Pareto curve of `recur check` (multi(Pmax=? [..], Pmax=? [..])).
#include <string>

#include "recur/report/check_results.h"
#include "recur/report/pictures.h"

namespace recur::report {

/// The curve's vertices as points joined by the piecewise-linear front, the first objective
/// across and the second up, each axis named by its objective as written; points whose
/// values are not finite are left out (the caption says how many). Files
/// pareto-curve-K.{csv,gp,svg,png}, K the result's index (c.index).
Picture pareto_curve_plot(const ParetoCurveView& c, const std::string& dir);

}  // namespace recur::report
