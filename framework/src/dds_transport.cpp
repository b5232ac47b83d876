#include "feudalnav/framework/dds_transport.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <stdexcept>

#include "feudalnav/framework/messages.hpp"

namespace fn {

namespace {
void check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("DDS: " + what + ": " + dds_strretcode(rc));
}
}  // namespace

std::string topic_safe(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  return out;
}

std::string tap_topic(const std::string& run, const std::string& actor, const std::string& port) {
  return "fn_tap_" + topic_safe(run) + "_" + topic_safe(actor) + "_" + topic_safe(port);
}

std::string guid_text(const dds_guid_t& guid) {
  std::string out;
  char b[3];
  for (unsigned char c : guid.v) {
    std::snprintf(b, sizeof b, "%02x", c);
    out += b;
  }
  return out;
}

namespace {
/// Cyclone's configuration of a domain this process creates, unless the user
/// gives one (CYCLONEDDS_URI): a socket receive buffer of up to 8 MB, which
/// the kernel caps at net.core.rmem_max. With the default (about 200 KB) a
/// 640x480 RGB-D frame (2.15 MB) in lockstep loses fragments at nearly every
/// tick and waits for their repair: 16x slower (docs/BENCHMARKS.md). And
/// participant announcements every second rather than Cyclone's 30 s: a
/// process that missed a peer's first announcement (both starting at once on
/// a loaded machine) finds it within a second, not after the peer timeout.
constexpr const char* kDomainConfig =
    "<Internal><SocketReceiveBufferSize max=\"8MB\"/></Internal><Discovery><SPDPInterval>1s</SPDPInterval></Discovery>";

/// The domains this process configured, with the number of DdsContexts on
/// each: a domain is created with kDomainConfig by the first and deleted with
/// the last (deleting a domain deletes every participant on it, and it must go
/// before the process exits: DDS Security's threads use OpenSSL, which exit
/// handlers tear down).
struct ConfiguredDomains {
  std::mutex mutex;
  std::map<dds_domainid_t, std::pair<dds_entity_t, int>> domains;  ///< id -> (entity or 0, contexts)
};
ConfiguredDomains& configured_domains() {
  static ConfiguredDomains d;
  return d;
}

void enter_domain(dds_domainid_t id) {
  auto& d = configured_domains();
  std::lock_guard<std::mutex> lock(d.mutex);
  auto& [entity, count] = d.domains[id];
  if (count++ == 0 && !std::getenv("CYCLONEDDS_URI")) {
    entity = dds_create_domain(id, kDomainConfig);
    if (entity < 0) entity = 0;  // it exists already (made by someone else): use it as it is
  }
}

void leave_domain(dds_domainid_t id) {
  auto& d = configured_domains();
  std::lock_guard<std::mutex> lock(d.mutex);
  auto it = d.domains.find(id);
  if (it == d.domains.end() || --it->second.second > 0) return;
  if (it->second.first > 0) dds_delete(it->second.first);
  d.domains.erase(it);
}
}  // namespace

DdsContext::DdsContext(int domain, const dds_qos_t* qos) : domain_(domain) {
  enter_domain(static_cast<dds_domainid_t>(domain));
  participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), qos, nullptr);
  if (participant_ < 0) {
    leave_domain(static_cast<dds_domainid_t>(domain));
    check(participant_, "cannot create participant");
  }
}

DdsContext::~DdsContext() {
  dds_delete(participant_);
  leave_domain(static_cast<dds_domainid_t>(domain_));
}

dds_entity_t DdsContext::topic(const MessageType& type, const std::string& name) {
  return topic(type.descriptor, name);
}

dds_entity_t DdsContext::topic(const dds_topic_descriptor_t* desc, const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  dds_entity_t t = dds_create_topic(participant_, desc, name.c_str(), nullptr, nullptr);
  check(t, "cannot create topic " + name);
  topics_[name] = t;
  return t;
}

static dds_qos_t* make_qos(const QosSpec& q) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_MSECS(200));
  if (q.keep_all) {
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    // Bounded so that a stalled reader applies back-pressure instead of
    // growing the writer's memory without end.
    dds_qset_resource_limits(qos, 64, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.history_depth);
  }
  if (q.ignore_local) dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);
  return qos;
}

dds_entity_t DdsContext::writer(dds_entity_t topic, const QosSpec& q, dds_entity_t parent) {
  dds_qos_t* qos = make_qos(q);
  dds_entity_t w = dds_create_writer(parent ? parent : participant_, topic, qos, nullptr);
  dds_delete_qos(qos);
  check(w, "cannot create writer");
  return w;
}

namespace {
/// A publisher or subscriber of `participant` in DDS partition `partition`.
dds_entity_t partitioned(dds_entity_t participant, const std::string& partition, bool publisher) {
  dds_qos_t* qos = dds_create_qos();
  const char* names[] = {partition.c_str()};
  dds_qset_partition(qos, 1, names);
  const dds_entity_t e = publisher ? dds_create_publisher(participant, qos, nullptr)
                                   : dds_create_subscriber(participant, qos, nullptr);
  dds_delete_qos(qos);
  check(e, std::string("cannot create a ") + (publisher ? "publisher" : "subscriber") + " in DDS partition " + partition);
  return e;
}
}  // namespace

dds_entity_t DdsContext::publisher(const std::string& partition) { return partition_entity(publishers_, partition, true); }

dds_entity_t DdsContext::subscriber(const std::string& partition) { return partition_entity(subscribers_, partition, false); }

dds_entity_t DdsContext::partition_entity(std::map<std::string, dds_entity_t>& made, const std::string& partition,
                                          bool publisher) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = made.find(partition); it != made.end()) return it->second;
  const dds_entity_t e = partitioned(participant_, partition, publisher);  // throws before anything is kept
  made[partition] = e;
  return e;
}

dds_entity_t DdsContext::reader(dds_entity_t topic, const QosSpec& q, dds_entity_t parent) {
  dds_qos_t* qos = make_qos(q);
  dds_entity_t r = dds_create_reader(parent ? parent : participant_, topic, qos, nullptr);
  dds_delete_qos(qos);
  check(r, "cannot create reader");
  return r;
}

std::vector<TakenSample> take_all(dds_entity_t reader, const MessageType& type) {
  std::vector<TakenSample> out;
  for (;;) {
    // Cyclone deserialises straight into our zeroed sample (its sequences are
    // allocated with dds_alloc), so the message is owned like any other.
    std::shared_ptr<void> msg = make_message(type);
    void* samples[1] = {msg.get()};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
    if (n <= 0) break;
    if (!info.valid_data) continue;
    TakenSample s;
    s.why = type.validate(msg.get());
    s.valid = s.why.empty();
    s.publication = info.publication_handle;
    s.message = std::move(msg);
    out.push_back(std::move(s));
  }
  return out;
}

PeerLost groups_not_seen(const std::string& missing, const std::string& run_id, std::chrono::milliseconds timeout) {
  return PeerLost("no process for deploy group(s) " + missing + " of run '" + run_id + "' appeared within " +
                  std::to_string(timeout.count() / 1000.0).substr(0, 4) +
                  " s (start them with `feudalnav run GRAPH --group NAME`)");
}

}  // namespace fn
