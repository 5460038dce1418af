#pragma once
/// @file
/// Plots for the reports, drawn by gnuplot (Debian `gnuplot-nox`) with its SVG terminal: the
/// data and the script go to a temporary directory, gnuplot runs there, the SVG is read back.
/// A missing or failing gnuplot is an outcome (PlotResult::error), not an exception, so a
/// report renders without its plots and says which are absent.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace robocert::reports {

struct GnuplotOptions {
  /// The gnuplot executable: a name looked up on PATH or a path. The CLI takes it from
  /// --gnuplot or the ROBOCERT_GNUPLOT environment variable.
  std::string binary{"gnuplot"};
  int timeout_seconds{60};  ///< a plot that takes longer is killed and reported absent
};

/// One plot: a gnuplot script body and the data files it reads (by their bare names).
struct PlotSpec {
  std::string name;     ///< file stem, e.g. "tuner-joint1-kp" (the plot is written as NAME.svg)
  std::string caption;  ///< one sentence for the reader, with units
  std::string script;   ///< gnuplot commands after the terminal set-up (no `set output`)
  std::vector<std::pair<std::string, std::string>> data;  ///< (file name, contents)
  int width{720};                                         ///< [px]
  int height{400};                                        ///< [px]
};

/// A drawn plot, or why it is absent.
struct PlotResult {
  std::string name;
  std::string caption;
  std::optional<std::string> svg;  ///< the standalone SVG document gnuplot wrote
  std::string error;               ///< when svg is empty: what went wrong
};

/// Runs gnuplot on `spec`. Deterministic: gnuplot's SVG terminal writes no date, and the
/// temporary directory's name never reaches the output.
PlotResult RenderPlot(const PlotSpec& spec, const GnuplotOptions& options);

/// `svg` made fit to sit inside an HTML page beside other plots: the XML declaration and
/// DOCTYPE dropped, and every id (gnuplot names its markers gpPt0, gpPt1, ... in every file)
/// and every reference to it prefixed with `prefix` + "-", so ids stay unique in the page.
std::string InlineSvg(const std::string& svg, const std::string& prefix);

}  // namespace robocert::reports
