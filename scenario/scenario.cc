#include "scenario/scenario.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "config/config_error.h"
#include "config/text_file.h"
#include "config/yaml_file.h"
#include "monitor/core/csv_format.h"
#include "plant/config/vehicle_params.h"
#include "road/core/profile_road.h"
#include "road/core/random_road.h"

namespace roadrig::scenario {

namespace {

// The size of a run refused unless confirmed (docs/cli.md, "Files and their limits"): about
// 8 minutes of RK4 at 0.5 ms here, and a trace of 4 GB (a row of 46 numbers in %.17g is about
// 900 bytes).
constexpr double kMaxIntegrationSteps = 1e9;
constexpr double kTraceRowBytes = 900.0;
constexpr double kMaxTraceBytes = 4e9;

using config::ConfigError;
namespace fs = std::filesystem;

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Where an error points: the scenario file, or the --set that put the value there.
struct Context {
  std::string file;
  std::map<std::string, std::string> overridden;  // key path -> the --set text
  std::string base_dir;

  /// `line`: of the key in the file (ConfigError::line), 0 when unknown.
  [[noreturn]] void Fail(const std::string& key, const std::string& reason, int line = 0) const {
    // The --set that put this value (or a mapping above it) there.
    for (const auto& [set_key, text] : overridden) {
      if (key == set_key || key.rfind(set_key + ".", 0) == 0) {
        throw ConfigError(file + " (--set " + text + ")", key, reason, line);
      }
    }
    throw ConfigError(file, key, reason, line);
  }
};

std::string Join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string Format(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

/// Reads one mapping of the scenario: typed getters that fill in defaults, and a check that no
/// key is left unread.
class MapReader {
 public:
  MapReader(YAML::Node node, const Context& ctx, std::string path)
      : node_(std::move(node)), ctx_(ctx), path_(std::move(path)) {
    if (!node_.IsMap()) ctx_.Fail(path_, "expected a mapping");
  }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  double Number(const std::string& key) {
    seen_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) ctx_.Fail(Join(path_, key), "missing key");
    return Parse(v, key);
  }
  double NumberOr(const std::string& key, double fallback) {
    if (!Has(key)) node_[key] = Format(fallback);
    return Number(key);
  }
  double Positive(const std::string& key) {
    const double v = Number(key);
    if (!(v > 0.0)) ctx_.Fail(Join(path_, key), "must be > 0, got " + Format(v));
    return v;
  }
  double NonNegative(const std::string& key) {
    const double v = Number(key);
    if (!(v >= 0.0)) ctx_.Fail(Join(path_, key), "must be >= 0, got " + Format(v));
    return v;
  }
  std::uint64_t Unsigned(const std::string& key, std::uint64_t fallback) {
    seen_.insert(key);
    if (!Has(key)) node_[key] = fallback;
    const YAML::Node v = node_[key];
    try {
      if (v.IsScalar() && v.Scalar().find_first_not_of("0123456789") == std::string::npos) {
        return v.as<std::uint64_t>();
      }
    } catch (const YAML::Exception&) {
    }
    ctx_.Fail(Join(path_, key), "expected a whole number >= 0, got '" + Text(v) + "'");
  }
  std::string String(const std::string& key) {
    seen_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) ctx_.Fail(Join(path_, key), "missing key");
    if (!v.IsScalar()) ctx_.Fail(Join(path_, key), "expected a text value");
    return v.Scalar();
  }
  std::string StringOr(const std::string& key, const std::string& fallback) {
    if (!Has(key)) node_[key] = fallback;
    return String(key);
  }
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::optional<std::string>& fallback = std::nullopt) {
    const std::string v = fallback ? StringOr(key, *fallback) : String(key);
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      ctx_.Fail(Join(path_, key), "'" + v + "' is not one of: " + list);
    }
    return v;
  }
  bool Bool(const std::string& key, bool fallback) {
    seen_.insert(key);
    if (!Has(key)) node_[key] = fallback;
    const YAML::Node v = node_[key];
    if (v.IsScalar() && (v.Scalar() == "true" || v.Scalar() == "false")) {
      return v.Scalar() == "true";
    }
    ctx_.Fail(Join(path_, key), "expected true or false, got '" + Text(v) + "'");
  }
  /// A list of whole numbers >= 0 (empty by default).
  std::vector<int> Indices(const std::string& key) {
    seen_.insert(key);
    if (!Has(key)) node_[key] = YAML::Load("[]");
    const YAML::Node v = node_[key];
    if (!v.IsSequence()) ctx_.Fail(Join(path_, key), "expected a list of whole numbers");
    std::vector<int> out;
    for (const YAML::Node& e : v) {
      if (!e.IsScalar() || e.Scalar().empty() || e.Scalar().size() > 4 ||
          e.Scalar().find_first_not_of("0123456789") != std::string::npos) {
        ctx_.Fail(Join(path_, key), "expected whole numbers >= 0, got '" + Text(e) + "'");
      }
      out.push_back(std::stoi(e.Scalar()));
    }
    return out;
  }
  /// The mapping under `key`, created empty when missing (every key in it has a default).
  YAML::Node ChildOrEmpty(const std::string& key) {
    if (!Has(key)) node_[key] = YAML::Node(YAML::NodeType::Map);
    return Child(key);
  }
  YAML::Node Child(const std::string& key) {
    seen_.insert(key);
    const YAML::Node v = node_[key];
    if (!v) ctx_.Fail(Join(path_, key), "missing key");
    return v;
  }
  /// A file named relative to the scenario; must exist.
  std::string File(const std::string& key) {
    const std::string name = String(key);
    const fs::path p =
        fs::path(name).is_absolute() ? fs::path(name) : fs::path(ctx_.base_dir) / name;
    if (!fs::exists(p)) ctx_.Fail(Join(path_, key), "no such file: " + p.string());
    return p.lexically_normal().string();
  }
  void Ignore(const std::string& key) { seen_.insert(key); }
  const std::string& path() const { return path_; }
  void Finish() const {
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (seen_.count(key) == 0) ctx_.Fail(Join(path_, key), "unknown key");
    }
  }

 private:
  static std::string Text(const YAML::Node& v) {
    return v.IsScalar() ? v.Scalar() : "(not a value)";
  }
  double Parse(const YAML::Node& v, const std::string& key) const {
    double value = 0.0;
    bool ok = v.IsScalar();
    if (ok) {
      try {
        value = v.as<double>();
      } catch (const YAML::Exception&) {
        ok = false;
      }
    }
    if (!ok) ctx_.Fail(Join(path_, key), "expected a number, got '" + Text(v) + "'");
    if (!std::isfinite(value)) ctx_.Fail(Join(path_, key), "must be finite");
    return value;
  }

  YAML::Node node_;
  const Context& ctx_;
  std::string path_;
  std::set<std::string> seen_;
};

