// Taps: every local output of a pipeline published on its own best-effort
// topic for `feudalnav tap`, written only while a tap listens, so that an
// untapped run pays nothing and a tap reads shared messages without touching
// the run's data. Private to the framework.
#pragma once

#include <string>

#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/port.hpp"

namespace fn {

/// Publishes what `out` writes on `topic` while a reader is matched. The
/// writer lives as long as the participant.
void add_tap(OutputBase& out, DdsContext& dds, const std::string& topic);

}  // namespace fn
