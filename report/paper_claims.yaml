# The paper's claims that `roadrig report paper` judges: the 18 rows of the table of docs/model.md 11.7,
# in its order. They are the specification; whether each holds is only ever read off the sweep's
# values (report/paper_report.h). Loaded by report::LoadPaperClaims (report/paper_claims.h), which
# refuses unknown and missing keys; `roadrig report paper --claims FILE` reads another file.
#
# One entry per row:
#   id         the claim's name in the report (c01 ...), unique
#   statement  the paper's claim, as 11.7 words it (its "paper claim" column)
#   scope      11.7's "scenario / sweep" column, as written there
#   trend      rises | falls: the direction the claim gives the metric as the swept factor grows
#   test       monotonic | endpoints: 11.7's test form (its "assert" column). monotonic: every
#              successive difference in the claimed direction by more than 1e-6 relative;
#              endpoints: only the last value against the first. Rows 11.7 asserts "no" (not
#              reproduced by the reference model) are judged monotonic, so that the report shows
#              the disagreement.
#   series     the series the claim is judged on, each one verdict, in the order listed:
#              scenario (step, lc, pit: scenarios/sweeps/paper.yaml), sweep (k_both, kf_only,
#              kr_only, c_both, ktf: docs/model.md 12.2) and metric (a section-9 metric, its unit in
#              its name). Each must be a series one of the report's figures draws.
# Yaw is psi(T_end) (yaw_end_deg) for the step steer and max |psi| (max_abs_yaw_deg) for the lane
# change, as 11.7 says.
claims:
  # 11.7 row 1; the paper's Fig 5.
  - id: c01
    statement: "higher k -> lower max roll (Fig 5)"
    scope: "step, LC; k_both, kf_only, kr_only"
    trend: falls
    test: monotonic
    series:
      - {scenario: step, sweep: k_both, metric: max_roll_deg}
      - {scenario: step, sweep: kf_only, metric: max_roll_deg}
      - {scenario: step, sweep: kr_only, metric: max_roll_deg}
      - {scenario: lc, sweep: k_both, metric: max_roll_deg}
      - {scenario: lc, sweep: kf_only, metric: max_roll_deg}
      - {scenario: lc, sweep: kr_only, metric: max_roll_deg}

  # 11.7 row 2; the paper's Fig 7.
  - id: c02
    statement: "higher k -> lower max pitch (Fig 7)"
    scope: "step, LC; k_both, kf_only, kr_only"
    trend: falls
    test: monotonic
    series:
      - {scenario: step, sweep: k_both, metric: max_pitch_deg}
      - {scenario: step, sweep: kf_only, metric: max_pitch_deg}
      - {scenario: step, sweep: kr_only, metric: max_pitch_deg}
      - {scenario: lc, sweep: k_both, metric: max_pitch_deg}
      - {scenario: lc, sweep: kf_only, metric: max_pitch_deg}
      - {scenario: lc, sweep: kr_only, metric: max_pitch_deg}

  # 11.7 row 3; the paper's Fig 6 and conclusion 4.
  - id: c03
    statement: "higher k -> larger yaw, i.e. smaller turning radius (Fig 6, concl. 4)"
    scope: "step psi(T_end), LC max|psi|; k_both, kf_only, kr_only"
    trend: rises
    test: monotonic
    series:
      - {scenario: step, sweep: k_both, metric: yaw_end_deg}
      - {scenario: step, sweep: kf_only, metric: yaw_end_deg}
      - {scenario: step, sweep: kr_only, metric: yaw_end_deg}
      - {scenario: lc, sweep: k_both, metric: max_abs_yaw_deg}
      - {scenario: lc, sweep: kf_only, metric: max_abs_yaw_deg}
      - {scenario: lc, sweep: kr_only, metric: max_abs_yaw_deg}

  # 11.7 row 4; the paper's Fig 11.
  - id: c04
    statement: "higher k -> larger max lateral acceleration (Fig 11)"
    scope: "step, LC; k_both"
    trend: rises
    test: monotonic
    series:
      - {scenario: step, sweep: k_both, metric: max_ay_m_per_s2}
      - {scenario: lc, sweep: k_both, metric: max_ay_m_per_s2}

  # 11.7 row 5; the paper's Fig 11. 11.7 asserts it for k_both only (not monotonic for kf_only or
  # kr_only alone).
  - id: c05
    statement: "higher k -> smaller max vertical acceleration (Fig 11)"
    scope: "step, LC; k_both"
    trend: falls
    test: monotonic
    series:
      - {scenario: step, sweep: k_both, metric: max_az_m_per_s2}
      - {scenario: lc, sweep: k_both, metric: max_az_m_per_s2}

  # 11.7 row 6; the paper's Fig 8. 11.7 tests it by its endpoints (0.5x > 2x).
  - id: c06
    statement: "higher c -> lower max roll (Fig 8)"
    scope: "step; c_both"
    trend: falls
    test: endpoints
    series:
      - {scenario: step, sweep: c_both, metric: max_roll_deg}

  # 11.7 row 7; the paper's Fig 10.
  - id: c07
    statement: "higher c -> lower max pitch (Fig 10)"
    scope: "step, LC; c_both"
    trend: falls
    test: monotonic
    series:
      - {scenario: step, sweep: c_both, metric: max_pitch_deg}
      - {scenario: lc, sweep: c_both, metric: max_pitch_deg}

  # 11.7 row 8; the paper's Fig 9 ("same pattern").
  - id: c08
    statement: "higher c -> larger yaw (\"same pattern\", Fig 9)"
    scope: "step psi(T_end); c_both"
    trend: rises
    test: monotonic
    series:
      - {scenario: step, sweep: c_both, metric: yaw_end_deg}

  # 11.7 row 9; the paper's Fig 12. 11.7 names no sweep: judged on k_both, the sweep 11.7 quotes
  # its values from. 11.7 asserts "no" (not reproduced).
  - id: c09
    statement: "higher k -> lower max lateral speed (Fig 12)"
    scope: "step, LC (k_both)"
    trend: falls
    test: monotonic
    series:
      - {scenario: step, sweep: k_both, metric: max_v_m_per_s}
      - {scenario: lc, sweep: k_both, metric: max_v_m_per_s}

  # 11.7 row 10; the paper's Fig 8. 11.7 asserts "no" (not reproduced).
  - id: c10
    statement: "higher c -> lower max roll in the lane change (Fig 8)"
    scope: "LC; c_both"
    trend: falls
    test: monotonic
    series:
      - {scenario: lc, sweep: c_both, metric: max_roll_deg}

  # 11.7 row 11; the paper's Fig 14.
  - id: c11
    statement: "higher ARB stiffness -> larger roll in the pit (Fig 14)"
    scope: "pit; ktf"
    trend: rises
    test: monotonic
    series:
      - {scenario: pit, sweep: ktf, metric: max_roll_deg}

  # 11.7 row 12; the paper's Fig 14.
  - id: c12
    statement: "higher ARB stiffness -> larger yaw in the pit (Fig 14)"
    scope: "pit; ktf, max|psi| and psi(T_end)"
    trend: rises
    test: monotonic
    series:
      - {scenario: pit, sweep: ktf, metric: max_abs_yaw_deg}
      - {scenario: pit, sweep: ktf, metric: yaw_end_deg}

  # 11.7 row 13; the paper's Fig 14. 11.7 tests it by its endpoints.
  - id: c13
    statement: "higher ARB stiffness -> larger vehicle deviation (Fig 14)"
    scope: "pit; ktf, max|Y|"
    trend: rises
    test: endpoints
    series:
      - {scenario: pit, sweep: ktf, metric: max_abs_y_m}

  # 11.7 row 14; the paper's Fig 15. 11.7 tests it by its endpoints.
  - id: c14
    statement: "higher ARB stiffness -> larger max lateral and vertical acceleration (Fig 15)"
    scope: "pit; ktf"
    trend: rises
    test: endpoints
    series:
      - {scenario: pit, sweep: ktf, metric: max_ay_m_per_s2}
      - {scenario: pit, sweep: ktf, metric: max_az_m_per_s2}

  # 11.7 row 15; the paper's abstract and conclusion 3 (the bump).
  - id: c15
    statement: "higher stiffness -> larger roll in the bump (abstract, concl. 3)"
    scope: "pit; kf_only"
    trend: rises
    test: monotonic
    series:
      - {scenario: pit, sweep: kf_only, metric: max_roll_deg}

  # 11.7 row 16 ("same claim, for all springs or for damping": the claim of row 15). 11.7 asserts
  # "no" (not reproduced).
  - id: c16
    statement: "same claim (larger roll in the bump), for all springs or for damping"
    scope: "pit; k_both, kr_only, c_both"
    trend: rises
    test: monotonic
    series:
      - {scenario: pit, sweep: k_both, metric: max_roll_deg}
      - {scenario: pit, sweep: kr_only, metric: max_roll_deg}
      - {scenario: pit, sweep: c_both, metric: max_roll_deg}

  # 11.7 row 17; the paper's conclusion 3.
  - id: c17
    statement: "higher stiffness -> larger pitch in the bump (concl. 3)"
    scope: "pit; k_both, kf_only"
    trend: rises
    test: monotonic
    series:
      - {scenario: pit, sweep: k_both, metric: max_pitch_deg}
      - {scenario: pit, sweep: kf_only, metric: max_pitch_deg}

  # 11.7 row 18 (the bump).
  - id: c18
    statement: "higher stiffness -> larger vertical acceleration in the bump"
    scope: "pit; k_both, kr_only"
    trend: rises
    test: monotonic
    series:
      - {scenario: pit, sweep: k_both, metric: max_az_m_per_s2}
      - {scenario: pit, sweep: kr_only, metric: max_az_m_per_s2}
