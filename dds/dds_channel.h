// SPDX-License-Identifier: MIT
#pragma once

#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include "runtime/channel.h"

namespace fdisim::dds {

/// Where listeners hand samples over: one mutex and condition variable per process, shared by
/// every reader, so the stepping thread waits for "all inputs of step k AND grant k" at once.
///
/// The stepping thread names what it waits for (`wanted`, `wanted_step`) before it waits, and a
/// listener wakes it only for that sample (or a later one of the same topic): a member with
/// several inputs would otherwise be woken once per sample and find its step still blocked,
/// which costs a context switch per sample on a 2-core machine. The grant listener always
/// wakes it. No wake-up is lost: the name is set and the sample queued under `mutex`.
///
/// Lock order: a listener runs with its DataReader's own mutex held and then takes `mutex`, so
/// nothing may call into Fast DDS (matched status, take, write) while holding `mutex`.
struct Inbox {
  std::mutex mutex;
  std::condition_variable cv;
  /// The channel (DdsChannelBase) whose sample the stepping thread waits for; nullptr: any
  /// sample wakes it; kGrantOnly: only the grant does.
  const void* wanted = nullptr;
  std::int64_t wanted_step = 0;
  static inline const char kGrantOnlyTag = 0;
  static constexpr const void* kGrantOnly = &kGrantOnlyTag;

  /// Whether a sample of `channel` at `step` should wake the stepping thread (mutex held).
  bool wakes(const void* channel, std::int64_t step) const {
    return wanted == nullptr || (wanted == channel && step >= wanted_step);
  }
};

/// The type-erased side of a DDS-backed channel (not a ChannelBase itself: the binding owns the
/// channel through its runtime::Channel<T> base, so Input/Output can static_cast to it).
class DdsChannelBase {
 public:
  virtual ~DdsChannelBase() = default;
  virtual eprosima::fastdds::dds::TopicDataType* make_type() const = 0;
  virtual void set_writer(eprosima::fastdds::dds::DataWriter* writer) = 0;
  /// The listener to install on this topic's reader; it only moves samples into the inbox.
  virtual eprosima::fastdds::dds::DataReaderListener* listener() = 0;
  /// Moves samples handed over by the listener into the step store (caller holds inbox.mutex).
  virtual void absorb() = 0;
  /// Whether the sample of `step` is in the store (after absorb()).
  virtual bool has(std::int64_t step) const = 0;
  /// Drops samples of steps below `step` (never needed again).
  virtual void prune_below(std::int64_t step) = 0;
  /// Samples of steps > `step` are also kept for a local reader of our own output.
  virtual void keep_own_samples() = 0;
};

/// A topic over DDS: publish() writes the sample; a reader's listener takes every sample of
/// this run into a pending list; the stepping thread moves them into a map by step, and
/// find() looks up by step (arrival order never matters).
template <class T, class PubSubType>
class DdsChannel final : public runtime::Channel<T>, public DdsChannelBase {
 public:
  DdsChannel(Inbox* inbox, std::uint64_t run_id)
      : listener_(this), inbox_(inbox), run_id_(run_id) {}

  eprosima::fastdds::dds::TopicDataType* make_type() const override { return new PubSubType(); }
  void set_writer(eprosima::fastdds::dds::DataWriter* writer) override { writer_ = writer; }
  eprosima::fastdds::dds::DataReaderListener* listener() override { return &listener_; }
  void keep_own_samples() override { own_ = true; }

  void publish(std::int64_t step, const T& sample) override {
    if (writer_ == nullptr) throw std::logic_error("publish on a topic without writer");
    if (!writer_->write(const_cast<T*>(&sample))) {
      throw std::runtime_error("DDS write failed at step " + std::to_string(step) +
                               " (history full: a reader is not keeping up)");
    }
    if (own_) store_[step] = sample;
  }

  const T* find(std::int64_t step) const override {
    auto it = store_.find(step);
    return it == store_.end() ? nullptr : &it->second;
  }

  void absorb() override {
    for (auto& [step, sample] : pending_) store_[step] = std::move(sample);
    pending_.clear();
  }
  bool has(std::int64_t step) const override { return store_.count(step) != 0; }
  void prune_below(std::int64_t step) override {
    store_.erase(store_.begin(), store_.lower_bound(step));
  }

 private:
  class Listener final : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(DdsChannel* channel) : channel_(channel) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      channel_->take_all(reader);
    }

   private:
    DdsChannel* channel_;
  };

  // Middleware thread: take, filter by run id, hand over. No other work here.
  void take_all(eprosima::fastdds::dds::DataReader* reader) {
    eprosima::fastdds::dds::SampleInfo info;
    bool wake = false;
    const void* self = static_cast<const DdsChannelBase*>(this);
    while (reader->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || scratch_.header().run_id() != run_id_) continue;
      const auto step = static_cast<std::int64_t>(scratch_.header().step());
      std::lock_guard<std::mutex> lock(inbox_->mutex);
      pending_.emplace_back(step, scratch_);
      wake = wake || inbox_->wakes(self, step);
    }
    if (wake) inbox_->cv.notify_one();
  }

  Listener listener_;
  Inbox* inbox_;
  std::uint64_t run_id_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  bool own_ = false;
  T scratch_;                                        // listener thread only
  std::vector<std::pair<std::int64_t, T>> pending_;  // guarded by inbox_->mutex
  std::map<std::int64_t, T> store_;                  // stepping thread only
};

}  // namespace fdisim::dds
