#include "dds_channel_reader.hpp"

#include <stdexcept>

#include "feudalnav/framework/run_agreement.hpp"

namespace fn {

DdsChannelReader::DdsChannelReader(const ConnectionSpec& spec, int producer, int output_index,
                                   std::string producer_group, const MessageType& type, dds_entity_t topic,
                                   std::shared_ptr<InputMailbox> mailbox)
    : spec_(&spec), producer_(producer), output_index_(output_index), producer_group_(std::move(producer_group)),
      type_(&type), topic_(topic), mailbox_(std::move(mailbox)) {}

void DdsChannelReader::open(DdsContext& dds, dds_entity_t waitset) {
  reader_.reset(dds.reader(topic_, spec_->qos));
  dds_waitset_attach(waitset, dds_create_readcondition(reader_.get(), DDS_ANY_STATE), 0);
}

void DdsChannelReader::take(RunAgreement* agreement, const EpisodeWindow& window, ArrivalCounts& counts) {
  for (auto& s : take_all(reader_.get(), *type_)) {
    if (agreement && !agreement->writes_for(producer_group_, reader_.get(), s.publication)) {
      ++counts.foreign[name()];
      continue;
    }
    const fn_Stamp st = stamp_of(s.message.get());
    if (window.late(st)) continue;
    if (!window.wanted(st)) {
      ++counts.ignored[name()];
      continue;
    }
    const TickKey key{st.episode, st.tick};
    if (!s.valid) {
      rejected_[key] = s.why;
      continue;
    }
    const bool delivered = window.in_episode && st.episode == window.current_episode && consumed_.count(st.tick);
    if (delivered || received_.count(key)) {
      const std::string why = "a second sample for episode " + std::to_string(st.episode) + ", tick " +
                              std::to_string(st.tick) + " on DDS channel " + name() +
                              " (another writer on the run's topic?)";
      if (delivered) {
        counts.conflict_once(why);
      } else {
        received_.erase(key);
        rejected_[key] = why;
      }
      continue;
    }
    received_[key] = std::move(s.message);
  }
}

void DdsChannelReader::deliver(const TickKey& key) {
  if (auto r = rejected_.find(key); r != rejected_.end())
    throw std::runtime_error("rejected a sample on DDS channel " + name() + ": " + r->second);
  mailbox_->push(received_[key]);
  received_.erase(key);
  consumed_.insert(key.second);
}

void DdsChannelReader::begin_episode(std::uint64_t episode) {
  consumed_.clear();
  for (auto it = received_.begin(); it != received_.end();)
    it = it->first.first < episode ? received_.erase(it) : std::next(it);
  for (auto it = rejected_.begin(); it != rejected_.end();)
    it = it->first.first < episode ? rejected_.erase(it) : std::next(it);
}

}  // namespace fn
