// SPDX-License-Identifier: MIT
#include "dds/security/run_grants.h"

#include <algorithm>

#include "dds/participant.h"

namespace fdisim::dds::security {

std::vector<MemberGrant> run_grants(const Wiring& wiring) {
  std::vector<MemberGrant> grants;
  for (const std::string& member : wiring.members) {
    MemberGrant g{member, {kReportTopic}, {kGrantTopic, kScenarioTopic}};
    for (const runtime::TopicInfo& t : wiring.topics) {
      if (t.producer == member) g.publish.push_back(wire_topic(t.name));
      const bool consumes =
          std::find(t.consumers.begin(), t.consumers.end(), member) != t.consumers.end();
      if (consumes && t.producer != member) g.subscribe.push_back(wire_topic(t.name));
    }
    grants.push_back(std::move(g));
  }
  grants.push_back({kCoordinatorIdentity,
                    {kGrantTopic, kScenarioTopic, kCtlAckTopic},
                    {kReportTopic, kCtlCommandTopic}});
  grants.push_back({kCtlIdentity, {kCtlCommandTopic}, {kCtlAckTopic}});
  return grants;
}

}  // namespace fdisim::dds::security