// Reads a CSV file with one header line whose columns are `names` (in that order); every other
// line is a row of numbers.
std::vector<std::vector<double>> ReadCsv(const std::string& file,
                                         const std::vector<std::string>& names, const Context& ctx,
                                         const std::string& key) {
  try {
    config::CheckReadableFile(file, config::kCsvFileLimit, "a CSV file");
  } catch (const ConfigError& e) {
    ctx.Fail(key, e.what());
  }
  std::ifstream in(file);
  if (!in) ctx.Fail(key, "cannot open " + file);
  std::string line;
  std::getline(in, line);
  std::string want;
  for (const auto& n : names) want += (want.empty() ? "" : ",") + n;
  line.erase(std::remove(line.begin(), line.end(), '\r'), line.end());
  line.erase(std::remove(line.begin(), line.end(), ' '), line.end());
  if (line != want) ctx.Fail(key, file + ": header must be '" + want + "', got '" + line + "'");
  std::vector<std::vector<double>> columns(names.size());
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    if (line.back() == '\r') line.pop_back();
    const std::vector<std::string> cells = monitor::SplitCsvLine(line);
    if (cells.size() != names.size()) {
      ctx.Fail(key, file + ": line " + std::to_string(number) + " has " +
                        std::to_string(cells.size()) + " columns, not " +
                        std::to_string(names.size()));
    }
    for (std::size_t c = 0; c < names.size(); ++c) {
      double v = 0.0;
      std::string why;
      if (!monitor::ParseCsvNumber(cells[c], &v, &why)) {
        ctx.Fail(key, file + ": line " + std::to_string(number) + ", column " + names[c] + ": '" +
                          cells[c] + "' is " + why);
      }
      columns[c].push_back(v);
    }
  }
  return columns;
}

