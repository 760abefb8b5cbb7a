#include "cli/security_documents.h"

#include <vector>

#include "runtime/security.h"

namespace roadrig::cli {

namespace {

std::string Lines(const std::string& indent, const char* tag, const std::vector<std::string>& v,
                  const std::string& prefix) {
  std::string out;
  for (const std::string& t : v) {
    out += indent + "<" + tag + ">" + prefix + t + "</" + tag + ">\n";
  }
  return out;
}

}  // namespace

std::string GovernanceXml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- roadrig lab governance (docs/security.md): only authenticated participants join; discovery,
     liveliness and every topic's data encrypted, their messages signed; reading and writing
     of every topic under access control (each role's permissions document). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string PermissionsXml(const std::string& identity, const std::string& role,
                           const std::string& prefix, const std::string& not_before,
                           const std::string& not_after) {
  const security::Grant g = security::GrantOf(role);
  const std::string topics = prefix + "/";
  const auto section = [&](const char* tag, const std::vector<std::string>& names) {
    return std::string("        <") + tag + ">\n          <topics>\n" +
           Lines("            ", "topic", names, topics) +
           "          </topics>\n          <partitions>\n"
           "            <partition>roadrig.*</partition>\n          </partitions>\n        </" +
           tag + ">\n";
  };
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- roadrig lab permissions of ")" +
         identity + "\" (role " + role + R"(, docs/security.md) -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="roadrig_)" +
         identity + R"(">
      <subject_name>)" +
         security::SubjectOf(identity) + R"(</subject_name>
      <validity>
        <not_before>)" +
         not_before + "</not_before>\n        <not_after>" + not_after + R"(</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id_range><min>0</min><max>232</max></id_range>
        </domains>
)" + section("publish", g.publish) +
         section("subscribe", g.subscribe) + R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

}  // namespace roadrig::cli
