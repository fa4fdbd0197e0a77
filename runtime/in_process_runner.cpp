// SPDX-License-Identifier: MIT
#include "runtime/in_process_runner.h"

#include <algorithm>

namespace fdisim::runtime {

void InProcessRunner::add(std::unique_ptr<Component> component) {
  if (prepared_) throw std::logic_error("InProcessRunner::add after prepare()");
  for (const auto& c : components_) {
    if (c->name() == component->name()) {
      throw WiringError("two components are named '" + component->name() + "'");
    }
  }
  components_.push_back(std::move(component));
}

TopicBinding& InProcessRunner::bind(const PortDecl& port) {
  return *topics_.find(port.topic)->second;
}

void InProcessRunner::prepare() {
  if (prepared_) return;
  std::vector<ComponentDecl> declarations;
  for (const auto& c : components_) declarations.push_back(c->declaration());
  const Dataflow flow = check_dataflow(std::move(declarations));

  std::map<std::string, int, std::less<>> index;
  for (std::size_t i = 0; i < components_.size(); ++i)
    index[components_[i]->name()] = static_cast<int>(i);
  for (const TopicInfo& t : flow.topics) {
    auto binding = std::make_unique<TopicBinding>();
    binding->name = t.name;
    binding->type = t.type;
    for (const auto& c : components_) {
      for (const PortDecl& port : c->declaration().ports) {
        if (!binding->channel && port.topic == t.name) binding->channel = port.make_ring();
      }
    }
    if (!t.producer.empty()) {
      binding->producer = index.at(t.producer);
      binding->producer_divider = t.producer_divider;
    }
    topics_.emplace(t.name, std::move(binding));
  }
  schedule_.clear();
  for (const std::string& name : flow.schedule) schedule_.push_back(index.at(name));

  digests_.assign(components_.size(), StepDigest{});
  has_stepped_.assign(components_.size(), false);
  for (std::size_t i = 0; i < components_.size(); ++i) {
    current_ = static_cast<int>(i);
    Ports::connect(*components_[i]);
  }
  current_ = -1;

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
    try {
      c.step(k);
    } catch (const std::exception& e) {
      throw StepFailure(c.name(), k, e.what());
    }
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

}  // namespace fdisim::runtime