// Walks to the parent of a dotted key, rebinding (never assigning) yaml-cpp nodes.
void ApplyOverride(YAML::Node root, const std::string& text, Context* ctx) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + text, "", "expected KEY=VALUE");
  }
  const std::string key = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream split(key);
  for (std::string part; std::getline(split, part, '.');) parts.push_back(part);
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    // The blocks whose every key has a default may be missing from the file.
    if (i == 0 && cur.IsMap() && !cur[parts[0]] &&
        (parts[0] == "input_policy" || parts[0] == "realtime")) {
      cur[parts[0]] = YAML::Node(YAML::NodeType::Map);
    }
    if (!cur.IsMap() || !cur[parts[i]]) {
      throw ConfigError("--set " + text, key, "the scenario has no key '" + parts[i] + "' here");
    }
    YAML::Node next = cur[parts[i]];
    cur.reset(next);
  }
  if (!cur.IsMap())
    throw ConfigError("--set " + text, key, "the parent of this key is not a mapping");
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + text, key, std::string("bad value: ") + e.what());
  }
  config::RefuseDuplicateKeys(parsed, "--set " + text, key);
  cur[parts.back()] = parsed;
  ctx->overridden[key] = text;
}

Steering ReadSteering(MapReader& r, const Scenario& s, std::optional<ClosedLoopSpec>* closed,
                      const Context& ctx) {
  const std::string type =
      r.Choice("type", {"none", "step", "sine", "double_sine", "trace", "path_follower"});
  if (type == "none") return NoSteer{};
  if (type == "step") {
    driver::StepSteer p{r.Number("delta0_deg") * kDegToRad, r.NonNegative("t0_s"),
                        r.Positive("ramp_s")};
    return p;
  }
  if (type == "sine" || type == "double_sine") {
    const driver::SineSteer sine{r.Number("amplitude_deg") * kDegToRad, r.NonNegative("t0_s"),
                                 r.Positive("period_s")};
    if (type == "sine") return sine;
    return driver::DoubleSineSteer{sine, r.NonNegative("hold_s")};
  }
  if (type == "trace") {
    const std::string file = r.File("file");
    const std::string unit = r.Choice("angle_unit", {"deg", "rad"}, std::string("deg"));
    const auto cols = ReadCsv(file, {"t_s", unit == "deg" ? "delta_deg" : "delta_rad"}, ctx,
                              Join(r.path(), "file"));
    driver::TraceSteer trace{cols[0], cols[1]};
    if (unit == "deg") {
      for (double& d : trace.delta_rad) d *= kDegToRad;
    }
    const std::string problem = driver::CheckTrace(trace);
    if (!problem.empty()) ctx.Fail(Join(r.path(), "file"), file + ": " + problem);
    return trace;
  }
  // path_follower
  ClosedLoopSpec spec;
  spec.vehicle_width_m = r.Positive("vehicle_width_m");
  spec.preview_s = r.Positive("preview_s");
  spec.bandwidth_rad_per_s = r.Positive("bandwidth_rad_per_s");
  spec.damping = r.Positive("damping");
  spec.max_delta_rad = r.Positive("max_delta_deg") * kDegToRad;
  const std::string path = r.String("path");
  if (path == "iso3888") {
    spec.track = driver::Iso3888Track(spec.vehicle_width_m);
    spec.path = spec.track->centre_path;
    spec.path_name = path;
  } else {
    const std::string file = r.File("path");
    const auto cols = ReadCsv(file, {"x_m", "y_m"}, ctx, Join(r.path(), "path"));
    spec.path = driver::Path{cols[0], cols[1]};
    const std::string problem = driver::CheckPath(spec.path);
    if (!problem.empty()) ctx.Fail(Join(r.path(), "path"), file + ": " + problem);
    spec.path_name = file;
  }
  (void)s;
  *closed = std::move(spec);
  return NoSteer{};
}

