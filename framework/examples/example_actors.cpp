// Small actors that exercise the framework without any navigation: the demo
// graphs in graphs/examples/ and the framework's tests and benchmarks use them.
// Actors that exist only for tests are in tests/framework/test_actors.cpp.
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include "feudalnav/framework/messages.hpp"
#include "feudalnav/framework/registry.hpp"

namespace fn::examples {

/// Writes start + tick * step + a seeded random jitter, so that outputs
/// depend on the episode seed and not on anything else.
class Counter : public Actor {
 public:
  Param<double> start{this, "start", 0.0, "first value"};
  Param<double> step{this, "step", 1.0, "increment per firing", Range{-1e6, 1e6}};
  Param<double> jitter{this, "jitter", 0.0, "amplitude of seeded random noise", Range{0.0, 1e6}};
  Input<fn_Scalar> feedback{this, "feedback", Optional{}};
  Output<fn_Scalar> count{this, "count"};

  void fire(FireContext& ctx) override {
    auto m = count.make();
    std::uniform_real_distribution<double> noise(-*jitter, *jitter);
    double fb = feedback.latest() ? feedback.latest()->value : 0.0;
    m->value = *start + ctx.tick() * *step + (*jitter > 0 ? noise(ctx.rng()) : 0.0) + 1e-3 * fb;
    count.write(m);
  }
};

/// Sums every value received; reports the sum and the ticks it fired at.
class Accumulator : public Actor {
 public:
  Input<fn_Scalar> value{this, "value"};
  Output<fn_Scalar> sum{this, "sum"};
  Param<int> end_at{this, "end_at", -1, "end the episode at this tick (-1: never)", Range{-1, 1e9}};
  Param<int> spin{this, "spin", 0, "busy-work iterations per firing (CPU-bound load)", Range{0, 1e9}};

  void reset(const EpisodeInfo&) override {
    total_ = 0;
    fired_.clear();
    seen_.clear();
  }
  void fire(FireContext& ctx) override {
    double x = 0;
    for (int i = 0; i < *spin; ++i) x += std::sin(double(i) * 1e-3 + total_);
    for (const auto& m : value.received()) {
      total_ += m->value;
      seen_ += (seen_.empty() ? "" : ",") + std::to_string(m->stamp.tick);
    }
    if (*spin > 0) total_ += x * 1e-12;
    fired_ += (fired_.empty() ? "" : ",") + std::to_string(ctx.tick());
    auto out = sum.make();
    out->value = total_;
    sum.write(out);
    ctx.report(name() + ".sum", total_);
    ctx.report(name() + ".fired", fired_);
    ctx.report(name() + ".seen", seen_);
    if (*end_at >= 0 && int(ctx.tick()) >= *end_at) ctx.end_episode("end_at");
  }

 private:
  double total_ = 0;
  std::string fired_, seen_;
};

/// Produces frames of seeded noise (RGB u8 or depth f32), like a camera.
class FrameSource : public Actor {
 public:
  Param<int> width{this, "width", 640, "pixels", Range{1, 16384}};
  Param<int> height{this, "height", 480, "pixels", Range{1, 16384}};
  Param<int> channels{this, "channels", 4, "values per pixel", Range{1, 64}};
  Param<bool> float_values{this, "float", false, "float32 values (depth) instead of uint8"};
  Param<int> end_at{this, "end_at", -1, "end the episode at this tick (-1: never)", Range{-1, 1e9}};
  Param<int> twice_at{this, "twice_at", -1,
                      "write a second frame at this tick (-1: never): over DDS, two samples for one tick",
                      Range{-1, 1e9}};
  Output<fn_Image> frame{this, "frame"};
  void fire(FireContext& ctx) override {
    if (int(ctx.tick()) == *twice_at) frame.write(make_image(1, 1, 1, 0));
    auto img = make_image(std::uint32_t(*width), std::uint32_t(*height), std::uint32_t(*channels),
                          *float_values ? 1 : 0);
    // Fill a few bytes per row from the RNG: cheap, yet seed-dependent.
    const std::size_t row = img->data._length / std::size_t(*height);
    for (int y = 0; y < *height; ++y) img->data._buffer[std::size_t(y) * row] = std::uint8_t(ctx.rng()() & 0xff);
    frame.write(img);
    if (*end_at >= 0 && int(ctx.tick()) >= *end_at) ctx.end_episode("end_at");
  }
};

/// Consumes frames; reports how many it saw and a checksum of their first bytes.
class FrameSink : public Actor {
 public:
  Input<fn_Image> frame{this, "frame"};
  Param<double> sleep_ms{this, "sleep_ms", 0.0, "wall-clock work per firing (free-running tests)", Range{0, 1e4}};
  void reset(const EpisodeInfo&) override { frames_ = 0, checksum_ = 0; }
  void fire(FireContext& ctx) override {
    for (const auto& f : frame.received()) {
      ++frames_;
      if (f->data._length) checksum_ = checksum_ * 31 + f->data._buffer[0];
    }
    if (*sleep_ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(*sleep_ms));
    ctx.report(name() + ".frames", double(frames_));
    ctx.report(name() + ".checksum", double(checksum_ % 1000003));
  }

 private:
  std::uint64_t frames_ = 0, checksum_ = 0;
};

}  // namespace fn::examples

FEUDALNAV_REGISTER_ACTOR(fn::examples::Counter, "Counter", "writes start + tick*step (+ seeded jitter)");
FEUDALNAV_REGISTER_ACTOR(fn::examples::Accumulator, "Accumulator", "sums received values; reports them");
FEUDALNAV_REGISTER_ACTOR(fn::examples::FrameSource, "FrameSource", "writes seeded image frames");
FEUDALNAV_REGISTER_ACTOR(fn::examples::FrameSink, "FrameSink", "consumes frames; reports a checksum");
