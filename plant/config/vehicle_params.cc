#include "plant/config/vehicle_params.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "config/yaml_file.h"
#include "plant/core/model.h"

namespace roadrig::plant {

namespace {

using config::ConfigError;

enum class Rule { kPositive, kNonNegative, kFinite };

/// One key of a vehicle file: where it goes, the factor from file units to SI, and its rule.
struct Field {
  const char* key;
  double& (*ref)(VehicleParams&);
  double to_si;
  Rule rule;
};

constexpr double kDegToRad = std::numbers::pi / 180.0;
// docs/model.md 3.1: 1 lbf = 4.4482216152605 N exactly as written there.
constexpr double kLbfToN = 4.4482216152605;

#define ROADRIG_FIELD(key, member, to_si, rule)                            \
  Field {                                                                  \
    key, [](VehicleParams& p) -> double& { return p.member; }, to_si, rule \
  }

const Field kFields[] = {
    ROADRIG_FIELD("ms_kg", ms_kg, 1.0, Rule::kPositive),
    ROADRIG_FIELD("m1_kg", m1_kg, 1.0, Rule::kPositive),
    ROADRIG_FIELD("m2_kg", m2_kg, 1.0, Rule::kPositive),
    ROADRIG_FIELD("m3_kg", m3_kg, 1.0, Rule::kPositive),
    ROADRIG_FIELD("ix_kg_m2", ix_kg_m2, 1.0, Rule::kPositive),
    ROADRIG_FIELD("iy_kg_m2", iy_kg_m2, 1.0, Rule::kPositive),
    ROADRIG_FIELD("iz_kg_m2", iz_kg_m2, 1.0, Rule::kPositive),
    ROADRIG_FIELD("ixy_kg_m2", ixy_kg_m2, 1.0, Rule::kFinite),
    ROADRIG_FIELD("ixz_kg_m2", ixz_kg_m2, 1.0, Rule::kFinite),
    ROADRIG_FIELD("iyz_kg_m2", iyz_kg_m2, 1.0, Rule::kFinite),
    ROADRIG_FIELD("iax_kg_m2", iax_kg_m2, 1.0, Rule::kPositive),
    ROADRIG_FIELD("hcg_m", hcg_m, 1.0, Rule::kPositive),
    // Roll centres may lie below ground on some linkages: any finite height.
    ROADRIG_FIELD("hf_m", hf_m, 1.0, Rule::kFinite),
    ROADRIG_FIELD("hr_m", hr_m, 1.0, Rule::kFinite),
    ROADRIG_FIELD("lf_m", lf_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("lr_m", lr_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("tf_m", tf_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("tr_m", tr_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("ts_m", ts_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("tw_m", tw_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("lp_m", lp_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("lpp_m", lpp_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("tk_m", tk_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("td_m", td_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("omega_deg", omega_rad, kDegToRad, Rule::kNonNegative),
    ROADRIG_FIELD("kf_n_per_m", kf_n_per_m, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("kr_n_per_m", kr_n_per_m, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("cf_n_s_per_m", cf_n_s_per_m, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("cr_n_s_per_m", cr_n_s_per_m, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("ktf_n_m_per_rad", ktf_n_m_per_rad, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("kt_n_per_m", kt_n_per_m, 1.0, Rule::kPositive),
    ROADRIG_FIELD("ct_n_s_per_m", ct_n_s_per_m, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("g_m_per_s2", g_m_per_s2, 1.0, Rule::kPositive),
    ROADRIG_FIELD("camber0_deg", camber0_rad, kDegToRad, Rule::kFinite),
    ROADRIG_FIELD("kcf", kcf, 1.0, Rule::kFinite),
    ROADRIG_FIELD("steering_ratio", steering_ratio, 1.0, Rule::kPositive),
    ROADRIG_FIELD("a0_lbf_per_rad", tyre.a0_n_per_rad, kLbfToN, Rule::kPositive),
    ROADRIG_FIELD("a1_per_rad", tyre.a1_per_rad, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("a2_lbf", tyre.a2_n, kLbfToN, Rule::kPositive),
    ROADRIG_FIELD("mu0", tyre.mu0, 1.0, Rule::kPositive),
    ROADRIG_FIELD("sn", tyre.sn, 1.0, Rule::kPositive),
    ROADRIG_FIELD("cgam_per_rad", tyre.cgam_per_rad, 1.0, Rule::kNonNegative),
    ROADRIG_FIELD("tp0_m", tyre.tp0_m, 1.0, Rule::kNonNegative),
};

#undef ROADRIG_FIELD

/// Keys with an alternative spelling in other units: a file gives exactly one of the two.
struct Alternative {
  const char* key;      // the key in kFields
  const char* alt_key;  // the alternative
  double alt_to_si;
};
const Alternative kAlternatives[] = {
    {"a0_lbf_per_rad", "a0_n_per_rad", 1.0},
    {"a2_lbf", "a2_n", 1.0},
};

/// Free-text keys that a vehicle file may carry.
const char* const kTextKeys[] = {"name", "description", "source"};

// The 1-based line of `node` in its file (ConfigError::line); 0 when it has none.
int Line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

double ReadNumber(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (!node.IsScalar()) {
    throw ConfigError(source, key, "expected a number", Line(node));
  }
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(source, key, "'" + node.Scalar() + "' is not a number", Line(node));
  }
  if (!std::isfinite(value)) throw ConfigError(source, key, "must be finite", Line(node));
  return value;
}

std::string Show(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

void CheckRule(Rule rule, double file_value, const std::string& source, const std::string& key) {
  if (rule == Rule::kPositive && !(file_value > 0.0)) {
    throw ConfigError(source, key, "must be > 0, got " + Show(file_value));
  }
  if (rule == Rule::kNonNegative && !(file_value >= 0.0)) {
    throw ConfigError(source, key, "must be >= 0, got " + Show(file_value));
  }
}

}  // namespace

std::vector<std::string> VehicleParamKeys() {
  std::vector<std::string> keys;
  for (const Field& f : kFields) keys.emplace_back(f.key);
  return keys;
}

VehicleParams ParseVehicleParams(const YAML::Node& node, const std::string& source) {
  if (!node.IsMap()) throw ConfigError(source, "", "expected a mapping of parameter keys");
  std::set<std::string> known;
  for (const Field& f : kFields) known.insert(f.key);
  for (const Alternative& a : kAlternatives) known.insert(a.alt_key);
  for (const char* key : kTextKeys) known.insert(key);
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (known.count(key) == 0) {
      throw ConfigError(source, key, "unknown key", Line(entry.first));
    }
  }

  VehicleParams p;
  for (const Field& f : kFields) {
    std::string key = f.key;
    double to_si = f.to_si;
    for (const Alternative& a : kAlternatives) {
      if (key != a.key) continue;
      const bool has_main = static_cast<bool>(node[a.key]);
      const bool has_alt = static_cast<bool>(node[a.alt_key]);
      if (has_main && has_alt) {
        throw ConfigError(source, a.alt_key,
                          std::string("give either ") + a.key + " or " + a.alt_key + ", not both");
      }
      if (has_alt) {
        key = a.alt_key;
        to_si = a.alt_to_si;
      }
    }
    const YAML::Node value = node[key];
    if (!value) throw ConfigError(source, key, "missing key");
    const double file_value = ReadNumber(value, source, key);
    CheckRule(f.rule, file_value, source, key);
    f.ref(p) = file_value * to_si;
  }
  ValidateVehicleParams(p, source);
  return p;
}

void ValidateVehicleParams(const VehicleParams& p, const std::string& source) {
  // Value rules of each key (again, for parameter sets built in code).
  VehicleParams copy = p;
  for (const Field& f : kFields) CheckRule(f.rule, f.ref(copy), source, f.key);
  // Geometry the model needs (docs/model.md 5.2, 5.3, 5.4).
  if (p.ts_m > p.tw_m) {
    throw ConfigError(source, "ts_m", "the spring must sit on the lower arm: ts_m <= tw_m");
  }
  if (!(p.lp_m / 2.0 > p.tf_m / 2.0 - p.tw_m)) {
    throw ConfigError(source, "lp_m",
                      "the ARB drop links must sit on the lower arms: lp_m/2 > tf_m/2 - tw_m");
  }
  if (p.omega_rad >= std::numbers::pi / 2.0) {
    throw ConfigError(source, "omega_deg", "the rear damper inclination must be below 90 deg");
  }
  // Physically absurd values pass a sign check (mu0 = 1e9 would run): a tyre on a road grips with a
  // peak friction of about 0.1 to 1.5.
  if (p.tyre.mu0 > 3.0) {
    throw ConfigError(source, "mu0", "a peak friction beyond 3 is not a tyre on a road");
  }
  if (p.tyre.sn > 2.0) {
    throw ConfigError(source, "sn", "a surface factor beyond 2 is not a road");
  }
  if (std::abs(p.camber0_rad) > 10.0 * kDegToRad) {
    throw ConfigError(source, "camber0_deg", "static camber beyond +-10 deg is not physical here");
  }
  // The mass matrix, and every other condition of the core itself.
  ModelError error;
  if (!Model::Create(p, 1.0, &error)) {
    if (error.key == "mass_matrix") {
      throw ConfigError(source, "ix_kg_m2, iy_kg_m2, iz_kg_m2, ixy_kg_m2, ixz_kg_m2, iyz_kg_m2",
                        "mass matrix " + error.reason);
    }
    throw ConfigError(source, error.key, error.reason);
  }
}

VehicleParams LoadVehicleParams(const std::string& path) {
  return ParseVehicleParams(config::LoadYamlFile(path), path);
}

}  // namespace roadrig::plant
