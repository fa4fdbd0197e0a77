// SPDX-License-Identifier: MIT
#include "runtime/in_process_runner.h"

#include <algorithm>
#include <cxxabi.h>
#include <set>

namespace fdisim::runtime {
namespace {

std::string type_name(std::type_index type) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string name = status == 0 && demangled ? demangled : type.name();
  std::free(demangled);
  return name;
}

}  // namespace

void InProcessRunner::add(std::unique_ptr<Component> component) {
  if (prepared_) throw std::logic_error("InProcessRunner::add after prepare()");
  for (const auto& c : components_) {
    if (c->name() == component->name()) {
      throw WiringError("two components are named '" + component->name() + "'");
    }
  }
  components_.push_back(std::move(component));
}

TopicBinding& InProcessRunner::bind(std::string_view topic, std::type_index type,
                                    ChannelMaker make) {
  auto it = topics_.find(topic);
  if (it == topics_.end()) {
    auto binding = std::make_unique<TopicBinding>();
    binding->name = std::string(topic);
    binding->type = type;
    binding->channel = make();
    it = topics_.emplace(binding->name, std::move(binding)).first;
  } else if (it->second->type != type) {
    throw WiringError("topic '" + std::string(topic) + "' is used as " + type_name(type) +
                      " by component '" + components_[static_cast<std::size_t>(current_)]->name() +
                      "' but as " + type_name(it->second->type) + " elsewhere");
  }
  return *it->second;
}

void InProcessRunner::declare_output(TopicBinding& binding) {
  if (binding.producer >= 0) {
    throw WiringError("topic '" + binding.name + "' is published by both '" +
                      components_[static_cast<std::size_t>(binding.producer)]->name() +
                      "' and '" + components_[static_cast<std::size_t>(current_)]->name() + "'");
  }
  binding.producer = current_;
  binding.producer_divider = components_[static_cast<std::size_t>(current_)]->rate_divider();
}

// One process steps every producer before its consumers: `use` changes nothing here.
void InProcessRunner::declare_input(TopicBinding& binding, Edge edge, Need need, Use) {
  consumers_.push_back(Consumer{&binding, current_, edge, need});
}

void InProcessRunner::prepare() {
  if (prepared_) return;
  digests_.assign(components_.size(), StepDigest{});
  has_stepped_.assign(components_.size(), false);
  for (std::size_t i = 0; i < components_.size(); ++i) {
    current_ = static_cast<int>(i);
    components_[i]->connect(*this);
  }
  current_ = -1;
  for (const Consumer& c : consumers_) {
    if (c.binding->producer < 0 && c.need == Need::required) {
      throw WiringError("component '" + components_[static_cast<std::size_t>(c.component)]->name() +
                        "' reads topic '" + c.binding->name + "' that no component publishes");
    }
  }
  order_schedule();

  by_name_.resize(components_.size());
  for (std::size_t i = 0; i < by_name_.size(); ++i) by_name_[i] = static_cast<int>(i);
  std::sort(by_name_.begin(), by_name_.end(), [&](int a, int b) {
    return components_[static_cast<std::size_t>(a)]->name() <
           components_[static_cast<std::size_t>(b)]->name();
  });
  name_hashes_.clear();
  for (const auto& c : components_) name_hashes_.push_back(fnv1a64(c->name()));
  prepared_ = true;
}

// Kahn's algorithm over same-step edges, ties broken by name so the order never depends on
// the order components were added. What is left over lies on or behind an algebraic loop.
void InProcessRunner::order_schedule() {
  const std::size_t n = components_.size();
  std::vector<std::set<int>> successors(n);
  std::vector<int> indegree(n, 0);
  for (const Consumer& c : consumers_) {
    const int p = c.binding->producer;
    if (p < 0 || c.edge != Edge::same_step || p == c.component) {
      if (p == c.component && c.edge == Edge::same_step) {
        throw WiringError("algebraic loop: component '" +
                          components_[static_cast<std::size_t>(p)]->name() +
                          "' reads its own topic '" + c.binding->name +
                          "' at the same step (make the edge previous_step)");
      }
      continue;
    }
    if (successors[static_cast<std::size_t>(p)].insert(c.component).second) {
      ++indegree[static_cast<std::size_t>(c.component)];
    }
  }
  auto by_name = [&](int a, int b) {
    return components_[static_cast<std::size_t>(a)]->name() >
           components_[static_cast<std::size_t>(b)]->name();
  };
  std::vector<int> ready;
  for (std::size_t i = 0; i < n; ++i) {
    if (indegree[i] == 0) ready.push_back(static_cast<int>(i));
  }
  schedule_.clear();
  while (!ready.empty()) {
    std::sort(ready.begin(), ready.end(), by_name);  // smallest name last
    const int next = ready.back();
    ready.pop_back();
    schedule_.push_back(next);
    for (int s : successors[static_cast<std::size_t>(next)]) {
      if (--indegree[static_cast<std::size_t>(s)] == 0) ready.push_back(s);
    }
  }
  if (schedule_.size() == n) return;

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
  std::string loop;
  auto start = std::find(path.begin(), path.end(), at);
  std::vector<int> cycle(start, path.end());
  std::reverse(cycle.begin(), cycle.end());
  for (int c : cycle) loop += components_[static_cast<std::size_t>(c)]->name() + " -> ";
  loop += components_[static_cast<std::size_t>(cycle.front())]->name();
  throw WiringError("algebraic loop of same-step edges: " + loop +
                    " (one edge of every feedback loop must be previous_step)");
}

void InProcessRunner::step(std::int64_t k) {
  for (int i : schedule_) {
    Component& c = *components_[static_cast<std::size_t>(i)];
    if (k % c.rate_divider() != 0) continue;
    if (membership_) {
      if (!membership_->present(c.name(), k)) continue;
      std::vector<bool>::reference stepped = has_stepped_[static_cast<std::size_t>(i)];
      if (stepped && membership_->joins_at(c.name(), k)) c.rejoin(k);
      stepped = true;
    }
    c.step(k);
  }
  for (int i : by_name_) {
    StepDigest& d = digests_[static_cast<std::size_t>(i)];
    if (d.published()) fingerprint_.fold(k, name_hashes_[static_cast<std::size_t>(i)], d.take());
  }
}

void InProcessRunner::finish() {
  for (int i : schedule_) components_[static_cast<std::size_t>(i)]->finish();
}

std::vector<std::string> InProcessRunner::schedule() const {
  std::vector<std::string> names;
  for (int i : schedule_) names.push_back(components_[static_cast<std::size_t>(i)]->name());
  return names;
}

std::vector<InProcessRunner::TopicInfo> InProcessRunner::topic_infos() const {
  std::vector<TopicInfo> infos;
  for (const auto& [name, binding] : topics_) {
    TopicInfo info;
    info.name = name;
    if (binding->producer >= 0) {
      info.producer = components_[static_cast<std::size_t>(binding->producer)]->name();
      info.producer_divider = binding->producer_divider;
    }
    std::set<std::string> consumers;
    for (const Consumer& c : consumers_) {
      if (c.binding == binding.get()) {
        consumers.insert(components_[static_cast<std::size_t>(c.component)]->name());
      }
    }
    info.consumers.assign(consumers.begin(), consumers.end());
    infos.push_back(std::move(info));
  }
  return infos;
}

}  // namespace fdisim::runtime
