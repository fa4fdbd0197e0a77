// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace fdisim::dds::security {

/// What one member of a launched run may do on the bus: the DDS-Security permissions grant of
/// its certificate's subject.
struct MemberGrant {
  std::string member;                  ///< also the certificate's common name
  std::vector<std::string> publish;    ///< topic names, exact
  std::vector<std::string> subscribe;  ///< topic names, exact
};

/// The subject name the launch gives a member's certificate (RFC 2253 order, as Fast DDS
/// compares it).
std::string subject_name(const std::string& member);

/// The governance document (DDS-Security 1.1, section 9.4.1.2) of a launched run on `domain`:
/// no unauthenticated participant, join, read and write access control on every topic, and
/// every RTPS message between authenticated participants encrypted (one AES-GCM operation per
/// message covers data, endpoint discovery and liveliness; only the participant announcements
/// that bootstrap authentication go in clear).
std::string governance_xml(int domain);

/// The permissions document (section 9.4.1.3) of one member: publish and subscribe exactly its
/// topics, in `partition` of `domain`, between `not_before` and `not_after` (UTC,
/// "YYYY-MM-DDThh:mm:ss"); everything else denied.
std::string permissions_xml(const MemberGrant& grant, int domain, const std::string& partition,
                            const std::string& not_before, const std::string& not_after);

}  // namespace fdisim::dds::security
