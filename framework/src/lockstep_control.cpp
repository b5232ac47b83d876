#include "lockstep_control.hpp"

#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/run_agreement.hpp"

namespace fn {

LockstepControl::LockstepControl(const GraphSpec& graph, std::vector<bool> local)
    : graph_(graph), local_(std::move(local)) {
  for (std::size_t i = 0; i < graph.actors.size(); ++i) index_[graph.actors[i].name] = int(i);
}

void LockstepControl::publish(DdsContext& dds, const std::string& topic, const std::string& group) {
  topic_ = topic;
  const dds_entity_t t = dds.topic(message_type<fn_ActorDone>(), topic);
  const dds_entity_t w = dds.writer(t, QosSpec{}, dds.publisher(group));  // reliable, keep-all
  // Matched by every other group's reader (not by this process's own).
  std::vector<std::string> others;
  for (const auto& g : graph_.groups())
    if (g != group) others.push_back(g);
  writer_ = std::make_unique<DdsChannelWriter>(w, topic, int(others.size()), others);
}

void LockstepControl::open(DdsContext& dds, dds_entity_t waitset) {
  QosSpec q;  // reliable, keep-all
  // Not its own records: a reader of this process on a topic it writes can
  // fill, and a write that then times out has already gone to the other
  // processes, so that writing it again would duplicate it there.
  q.ignore_local = true;
  reader_.reset(dds.reader(dds.topic(message_type<fn_ActorDone>(), topic_), q, dds.subscriber("*")));  // every group's
  dds_waitset_attach(waitset, dds_create_readcondition(reader_.get(), DDS_ANY_STATE), 0);
}

void LockstepControl::take(RunAgreement* agreement, const EpisodeWindow& window, ArrivalCounts& counts) {
  if (!reader_) return;
  for (auto& s : take_all(reader_.get(), message_type<fn_ActorDone>())) {
    if (!s.valid) continue;
    const auto* d = static_cast<const fn_ActorDone*>(s.message.get());
    // A record counts only from the process of the actor's own group.
    if (agreement && (!d->actor || !index_.count(d->actor) ||
                      !agreement->writes_for(graph_.group_of(d->actor), reader_.get(), s.publication))) {
      ++counts.foreign["control"];
      continue;
    }
    if (window.late(d->stamp)) continue;
    if (!window.wanted(d->stamp)) {
      ++counts.ignored["control"];
      continue;
    }
    if (!window.in_episode || d->stamp.episode > window.current_episode) {
      early_[d->stamp.episode].push_back(s.message);
      continue;
    }
    apply(*d, counts);
  }
}

void LockstepControl::apply(const fn_ActorDone& d, ArrivalCounts& counts) {
  auto it = index_.find(d.actor ? d.actor : "");
  if (it == index_.end() || local_[std::size_t(it->second)]) return;  // junk, or a record for one of ours
  if (done_[it->second].count(d.stamp.tick)) {
    // Its process announced this (actor, tick) already: the lockstep cannot tell which to believe.
    counts.conflict_once("a second lockstep record for actor '" + it->first + "' in episode " +
                         std::to_string(d.stamp.episode) + ", tick " + std::to_string(d.stamp.tick) +
                         " on DDS topic " + topic_);
    return;
  }
  done_[it->second][d.stamp.tick] = DoneRecord{d.outputs_written, d.end_episode, d.failed, d.error ? d.error : ""};
}

void LockstepControl::begin_episode(std::uint64_t episode, ArrivalCounts& counts) {
  done_.clear();
  if (auto f = early_.find(episode); f != early_.end()) {
    for (auto& m : f->second) apply(*static_cast<const fn_ActorDone*>(m.get()), counts);
    early_.erase(f);
  }
  for (auto it = early_.begin(); it != early_.end();) it = it->first < episode ? early_.erase(it) : std::next(it);
}

void LockstepControl::record(int actor, std::uint64_t episode, std::uint32_t tick, DoneRecord r, WriteWait& wait) {
  if (writer_) {
    fn_ActorDone d{};
    d.stamp.episode = episode;
    d.stamp.tick = tick;
    d.actor = const_cast<char*>(graph_.actors[std::size_t(actor)].name.c_str());
    d.outputs_written = r.bits;
    d.end_episode = r.end;
    d.failed = r.failed;
    d.error = const_cast<char*>(r.error.c_str());
    done_[actor][tick] = r;
    writer_->write(&d, wait);
    return;
  }
  done_[actor][tick] = std::move(r);
}

const DoneRecord* LockstepControl::find(int actor, std::uint32_t tick) const {
  const auto a = done_.find(actor);
  if (a == done_.end()) return nullptr;
  const auto t = a->second.find(tick);
  return t == a->second.end() ? nullptr : &t->second;
}

}  // namespace fn
