// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/component.h"
#include "runtime/dataflow.h"
#include "runtime/membership.h"
#include "runtime/ports.h"
#include "runtime/run_fingerprint.h"

namespace fdisim::runtime {

/// A component's step threw: which component, at which base step (what() is its message).
class StepFailure : public std::runtime_error {
 public:
  StepFailure(std::string component, std::int64_t step, const std::string& what)
      : std::runtime_error(what), component_(std::move(component)), step_(step) {}
  const std::string& component() const { return component_; }
  std::int64_t step() const { return step_; }

 private:
  std::string component_;
  std::int64_t step_;
};

/// Runs all components in one process over the in-process bus (`fdisim run`).
/// Per step: every due component in dependency order (producers of same-step edges first,
/// ties by name), then the step digests folded into the fingerprint.
class InProcessRunner final : public Ports {
 public:
  explicit InProcessRunner(std::uint64_t run_id) : run_id_(run_id) {}

  void add(std::unique_ptr<Component> component);
  /// Who is present at which step (components it does not name are always present); the
  /// runner steps a component only at the steps it is present, so its digest enters the
  /// fingerprint only for those. nullptr (default): everyone always.
  void set_membership(const Membership* membership) { membership_ = membership; }

  /// Checks the wiring of the components' declarations (check_dataflow), fixes the schedule
  /// and connects every component. Throws WiringError.
  void prepare();
  /// Runs base step k (call with k = 0, 1, 2, ... in order). A component that throws makes
  /// it throw StepFailure, naming that component.
  void step(std::int64_t k);
  /// Lets every component flush.
  void finish();

  std::uint64_t fingerprint() const { return fingerprint_.value(); }
  /// Component names in schedule order.
  std::vector<std::string> schedule() const;

 protected:
  TopicBinding& bind(const PortDecl& port) override;
  StepDigest& current_digest() override { return digests_[static_cast<std::size_t>(current_)]; }
  std::uint64_t run_id() const override { return run_id_; }

 private:
  std::uint64_t run_id_;
  std::vector<std::unique_ptr<Component>> components_;
  std::vector<StepDigest> digests_;
  std::map<std::string, std::unique_ptr<TopicBinding>, std::less<>> topics_;
  std::vector<int> schedule_;  ///< component indices in run order
  std::vector<int> by_name_;   ///< component indices in name order (fingerprint order)
  std::vector<std::uint64_t> name_hashes_;
  const Membership* membership_ = nullptr;
  std::vector<bool> has_stepped_;
  int current_ = -1;
  bool prepared_ = false;
  RunFingerprint fingerprint_;
};

}  // namespace fdisim::runtime