Road ReadRoad(MapReader& r, const Scenario& s, const Context& ctx) {
  const std::string type = r.Choice("type", {"smooth", "pit", "random", "profile"});
  const double wheelbase = s.vehicle.lf_m + s.vehicle.lr_m;
  if (type == "smooth") return SmoothRoad{};
  if (type == "pit") {
    road::PitRoad pit;
    const std::string side = r.Choice("side", {"right", "left", "both"});
    pit.side = side == "right"  ? road::PitSide::kRight
               : side == "left" ? road::PitSide::kLeft
                                : road::PitSide::kBoth;
    pit.entry_time_s = r.Number("entry_s");
    pit.geometry.depth_m = r.NonNegative("depth_m");
    const std::string form = r.Choice("form", {"distance", "time"}, std::string("distance"));
    pit.time_literal = form == "time";
    if (pit.time_literal) {
      pit.geometry.ramp_m = r.Positive("ramp_s");
      pit.geometry.flat_m = r.NonNegative("flat_s");
    } else {
      pit.geometry.ramp_m = r.Positive("ramp_m");
      pit.geometry.flat_m = r.NonNegative("flat_m");
    }
    pit.speed_mps = s.speed_mps;
    pit.wheelbase_m = wheelbase;
    return pit;
  }
  if (type == "random") {
    road::RandomRoadSpec spec;
    const std::string cls = r.String("class");
    if (cls.size() != 1 || !road::Iso8608Gd0(cls[0])) {
      ctx.Fail(Join(r.path(), "class"), "'" + cls + "' is not an ISO 8608 class (A to H)");
    }
    spec.road_class = cls[0];
    const std::uint64_t bands = r.Unsigned("bands", 100);
    if (bands < 1 || bands > 100000) ctx.Fail(Join(r.path(), "bands"), "must be 1 to 100000");
    spec.bands = static_cast<int>(bands);
    spec.seed = s.seed;
    return std::make_shared<const road::RandomRoad>(spec, s.speed_mps, wheelbase);
  }
  // profile
  const std::string file = r.File("file");
  const auto cols = ReadCsv(file, {"s_m", "left_m", "right_m"}, ctx, Join(r.path(), "file"));
  road::ProfileSamples samples{cols[0], cols[1], cols[2]};
  const std::string problem = road::CheckProfile(samples);
  if (!problem.empty()) ctx.Fail(Join(r.path(), "file"), file + ": " + problem);
  const double start = r.NumberOr("start_m", 0.0);
  return std::make_shared<const road::ProfileRoad>(std::move(samples), s.speed_mps, wheelbase,
                                                   start);
}

// An integer ratio of two step lengths, or the failure naming `key`.
long long Ratio(double big, double small, const Context& ctx, const std::string& key,
                const std::string& what) {
  const long long n = plant::WholeSteps(big, small);
  if (n <= 0) ctx.Fail(key, what);
  return n;
}

// A plain (unquoted) YAML scalar as a JSON value when it reads as a boolean, a whole number (all
// 64 bits kept: seeds) or a finite number; nullopt when it stays a string.
std::optional<nlohmann::json> PlainScalar(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (text == "true" || text == "false") return nlohmann::json(text == "true");
  if (!text.empty() && text.size() <= 20 &&
      text.find_first_not_of("0123456789") == std::string::npos) {
    try {
      return nlohmann::json(static_cast<std::uint64_t>(std::stoull(text)));
    } catch (const std::exception&) {  // beyond 64 bits: a floating-point number, below
    }
  }
  try {
    const double v = node.as<double>();
    if (std::isfinite(v)) return nlohmann::json(v);
  } catch (const YAML::Exception&) {
  }
  return std::nullopt;
}

