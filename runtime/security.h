#pragma once
// DDS Security for a lab (docs/security.md): the files of a lab's security folder, the topics
// each role may write and read, the check of a folder before anything runs, and the participant
// properties that turn Fast DDS's builtin plugins on (PKI-DH authentication, access control with
// signed governance and permissions, AES-GCM).
//
// A security folder DIR:
//   ca.pem, ca.key            the lab's authority (identities and permissions); ca.key 0600
//   governance.xml, .p7s      the domain rules, and the same signed by the authority
//   IDENTITY/cert.pem         one identity per process role (plant, road, driver, monitor) or
//   IDENTITY/key.pem          named driver (roadrig security add-driver); key.pem 0600
//   IDENTITY/role             its role: plant, road, driver or monitor
//   IDENTITY/permissions.xml, .p7s   what it may write and read, signed by the authority

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace roadrig::security {

/// The participant lease of a secured process, in place of the QoS file's 0.6 s
/// (node::kParticipantLease). Fast DDS 2.9 does not authenticate a participant again once one
/// side alone has dropped it: the side that dropped it starts a new handshake, the other still
/// holds the first one and ignores every message of the new one, and the two never talk again
/// (a secured road paused at the barrier past the lease of its peers never starts its run). A
/// process starved of CPU for its peers' lease does that, and a busy machine can starve one for
/// 0.6 s (docs/security.md). The cost: a secured process that is gone is dropped after this, not
/// after 0.6 s; in lockstep its peers still name it after the 2 s of a lapsed liveliness with no
/// sample (node::kLockstepLapse), but a lost monitor, which has no writer the plant reads, is
/// named after this lease.
inline constexpr std::chrono::seconds kSecuredParticipantLease{5};

/// The roles of the project's processes.
inline constexpr const char* kRoles[] = {"plant", "road", "driver", "monitor"};

/// The topics (their names after the prefix) a role writes and reads.
struct Grant {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};
/// Of `role` (one of kRoles); empty for another name.
Grant GrantOf(const std::string& role);

/// The subject of an identity's certificate in RFC 2253 form: "CN=roadrig plant,O=roadrig lab".
std::string SubjectOf(const std::string& identity);

/// One identity of a folder, resolved.
struct Identity {
  std::string dir;   ///< the folder, absolute
  std::string name;  ///< plant, road, driver, monitor, or a driver's name
  std::string role;  ///< from IDENTITY/role
};

/// Checks `dir` for `identity` to run as `role` before anything runs: every file there and
/// readable, the keys 0600, the certificate signed by the folder's authority, valid now and
/// matching its key, governance and permissions signed by the authority, and the permissions
/// granting this certificate's subject. Empty when fine, else the file and the reason.
std::string Check(const std::string& dir, const std::string& identity, const std::string& role,
                  Identity* resolved);

/// The Fast DDS participant properties of `identity` (name, value).
std::vector<std::pair<std::string, std::string>> ParticipantProperties(const Identity& identity);

}  // namespace roadrig::security
