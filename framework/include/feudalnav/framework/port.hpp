// Typed ports. An actor declares them as members:
//
//   Input<fn_Image>  observation{this, "observation"};
//   Output<fn_Image> map{this, "map"};
//   Output<Pose>     ground_truth{this, "ground_truth", Privileged{}};
//
// An input holds the latest message it has seen (sample-and-hold across
// ticks) and the messages received since the actor last fired (bounded queue,
// see QueuePolicy). Outputs stamp what is written with the current episode and
// tick and hand the same immutable object to every reader.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "feudalnav/framework/message.hpp"

namespace fn {

class Actor;

/// What a full input queue does to the next message.
enum class QueuePolicy {
  DropOldest,  ///< drop the oldest queued message (counted in `dropped`); the writer never waits
  Block,       ///< the writer waits until the reader fires (free-running mode only)
};

/// Marks an input as optional (may stay unconnected).
struct Optional {};
/// Marks an output as privileged (ground truth): agent actors may not read it.
struct Privileged {};

/// The consumer end of one connection; owned by the pipeline, shared with the port.
struct InputMailbox {
  std::size_t depth = 8;
  QueuePolicy policy = QueuePolicy::DropOldest;
  std::mutex mutex;  // free-running mode: writer and reader are on different threads
  std::condition_variable space_or_data;
  std::deque<std::shared_ptr<const void>> queue;  // received since the reader last fired
  std::shared_ptr<const void> latest;
  std::uint64_t received = 0, dropped = 0;
  bool closing = false;  // set at shutdown: blocked writers give up
  bool fresh = false;    // a message arrived during the current tick (lockstep)

  /// Delivers one message according to the policy (blocks for Block).
  void push(std::shared_ptr<const void> msg);
  /// Clears state at an episode boundary.
  void clear();
};

/// Type-erased port, as the framework sees it.
class PortBase {
 public:
  PortBase(Actor* owner, std::string name, const MessageType& type, bool is_input, bool required, bool privileged,
           int index);
  virtual ~PortBase() = default;
  const std::string& name() const { return name_; }
  const MessageType& type() const { return *type_; }
  bool is_input() const { return is_input_; }
  bool required() const { return required_; }
  bool privileged() const { return privileged_; }
  int index() const { return index_; }  ///< declaration order among the actor's inputs or outputs
  Actor& owner() const { return *owner_; }

 protected:
  Actor* owner_;

 private:
  std::string name_;
  const MessageType* type_;
  bool is_input_, required_, privileged_;
  int index_;
};

class InputBase : public PortBase {
 public:
  InputBase(Actor* owner, std::string name, const MessageType& type, bool required);
  /// Connects the port to its mailbox (done by the pipeline).
  void bind(std::shared_ptr<InputMailbox> mailbox) { mailbox_ = std::move(mailbox); }
  bool connected() const { return mailbox_ != nullptr; }
  /// Moves the queue into the view the actor sees during its firing.
  void begin_firing();
  std::shared_ptr<const void> latest_erased() const;
  /// The messages received since the actor last fired, oldest first (untyped: Input<T>::received()).
  const std::vector<std::shared_ptr<const void>>& received_erased() const { return view_; }

 protected:
  std::shared_ptr<InputMailbox> mailbox_;
  std::vector<std::shared_ptr<const void>> view_;
  bool fresh_view_ = false;
};

/// A typed input port.
template <class T>
class Input : public InputBase {
 public:
  Input(Actor* owner, std::string name) : InputBase(owner, std::move(name), message_type<T>(), true) {}
  Input(Actor* owner, std::string name, Optional)
      : InputBase(owner, std::move(name), message_type<T>(), false) {}

  /// The most recent message ever received this episode, or null.
  Msg<T> latest() const { return std::static_pointer_cast<const T>(latest_erased()); }
  /// Messages received since this actor last fired, oldest first.
  std::vector<Msg<T>> received() const {
    std::vector<Msg<T>> out;
    out.reserve(view_.size());
    for (const auto& m : view_) out.push_back(std::static_pointer_cast<const T>(m));
    return out;
  }
  /// True if a message arrived since this actor last fired.
  bool fresh() const { return !view_.empty(); }
};

class OutputBase : public PortBase {
 public:
  OutputBase(Actor* owner, std::string name, const MessageType& type, bool privileged);
  /// Where written messages go (set by the pipeline): one sink per connection.
  void add_sink(std::function<void(const std::shared_ptr<const void>&)> sink) { sinks_.push_back(std::move(sink)); }
  void clear_sinks() { sinks_.clear(); }
  /// Stamps and delivers an erased message.
  void write_erased(std::shared_ptr<void> msg);

 private:
  std::vector<std::function<void(const std::shared_ptr<const void>&)>> sinks_;
};

/// A typed output port.
template <class T>
class Output : public OutputBase {
 public:
  Output(Actor* owner, std::string name) : OutputBase(owner, std::move(name), message_type<T>(), false) {}
  Output(Actor* owner, std::string name, Privileged)
      : OutputBase(owner, std::move(name), message_type<T>(), true) {}
  /// A fresh zeroed message to fill and write.
  std::shared_ptr<T> make() const { return make_message<T>(); }
  /// Stamps `msg` with the current episode and tick and hands it to every reader.
  /// The message must not be modified afterwards.
  void write(std::shared_ptr<T> msg) { write_erased(std::static_pointer_cast<void>(std::move(msg))); }
};

}  // namespace fn
