#pragma once
// The paper report (`roadrig report paper`): the sweeps of docs/model.md 12.2 drawn as the paper's
// figures (Figs 5-12 and 14-15, and the bump claims of its abstract and conclusion 3), each with
// its table of values and a verdict on every claim of docs/model.md 11.7 that the figure carries,
// computed from the sweep's own values. The claims (which metric, which sweep, which direction:
// report/paper_claims.yaml) are the specification; whether they hold is only ever read off the
// data.
//
// Pure: data and text from CaseResults. Running the sweep and gnuplot and writing the files is
// the CLI's business (cli/report_command.cc).

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/sweep.h"

namespace roadrig::report {

/// The direction a claim says a metric takes as the swept factor grows.
enum class Trend { kRises, kFalls };

/// How docs/model.md 11.7 tests a claim: every successive difference, or only the last value
/// against the first ("endpoints"). The monotonic verdict is given for every claim; the endpoint
/// verdict is reported besides for the claims 11.7 tests by their endpoints.
enum class TrendTest { kMonotonic, kEndpoints };

/// docs/model.md 11.7's margin: a difference counts only when it exceeds this fraction of the
/// larger magnitude of the two values, so that values tied at rounding level are not a trend.
inline constexpr double kTrendRelativeMargin = 1e-6;

/// The words a verdict is written with: "max roll rises from 0.87101 to 0.88103 deg between
/// c = 1x and 1.5x".
struct TrendWords {
  std::string quantity;     ///< "max roll"
  std::string unit;         ///< "deg"
  std::string factor;       ///< "c"
  std::string factor_unit;  ///< "x", or " kN/m" (with its space)
};

/// The verdict on one series.
struct TrendVerdict {
  bool holds = false;            ///< every successive difference in the claimed direction
  bool endpoints_agree = false;  ///< the last value against the first in the claimed direction
  std::string text;              ///< "holds: ..." or "does not hold: ..." with every failing step
  std::string endpoints_text;    ///< "endpoints agree: ..." or "endpoints do not agree: ..."
};

/// Judges the claim that y rises (or falls) with x, in the test form of docs/model.md 11.7. The
/// points are taken in ascending x. Fewer than two points do not hold.
TrendVerdict JudgeTrend(const std::vector<double>& x, const std::vector<double>& y, Trend trend,
                        const TrendWords& words);

/// A series: one metric of one scenario against the factor of one sweep.
struct SeriesKey {
  std::string scenario;  ///< scenario name: step, lc, pit
  std::string sweep;     ///< k_both, kf_only, kr_only, c_both, ktf
  std::string metric;    ///< a MetricRows name: max_roll_deg, yaw_end_deg, ...
  bool operator==(const SeriesKey&) const = default;
};

/// A series with its values.
struct Series {
  SeriesKey key;
  std::string label;               ///< legend and table heading
  std::vector<double> x;           ///< the factor, in the figure's axis units, ascending
  std::vector<double> y;           ///< the metric, in its unit
  std::vector<std::string> cases;  ///< the case id of each point
};

/// A figure: one scenario, one factor axis, one or more series.
struct Figure {
  std::string id;        ///< file stem: fig05_step
  std::string caption;   ///< "Fig 5, step steer: max roll against spring stiffness"
  std::string x_label;   ///< with its unit
  std::string y_label;   ///< with its unit
  std::string x_column;  ///< name of the x column of the figure's CSV
  std::vector<Series> series;
};

/// A claim of docs/model.md 11.7: the paper's statement and the series it is judged on. The paper's
/// claims are data: report/paper_claims.yaml, read by LoadPaperClaims (report/paper_claims.h).
struct Claim {
  std::string id;         ///< c01 ...
  std::string statement;  ///< the paper's claim, as 11.7 words it
  std::string scope;      ///< 11.7's scenario / sweep column
  Trend trend = Trend::kRises;
  TrendTest test = TrendTest::kMonotonic;
  std::vector<SeriesKey> series;
};

/// Every series the report's figures draw, in figure order: the series a claim can be judged on.
std::vector<SeriesKey> DrawnSeries();

/// One claim judged on one series.
struct ClaimVerdict {
  Claim claim;
  SeriesKey key;
  std::string figure_id;  ///< the figure that draws the series
  TrendVerdict verdict;
};

/// The damping of a scenario's baseline vehicle: c_both is drawn as the scale s of
/// (cf, cr) = s (cf0, cr0).
struct DampingBaseline {
  double cf_n_s_per_m = 0.0;
  double cr_n_s_per_m = 0.0;
};

/// Results of a sweep that the paper's figures cannot be made from (BuildPaperReport): `what()`
/// names the case, series or scenario. The command maps it to exit code 2 (bad input: an edited
/// sweep file).
class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The figures and verdicts of the report.
struct PaperReport {
  std::vector<Claim> claims;
  std::vector<Figure> figures;
  std::vector<ClaimVerdict> verdicts;  ///< claim order, then series order
};

/// Builds the report from the results of the paper sweep (scenarios/sweeps/paper.yaml), the
/// damping baseline of each scenario (by name) and the claims to judge (LoadPaperClaims), each on
/// every series it names, in its order. Throws ReportError naming what is wrong: a
/// failed case, a series the figures need and the results lack, a k_both case with kf != kr, a
/// c_both case that does not scale cf and cr alike; std::logic_error (a defect of the code, never
/// bad input) for a claim on a series no figure draws (LoadPaperClaims refuses those).
PaperReport BuildPaperReport(const std::vector<sim::CaseResult>& results,
                             const std::map<std::string, DampingBaseline>& baselines,
                             const std::vector<Claim>& claims);

/// The values of a figure as CSV: the x column, then one column per series (named
/// SWEEP:METRIC), %.17g; NaN where a series has no value at that x.
std::string FigureCsv(const Figure& figure);

/// A gnuplot script that draws every figure from out_dir/ID.csv into out_dir/ID.png.
std::string ReportGnuplotScript(const PaperReport& report, const std::string& out_dir);

/// The PNG files the script writes.
std::vector<std::string> ReportImages(const PaperReport& report, const std::string& out_dir);

/// What the HTML says about how the values were made.
struct ReportContext {
  std::string sweep_file;
  std::string inputs;  ///< the input mode of the cases (sampled, analytic)
  std::string code_version;
  std::size_t cases = 0;
};

/// report.html: a summary of every verdict, then every figure (its PNG, its table with values
/// shown to 5 significant digits and the full %.17g in each cell's data-v and title, a link to
/// its CSV) and the verdicts of the claims it carries. Deterministic: the same results give the
/// same bytes.
std::string ReportHtml(const PaperReport& report, const ReportContext& context);

}  // namespace roadrig::report