// The canonical text of `value`: compact, keys sorted (nlohmann::json keeps objects sorted),
// floating-point numbers as %.17g; every other scalar as nlohmann writes it.
void Canonical(const nlohmann::json& value, std::string* out) {
  constexpr auto kReplace = nlohmann::json::error_handler_t::replace;
  switch (value.type()) {
    case nlohmann::json::value_t::object: {
      *out += '{';
      bool first = true;
      for (const auto& [key, item] : value.items()) {
        if (!first) *out += ',';
        first = false;
        *out += nlohmann::json(key).dump(-1, ' ', false, kReplace);
        *out += ':';
        Canonical(item, out);
      }
      *out += '}';
      return;
    }
    case nlohmann::json::value_t::array: {
      *out += '[';
      bool first = true;
      for (const nlohmann::json& item : value) {
        if (!first) *out += ',';
        first = false;
        Canonical(item, out);
      }
      *out += ']';
      return;
    }
    case nlohmann::json::value_t::number_float: {
      // %.17g, not nlohmann's shortest form: the parameter hashes of every recorded run stay.
      const double v = value.get<double>();
      *out += std::isfinite(v) ? Format(v) : std::string("null");
      return;
    }
    default:
      *out += value.dump(-1, ' ', false, kReplace);
  }
}

}  // namespace

long long Scenario::steps() const { return plant::WholeSteps(duration_s, integration_step_s); }
long long Scenario::exchange_steps() const {
  return plant::WholeSteps(duration_s, exchange_step_s);
}

nlohmann::json ScenarioJson(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json object = nlohmann::json::object();
    // emplace: the first of repeated keys counts
    for (const auto& e : node) object.emplace(e.first.as<std::string>(), ScenarioJson(e.second));
    return object;
  }
  if (node.IsSequence()) {
    nlohmann::json array = nlohmann::json::array();
    for (std::size_t i = 0; i < node.size(); ++i) array.push_back(ScenarioJson(node[i]));
    return array;
  }
  if (!node.IsScalar()) return nullptr;
  if (node.Tag() != "!") {  // a plain (unquoted) scalar may be a number or a boolean
    if (std::optional<nlohmann::json> v = PlainScalar(node)) return *std::move(v);
  }
  return node.Scalar();
}

YAML::Node ScenarioYaml(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::object: {
      YAML::Node map(YAML::NodeType::Map);
      for (const auto& [key, item] : value.items()) map[key] = ScenarioYaml(item);
      return map;
    }
    case nlohmann::json::value_t::array: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (const nlohmann::json& item : value) seq.push_back(ScenarioYaml(item));
      return seq;
    }
    case nlohmann::json::value_t::string: {
      // Quoted, as YAML reads a JSON string: never taken for a number or a boolean.
      YAML::Node text(value.get<std::string>());
      text.SetTag("!");
      return text;
    }
    case nlohmann::json::value_t::number_float:
      return YAML::Node(Format(value.get<double>()));
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return YAML::Node(YAML::NodeType::Null);
    default:  // booleans and whole numbers: their JSON text is their plain YAML text
      return YAML::Node(value.dump());
  }
}

std::string CanonicalJson(const nlohmann::json& value) {
  std::string out;
  Canonical(value, &out);
  return out;
}

std::string CanonicalJson(const YAML::Node& node) { return CanonicalJson(ScenarioJson(node)); }

std::string HexDigest(const unsigned char* digest, unsigned int size);

std::string Sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr);
  return HexDigest(digest, size);
}

std::string Sha256OfFile(const std::string& path) {
  // In pieces: a one-hour trace is hundreds of MB, and the monitor's memory stays flat.
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) return {};
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    if (in.gcount() > 0 &&
        EVP_DigestUpdate(ctx.get(), buffer.data(), static_cast<std::size_t>(in.gcount())) != 1) {
      return {};
    }
  }
  if (!in.eof()) return {};
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_DigestFinal_ex(ctx.get(), digest, &size) != 1) return {};
  return HexDigest(digest, size);
}

