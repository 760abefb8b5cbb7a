#pragma once
// Where the binary finds the data it ships with (the QoS files, the scenarios and vehicles, the
// paper report's sweep and claims), wherever it is installed:
//
//   1. the path as given, relative to the working directory, when it exists there (a user in a
//      checkout of the repository: deploy/qos/local.xml, scenarios/..., report/...);
//   2. $ROADRIG_DATA_DIR/NAME, when that variable is set;
//   3. DIR/../share/roadrig/NAME, DIR the folder of the running binary: the installed layout
//      (PREFIX/bin/roadrig, PREFIX/share/roadrig/...) and the build tree's (build/bin/roadrig,
//      build/share/roadrig/..., made at configure time).
//
// The binary holds no path of the source tree it was built from.

#include <string>

namespace roadrig::cli {

/// The data directory of step 3: DIR/../share/roadrig.
std::string InstalledDataDir();

/// The data file `repo_path` (its path in the repository, tried in the working directory) or
/// `name` under the data directory. When none exists, the installed path (so that the error
/// that follows names where it was looked for).
std::string DataFile(const std::string& repo_path, const std::string& name);

/// The default QoS file of the roles: deploy/qos/local.xml (qos/local.xml installed).
std::string DefaultQosFile();
/// The vehicle of the paper's Table 1 (scenarios/vehicles/paper_table1.yaml).
std::string DefaultVehicleFile();
/// The paper report's sweep (scenarios/sweeps/paper.yaml).
std::string PaperSweepFile();
/// The paper report's claims (report/paper_claims.yaml; paper_claims.yaml installed).
std::string PaperClaimsFile();

}  // namespace roadrig::cli
