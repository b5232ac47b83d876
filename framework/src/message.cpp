#include "feudalnav/framework/message.hpp"

#include <cstring>
#include <map>
#include <mutex>

namespace fn {
namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, const MessageType*>& registry() {
  static std::map<std::string, const MessageType*> r;
  return r;
}
}  // namespace

const MessageType* find_message_type(const std::string& name) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second;
}

bool register_message_type(const MessageType* type) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[type->name] = type;
  return true;
}

std::shared_ptr<void> make_message(const MessageType& type) {
  const dds_topic_descriptor_t* desc = type.descriptor;
  void* sample = dds_alloc(desc->m_size);  // zeroed by Cyclone
  return std::shared_ptr<void>(sample, [desc](void* p) { dds_sample_free(p, desc, DDS_FREE_ALL); });
}

void assign_string(char*& member, const std::string& s) {
  if (member) dds_free(member);
  member = static_cast<char*>(dds_alloc(s.size() + 1));
  std::memcpy(member, s.c_str(), s.size() + 1);
}

namespace detail {
std::string no_summary(const void*) { return ""; }
bool not_an_image(const void*, int&, int&, int&, int&, const std::uint8_t*&) { return false; }
std::string always_valid(const void*) { return ""; }
}  // namespace detail

}  // namespace fn
