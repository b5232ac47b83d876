#include "feudalnav/framework/port.hpp"

#include "feudalnav/framework/actor.hpp"

namespace fn {

void InputMailbox::push(std::shared_ptr<const void> msg) {
  std::unique_lock<std::mutex> lock(mutex);
  if (policy == QueuePolicy::Block) {
    space_or_data.wait(lock, [&] { return queue.size() < depth || closing; });
    if (closing) return;
  } else if (queue.size() >= depth) {
    queue.pop_front();
    ++dropped;
  }
  latest = msg;
  queue.push_back(std::move(msg));
  ++received;
  fresh = true;
  lock.unlock();
  space_or_data.notify_all();
}

void InputMailbox::clear() {
  std::lock_guard<std::mutex> lock(mutex);
  queue.clear();
  latest.reset();
  fresh = false;
}

PortBase::PortBase(Actor* owner, std::string name, const MessageType& type, bool is_input, bool required,
                   bool privileged, int index)
    : owner_(owner), name_(std::move(name)), type_(&type), is_input_(is_input), required_(required),
      privileged_(privileged), index_(index) {}

InputBase::InputBase(Actor* owner, std::string name, const MessageType& type, bool required)
    : PortBase(owner, std::move(name), type, true, required, false, int(owner->inputs().size())) {
  owner->add_input(this);
}

OutputBase::OutputBase(Actor* owner, std::string name, const MessageType& type, bool privileged)
    : PortBase(owner, std::move(name), type, false, false, privileged, int(owner->outputs().size())) {
  owner->add_output(this);
}

void InputBase::begin_firing() {
  view_.clear();
  if (!mailbox_) return;
  {
    std::lock_guard<std::mutex> lock(mailbox_->mutex);
    view_.assign(mailbox_->queue.begin(), mailbox_->queue.end());
    mailbox_->queue.clear();
  }
  mailbox_->space_or_data.notify_all();
}

std::shared_ptr<const void> InputBase::latest_erased() const {
  if (!mailbox_) return nullptr;
  std::lock_guard<std::mutex> lock(mailbox_->mutex);
  return mailbox_->latest;
}

void OutputBase::write_erased(std::shared_ptr<void> msg) {
  stamp_of(msg.get()) = owner_->current_stamp;
  owner_->outputs_written |= (1ull << index());
  std::shared_ptr<const void> shared = std::move(msg);
  for (const auto& sink : sinks_) sink(shared);
}

}  // namespace fn
