#pragma once
// The paper's claims as data: report/paper_claims.yaml (the rows of docs/model.md 11.7) read into
// the Claims that BuildPaperReport judges (report/paper_report.h). Reads a file: not real-time
// safe.

#include <string>
#include <vector>

#include "report/paper_report.h"

namespace roadrig::report {

/// The claims file in the source tree, relative to its root.
inline constexpr char kPaperClaimsFile[] = "report/paper_claims.yaml";

/// Reads the claims file at `path`: a mapping with the one key `claims`, a non-empty list of
/// entries with the keys id, statement, scope, trend (rises, falls), test (monotonic, endpoints)
/// and series (a non-empty list of {scenario, sweep, metric}, each a series that one of the
/// report's figures draws: DrawnSeries()). The claims come in the file's order. Throws
/// config::ConfigError naming the file, the entry and its key ("claims[2].trend") for a file that
/// cannot be read, a missing or unknown key, a value that is not text, a trend or test that is
/// not one of the allowed words (listing them), a series no figure draws, a repeated id or a
/// series listed twice in one claim.
std::vector<Claim> LoadPaperClaims(const std::string& path);

}  // namespace roadrig::report
