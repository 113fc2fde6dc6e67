#pragma once
// The report's pictures. Each writes its data (CSV), its source (a gnuplot script or a DOT
// file) and the picture as SVG and PNG into a folder, running gnuplot or Graphviz as a
// subprocess (tools.h): the study's figure, the Pareto front, the strategy on the building,
// the schedule chart.
#include <set>
#include <string>

#include "recur/report/gnuplot.h"  // two_terminals, run_gnuplot: shared by every picture
#include "recur/report/report.h"
#include "recur/report/sweep.h"
#include "recur/scenario/scenario.h"
#include "recur/scenario/simulate.h"

namespace recur::report {

/// The files of one picture (absolute or relative paths as given by the folder).
struct Picture {
  std::string name;     ///< "study", "pareto", "building", "schedule"
  std::string title;    ///< a caption
  std::string svg, png, csv, source;
};

/// The study's figure (the paper's Figure "runs"): one panel per grid resolution, a_bit on a
/// log axis against the cumulative contamination probability, points coloured by class
/// (incorrect red, correct -- not recurrent -- orange, recurrent green), border points ringed, the
/// least-energy recurrent point marked with its energy. Files study.{csv,gp,svg,png}.
Picture study_figure(const SweepSummary& s, const std::string& dir);

/// The Pareto front of `recur synth --objective pareto`: worst contamination (the maximum over
/// rooms and steps from the worst state of omega) across, energy up, the points joined as the
/// front's staircase (the boundary of what they dominate), points whose solve a budget cut
/// hollow, each labelled with its energy, the folder's schedule ringed. Files
/// pareto.{csv,gp,svg,png}.
Picture pareto_plot(const ParetoView& p, const std::string& dir);

/// The strategy on the building (the paper's Figure 4a/4b), laid out by Graphviz neato:
/// chargers as boxes, rooms as ellipses, doors as undirected grey edges, each robot's moves as
/// directed arcs in its colour, labelled with the steps t at which they are taken (the move
/// from its place at t to its place at t+1). Places named in `blocking` (an infeasible
/// result's, with an empty schedule) are drawn red. Files building.{csv,dot,svg,png}.
Picture building_figure(const scenario::Scenario& s, const scenario::Schedule& schedule,
                        const std::string& dir, const std::set<std::string>& blocking = {});

/// The schedule over one period from the worst state of ω: a row per robot coloured by place
/// (names written in), a row per room with its use windows shaded; each room's contamination
/// with its threshold and ω; each battery's charge with its capacity, ω and empty line.
/// Files schedule.{csv,gp,svg,png}.
Picture schedule_chart(const scenario::Scenario& s, const scenario::SimulationResult& sim,
                       const std::string& dir);

}  // namespace recur::report
