// SPDX-License-Identifier: MIT
#include "runtime/dataflow.h"

#include <algorithm>
#include <map>
#include <set>

namespace fdisim::runtime {
namespace {

struct Topic {
  std::type_index type = typeid(void);
  int producer = -1;  // member index
};

struct Reader {
  int component;
  int producer;  // -1: none
  const PortDecl* port;
};

// Kahn's algorithm over same-step edges, ties broken by name. What is left over lies on or
// behind an algebraic loop, which is named.
std::vector<int> order(const std::vector<ComponentDecl>& m, const std::vector<Reader>& readers) {
  const std::size_t n = m.size();
  auto name = [&](int i) -> const std::string& { return m[static_cast<std::size_t>(i)].name; };
  std::vector<std::set<int>> successors(n);
  std::vector<int> indegree(n, 0);
  for (const Reader& r : readers) {
    const int p = r.producer;
    if (p < 0 || r.port->edge != Edge::same_step) continue;
    if (p == r.component) {
      throw WiringError("algebraic loop: component '" + name(p) + "' reads its own topic '" +
                        r.port->topic + "' at the same step (make the edge previous_step)");
    }
    if (successors[static_cast<std::size_t>(p)].insert(r.component).second) {
      ++indegree[static_cast<std::size_t>(r.component)];
    }
  }
  std::vector<int> ready;
  for (std::size_t i = 0; i < n; ++i) {
    if (indegree[i] == 0) ready.push_back(static_cast<int>(i));
  }
  std::vector<int> schedule;
  while (!ready.empty()) {
    std::sort(ready.begin(), ready.end(), [&](int a, int b) { return name(a) > name(b); });
    const int next = ready.back();  // the smallest name
    ready.pop_back();
    schedule.push_back(next);
    for (int s : successors[static_cast<std::size_t>(next)]) {
      if (--indegree[static_cast<std::size_t>(s)] == 0) ready.push_back(s);
    }
  }
  if (schedule.size() == n) return schedule;

  // Walk back along same-step edges from a blocked component until a name repeats.
  std::vector<int> path;
  int at = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (indegree[i] > 0) at = static_cast<int>(i);
  }
  std::vector<bool> seen(n, false);
  while (!seen[static_cast<std::size_t>(at)]) {
    seen[static_cast<std::size_t>(at)] = true;
    path.push_back(at);
    for (std::size_t p = 0; p < n; ++p) {
      if (indegree[p] > 0 && successors[p].count(at)) {
        at = static_cast<int>(p);
        break;
      }
    }
  }
  auto start = std::find(path.begin(), path.end(), at);
  std::vector<int> cycle(start, path.end());
  std::reverse(cycle.begin(), cycle.end());
  std::string loop;
  for (int c : cycle) loop += name(c) + " -> ";
  loop += name(cycle.front());
  throw WiringError("algebraic loop of same-step edges: " + loop +
                    " (one edge of every feedback loop must be previous_step)");
}

}  // namespace

const TopicInfo* Dataflow::topic(std::string_view name) const {
  for (const TopicInfo& t : topics) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

const ComponentDecl* Dataflow::member(std::string_view name) const {
  for (const ComponentDecl& m : members) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

Dataflow check_dataflow(std::vector<ComponentDecl> components) {
  Dataflow flow;
  flow.members = std::move(components);
  const std::vector<ComponentDecl>& m = flow.members;
  for (std::size_t i = 0; i < m.size(); ++i) {
    check_declaration(m[i]);
    for (std::size_t j = 0; j < i; ++j) {
      if (m[j].name == m[i].name) throw WiringError("two components are named '" + m[i].name + "'");
    }
  }
  std::map<std::string, Topic, std::less<>> topics;
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (const PortDecl& port : m[i].ports) {
      auto [it, added] = topics.emplace(port.topic, Topic{port.type, -1});
      if (!added && it->second.type != port.type) {
        throw WiringError("topic '" + port.topic + "' is used as " + type_name(port.type) +
                          " by component '" + m[i].name + "' but as " + type_name(it->second.type) +
                          " elsewhere");
      }
      if (port.direction != Direction::output) continue;
      if (it->second.producer >= 0) {
        throw WiringError("topic '" + port.topic + "' is published by both '" +
                          m[static_cast<std::size_t>(it->second.producer)].name + "' and '" +
                          m[i].name + "'");
      }
      it->second.producer = static_cast<int>(i);
    }
  }
  std::vector<Reader> readers;
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (const PortDecl& port : m[i].ports) {
      if (port.direction != Direction::input) continue;
      readers.push_back(
          Reader{static_cast<int>(i), topics.find(port.topic)->second.producer, &port});
    }
  }
  for (const Reader& r : readers) {
    if (r.producer < 0 && r.port->need == Need::required) {
      throw WiringError("component '" + m[static_cast<std::size_t>(r.component)].name +
                        "' reads topic '" + r.port->topic + "' that no component publishes");
    }
  }
  for (int i : order(m, readers)) flow.schedule.push_back(m[static_cast<std::size_t>(i)].name);

  for (const auto& [name, topic] : topics) {
    TopicInfo info;
    info.name = name;
    info.type = topic.type;
    if (topic.producer >= 0) {
      info.producer = m[static_cast<std::size_t>(topic.producer)].name;
      info.producer_divider = m[static_cast<std::size_t>(topic.producer)].rate_divider;
    }
    std::set<std::string> consumers;
    for (const Reader& r : readers) {
      if (r.port->topic == name) consumers.insert(m[static_cast<std::size_t>(r.component)].name);
    }
    info.consumers.assign(consumers.begin(), consumers.end());
    flow.topics.push_back(std::move(info));
  }
  return flow;
}

}  // namespace fdisim::runtime
