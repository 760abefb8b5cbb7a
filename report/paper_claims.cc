#include "report/paper_claims.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <utility>

#include "config/config_error.h"
#include "config/yaml_file.h"

namespace roadrig::report {

namespace {

using config::ConfigError;

std::string JoinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// One mapping of the file: every key read through it, the rest refused by Finish(). `entry`
// names the mapping in errors ("claims[2]"); `claim` is the id of the claim it belongs to, once
// known, added to every reason.
class Mapping {
 public:
  Mapping(const YAML::Node& node, std::string file, std::string entry)
      : node_(node), file_(std::move(file)), entry_(std::move(entry)) {
    if (!node_.IsMap()) Fail("", "expected a mapping");
  }

  void set_claim(const std::string& id) { claim_ = id; }

  /// The text value of `key`, required and not empty.
  std::string Text(const std::string& key) {
    const YAML::Node v = Get(key);
    if (!v.IsScalar() || v.Scalar().empty()) Fail(key, "expected a text value");
    return v.Scalar();
  }

  /// The text value of `key`, one of `allowed`.
  std::string Word(const std::string& key, const std::vector<std::string>& allowed) {
    const std::string v = Text(key);
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      Fail(key, "'" + v + "' is not one of: " + JoinWords(allowed));
    }
    return v;
  }

  /// The list under `key`, required and not empty.
  YAML::Node List(const std::string& key) {
    const YAML::Node v = Get(key);
    if (!v.IsSequence() || v.size() == 0) Fail(key, "expected a non-empty list");
    return v;
  }

  /// Refuses every key not read.
  void Finish() const {
    for (const auto& e : node_) {
      const std::string key = e.first.Scalar();
      if (seen_.count(key) == 0) Fail(key, "unknown key");
    }
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& reason) const {
    const std::string where = entry_.empty() ? key : key.empty() ? entry_ : entry_ + "." + key;
    throw ConfigError(file_, where, claim_.empty() ? reason : reason + " (claim " + claim_ + ")");
  }

 private:
  YAML::Node Get(const std::string& key) {
    seen_.insert(key);
    const YAML::Node v = std::as_const(node_)[key];  // const: a missing key is not added
    if (!v) Fail(key, "missing key");
    return v;
  }

  YAML::Node node_;
  std::string file_;
  std::string entry_;
  std::string claim_;
  std::set<std::string> seen_;
};

// The distinct values of one field of the drawn series, in their first order.
std::vector<std::string> Distinct(const std::vector<SeriesKey>& drawn,
                                  std::string SeriesKey::*field) {
  std::vector<std::string> out;
  for (const SeriesKey& k : drawn) {
    if (std::find(out.begin(), out.end(), k.*field) == out.end()) out.push_back(k.*field);
  }
  return out;
}

SeriesKey ReadSeries(const YAML::Node& node, const std::string& file, const std::string& entry,
                     const std::string& claim, const std::vector<SeriesKey>& drawn) {
  Mapping m(node, file, entry);
  m.set_claim(claim);
  SeriesKey key;
  key.scenario = m.Word("scenario", Distinct(drawn, &SeriesKey::scenario));
  key.sweep = m.Word("sweep", Distinct(drawn, &SeriesKey::sweep));
  key.metric = m.Word("metric", Distinct(drawn, &SeriesKey::metric));
  m.Finish();
  if (std::find(drawn.begin(), drawn.end(), key) == drawn.end()) {
    m.Fail("", "no figure draws " + key.metric + " of " + key.scenario + " against " + key.sweep);
  }
  return key;
}

}  // namespace

std::vector<Claim> LoadPaperClaims(const std::string& path) {
  const YAML::Node root = config::LoadYamlFile(path);
  Mapping top(root, path, "");
  const YAML::Node entries = top.List("claims");
  top.Finish();

  const std::vector<SeriesKey> drawn = DrawnSeries();
  std::vector<Claim> claims;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string entry = "claims[" + std::to_string(i) + "]";
    Mapping m(entries[i], path, entry);
    Claim c;
    c.id = m.Text("id");
    const bool repeated = std::any_of(claims.begin(), claims.end(),
                                      [&](const Claim& other) { return other.id == c.id; });
    if (repeated) m.Fail("id", "'" + c.id + "' is the id of an earlier claim");
    m.set_claim(c.id);
    c.statement = m.Text("statement");
    c.scope = m.Text("scope");
    // The words of docs/model.md 11.7 and of the report's data-trend and data-test attributes.
    c.trend = m.Word("trend", {"rises", "falls"}) == "rises" ? Trend::kRises : Trend::kFalls;
    c.test = m.Word("test", {"monotonic", "endpoints"}) == "monotonic" ? TrendTest::kMonotonic
                                                                       : TrendTest::kEndpoints;
    const YAML::Node series = m.List("series");
    m.Finish();
    for (std::size_t j = 0; j < series.size(); ++j) {
      const std::string where = entry + ".series[" + std::to_string(j) + "]";
      const SeriesKey key = ReadSeries(series[j], path, where, c.id, drawn);
      if (std::find(c.series.begin(), c.series.end(), key) != c.series.end()) {
        throw ConfigError(path, where, "the series is listed twice (claim " + c.id + ")");
      }
      c.series.push_back(key);
    }
    claims.push_back(std::move(c));
  }
  return claims;
}

}  // namespace roadrig::report
