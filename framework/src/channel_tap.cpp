#include "channel_tap.hpp"

namespace fn {

void add_tap(OutputBase& out, DdsContext& dds, const std::string& topic) {
  QosSpec q;
  q.reliable = false;
  q.keep_all = false;
  q.history_depth = 1;
  const dds_entity_t w = dds.writer(dds.topic(out.type(), topic), q);
  out.add_sink([w](const std::shared_ptr<const void>& m) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(w, &st) == DDS_RETCODE_OK && st.current_count > 0) dds_write(w, m.get());
  });
}

}  // namespace fn
