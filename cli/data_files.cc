#include "cli/data_files.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "report/paper_claims.h"

namespace roadrig::cli {

namespace fs = std::filesystem;

std::string InstalledDataDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error) return "share/roadrig";
  return (exe.parent_path().parent_path() / "share" / "roadrig").string();
}

std::string DataFile(const std::string& repo_path, const std::string& name) {
  if (fs::exists(repo_path)) return repo_path;
  if (const char* dir = std::getenv("ROADRIG_DATA_DIR"); dir != nullptr && *dir != '\0') {
    const fs::path p = fs::path(dir) / name;
    if (fs::exists(p)) return p.string();
  }
  return (fs::path(InstalledDataDir()) / name).string();
}

std::string DefaultQosFile() { return DataFile("deploy/qos/local.xml", "qos/local.xml"); }

std::string DefaultVehicleFile() {
  return DataFile("scenarios/vehicles/paper_table1.yaml", "scenarios/vehicles/paper_table1.yaml");
}

std::string PaperSweepFile() {
  return DataFile("scenarios/sweeps/paper.yaml", "scenarios/sweeps/paper.yaml");
}

std::string PaperClaimsFile() { return DataFile(report::kPaperClaimsFile, "paper_claims.yaml"); }

}  // namespace roadrig::cli
