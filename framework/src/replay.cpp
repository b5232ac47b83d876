#include "feudalnav/framework/replay.hpp"

#include <stdexcept>

#include "feudalnav/framework/recorder.hpp"

namespace fn {

std::shared_ptr<const ReplayIndex> ReplayIndex::load(const std::string& path) {
  auto index = std::make_shared<ReplayIndex>();
  index->path_ = path;
  for (auto& r : read_recording(path)) {
    const fn_Stamp st = stamp_of(r.message.get());
    const std::string actor = r.channel.substr(0, r.channel.find('.'));
    index->messages_[r.channel][{st.episode, st.tick}].push_back(std::move(r.message));
    auto& last = index->last_tick_[actor][st.episode];
    last = std::max(last, st.tick);
  }
  return index;
}

const std::vector<std::shared_ptr<const void>>* ReplayIndex::at(const std::string& channel, std::uint64_t episode,
                                                                 std::uint32_t tick) const {
  auto c = messages_.find(channel);
  if (c == messages_.end()) return nullptr;
  auto m = c->second.find({episode, tick});
  return m == c->second.end() ? nullptr : &m->second;
}

long ReplayIndex::last_tick(const std::string& actor, std::uint64_t episode) const {
  auto a = last_tick_.find(actor);
  if (a == last_tick_.end()) return -1;
  auto e = a->second.find(episode);
  return e == a->second.end() ? -1 : long(e->second);
}

std::set<std::string> ReplayIndex::channels_of(const std::string& actor) const {
  std::set<std::string> out;
  for (const auto& [channel, m] : messages_)
    if (channel.substr(0, channel.find('.')) == actor) out.insert(channel);
  return out;
}

namespace {

class ReplayActor : public Actor {
 public:
  ReplayActor(const Actor& original, const std::string& name, std::shared_ptr<const ReplayIndex> recording)
      : recording_(std::move(recording)) {
    set_name(name);
    for (const OutputBase* o : original.outputs()) {
      outputs_.push_back(std::make_unique<OutputBase>(this, o->name(), o->type(), o->privileged()));
      channels_.push_back(name + "." + o->name());  // built once, not per tick
    }
  }
  bool is_agent() const override { return false; }
  void fire(FireContext& ctx) override {
    for (std::size_t i = 0; i < outputs_.size(); ++i)
      if (const auto* msgs = recording_->at(channels_[i], ctx.episode().id, ctx.tick()))
        for (const auto& m : *msgs) emit(*outputs_[i], m);
    const long last = recording_->last_tick(name(), ctx.episode().id);
    if (last < 0) throw std::runtime_error("recording " + recording_->path() + " holds no message of '" + name() +
                                           "' for episode " + std::to_string(ctx.episode().id));
    if (long(ctx.tick()) >= last) ctx.end_episode("recording ended");
  }

 private:
  // Recorded messages are immutable and already stamped with this episode
  // and tick; hand the same object on (a copy only to restamp would be waste).
  void emit(OutputBase& out, const std::shared_ptr<const void>& m) {
    out.write_erased(std::const_pointer_cast<void>(m));
  }
  std::shared_ptr<const ReplayIndex> recording_;
  std::vector<std::unique_ptr<OutputBase>> outputs_;
  std::vector<std::string> channels_;  ///< "actor.port" of each output, the recording's key
};

}  // namespace

std::unique_ptr<Actor> make_replay_actor(const Actor& original, const std::string& name,
                                         std::shared_ptr<const ReplayIndex> recording) {
  if (recording->channels_of(name).empty())
    throw std::runtime_error("recording " + recording->path() + " holds no channel of actor '" + name +
                             "' (was it recorded with `run --record`?)");
  return std::make_unique<ReplayActor>(original, name, std::move(recording));
}

}  // namespace fn