std::string HexDigest(const unsigned char* digest, unsigned int size) {
  std::string hex;
  char two[3];
  for (unsigned int i = 0; i < size; ++i) {
    std::snprintf(two, sizeof two, "%02x", digest[i]);
    hex += two;
  }
  return hex;
}

// The scenario's own inputs must be inside its declared ranges: the distributed plant refuses
// (and holds) a sample beyond them, which would silently make a run other than the scenario's.
// The steering (open loop: every exchange step; closed loop: its saturation) and a pit or profile
// road are checked; a random road's heights are not bounded here.
void CheckInputLimits(const Scenario& s, const Context& ctx) {
  const auto fail = [&ctx](const std::string& key, const std::string& what, double value,
                           double t) {
    ctx.Fail(key, "the scenario's own " + what + " reaches " + Format(value) +
                      " at t = " + Format(t) + " s: beyond this limit, the plant would refuse it");
  };
  if (s.closed_loop) {
    if (s.closed_loop->max_delta_rad > s.input_policy.max_abs_delta_rad) {
      ctx.Fail("input_policy.max_abs_delta_deg",
               "below the closed-loop driver's max_delta_deg " +
                   Format(s.closed_loop->max_delta_rad / kDegToRad));
    }
  }
  const long long n = s.exchange_steps();
  const bool check_road = std::holds_alternative<road::PitRoad>(s.road) ||
                          std::holds_alternative<std::shared_ptr<const road::ProfileRoad>>(s.road);
  for (long long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * s.exchange_step_s;
    if (!s.closed_loop) {
      const double delta = SteeringAngle(s.steering, t);
      if (std::abs(delta) > s.input_policy.max_abs_delta_rad) {
        fail("input_policy.max_abs_delta_deg", "steering angle (deg)", delta / kDegToRad, t);
      }
    }
    if (check_road) {
      for (const double u : RoadAt(s.road, t).u_m) {
        if (std::abs(u) > s.input_policy.max_abs_road_m) {
          fail("input_policy.max_abs_road_m", "road height (m)", u, t);
        }
      }
    }
  }
}

