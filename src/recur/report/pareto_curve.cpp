#include "recur/report/pareto_curve.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "recur/base/atomic_file.h"
#include "recur/base/csv.h"
#include "recur/base/error.h"
#include "recur/report/gnuplot.h"
#include "recur/report/tools.h"

namespace recur::report {

namespace {

// The shortest text that reads back to the same double.
std::string exact_text(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return {buf, res.ptr};
}

// An axis range around [lo, hi] with a margin, so that no point sits on the frame; a single
// value gets a range of its own size (or 0.1 around 0).
std::string range_text(double lo, double hi) {
  const double span = hi > lo ? hi - lo : std::max(std::fabs(hi), 1.0);
  const double pad = span * 0.08;
  return "[" + exact_text(lo - pad) + ":" + exact_text(hi + pad) + "]";
}

}  // namespace

Picture pareto_curve_plot(const ParetoCurveView& c, const std::string& dir) {
  const std::string base = "pareto-curve-" + std::to_string(c.index);
  const auto path = [&](const char* ext) {
    return (std::filesystem::path(dir) / (base + ext)).string();
  };
  Picture pic{base, "", path(".svg"), path(".png"), path(".csv"), path(".gp")};
  std::vector<std::array<double, 2>> pts;
  for (const auto& p : c.points)
    if (std::isfinite(p[0]) && std::isfinite(p[1])) pts.push_back(p);
  std::sort(pts.begin(), pts.end());
  if (pts.empty())
    throw Error::input(c.property + ": the Pareto curve has no finite point to draw");
  pic.title =
      "Pareto curve of " + c.property + (c.constants.empty() ? "" : " [" + c.constants + "]");
  if (pts.size() < c.points.size())
    pic.title += " (" + std::to_string(c.points.size() - pts.size()) + " infinite points left out)";

  // The data beside the picture: the vertices by increasing first objective.
  std::string csv = csv_text(c.axes[0]) + "," + csv_text(c.axes[1]) + "\n";
  for (const auto& p : pts) csv += exact_text(p[0]) + "," + exact_text(p[1]) + "\n";
  write_file_atomic(pic.csv, csv);

  double xmin = pts.front()[0], xmax = pts.back()[0], ymin = pts.front()[1], ymax = ymin;
  std::ostringstream data, body;
  data << "$FRONT << EOD\n";
  for (const auto& p : pts) {
    ymin = std::min(ymin, p[1]);
    ymax = std::max(ymax, p[1]);
    data << exact_text(p[0]) << " " << exact_text(p[1]) << " \"(" << exact_text(p[0]) << ", "
         << exact_text(p[1]) << ")\"\n";
  }
  data << "EOD\n";
  body << "set title " << gnuplot_quote(pic.title) << "\n";
  body << "set xrange " << range_text(xmin, xmax) << "\nset yrange " << range_text(ymin, ymax)
       << "\n";
  body << "set xlabel " << gnuplot_quote(c.axes[0]) << "\nset ylabel " << gnuplot_quote(c.axes[1])
       << "\n";
  body << "set grid\nset key outside right top vertical font ',9' samplen 2\nset format '%g'\n";
  body << "plot $FRONT using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'Pareto front', \\\n"
          "  $FRONT using 1:2 with points pt 7 ps 1.5 lc rgb '#1f77b4' title 'vertex', \\\n"
          "  $FRONT using 1:2:3 with labels offset char 0,1.2 font ',8' notitle\n";
  write_file_atomic(pic.source, two_terminals(data.str(), body.str(), 900, 520, pic.svg, pic.png));
  run_gnuplot(pic.source);
  return pic;
}

}  // namespace recur::report
