// SPDX-License-Identifier: MIT
#include "dds/security/access_documents.h"

#include <stdexcept>

namespace fdisim::dds::security {
namespace {

// Topic names go into the documents verbatim, and Fast DDS matches them as fnmatch patterns:
// a name with XML or pattern characters would widen or break the grant.
const std::string& checked_name(const std::string& name) {
  for (const char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '.' || c == '/' || c == '-';
    if (!plain)
      throw std::invalid_argument("name '" + name + "' cannot go into a permissions grant");
  }
  if (name.empty()) throw std::invalid_argument("an empty name cannot go into a permissions grant");
  return name;
}

std::string topic_rule(const char* verb, const std::vector<std::string>& topics,
                       const std::string& partition) {
  std::string xml = std::string("        <") + verb + ">\n          <topics>\n";
  for (const auto& t : topics) xml += "            <topic>" + checked_name(t) + "</topic>\n";
  xml += "          </topics>\n          <partitions>\n            <partition>" +
         checked_name(partition) + "</partition>\n          </partitions>\n        </" + verb +
         ">\n";
  return xml;
}

}  // namespace

std::string subject_name(const std::string& member) {
  return "CN=" + checked_name(member) + ",O=fdisim";
}

std::string governance_xml(int domain) {
  const std::string d = std::to_string(domain);
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id>)" +
         d + R"(</id>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>NONE</discovery_protection_kind>
      <liveliness_protection_kind>NONE</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>false</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const MemberGrant& grant, int domain, const std::string& partition,
                            const std::string& not_before, const std::string& not_after) {
  std::string xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" +
                    checked_name(grant.member) +
                    R"(">
      <subject_name>)" +
                    subject_name(grant.member) +
                    R"(</subject_name>
      <validity>
        <not_before>)" +
                    not_before + "</not_before>\n        <not_after>" + not_after +
                    R"(</not_after>
      </validity>
      <allow_rule>
        <domains>
          <id>)" + std::to_string(domain) +
                    "</id>\n        </domains>\n";
  if (!grant.publish.empty()) xml += topic_rule("publish", grant.publish, partition);
  if (!grant.subscribe.empty()) xml += topic_rule("subscribe", grant.subscribe, partition);
  xml += R"(      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  return xml;
}

}  // namespace fdisim::dds::security
