#include "report/paper_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "monitor/core/csv_format.h"
#include "report/gnuplot_text.h"
#include "sim/run.h"

namespace roadrig::report {

namespace {

// Tables and verdicts show this many significant digits; a pair that would print alike gets
// more, so that a verdict never reads "rises from 1.0600 to 1.0600".
constexpr int kShownDigits = 5;

std::string Significant(double v, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%#.*g", digits, v);
  return text;
}

std::string Shown(double v) { return Significant(v, kShownDigits); }

std::pair<std::string, std::string> ShownPair(double a, double b) {
  for (int digits = kShownDigits; digits < 17; ++digits) {
    std::string sa = Significant(a, digits);
    std::string sb = Significant(b, digits);
    if (sa != sb) return {sa, sb};
  }
  return {Significant(a, 17), Significant(b, 17)};
}

// A factor value as a sweep file writes it: 10, 0.75, 8000.
std::string FactorText(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

std::string Join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

// ---- what the report knows about metrics, sweeps and figures ----

struct MetricInfo {
  const char* name;      // MetricRows name
  const char* quantity;  // in words
  const char* unit;
};

constexpr MetricInfo kMetrics[] = {
    {"max_roll_deg", "max roll", "deg"},
    {"max_pitch_deg", "max pitch", "deg"},
    {"yaw_end_deg", "yaw psi(T_end)", "deg"},
    {"max_abs_yaw_deg", "max |psi|", "deg"},
    {"max_ay_m_per_s2", "max lateral acceleration |a_y|", "m/s^2"},
    {"max_az_m_per_s2", "max vertical acceleration |a_z|", "m/s^2"},
    {"max_v_m_per_s", "max lateral speed |v|", "m/s"},
    {"max_abs_y_m", "vehicle deviation max |Y|", "m"},
};

const MetricInfo& Metric(const std::string& name) {
  for (const MetricInfo& m : kMetrics) {
    if (name == m.name) return m;
  }
  throw std::logic_error("report: unknown metric " + name);
}

enum class Axis { kStiffness, kDamping, kArb };

struct SweepInfo {
  const char* sweep;
  Axis axis;
  const char* key;   // the setting that is the factor
  double divide_by;  // to the axis unit (0: the damping scale, by the baseline)
  const char* factor;
  const char* factor_unit;
  const char* label;
};

constexpr SweepInfo kSweeps[] = {
    {"k_both", Axis::kStiffness, "vehicle.kf_n_per_m", 1000.0, "k", " kN/m", "k_both: kf = kr"},
    {"kf_only", Axis::kStiffness, "vehicle.kf_n_per_m", 1000.0, "kf", " kN/m",
     "kf_only: kf (kr at baseline)"},
    {"kr_only", Axis::kStiffness, "vehicle.kr_n_per_m", 1000.0, "kr", " kN/m",
     "kr_only: kr (kf at baseline)"},
    {"c_both", Axis::kDamping, "vehicle.cf_n_s_per_m", 0.0, "c", "x",
     "c_both: cf and cr scaled together"},
    {"ktf", Axis::kArb, "vehicle.ktf_n_m_per_rad", 1.0, "ktf", " N m/rad",
     "ktf: front anti-roll bar"},
};

const SweepInfo& Sweep(const std::string& name) {
  for (const SweepInfo& s : kSweeps) {
    if (name == s.sweep) return s;
  }
  throw std::logic_error("report: unknown sweep " + name);
}

struct FigureSpec {
  std::string id;
  std::string caption;
  std::string scenario;
  Axis axis;
  std::vector<std::pair<std::string, std::string>> series;  // (sweep, metric)
  std::string y_label;                                      // empty: the metric's
};

std::vector<std::string> StiffnessSweeps() { return {"k_both", "kf_only", "kr_only"}; }

std::vector<std::pair<std::string, std::string>> OnSweeps(const std::vector<std::string>& sweeps,
                                                          const std::string& metric) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& s : sweeps) out.emplace_back(s, metric);
  return out;
}

// The paper's figures: Figs 5-12 for the step steer and the lane change, Figs 14-15 for the pit
// against the anti-roll bar, and the pit against the springs and dampers for the bump claims of
// the abstract and conclusion 3. Yaw is psi(T_end) for the step and max |psi| for the lane
// change (docs/model.md 11.7).
std::vector<FigureSpec> FigureSpecs() {
  std::vector<FigureSpec> f;
  const std::pair<const char*, const char*> manoeuvres[] = {{"step", "step steer"},
                                                            {"lc", "lane change"}};
  for (const auto& [s, name] : manoeuvres) {
    const std::string id = std::string("_") + s;
    const std::string n = std::string(", ") + name + ": ";
    const std::string yaw = std::string(s) == "step" ? "yaw_end_deg" : "max_abs_yaw_deg";
    const std::vector<std::string> damping = {"c_both"};
    f.push_back({"fig05" + id, "Fig 5" + n + "max roll against spring stiffness", s,
                 Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_roll_deg"), ""});
    f.push_back({"fig06" + id, "Fig 6" + n + Metric(yaw).quantity + " against spring stiffness", s,
                 Axis::kStiffness, OnSweeps(StiffnessSweeps(), yaw), ""});
    f.push_back({"fig07" + id, "Fig 7" + n + "max pitch against spring stiffness", s,
                 Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_pitch_deg"), ""});
    f.push_back({"fig08" + id, "Fig 8" + n + "max roll against damping", s, Axis::kDamping,
                 OnSweeps(damping, "max_roll_deg"), ""});
    f.push_back({"fig09" + id, "Fig 9" + n + Metric(yaw).quantity + " against damping", s,
                 Axis::kDamping, OnSweeps(damping, yaw), ""});
    f.push_back({"fig10" + id, "Fig 10" + n + "max pitch against damping", s, Axis::kDamping,
                 OnSweeps(damping, "max_pitch_deg"), ""});
    f.push_back({"fig11a" + id, "Fig 11" + n + "max lateral acceleration against spring stiffness",
                 s, Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_ay_m_per_s2"), ""});
    f.push_back({"fig11b" + id, "Fig 11" + n + "max vertical acceleration against spring stiffness",
                 s, Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_az_m_per_s2"), ""});
    f.push_back({"fig12" + id, "Fig 12" + n + "max lateral speed against spring stiffness", s,
                 Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_v_m_per_s"), ""});
  }
  const std::vector<std::string> arb = {"ktf"};
  f.push_back({"fig14a_pit", "Fig 14, pit: max roll against anti-roll bar stiffness", "pit",
               Axis::kArb, OnSweeps(arb, "max_roll_deg"), ""});
  f.push_back({"fig14b_pit",
               "Fig 14, pit: yaw against anti-roll bar stiffness",
               "pit",
               Axis::kArb,
               {{"ktf", "max_abs_yaw_deg"}, {"ktf", "yaw_end_deg"}},
               "yaw [deg]"});
  f.push_back({"fig14c_pit", "Fig 14, pit: vehicle deviation against anti-roll bar stiffness",
               "pit", Axis::kArb, OnSweeps(arb, "max_abs_y_m"), ""});
  f.push_back({"fig15a_pit",
               "Fig 15, pit: max lateral acceleration against anti-roll bar stiffness", "pit",
               Axis::kArb, OnSweeps(arb, "max_ay_m_per_s2"), ""});
  f.push_back({"fig15b_pit",
               "Fig 15, pit: max vertical acceleration against anti-roll bar stiffness", "pit",
               Axis::kArb, OnSweeps(arb, "max_az_m_per_s2"), ""});
  f.push_back({"bump_roll_k_pit",
               "Bump (abstract, concl. 3), pit: max roll against spring stiffness", "pit",
               Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_roll_deg"), ""});
  f.push_back({"bump_roll_c_pit", "Bump (abstract, concl. 3), pit: max roll against damping", "pit",
               Axis::kDamping, OnSweeps({"c_both"}, "max_roll_deg"), ""});
  f.push_back({"bump_pitch_k_pit", "Bump (concl. 3), pit: max pitch against spring stiffness",
               "pit", Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_pitch_deg"), ""});
  f.push_back({"bump_az_k_pit", "Bump, pit: max vertical acceleration against spring stiffness",
               "pit", Axis::kStiffness, OnSweeps(StiffnessSweeps(), "max_az_m_per_s2"), ""});
  return f;
}

// ---- values ----

double SettingValue(const sim::CaseResult& r, const std::string& key) {
  for (const std::string& s : r.c.settings) {
    if (s.rfind(key + "=", 0) != 0) continue;
    const std::string text = s.substr(key.size() + 1);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
      throw ReportError("case " + r.c.id + ": " + key + " = '" + text + "' is not a number");
    }
    return v;
  }
  throw ReportError("case " + r.c.id + " of sweep " + r.c.sweep + " sets no " + key);
}

// The factor of a case in its figure's axis unit.
double FactorOf(const sim::CaseResult& r, const SweepInfo& sweep,
                const std::map<std::string, DampingBaseline>& baselines) {
  if (sweep.axis == Axis::kDamping) {
    const auto b = baselines.find(r.c.scenario);
    if (b == baselines.end() || b->second.cf_n_s_per_m <= 0.0 || b->second.cr_n_s_per_m <= 0.0) {
      throw ReportError("no damping baseline for scenario " + r.c.scenario);
    }
    const double sf = SettingValue(r, "vehicle.cf_n_s_per_m") / b->second.cf_n_s_per_m;
    const double sr = SettingValue(r, "vehicle.cr_n_s_per_m") / b->second.cr_n_s_per_m;
    // The axis is one scale for both dampers; a case that scales them differently is not on it.
    if (std::fabs(sf - sr) > 1e-12 * std::fabs(sf)) {
      throw ReportError("case " + r.c.id + " scales cf by " + FactorText(sf) + " but cr by " +
                        FactorText(sr));
    }
    return sf;
  }
  if (std::string(sweep.sweep) == "k_both") {
    const double kf = SettingValue(r, "vehicle.kf_n_per_m");
    if (kf != SettingValue(r, "vehicle.kr_n_per_m")) {
      throw ReportError("case " + r.c.id + " of k_both has kf != kr");
    }
  }
  return SettingValue(r, sweep.key) / sweep.divide_by;
}

double MetricValue(const plant::Metrics& m, const std::string& name) {
  for (const auto& [row, value] : sim::MetricRows(m)) {
    if (row == name) return value;
  }
  throw std::logic_error("report: no metric " + name);
}

std::string AxisLabel(Axis axis, const DampingBaseline* baseline) {
  switch (axis) {
    case Axis::kStiffness:
      return "spring stiffness [kN/m] (k_both: kf = kr; kf_only: kf; kr_only: kr)";
    case Axis::kDamping:
      return "damping scale s: (cf, cr) = s (" + FactorText(baseline->cf_n_s_per_m) + ", " +
             FactorText(baseline->cr_n_s_per_m) + ") N s/m";
    case Axis::kArb:
      return "front anti-roll bar stiffness ktf [N m/rad]";
  }
  return {};
}

const char* AxisColumn(Axis axis) {
  switch (axis) {
    case Axis::kStiffness:
      return "k_kN_per_m";
    case Axis::kDamping:
      return "damping_scale";
    case Axis::kArb:
      return "ktf_N_m_per_rad";
  }
  return "";
}

std::string SeriesId(const SeriesKey& k) { return k.sweep + ":" + k.metric; }

// The rows of a figure's table: every x any series has, ascending, and each series' value there.
struct TableRow {
  double x;
  std::vector<double> y;  // NaN: the series has no value at this x
};

std::vector<TableRow> Rows(const Figure& f) {
  std::vector<double> xs;
  for (const Series& s : f.series) xs.insert(xs.end(), s.x.begin(), s.x.end());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<TableRow> rows;
  for (const double x : xs) {
    TableRow row{x, {}};
    for (const Series& s : f.series) {
      const auto it = std::find(s.x.begin(), s.x.end(), x);
      row.y.push_back(it == s.x.end() ? std::numeric_limits<double>::quiet_NaN()
                                      : s.y[static_cast<std::size_t>(it - s.x.begin())]);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string Escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* TrendWord(Trend t) { return t == Trend::kRises ? "rises" : "falls"; }
const char* TestWord(TrendTest t) { return t == TrendTest::kMonotonic ? "monotonic" : "endpoints"; }

std::string SummaryVerdict(const ClaimVerdict& v) {
  std::string s = v.verdict.holds ? "holds" : "does not hold";
  if (v.claim.test == TrendTest::kEndpoints) {
    s += v.verdict.endpoints_agree ? " (endpoints agree)" : " (endpoints do not agree)";
  }
  return s;
}

}  // namespace

TrendVerdict JudgeTrend(const std::vector<double>& x, const std::vector<double>& y, Trend trend,
                        const TrendWords& words) {
  TrendVerdict v;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) {
    v.text = "does not hold: fewer than two values";
    v.endpoints_text = "endpoints do not agree: fewer than two values";
    return v;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  const bool rises = trend == Trend::kRises;
  // +1: the step goes the claimed way by more than the margin; -1: the other way; 0: tied.
  auto step = [&](double a, double b) {
    const double d = (rises ? 1.0 : -1.0) * (b - a);
    const double margin = kTrendRelativeMargin * std::max(std::fabs(a), std::fabs(b));
    return d > margin ? 1 : d < -margin ? -1 : 0;
  };
  auto at = [&](std::size_t i) {
    return words.factor + " = " + FactorText(x[i]) + words.factor_unit;
  };
  auto between = [&](std::size_t i, std::size_t j) {
    return "between " + words.factor + " = " + FactorText(x[i]) + words.factor_unit + " and " +
           FactorText(x[j]) + words.factor_unit;
  };
  std::vector<std::string> breaks;
  std::size_t against = 0;  // steps beyond the margin the other way
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const std::size_t i = order[k], j = order[k + 1];
    const double a = y[i], b = y[j];
    if (!std::isfinite(a) || !std::isfinite(b)) {
      breaks.push_back(words.quantity + " is not a finite number " + between(i, j));
      continue;
    }
    const int s = step(a, b);
    if (s == 1) continue;
    against += s == -1 ? 1 : 0;
    const auto [sa, sb] = ShownPair(a, b);
    if (s == -1) {
      breaks.push_back(words.quantity + " " + TrendWord(rises ? Trend::kFalls : Trend::kRises) +
                       " from " + sa + " to " + sb + " " + words.unit + " " + between(i, j));
    } else {
      breaks.push_back(words.quantity + " is tied within 1e-6 relative " + between(i, j) + " (" +
                       sa + " and " + sb + " " + words.unit + ")");
    }
  }
  const std::size_t first = order.front(), last = order.back();
  const std::string whole_way = " at every step, from " + Shown(y[first]) + " " + words.unit +
                                " at " + at(first) + " to " + Shown(y[last]) + " " + words.unit +
                                " at " + at(last);
  v.holds = breaks.empty();
  if (v.holds) {
    v.text = "holds: " + words.quantity + " " + TrendWord(trend) + whole_way;
  } else if (against == n - 1) {
    // Every step goes the other way: one sentence says it better than n - 1.
    v.text = "does not hold: " + words.quantity + " " +
             TrendWord(rises ? Trend::kFalls : Trend::kRises) + " instead" + whole_way;
  } else {
    v.text = "does not hold: " + Join(breaks, "; ");
  }
  const int ends = std::isfinite(y[first]) && std::isfinite(y[last]) ? step(y[first], y[last]) : 0;
  v.endpoints_agree = ends == 1;
  const auto [sf, sl] = ShownPair(y[first], y[last]);
  const std::string last_value =
      words.quantity + " at " + at(last) + " (" + sl + " " + words.unit + ")";
  const std::string first_value = at(first) + " (" + sf + " " + words.unit + ")";
  if (v.endpoints_agree) {
    v.endpoints_text = "endpoints agree: " + last_value + " is " + (rises ? "larger" : "smaller") +
                       " than at " + first_value;
  } else {
    v.endpoints_text = "endpoints do not agree: " + last_value + " is " +
                       (ends == 0 ? "tied within 1e-6 relative with the value"
                                  : (rises ? "smaller than the value" : "larger than the value")) +
                       " at " + first_value;
  }
  return v;
}

std::vector<SeriesKey> DrawnSeries() {
  std::vector<SeriesKey> out;
  for (const FigureSpec& spec : FigureSpecs()) {
    for (const auto& [sweep, metric] : spec.series) out.push_back({spec.scenario, sweep, metric});
  }
  return out;
}

PaperReport BuildPaperReport(const std::vector<sim::CaseResult>& results,
                             const std::map<std::string, DampingBaseline>& baselines,
                             const std::vector<Claim>& claims) {
  std::map<std::pair<std::string, std::string>, std::vector<const sim::CaseResult*>> cases;
  for (const sim::CaseResult& r : results) {
    if (!r.ok) throw ReportError("case " + r.c.id + " failed: " + r.error);
    cases[{r.c.scenario, r.c.sweep}].push_back(&r);
  }
  PaperReport report;
  report.claims = claims;
  for (const FigureSpec& spec : FigureSpecs()) {
    Figure f;
    f.id = spec.id;
    f.caption = spec.caption;
    const auto baseline = baselines.find(spec.scenario);
    if (spec.axis == Axis::kDamping && baseline == baselines.end()) {
      throw ReportError("no damping baseline for scenario " + spec.scenario);
    }
    f.x_label = AxisLabel(spec.axis, baseline == baselines.end() ? nullptr : &baseline->second);
    f.x_column = AxisColumn(spec.axis);
    const bool one_metric = std::all_of(spec.series.begin(), spec.series.end(), [&](const auto& s) {
      return s.second == spec.series.front().second;
    });
    const MetricInfo& first = Metric(spec.series.front().second);
    f.y_label = !spec.y_label.empty() ? spec.y_label
                                      : std::string(first.quantity) + " [" + first.unit + "]";
    for (const auto& [sweep_name, metric] : spec.series) {
      const SweepInfo& sweep = Sweep(sweep_name);
      const auto found = cases.find({spec.scenario, sweep_name});
      if (found == cases.end()) {
        throw ReportError("the results have no sweep '" + sweep_name + "' on scenario '" +
                          spec.scenario + "' (figure " + spec.id + ")");
      }
      Series s;
      s.key = {spec.scenario, sweep_name, metric};
      s.label = one_metric ? sweep.label : Metric(metric).quantity;
      std::vector<std::pair<double, const sim::CaseResult*>> points;
      for (const sim::CaseResult* r : found->second)
        points.emplace_back(FactorOf(*r, sweep, baselines), r);
      std::stable_sort(points.begin(), points.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [x, r] : points) {
        s.x.push_back(x);
        s.y.push_back(MetricValue(r->metrics, metric));
        s.cases.push_back(r->c.id);
      }
      f.series.push_back(std::move(s));
    }
    report.figures.push_back(std::move(f));
  }
  for (const Claim& claim : report.claims) {
    for (const SeriesKey& key : claim.series) {
      const Figure* figure = nullptr;
      const Series* series = nullptr;
      for (const Figure& f : report.figures) {
        for (const Series& s : f.series) {
          if (s.key == key) {
            figure = &f;
            series = &s;
          }
        }
      }
      if (series == nullptr) {
        throw std::logic_error("report: claim " + claim.id + " has no figure for " + key.scenario +
                               " " + SeriesId(key));
      }
      const MetricInfo& m = Metric(key.metric);
      const SweepInfo& sw = Sweep(key.sweep);
      const TrendWords words{m.quantity, m.unit, sw.factor, sw.factor_unit};
      report.verdicts.push_back(
          {claim, key, figure->id, JudgeTrend(series->x, series->y, claim.trend, words)});
    }
  }
  return report;
}

std::string FigureCsv(const Figure& figure) {
  std::string out = figure.x_column;
  // Appended piece by piece: "," + a temporary trips a false -Wrestrict of GCC 12 at -O3.
  for (const Series& s : figure.series) out.append(",").append(SeriesId(s.key));
  out += "\n";
  for (const TableRow& row : Rows(figure)) {
    out += monitor::FormatDouble(row.x);
    for (const double y : row.y) {
      out.append(",").append(std::isnan(y) ? std::string("NaN") : monitor::FormatDouble(y));
    }
    out += "\n";
  }
  return out;
}

std::string ReportGnuplotScript(const PaperReport& report, const std::string& out_dir) {
  std::string s = "# Written by roadrig report paper: every figure from its CSV.\n";
  for (const Figure& f : report.figures) {
    s += "\nreset\nset datafile separator ','\nset grid\nset key outside right top\n";
    // A little room around the data, so that the end points do not sit on the border.
    s += "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n";
    s += "set title " + GnuplotText(f.caption) + "\n";
    s += "set xlabel " + GnuplotText(f.x_label) + "\n";
    s += "set ylabel " + GnuplotText(f.y_label) + "\n";
    s += PngOutput(out_dir + "/" + f.id + ".png");
    s += "plot ";
    for (std::size_t i = 0; i < f.series.size(); ++i) {
      s += (i == 0 ? GnuplotQuote(out_dir + "/" + f.id + ".csv") : std::string("''")) +
           " skip 1 using 1:" + std::to_string(i + 2) +
           " with linespoints linewidth 1.5 pointtype 7 title " + GnuplotText(f.series[i].label) +
           (i + 1 < f.series.size() ? ", \\\n     " : "\n");
    }
    s += "unset output\n";
  }
  return s;
}

std::vector<std::string> ReportImages(const PaperReport& report, const std::string& out_dir) {
  std::vector<std::string> files;
  for (const Figure& f : report.figures) files.push_back(out_dir + "/" + f.id + ".png");
  return files;
}

std::string ReportHtml(const PaperReport& report, const ReportContext& context) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>roadrig: the paper's figures from the sweeps of docs/model.md "
       "12.2</title>\n<style>\n"
    << "body { font-family: sans-serif; max-width: 1060px; margin: 2em auto; color: #222; }\n"
    << "table { border-collapse: collapse; margin: 0.6em 0; }\n"
    << "th, td { border: 1px solid #bbb; padding: 2px 8px; text-align: right; }\n"
    << "th { background: #eee; } td.text, th.text { text-align: left; }\n"
    << ".holds { color: #0a6b0a; } .fails { color: #a30000; }\n"
    << "img { border: 1px solid #ddd; max-width: 100%; height: auto; }\n"
    << "section { margin-top: 2.5em; }\n</style>\n</head>\n<body>\n";
  h << "<h1>The paper's figures from the sweeps of docs/model.md 12.2</h1>\n";
  h << "<p>Sweep file <code>" << Escape(context.sweep_file) << "</code>: " << context.cases
    << " cases, inputs <code>" << Escape(context.inputs) << "</code>, code version <code>"
    << Escape(context.code_version) << "</code>. Every value is a section-9 metric over every "
    << "integration step of one case; the figures and verdicts below are computed from these "
    << "values alone.</p>\n";
  h << "<p>How a claim is judged (docs/model.md 11.7): it <b>holds</b> when every successive "
    << "difference, in ascending order of the swept factor, has the claimed sign and is larger "
    << "than 1e-6 of the larger magnitude of its two values; otherwise it <b>does not hold</b>, "
    << "and the verdict names every step that rises, falls or ties against the claim. For the "
    << "claims that 11.7 tests by their endpoints, the verdict also says whether the last value "
    << "against the first goes the claimed way. Tables show 5 significant digits (more where "
    << "two values of a verdict would print alike); each cell's full value (%.17g) is in its "
    << "tooltip and in the figure's CSV.</p>\n";

  std::size_t holding = 0, endpoint_claims = 0, endpoints_agree = 0;
  for (const ClaimVerdict& v : report.verdicts) {
    holding += v.verdict.holds ? 1 : 0;
    if (v.claim.test == TrendTest::kEndpoints) {
      ++endpoint_claims;
      endpoints_agree += v.verdict.endpoints_agree ? 1 : 0;
    }
  }
  h << "<h2>Claims of docs/model.md 11.7</h2>\n<p class=\"tally\">" << holding << " of "
    << report.verdicts.size() << " series hold the paper's claimed trend at every step; of the "
    << endpoint_claims << " series judged by their endpoints, " << endpoints_agree
    << " agree there.</p>\n";
  h << "<table class=\"claims\">\n<tr><th>claim</th><th class=\"text\">the paper says</th>"
    << "<th class=\"text\">11.7 scope</th><th class=\"text\">series</th><th>test</th>"
    << "<th class=\"text\">verdict</th></tr>\n";
  for (const ClaimVerdict& v : report.verdicts) {
    h << "<tr><td>" << v.claim.id << "</td><td class=\"text\">" << Escape(v.claim.statement)
      << "</td><td class=\"text\">" << Escape(v.claim.scope)
      << "</td><td class=\"text\"><a href=\"#" << v.figure_id << "\">" << v.key.scenario << ", "
      << v.key.sweep << ", " << Escape(Metric(v.key.metric).quantity) << "</a></td><td>"
      << TestWord(v.claim.test) << "</td><td class=\"text " << (v.verdict.holds ? "holds" : "fails")
      << "\">" << SummaryVerdict(v) << "</td></tr>\n";
  }
  h << "</table>\n";

  for (const Figure& f : report.figures) {
    h << "\n<section class=\"figure\" id=\"" << f.id << "\">\n<h2>" << Escape(f.caption)
      << "</h2>\n";
    h << "<img src=\"" << f.id << ".png\" width=\"" << kFigureWidthPx << "\" height=\""
      << kFigureHeightPx << "\" alt=\"" << Escape(f.caption) << "\">\n";
    h << "<table class=\"values\" data-figure=\"" << f.id << "\">\n<tr><th data-role=\"x\">"
      << Escape(f.x_label) << "</th>";
    for (const Series& s : f.series) {
      h << "<th data-series=\"" << SeriesId(s.key) << "\">" << Escape(s.label) << "</th>";
    }
    h << "</tr>\n";
    for (const TableRow& row : Rows(f)) {
      h << "<tr><td data-v=\"" << monitor::FormatDouble(row.x) << "\">" << FactorText(row.x)
        << "</td>";
      for (const double y : row.y) {
        if (std::isnan(y)) {
          h << "<td data-v=\"\">-</td>";
        } else {
          const std::string full = monitor::FormatDouble(y);
          h << "<td data-v=\"" << full << "\" title=\"" << full << "\">" << Shown(y) << "</td>";
        }
      }
      h << "</tr>\n";
    }
    h << "</table>\n<p class=\"full\">y: " << Escape(f.y_label) << ". Full values: <a href=\""
      << f.id << ".csv\">" << f.id << ".csv</a>. Cases:";
    for (const Series& s : f.series) {
      h << " " << Escape(s.label) << ": " << Escape(Join(s.cases, ", ")) << ".";
    }
    h << "</p>\n";
    for (const ClaimVerdict& v : report.verdicts) {
      if (v.figure_id != f.id) continue;
      h << "<p class=\"verdict\" data-claim=\"" << v.claim.id << "\" data-series=\""
        << SeriesId(v.key) << "\" data-trend=\"" << TrendWord(v.claim.trend) << "\" data-test=\""
        << TestWord(v.claim.test) << "\" data-holds=\"" << (v.verdict.holds ? "yes" : "no")
        << "\" data-endpoints=\"" << (v.verdict.endpoints_agree ? "yes" : "no") << "\"><b>"
        << v.claim.id << "</b> &ldquo;" << Escape(v.claim.statement) << "&rdquo;, " << v.key.sweep
        << ": <span class=\"outcome " << (v.verdict.holds ? "holds" : "fails") << "\">"
        << Escape(v.verdict.text) << "</span>";
      if (v.claim.test == TrendTest::kEndpoints) {
        h << "; <span class=\"endpoints " << (v.verdict.endpoints_agree ? "holds" : "fails")
          << "\">" << Escape(v.verdict.endpoints_text) << "</span>";
      }
      h << "</p>\n";
    }
    h << "</section>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace roadrig::report
