#pragma once
// Reference values of docs/model.md 12.3, shared by the plant and sim tests: sample states of the
// step, lc and pit runs and the section-9 metrics of step, lc, dlc and pit.

#include <vector>

#include "plant/core/metrics.h"
#include "plant/integrator/simulate.h"

namespace roadrig::plant {

// Signals of the sample-state table: Y, z, phi, theta, psi, v, r, a_y, Fz_1, Fy_1.
inline double Signal(const plant::TraceRow& row, int column) {
  switch (column) {
    case 0:
      return row.x[kY];
    case 1:
      return row.x[kZ];
    case 2:
      return row.x[kPhi];
    case 3:
      return row.x[kTheta];
    case 4:
      return row.x[kPsi];
    case 5:
      return row.x[kV];
    case 6:
      return row.x[kR];
    case 7:
      return row.outputs.ay;
    case 8:
      return row.outputs.fz_n[0];
    default:
      return row.outputs.fy_n[0];
  }
}

struct SampleRow {
  const char* scenario;
  double t;
  const char* values[10];
};

inline const SampleRow kSamples[] = {
    {"step",
     1.0,
     {"8.789878915e-02", "2.885959521e-04", "8.932883752e-03", "-4.258025948e-06",
      "2.330247676e-02", "-2.343474306e-01", "9.144346428e-02", "1.665254697e+00", "2966.529031",
      "612.586225"}},
    {"step",
     2.0,
     {"1.823913163e+00", "1.782455446e-03", "1.755611450e-02", "-1.204069236e-03",
      "1.412434079e-01", "-9.259866348e-01", "1.255954620e-01", "3.519590922e+00", "3258.281304",
      "1135.198799"}},
    {"step",
     3.0,
     {"6.921522624e+00", "2.022821108e-03", "1.848266168e-02", "-1.349098281e-03",
      "2.650592473e-01", "-9.951707543e-01", "1.221855442e-01", "3.677975321e+00", "3286.042385",
      "1190.701725"}},
    {"lc",
     1.0,
     {"9.985952957e-02", "6.179074729e-04", "1.286206434e-02", "-5.910407561e-05",
      "2.876424985e-02", "-1.418158401e-01", "1.355842078e-01", "2.224004186e+00", "3141.154940",
      "920.009699"}},
    {"lc",
     2.0,
     {"1.950561743e+00", "-5.453373938e-05", "-2.912754501e-03", "-2.624344555e-04",
      "1.189269477e-01", "-3.189211313e-01", "-1.093336817e-01", "-5.352392842e-01", "2409.409758",
      "-361.968418"}},
    {"lc",
     3.0,
     {"3.618560970e+00", "2.960948753e-04", "-9.983331147e-03", "-5.148770807e-05",
      "4.184444889e-03", "4.418704047e-01", "-3.426233878e-02", "-1.715082253e+00", "2324.138768",
      "-330.780862"}},
    {"pit",
     1.0,
     {"-5.422214504e-03", "-3.107166531e-02", "3.869214570e-02", "-4.918336647e-04",
      "-5.279198597e-04", "-6.812898523e-02", "-1.310344565e-02", "-2.396649232e-01", "4001.891629",
      "128.890789"}},
    {"pit",
     2.0,
     {"-2.509818680e-02", "-3.175130049e-04", "-3.743009511e-03", "2.657015178e-04",
      "-1.975289891e-04", "6.357389421e-03", "5.071547596e-04", "3.325166563e-02", "2519.132044",
      "38.677797"}},
    {"pit",
     3.0,
     {"-2.371385122e-02", "1.127307121e-06", "3.588001138e-04", "4.024782398e-05",
      "9.304094092e-05", "-5.040104011e-04", "-2.132814085e-05", "-4.854437283e-03", "2631.998365",
      "46.178002"}},
};

struct MetricsRow {
  const char* scenario;
  const char* values[11];  // docs/model.md 12.3 order
};

// docs/model.md 12.3, metrics at every 0.5 ms step.
inline const MetricsRow kMetrics[] = {
    {"step",
     {"1.06043", "0.07764", "36.0713", "36.0713", "7.1984", "3.68046", "0.00606", "0.99651",
      "42.99721", "42.99721", "1787.62"}},
    {"lc",
     {"0.87101", "0.06539", "-0.2369", "7.4842", "9.9270", "2.99272", "0.02309", "0.78821",
      "3.73645", "3.30010", "1853.37"}},
    {"dlc",
     {"0.87193", "0.07291", "0.0253", "7.6512", "9.9270", "2.99272", "0.02392", "0.78821",
      "3.73631", "-0.21002", "1846.50"}},
    {"pit",
     {"2.62650", "0.55929", "0.0041", "0.1239", "0.7808", "0.50123", "1.97458", "0.06829",
      "0.02523", "-0.02162", "1135.74"}},
};

inline std::vector<double> MetricValues(const Metrics& m) {
  return {m.max_roll_deg,
          m.max_pitch_deg,
          m.yaw_end_deg,
          m.max_abs_yaw_deg,
          m.max_yaw_rate_deg_per_s,
          m.max_ay_m_per_s2,
          m.max_az_m_per_s2,
          m.max_v_m_per_s,
          m.max_abs_y_m,
          m.y_end_m,
          m.min_fz_n};
}

}  // namespace roadrig::plant
