#pragma once
// The figures of `roadrig plot`: docs/model.md 9 signals of a trace.csv (Appendix B) against
// simulation time, chosen by column name, and the gnuplot script that draws them. Pure: it reads
// and writes strings only (no files, no processes).

#include <string>
#include <vector>

namespace roadrig::report {

/// One curve of a figure: its legend title and a gnuplot `using` expression in which the trace's
/// columns are already resolved to column(N).
struct PlotCurve {
  std::string title;
  std::string expression;
  bool right_axis = false;  ///< drawn against the y2 axis
};

/// One figure, written as NAME.png and NAME.svg.
struct PlotFigure {
  std::string name;
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string y2_label;  ///< empty: no right axis
  std::string x_expression;
  bool equal_axes = false;       ///< one metre is as long on x as on y (the trajectory)
  double min_y_half_span = 0.0;  ///< > 0: the y axis reaches at least +-this, in its unit
  std::vector<PlotCurve> curves;
};

/// Column names of a CSV header line, trimmed of blanks (and of the CR of a CRLF file).
std::vector<std::string> SplitCsvHeader(const std::string& line);

/// Replaces every {NAME} in `expression` by column(N), N the 1-based position of NAME in
/// `header` (its first occurrence). False with `missing` set to the first name not in the header.
bool ResolveColumns(const std::string& expression, const std::vector<std::string>& header,
                    std::string* resolved, std::string* missing);

/// The figures of `roadrig plot`: roll, pitch, yaw (deg); yaw rate (deg/s) with the sideslip
/// beta = atan2(v, V) (deg); a_y with a_z (m/s^2); the trajectory X-Y (equal scales); tyre loads
/// Fz1..4 and lateral forces Fy1..4 (N); the inputs delta (deg) with u1..u4 (mm). The sideslip
/// refers to the script variable V (TracePlotScript sets it). `run_label` goes into every title.
/// An empty list with `missing` naming a column when the header lacks one that a figure needs.
std::vector<PlotFigure> TraceFigures(const std::vector<std::string>& header,
                                     const std::string& run_label, std::string* missing);

/// A gnuplot script that draws every figure from the CSV `data_path` (comma-separated, first
/// line skipped as the header) into out_dir/NAME.png and out_dir/NAME.svg. `speed_mps` is the
/// constant forward speed V of the run (m/s), `speed_source` says where it came from.
std::string TracePlotScript(const std::vector<PlotFigure>& figures, const std::string& data_path,
                            const std::string& out_dir, double speed_mps,
                            const std::string& speed_source);

/// The files TracePlotScript writes, in the order it writes them.
std::vector<std::string> TracePlotFiles(const std::vector<PlotFigure>& figures,
                                        const std::string& out_dir);

}  // namespace roadrig::report
