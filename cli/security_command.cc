// `roadrig security init DIR`, `roadrig security add-driver DIR NAME`, `roadrig security renew
// DIR [IDENTITY...]`: a lab's DDS Security folder (runtime/security.h, docs/security.md), made
// with the openssl command of Debian's openssl package (no shell: each step is one process).

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/security_documents.h"
#include "config/config_error.h"
#include "runtime/log.h"
#include "runtime/security.h"

extern char** environ;

namespace roadrig::cli {

namespace {

namespace fs = std::filesystem;

struct SecurityArgs {
  std::string dir;
  std::vector<std::string> drivers;     // init --drivers
  std::string name;                     // add-driver
  std::vector<std::string> identities;  // renew
  int days = 365;
  int ca_days = 3650;
  std::string prefix = "roadrig";
};

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

// Runs `openssl ARGS...`; false with `error` naming the step.
bool OpenSsl(const std::vector<std::string>& args, const std::string& what, std::string* error) {
  std::vector<std::string> argv = {"openssl"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c;
  for (std::string& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // Its chatter ("Certificate request self-signature ok") is not the user's business: its
  // output is shown only when it fails.
  char chatter[] = "/tmp/roadrig-openssl-XXXXXX";
  const int fd = ::mkstemp(chatter);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  if (fd >= 0) posix_spawn_file_actions_adddup2(&actions, fd, 2);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "openssl", &actions, nullptr, c.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    *error = "cannot run openssl (" + std::string(std::strerror(spawned)) +
             "): install Debian's openssl package";
    return false;
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::string said;
  if (fd >= 0) {
    said = ReadText(chatter);
    ::close(fd);
    ::unlink(chatter);
  }
  if (!ok) {
    *error = "openssl failed to " + what + (said.empty() ? std::string() : ": " + said);
    return false;
  }
  return true;
}

bool WriteText(const fs::path& path, const std::string& text, std::string* error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    *error = path.string() + ": cannot write";
    return false;
  }
  return true;
}

// "2026-12-20T21:52:22" of `t` (UTC).
std::string Iso(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

bool Sign(const fs::path& root, const fs::path& document, const fs::path& signed_document,
          std::string* error) {
  return OpenSsl(
      {"smime", "-sign", "-text", "-in", document.string(), "-out", signed_document.string(),
       "-signer", (root / "ca.pem").string(), "-inkey", (root / "ca.key").string()},
      "sign " + document.string(), error);
}

// A new key, certificate and signed permissions for `name` of `role` in `root`.
bool Issue(const fs::path& root, const std::string& name, const std::string& role, int days,
           const std::string& prefix, std::string* error) {
  const fs::path own = root / name;
  std::error_code ec;
  fs::create_directories(own, ec);
  if (ec) {
    *error = own.string() + ": cannot create (" + ec.message() + ")";
    return false;
  }
  const fs::path key = own / "key.pem";
  const fs::path request = own / "cert.csr";
  const std::string subject = "/O=roadrig lab/CN=roadrig " + name;
  const std::time_t now = std::time(nullptr);
  if (!OpenSsl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out",
                key.string()},
               "make the key of " + name, error) ||
      !OpenSsl({"req", "-new", "-key", key.string(), "-subj", subject, "-out", request.string()},
               "make the certificate request of " + name, error) ||
      !OpenSsl(
          {"x509", "-req", "-in", request.string(), "-CA", (root / "ca.pem").string(), "-CAkey",
           (root / "ca.key").string(), "-CAserial", (root / "ca.srl").string(), "-CAcreateserial",
           "-days", std::to_string(days), "-sha256", "-out", (own / "cert.pem").string()},
          "issue the certificate of " + name, error)) {
    return false;
  }
  fs::remove(request, ec);
  fs::permissions(key, fs::perms::owner_read | fs::perms::owner_write, ec);
  const std::string permissions = PermissionsXml(name, role, prefix, Iso(now),
                                                 Iso(now + static_cast<std::time_t>(days) * 86400));
  return WriteText(own / "role", role + "\n", error) &&
         WriteText(own / "permissions.xml", permissions, error) &&
         Sign(root, own / "permissions.xml", own / "permissions.p7s", error);
}

bool ValidDays(int days, const char* flag, std::string* error) {
  if (days >= 1 && days <= 36500) return true;
  *error = std::string(flag) + " must be 1 to 36500, got " + std::to_string(days);
  return false;
}

bool ValidName(const std::string& name, std::string* error) {
  static const std::regex kName("[a-z0-9][a-z0-9_-]{0,31}");
  if (!std::regex_match(name, kName)) {
    *error = "driver name '" + name +
             "': 1 to 32 characters of a-z, 0-9, '_' and '-', beginning with a letter or digit";
    return false;
  }
  for (const char* role : security::kRoles) {
    if (name == role) {
      *error = "driver name '" + name + "' is the name of a role's identity";
      return false;
    }
  }
  if (name == "doctor") {
    *error = "driver name 'doctor' is the name of roadrig doctor's identity";
    return false;
  }
  return true;
}

int Init(const SecurityArgs& a) {
  std::string error;
  const fs::path root = fs::absolute(a.dir);
  std::error_code ec;
  if (!ValidDays(a.days, "--days", &error) || !ValidDays(a.ca_days, "--ca-days", &error)) {
    throw config::ConfigError(a.dir, "", error);
  }
  for (const std::string& d : a.drivers) {
    if (!ValidName(d, &error)) throw config::ConfigError(a.dir, "--drivers", error);
  }
  if (fs::exists(root, ec) && !fs::is_empty(root, ec)) {
    throw config::ConfigError(a.dir, "",
                              "exists and is not empty: a lab's folder is made once (roadrig "
                              "security renew issues new certificates in it)");
  }
  const mode_t old_mask = ::umask(077);  // every key 0600 from its first byte
  fs::create_directories(root, ec);
  bool ok = !ec;
  if (!ok) error = root.string() + ": cannot create (" + ec.message() + ")";
  ok = ok &&
       OpenSsl({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:P-256", "-out",
                (root / "ca.key").string()},
               "make the authority's key", &error) &&
       OpenSsl({"req", "-new", "-x509", "-key", (root / "ca.key").string(), "-out",
                (root / "ca.pem").string(), "-days", std::to_string(a.ca_days), "-sha256", "-subj",
                "/O=roadrig lab/CN=roadrig lab authority"},
               "make the authority's certificate", &error) &&
       WriteText(root / "prefix", a.prefix + "\n", &error) &&
       WriteText(root / "governance.xml", GovernanceXml(), &error) &&
       Sign(root, root / "governance.xml", root / "governance.p7s", &error);
  std::vector<std::pair<std::string, std::string>> identities = {{"plant", "plant"},
                                                                 {"road", "road"},
                                                                 {"driver", "driver"},
                                                                 {"monitor", "monitor"},
                                                                 {"doctor", "doctor"}};
  for (const std::string& d : a.drivers) identities.emplace_back(d, "driver");
  for (const auto& [name, role] : identities) {
    ok = ok && Issue(root, name, role, a.days, a.prefix, &error);
  }
  ::umask(old_mask);
  if (!ok) {
    log::Error("roadrig security init: {}", error);
    return kExitFailed;
  }
  std::printf(
      "roadrig security init: %s: the lab's authority (ca.pem; keep ca.key off the rig), its "
      "governance, and %zu identities valid for %d days:",
      root.c_str(), identities.size(), a.days);
  for (const auto& [name, role] : identities) std::printf(" %s", name.c_str());
  std::printf("\n");
  return kExitDone;
}

// The folder of an existing lab, checked enough to issue in it.
fs::path ExistingLab(const std::string& dir) {
  const fs::path root = fs::absolute(dir);
  std::error_code ec;
  for (const char* f : {"ca.pem", "ca.key", "prefix"}) {
    if (!fs::is_regular_file(root / f, ec)) {
      throw config::ConfigError((root / f).string(), "",
                                "missing: not a lab's security folder (roadrig security init)");
    }
  }
  return root;
}

int AddDriver(const SecurityArgs& a) {
  std::string error;
  if (!ValidDays(a.days, "--days", &error) || !ValidName(a.name, &error)) {
    throw config::ConfigError(a.dir, "", error);
  }
  const fs::path root = ExistingLab(a.dir);
  std::error_code ec;
  if (fs::exists(root / a.name, ec)) {
    throw config::ConfigError((root / a.name).string(), "",
                              "exists: roadrig security renew issues a new certificate for it");
  }
  const mode_t old_mask = ::umask(077);
  const bool ok = Issue(root, a.name, "driver", a.days, ReadText(root / "prefix"), &error);
  ::umask(old_mask);
  if (!ok) {
    log::Error("roadrig security add-driver: {}", error);
    return kExitFailed;
  }
  std::printf(
      "roadrig security add-driver: %s/%s, a driver valid for %d days (run it with "
      "roadrig driver --security %s --identity %s)\n",
      root.c_str(), a.name.c_str(), a.days, root.c_str(), a.name.c_str());
  return kExitDone;
}

int Renew(const SecurityArgs& a) {
  std::string error;
  if (!ValidDays(a.days, "--days", &error)) throw config::ConfigError(a.dir, "", error);
  const fs::path root = ExistingLab(a.dir);
  std::vector<std::string> names = a.identities;
  if (names.empty()) {
    for (const auto& entry : fs::directory_iterator(root)) {
      if (entry.is_directory() && fs::is_regular_file(entry.path() / "role")) {
        names.push_back(entry.path().filename().string());
      }
    }
    std::sort(names.begin(), names.end());
  }
  const std::string prefix = ReadText(root / "prefix");
  const mode_t old_mask = ::umask(077);
  bool ok = true;
  for (const std::string& name : names) {
    const fs::path role_file = root / name / "role";
    if (!fs::is_regular_file(role_file)) {
      ::umask(old_mask);
      throw config::ConfigError(role_file.string(), "", "missing: no identity '" + name + "'");
    }
    ok = ok && Issue(root, name, ReadText(role_file), a.days, prefix, &error);
  }
  ::umask(old_mask);
  if (!ok) {
    log::Error("roadrig security renew: {}", error);
    return kExitFailed;
  }
  std::printf("roadrig security renew: %s: new keys and certificates valid for %d days:",
              root.c_str(), a.days);
  for (const std::string& n : names) std::printf(" %s", n.c_str());
  std::printf("\n");
  return kExitDone;
}

}  // namespace

void RegisterSecurityCommand(CLI::App& app, CommandRegistry* registry) {
  auto a = std::make_shared<SecurityArgs>();
  CLI::App* sub = app.add_subcommand(
      "security", "A lab's DDS Security: its authority, identities and permissions");
  sub->require_subcommand(1);
  CLI::App* init = sub->add_subcommand(
      "init",
      "Make a lab's security folder: authority, governance, and the identities of the "
      "plant, road, driver, monitor and doctor, each with its permissions");
  init->add_option("dir", a->dir, "the folder to make (new or empty)")->required();
  init->add_option("--drivers", a->drivers, "more drivers by name (NAME[,NAME...])")
      ->delimiter(',');
  init->add_option("--days", a->days, "how long the identities are valid")->capture_default_str();
  init->add_option("--ca-days", a->ca_days, "how long the authority is valid")
      ->capture_default_str();
  init->add_option("--prefix", a->prefix, "the topic name prefix of the lab's runs")
      ->capture_default_str();
  registry->Add(init, [a] { return Init(*a); });
  CLI::App* add = sub->add_subcommand("add-driver", "Add a driver's identity to a lab's folder");
  add->add_option("dir", a->dir, "the lab's security folder")->required();
  add->add_option("name", a->name, "the driver's name (its --identity)")->required();
  add->add_option("--days", a->days, "how long it is valid")->capture_default_str();
  registry->Add(add, [a] { return AddDriver(*a); });
  CLI::App* renew = sub->add_subcommand(
      "renew",
      "Issue new keys, certificates and permissions (rotation) for identities of a "
      "lab's folder, by the same authority");
  renew->add_option("dir", a->dir, "the lab's security folder")->required();
  renew->add_option("identities", a->identities, "the identities to renew (default: every one)");
  renew->add_option("--days", a->days, "how long they are valid")->capture_default_str();
  registry->Add(renew, [a] { return Renew(*a); });
}

}  // namespace roadrig::cli
