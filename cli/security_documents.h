#pragma once
// The documents `roadrig security init` signs into a lab's folder (docs/security.md): the
// governance of every lab and the permissions of each identity, from the one table of who writes
// and reads what (security::GrantOf). Writing them is the command's; checking a folder before a
// run is the runtime's (runtime/security.h).

#include <string>

namespace roadrig::cli {

/// The governance document of every lab: only authenticated participants join (on every domain),
/// discovery and liveliness encrypted, every topic's data encrypted (AES-GCM) and its messages
/// signed, reading and writing of every topic under access control.
std::string GovernanceXml();
/// The permissions document of `identity` of `role` for topics under `prefix`: its grant valid
/// from `not_before` to `not_after` (ISO 8601, UTC), on every domain, in the partitions of
/// runs (roadrig.*); everything else denied.
std::string PermissionsXml(const std::string& identity, const std::string& role,
                           const std::string& prefix, const std::string& not_before,
                           const std::string& not_after);

}  // namespace roadrig::cli