Scenario ResolveScenario(YAML::Node root, const std::string& source, const std::string& base_dir,
                         const std::vector<std::string>& overrides) {
  Context ctx{source, {}, base_dir};
  if (!root.IsMap()) throw ConfigError(source, "", "expected a mapping of scenario keys");
  Scenario s;
  s.file = source;
  s.resolved = YAML::Clone(root);

  // The vehicle by file: inline it, so that --set reaches its parameters.
  YAML::Node vehicle = s.resolved["vehicle"];
  if (!vehicle) ctx.Fail("vehicle", "missing key");
  // Where a vehicle key is written, for its errors (the clone above has no line numbers): the
  // vehicle file and its node, or the scenario's own vehicle mapping.
  std::string vehicle_file;
  YAML::Node vehicle_source = root["vehicle"];
  if (vehicle.IsScalar()) {
    const fs::path p = fs::path(base_dir) / vehicle.Scalar();
    if (!fs::exists(p)) ctx.Fail("vehicle", "no such file: " + p.string());
    vehicle_file = p.string();
    vehicle_source = config::LoadYamlFile(vehicle_file);
    s.resolved["vehicle"] = YAML::Clone(vehicle_source);
  }
  for (const std::string& text : overrides) ApplyOverride(s.resolved, text, &ctx);

  MapReader top(s.resolved, ctx, "");
  s.name = top.String("name");
  if (s.name.empty() || s.name.find_first_not_of(
                            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") !=
                            std::string::npos) {
    ctx.Fail("name", "use letters, digits, '_', '.' and '-' only (it names result folders)");
  }
  if (s.name == "." || s.name == "..") {
    ctx.Fail("name", "'" + s.name + "' is not a folder name of its own (it names result folders)");
  }
  top.StringOr("description", "");
  try {
    s.vehicle = plant::ParseVehicleParams(top.Child("vehicle"), source + ": vehicle");
  } catch (const ConfigError& e) {
    // The line as the file that has the key says it (none for a value given by --set).
    const std::string dotted = e.key().empty() ? "vehicle" : "vehicle." + e.key();
    const bool overridden = ctx.overridden.count(dotted) != 0;
    const YAML::Node written = !overridden && vehicle_source.IsMap() && !e.key().empty()
                                   ? vehicle_source[e.key()]
                                   : YAML::Node();
    const int line = written && written.Mark().line >= 0 ? written.Mark().line + 1 : 0;
    if (!vehicle_file.empty() && !overridden) {
      throw ConfigError(vehicle_file + " (the vehicle of " + source + ")", e.key(), e.reason(),
                        line);
    }
    ctx.Fail(dotted, e.reason(), line);
  }
  s.speed_mps = top.Positive("speed_mps");
  // The model is a passenger car's ride and handling (speed 1e6 m/s would run).
  if (s.speed_mps > 100.0) {
    ctx.Fail("speed_mps", Format(s.speed_mps) + " m/s (" + Format(s.speed_mps * 3.6) +
                              " km/h) is beyond the 100 m/s of a road vehicle here");
  }
  s.duration_s = top.Positive("duration_s");
  const std::string integrator =
      top.Choice("integrator", {"rk4", "cvode-adams", "cvode-bdf"}, std::string("rk4"));
  s.integrator = integrator == "rk4"           ? plant::IntegratorKind::kRk4
                 : integrator == "cvode-adams" ? plant::IntegratorKind::kCvodeAdams
                                               : plant::IntegratorKind::kCvodeBdf;
  s.integration_step_s = top.NumberOr("integration_step_ms", 0.5) * 1e-3;
  s.exchange_step_s = top.NumberOr("exchange_step_ms", 1.0) * 1e-3;
  s.output_interval_s = top.NumberOr("output_interval_ms", 10.0) * 1e-3;
  if (!(s.integration_step_s > 0.0)) ctx.Fail("integration_step_ms", "must be > 0");
  if (!(s.exchange_step_s > 0.0)) ctx.Fail("exchange_step_ms", "must be > 0");
  if (!(s.output_interval_s > 0.0)) ctx.Fail("output_interval_ms", "must be > 0");
  Ratio(s.exchange_step_s, s.integration_step_s, ctx, "integration_step_ms",
        "the integration step must divide the exchange step (" + Format(s.exchange_step_s * 1e3) +
            " ms)");
  Ratio(s.output_interval_s, s.exchange_step_s, ctx, "exchange_step_ms",
        "the exchange step must divide the output interval (" + Format(s.output_interval_s * 1e3) +
            " ms)");
  Ratio(s.duration_s, s.output_interval_s, ctx, "duration_s",
        "the duration must be a whole number of output intervals (" +
            Format(s.output_interval_s * 1e3) + " ms)");
  // A run of absurd size is refused before anything is built for it (a profile per exchange
  // step, a trace of gigabytes): `allow_large_run: true` confirms one (the key is not written
  // unless given, so that the parameter hash of an ordinary scenario does not depend on it).
  if (!(top.Has("allow_large_run") && top.Bool("allow_large_run", false))) {
    const double integration_steps = s.duration_s / s.integration_step_s;
    const double rows = s.duration_s / s.output_interval_s;
    if (integration_steps > kMaxIntegrationSteps) {
      ctx.Fail(s.integration_step_s < 1e-5 ? "integration_step_ms" : "duration_s",
               Format(integration_steps) + " integration steps, more than the limit of " +
                   Format(kMaxIntegrationSteps) +
                   " (hours of computing); allow_large_run: true to run it anyway");
    }
    if (rows * kTraceRowBytes > kMaxTraceBytes) {
      ctx.Fail("duration_s", "a trace of about " + Format(rows * kTraceRowBytes / 1e9) + " GB (" +
                                 Format(rows) + " rows), more than the limit of " +
                                 Format(kMaxTraceBytes / 1e9) +
                                 " GB; a longer output_interval_ms, or allow_large_run: true");
    }
  }
  const std::string inputs = top.Choice("inputs", {"sampled", "analytic"}, std::string("sampled"));
  s.inputs = inputs == "sampled" ? InputMode::kSampled : InputMode::kAnalytic;
  s.seed = top.Unsigned("seed", 1);
  s.monitor_required =
      top.Choice("monitor", {"required", "optional"}, std::string("required")) == "required";

  MapReader steering(top.Child("steering"), ctx, "steering");
  s.steering = ReadSteering(steering, s, &s.closed_loop, ctx);
  steering.Finish();
  if (s.closed_loop && s.inputs == InputMode::kAnalytic) {
    ctx.Fail("inputs",
             "a closed-loop driver sees the state one exchange step late: only "
             "'sampled' applies");
  }
  MapReader road(top.Child("road"), ctx, "road");
  s.road = ReadRoad(road, s, ctx);
  road.Finish();

  MapReader policy(top.ChildOrEmpty("input_policy"), ctx, "input_policy");
  s.input_policy.hold =
      policy.Choice("on_missing", {"hold", "stop"}, std::string("hold")) == "hold";
  s.input_policy.max_held_steps = policy.Unsigned("max_held_steps", 250);
  s.input_policy.max_abs_delta_rad = policy.NumberOr("max_abs_delta_deg", 45.0) * kDegToRad;
  s.input_policy.max_abs_road_m = policy.NumberOr("max_abs_road_m", 1.0);
  if (!(s.input_policy.max_abs_delta_rad > 0.0)) {
    ctx.Fail("input_policy.max_abs_delta_deg", "must be > 0");
  }
  if (!(s.input_policy.max_abs_road_m > 0.0))
    ctx.Fail("input_policy.max_abs_road_m", "must be > 0");
  policy.Finish();
  CheckInputLimits(s, ctx);

  MapReader realtime(top.ChildOrEmpty("realtime"), ctx, "realtime");
  s.realtime.start_delay_s = realtime.NumberOr("start_delay_s", 0.5);
  if (!(s.realtime.start_delay_s >= 0.0 && s.realtime.start_delay_s <= 60.0)) {
    ctx.Fail("realtime.start_delay_s", "must be in 0..60 s");
  }
  s.realtime.lock_memory = realtime.Bool("lock_memory", false);
  const std::uint64_t priority = realtime.Unsigned("fifo_priority", 0);
  if (priority > 99) ctx.Fail("realtime.fifo_priority", "must be 0 (off) or 1..99");
  s.realtime.fifo_priority = static_cast<int>(priority);
  s.realtime.cpus = realtime.Indices("cpus");
  realtime.Finish();
  if (top.Has("expect")) {
    const nlohmann::ordered_json block = ScenarioJson(top.Child("expect"));
    std::string key, reason;
    const auto parsed = ParseExpectations(
        block, s.closed_loop.has_value() && s.closed_loop->track.has_value(), &key, &reason);
    if (!parsed) ctx.Fail(key.empty() ? "expect" : "expect." + key, reason);
    s.expect = *parsed;
  }
  top.Finish();
  // What a run must show is not what it is: out of the resolved scenario and its hash.
  s.resolved.remove("expect");
  return s;
}

Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  if (!fs::exists(path)) throw ConfigError(path, "", "no such file");
  const YAML::Node root = config::LoadYamlFile(path);
  return ResolveScenario(root, path, fs::path(path).parent_path().string(), overrides);
}

plant::Model MakeModel(const Scenario& s) {
  plant::ModelError error;
  auto model = plant::Model::Create(s.vehicle, s.speed_mps, &error);
  if (!model) throw ConfigError(s.file, "vehicle." + error.key, error.reason);
  return *model;
}

}  // namespace roadrig::scenario
