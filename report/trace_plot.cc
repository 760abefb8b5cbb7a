#include "report/trace_plot.h"

#include <algorithm>

#include "monitor/core/csv_format.h"
#include "report/gnuplot_text.h"

namespace roadrig::report {

namespace {

// A curve as written below: a title and an expression over {column names}.
struct CurveSpec {
  const char* title;
  std::string expression;
  bool right_axis;
};

struct FigureSpec {
  const char* name;
  const char* title;
  const char* x_label;
  const char* y_label;
  const char* y2_label;
  std::string x_expression;
  bool equal_axes;
  std::vector<CurveSpec> curves;
  double min_y_half_span = 0.0;
};

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// The figures by column name. Angles are radians in the trace (Appendix B): shown in degrees, as
// docs/model.md 9 reports them; road elevations in mm because they are centimetres at most.
std::vector<FigureSpec> Specs() {
  const std::string deg = "*180/pi";
  const std::string t = "{t}";
  // The sideslip at O is not a trace column: docs/model.md 9 defines it as atan2(v, V).
  const std::string beta = "atan2({v}, V)" + deg;
  return {
      {"roll",
       "roll angle",
       "t [s]",
       "phi [deg]",
       "",
       t,
       false,
       {{"roll phi", "{phi}" + deg, false}}},
      {"pitch",
       "pitch angle",
       "t [s]",
       "theta [deg]",
       "",
       t,
       false,
       {{"pitch theta", "{theta}" + deg, false}}},
      {"yaw", "yaw angle", "t [s]", "psi [deg]", "", t, false, {{"yaw psi", "{psi}" + deg, false}}},
      {"yaw_rate_sideslip",
       "yaw rate and sideslip at O",
       "t [s]",
       "r [deg/s]",
       "beta = atan2(v, V) [deg]",
       t,
       false,
       {{"yaw rate r (left axis)", "{r}" + deg, false},
        {"sideslip beta (right axis)", beta, true}}},
      {"acceleration",
       "lateral and vertical acceleration",
       "t [s]",
       "a_y [m/s^2]",
       "a_z = zdd [m/s^2]",
       t,
       false,
       {{"lateral a_y at O (left axis)", "{ay}", false},
        {"vertical a_z of the sprung CG (right axis)", "{zdd}", true}}},
      {"trajectory",
       "trajectory of O (equal axis scales)",
       "X [m]",
       "Y [m]",
       "",
       "{X}",
       true,
       {{"path of O", "{Y}", false}},
       5.0},
      {"tyre_loads",
       "tyre normal loads",
       "t [s]",
       "Fz [N]",
       "",
       t,
       false,
       {{"Fz1 front right", "{Fz1}", false},
        {"Fz2 front left", "{Fz2}", false},
        {"Fz3 rear right", "{Fz3}", false},
        {"Fz4 rear left", "{Fz4}", false}}},
      {"lateral_forces",
       "tyre lateral forces (wheel frame, with camber thrust)",
       "t [s]",
       "Fy [N]",
       "",
       t,
       false,
       {{"Fy1 front right", "{Fy1}", false},
        {"Fy2 front left", "{Fy2}", false},
        {"Fy3 rear right", "{Fy3}", false},
        {"Fy4 rear left", "{Fy4}", false}}},
      {"inputs",
       "inputs: road-wheel steer angle and road elevations",
       "t [s]",
       "delta [deg]",
       "u [mm]",
       t,
       false,
       {{"delta (left axis)", "{delta}" + deg, false},
        {"u1 front right (right axis)", "{u1}*1000", true},
        {"u2 front left (right axis)", "{u2}*1000", true},
        {"u3 rear right (right axis)", "{u3}*1000", true},
        {"u4 rear left (right axis)", "{u4}*1000", true}}},
  };
}

}  // namespace

std::vector<std::string> SplitCsvHeader(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(Trim(line.substr(start, comma == std::string::npos ? comma : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool ResolveColumns(const std::string& expression, const std::vector<std::string>& header,
                    std::string* resolved, std::string* missing) {
  std::string out;
  std::size_t at = 0;
  while (at < expression.size()) {
    const std::size_t open = expression.find('{', at);
    const std::size_t close = open == std::string::npos ? open : expression.find('}', open);
    if (close == std::string::npos) {
      out += expression.substr(at);
      break;
    }
    out += expression.substr(at, open - at);
    const std::string name = expression.substr(open + 1, close - open - 1);
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      *missing = name;
      return false;
    }
    out += "column(" + std::to_string(it - header.begin() + 1) + ")";
    at = close + 1;
  }
  *resolved = out;
  return true;
}

std::vector<PlotFigure> TraceFigures(const std::vector<std::string>& header,
                                     const std::string& run_label, std::string* missing) {
  std::vector<PlotFigure> figures;
  for (const FigureSpec& spec : Specs()) {
    PlotFigure f;
    f.name = spec.name;
    f.title = run_label.empty() ? spec.title : run_label + ": " + spec.title;
    f.x_label = spec.x_label;
    f.y_label = spec.y_label;
    f.y2_label = spec.y2_label;
    f.equal_axes = spec.equal_axes;
    f.min_y_half_span = spec.min_y_half_span;
    if (!ResolveColumns(spec.x_expression, header, &f.x_expression, missing)) return {};
    for (const CurveSpec& c : spec.curves) {
      PlotCurve curve{c.title, "", c.right_axis};
      if (!ResolveColumns(c.expression, header, &curve.expression, missing)) return {};
      f.curves.push_back(std::move(curve));
    }
    figures.push_back(std::move(f));
  }
  return figures;
}

std::string TracePlotScript(const std::vector<PlotFigure>& figures, const std::string& data_path,
                            const std::string& out_dir, double speed_mps,
                            const std::string& speed_source) {
  std::string s = "# Written by roadrig plot: the figures of " + data_path + ".\n";
  s += "# The forward speed V [m/s], from " + speed_source +
       ".\nV = " + monitor::FormatDouble(speed_mps) + "\n";
  for (const PlotFigure& f : figures) {
    // reset: nothing of the previous figure (y2 axis, equal scales) leaks into the next. The
    // key sits outside the axes, so that it never hides data; the offsets keep a held value
    // (a steer angle) off the border.
    s += "\nreset\nset datafile separator ','\nset grid\nset key outside right top\n";
    s += "set offsets 0, 0, graph 0.05, graph 0.05\n";
    s += "set title " + GnuplotText(f.title) + "\n";
    s += "set xlabel " + GnuplotText(f.x_label) + "\n";
    s += "set ylabel " + GnuplotText(f.y_label) + "\n";
    if (!f.y2_label.empty()) {
      s += "set y2label " + GnuplotText(f.y2_label) + "\nset ytics nomirror\nset y2tics\n";
    }
    if (f.equal_axes) s += "set size ratio -1\n";
    if (f.min_y_half_span > 0.0) {
      // Autoscaled, but reaching at least +-span: a path that stays within centimetres of its
      // lane would otherwise get an axis of centimetres, squeezed flat by the equal scales.
      const std::string span = monitor::FormatDouble(f.min_y_half_span);
      s += "set yrange [*<-" + span + ":" + span + "<*]\n";
    }
    std::string plot = "plot ";
    for (std::size_t i = 0; i < f.curves.size(); ++i) {
      const PlotCurve& c = f.curves[i];
      plot += (i == 0 ? GnuplotQuote(data_path) : std::string("''")) + " skip 1 using (" +
              f.x_expression + "):(" + c.expression + ") axes " + (c.right_axis ? "x1y2" : "x1y1") +
              " with lines linewidth 1.5 title " + GnuplotText(c.title) +
              (i + 1 < f.curves.size() ? ", \\\n     " : "\n");
    }
    s += PngOutput(out_dir + "/" + f.name + ".png") + plot;
    s += SvgOutput(out_dir + "/" + f.name + ".svg") + "replot\nunset output\n";
  }
  return s;
}

std::vector<std::string> TracePlotFiles(const std::vector<PlotFigure>& figures,
                                        const std::string& out_dir) {
  std::vector<std::string> files;
  for (const PlotFigure& f : figures) {
    files.push_back(out_dir + "/" + f.name + ".png");
    files.push_back(out_dir + "/" + f.name + ".svg");
  }
  return files;
}

}  // namespace roadrig::report
