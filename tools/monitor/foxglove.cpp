// The monitor's drawn views on a Foxglove connection (views.hpp).
#include <chrono>
#include <memory>
#include <vector>

#include "monitor/views.hpp"

namespace fn::tools {

void connect_views_to_foxglove(LiveViews& views, std::shared_ptr<FoxgloveServer> foxglove, int panes) {
  auto ids = std::make_shared<std::vector<std::vector<std::uint32_t>>>(std::size_t(panes));
  const std::vector<bool> drawable = views.drawable();
  const auto& names = LiveViews::view_names();
  for (int p = 0; p < panes; ++p)
    for (std::size_t v = 0; v < names.size(); ++v)  // 0: a view this graph never fills, not advertised
      (*ids)[std::size_t(p)].push_back(!drawable[v] ? 0
                                                    : foxglove->add_channel("/p" + std::to_string(p) + "/views/" + names[v],
                                                                            "foxglove::CompressedImage", foxglove_image_idl()));
  auto id_of = [ids](int pane, int view) -> std::uint32_t {
    return pane < 0 || std::size_t(pane) >= ids->size() ? 0 : (*ids)[std::size_t(pane)][std::size_t(view)];
  };
  auto wanted = [foxglove, id_of](int pane, int view) {
    const std::uint32_t id = id_of(pane, view);
    return id != 0 && foxglove->subscribed(id);
  };
  views.add_view_listener([foxglove, id_of](int pane, int view, std::uint64_t, const std::string& jpeg) {
    const std::uint32_t id = id_of(pane, view);
    if (id == 0) return;
    const auto ns = std::uint64_t(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                      std::chrono::system_clock::now().time_since_epoch())
                                      .count());
    foxglove->publish(id, ns, foxglove_compressed_image(ns, LiveViews::view_names()[std::size_t(view)], "jpeg", jpeg));
  }, wanted);
}

}  // namespace fn::tools
