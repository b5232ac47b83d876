#include "dds_channel_writer.hpp"

#include <algorithm>

#include "feudalnav/framework/run_agreement.hpp"

namespace fn {

DdsChannelWriter::DdsChannelWriter(dds_entity_t writer, std::string topic, int expected_readers,
                                   std::vector<std::string> reader_groups)
    : writer_(writer), topic_(std::move(topic)), expected_readers_(expected_readers),
      reader_groups_(std::move(reader_groups)) {}

void DdsChannelWriter::write(const void* sample, WriteWait& wait) {
  for (;;) {
    const auto attempt = std::chrono::steady_clock::now();
    const dds_return_t rc = dds_write(writer_.get(), sample);
    const auto took = std::chrono::steady_clock::now() - attempt;
    wait.blocked_in_episode += took;
    if (took > std::chrono::milliseconds(2)) {  // an unblocked write takes microseconds
      blocked_seconds_ += std::chrono::duration<double>(took).count();
      if (blocked_readers_.empty() || took > std::chrono::milliseconds(50))
        blocked_readers_ = stalled_readers(wait.agreement);
    }
    if (rc != DDS_RETCODE_OK && rc != DDS_RETCODE_TIMEOUT)
      throw std::runtime_error("DDS write on " + topic_ + " failed: " + dds_strretcode(rc));
    if (wait.blocked_in_episode > wait.peer_timeout)
      throw PeerLost("writing on DDS topic " + topic_ + " has been blocked for " +
                     std::to_string(wait.peer_timeout.count() / 1000) +
                     " s in this episode by a reader that takes no samples (" + stalled_readers(wait.agreement) + ")");
    if (rc == DDS_RETCODE_OK) return;
    if (wait.agreement) wait.agreement->check_peers();
    // The full queue may be this process's own reader (the control topic's
    // echo, filled by a burst from elsewhere): only this thread takes from it.
    if (wait.poll) wait.poll();
  }
}

bool DdsChannelWriter::readers_ready(RunAgreement* agreement) const {
  if (agreement && !reader_groups_.empty()) {
    for (const auto& g : reader_groups_)
      if (!agreement->matched_by(g, writer_.get())) return false;
    return true;
  }
  dds_publication_matched_status_t st;
  return dds_get_publication_matched_status(writer_.get(), &st) == DDS_RETCODE_OK &&
         int(st.current_count) >= expected_readers_;
}

std::string DdsChannelWriter::stalled_readers(RunAgreement* agreement) const {
  dds_instance_handle_t handles[16];
  const dds_return_t n = dds_get_matched_subscriptions(writer_.get(), handles, 16);
  if (n <= 0) return "no reader matched now";
  std::string out = std::to_string(n) + " matched reader(s):";
  for (int i = 0; i < std::min<int>(n, 16); ++i) {
    dds_builtintopic_endpoint_t* ep = dds_get_matched_subscription_data(writer_.get(), handles[i]);
    if (!ep) continue;
    std::string whose;
    if (agreement) {
      const std::string group = agreement->group_of_participant(ep->participant_key);
      whose = group.empty() ? " (not a process of this run)" : " (deploy group '" + group + "')";
    }
    out += std::string(i ? "," : "") + " participant " + guid_text(ep->participant_key) + whose;
    dds_builtintopic_free_endpoint(ep);
  }
  return out;
}

}  // namespace fn
