// RunAgreement: claims on a transient-local topic, compared setting by setting.
#include "feudalnav/framework/run_agreement.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "feudalnav/framework/dds_transport.hpp"
#include "feudalnav/framework/messages.hpp"

namespace fn {

namespace {

/// FNV-1a, 64 bits: agreement between honest processes, not a defence against
/// forgery (that is DDS Security's job).
class Fnv {
 public:
  void add(const std::string& s) {
    for (unsigned char c : s) h_ = (h_ ^ c) * 0x100000001b3ull;
    h_ = (h_ ^ 0xff) * 0x100000001b3ull;  // field separator
  }
  std::string hex() const {
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h_));
    return b;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::string param_text(const ParamValue& v) {
  if (!v.is_list) return v.scalar;
  std::string s = "[";
  for (const auto& e : v.list) s += e + ",";
  return s + "]";
}

/// The digest of a file's bytes when `path` names a regular file (a model's
/// weights, a plugin, an episode list), else "": two hosts with different
/// files under one name must not agree.
std::string content_digest(const std::string& path) {
  std::error_code ec;
  if (path.empty() || path.size() > 4096 || !std::filesystem::is_regular_file(path, ec)) return "";
  std::ifstream in(path, std::ios::binary);
  Fnv h;
  std::string block(1 << 16, '\0');
  while (in.read(block.data(), std::streamsize(block.size())) || in.gcount() > 0)
    h.add(block.substr(0, std::size_t(in.gcount())));
  return h.hex();
}

std::string settings_text(const RunSettings& settings) {
  std::string s;
  for (const auto& [name, value] : settings) s += name + "=" + value + "\n";
  return s;
}

RunSettings parse_settings(const std::string& text) {
  RunSettings out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) out.emplace_back(line.substr(0, eq), line.substr(eq + 1));
  }
  return out;
}

/// Claims (nonces) the reader keeps at most.
constexpr int kMaxClaims = 256;
/// Samples the reader keeps per claim (instance).
constexpr int kSamplesPerClaim = 4;
/// Samples the reader can hold: every kept claim's.
constexpr int kMaxSamples = kMaxClaims * kSamplesPerClaim;

/// How long an agreed process's claim may be gone before check_peers reports it:
/// what it wrote before exiting may still be on its way.
constexpr std::chrono::milliseconds kGoneGrace{500};

std::array<unsigned char, 16> guid_bytes(const dds_guid_t& g) {
  std::array<unsigned char, 16> out{};
  std::memcpy(out.data(), g.v, out.size());
  return out;
}

std::string guid_text(const std::array<unsigned char, 16>& g) {
  char b[33];
  for (int i = 0; i < 16; ++i) std::snprintf(b + 2 * i, 3, "%02x", g[std::size_t(i)]);
  return b;
}

/// The participant a claim is bound to (its `participant` field).
std::array<unsigned char, 16> bound_of(const fn_RunAnnounce& c) {
  std::array<unsigned char, 16> out{};
  std::memcpy(out.data(), c.participant, out.size());
  return out;
}

std::uint64_t fresh_nonce() {
  std::random_device rd;
  std::uint64_t n = 0;
  while (n == 0) n = (std::uint64_t(rd()) << 32) ^ rd();
  return n;
}

}  // namespace

std::string graph_digest(const GraphSpec& g) {
  Fnv h;
  h.add(g.mode);
  h.add(g.transport);
  h.add("max_ticks=" + std::to_string(g.max_ticks));
  for (const auto& p : g.plugins) h.add("plugin " + p + " " + content_digest(p));
  for (const ActorSpec& a : g.actors) {
    h.add(a.name);
    h.add(a.type);
    for (const auto& [k, v] : a.params) {
      h.add(k);
      h.add(param_text(v));
      if (!v.is_list) h.add(content_digest(v.scalar));  // a file a parameter names, by content
    }
    h.add(std::to_string(a.clock.every) + "/" + std::to_string(a.clock.offset) + "/" + a.clock.on + "/" +
          std::to_string(a.clock.hz));
    h.add(a.agent ? (*a.agent ? "agent" : "not agent") : "");
  }
  for (const ConnectionSpec& c : g.connections) {
    h.add(c.from.str() + ">" + c.to.str());
    h.add(std::to_string(c.delay) + "/" + c.transport + "/" + std::to_string(c.depth) + "/" +
          std::to_string(int(c.policy)) + "/" + std::to_string(c.qos.reliable) + std::to_string(c.qos.keep_all) + "/" +
          std::to_string(c.qos.history_depth));
  }
  for (const auto& [group, actors] : g.deploy) {
    h.add(group);
    for (const auto& a : actors) h.add(a);
  }
  return h.hex();
}

std::string episodes_digest(const std::vector<EpisodeInfo>& episodes) {
  Fnv h;
  for (const EpisodeInfo& e : episodes) {
    h.add(std::to_string(e.id) + "/" + std::to_string(e.seed));
    h.add(e.spec);
  }
  return h.hex();
}

bool RunAgreement::admit(const void* sample, void* self) {
  const auto* c = static_cast<const fn_RunAnnounce*>(sample);
  auto* a = static_cast<RunAgreement*>(self);
  std::lock_guard<std::mutex> lock(a->admitted_mutex_);
  if (a->admitted_.count(c->nonce)) return true;
  // A key-only sample (a claim withdrawn) counts only for a claim already kept.
  if (!c->run_id || !c->group) return false;
  if (a->admitted_.size() >= std::size_t(kMaxClaims)) {
    ++a->flooded_;
    return false;
  }
  a->admitted_.insert(c->nonce);
  return true;
}

RunAgreement::RunAgreement(DdsContext& dds, std::string run_id, std::string group, std::vector<std::string> groups,
                           RunSettings settings)
    : dds_(dds), run_id_(std::move(run_id)), group_(std::move(group)), groups_(std::move(groups)),
      settings_(std::move(settings)), settings_text_(settings_text(settings_)), nonce_(fresh_nonce()) {
  const std::string topic_name = "fn_" + topic_safe(run_id_) + "_announce";
  const dds_entity_t topic = dds_.topic(&fn_RunAnnounce_desc, topic_name);
  // The reader's own topic entity, for its filter (Cyclone filters per topic entity).
  reader_topic_ = dds_create_topic(dds_.participant(), &fn_RunAnnounce_desc, topic_name.c_str(), nullptr, nullptr);
  if (reader_topic_ < 0) throw std::runtime_error("cannot create the run announcement topic for run '" + run_id_ + "'");
  // Claims kept: at most kMaxClaims nonces, counted by the filter as they
  // arrive (see admit). Not by resource limits: a reliable reader past its
  // limits makes Cyclone's receive thread retry delivery forever, which stalls
  // every reader of the process and then its exit.
  dds_set_topic_filter_and_arg(reader_topic_, &RunAgreement::admit, this);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  // The reader keeps a few samples per claim, so that a claim also written by
  // an outsider shows both writers (refused below) instead of only the latest.
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, kSamplesPerClaim);
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_liveliness_changed(listener, &RunAgreement::on_liveliness_changed);
  reader_ = dds_create_reader(dds_.subscriber("*"), reader_topic_, q, listener);  // every group's claims
  dds_delete_listener(listener);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_resource_limits(q, 1, 1, 1);
  // The writer's liveliness is the process's: asserted by DDS itself (automatic),
  // lost when the process stops answering for the lease.
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(kLease.count()));
  // In the partition of its group: DDS Security grants it to the group's certificate alone.
  writer_ = dds_create_writer(dds_.publisher(group_), topic, q, nullptr);
  dds_delete_qos(q);
  if (writer_ < 0 || reader_ < 0) throw std::runtime_error("cannot create the run announcement writer/reader for run '" + run_id_ + "'");
  dds_guid_t self{};
  if (dds_get_guid(dds_.participant(), &self) != DDS_RETCODE_OK)
    throw std::runtime_error("cannot read this process's DDS participant GUID");
  self_ = guid_bytes(self);
  owner_[group_] = self_;
  publish_claim();
}

void RunAgreement::publish_claim() {
  fn_RunAnnounce claim{};
  std::memcpy(claim.participant, self_.data(), self_.size());
  claim.nonce = nonce_;
  claim.run_id = const_cast<char*>(run_id_.c_str());
  claim.group = const_cast<char*>(group_.c_str());
  claim.settings = const_cast<char*>(settings_text_.c_str());
  claim.refusal = const_cast<char*>(refusal_.c_str());
  std::vector<std::uint64_t> heard;
  for (const auto& [group, nonce] : heard_) heard.push_back(nonce);
  claim.heard._length = claim.heard._maximum = std::uint32_t(heard.size());
  claim.heard._buffer = heard.data();
  claim.heard._release = false;
  const dds_return_t rc = dds_write(writer_, &claim);
  if (rc != DDS_RETCODE_OK) throw std::runtime_error(std::string("cannot announce this process: ") + dds_strretcode(rc));
  published_heard_ = heard_.size();
}

std::optional<std::array<unsigned char, 16>> RunAgreement::writer_participant(std::uint64_t publication) {
  if (const auto it = participant_of_.find(publication); it != participant_of_.end()) return it->second;
  dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader_, publication);
  if (!ep) return std::nullopt;  // not matched (yet, or any more)
  const auto guid = guid_bytes(ep->participant_key);
  std::string partitions;
  uint32_t n = 0;
  char** names = nullptr;
  if (ep->qos && dds_qget_partition(ep->qos, &n, &names)) {
    for (uint32_t k = 0; k < n; ++k) {
      partitions += (k ? "," : "") + std::string(names[k]);
      dds_free(names[k]);
    }
    dds_free(names);
  }
  partition_of_[publication] = partitions;
  dds_builtintopic_free_endpoint(ep);
  return participant_of_.emplace(publication, guid).first->second;
}

std::string RunAgreement::partition_conflict(const std::string& group, std::uint64_t publication) {
  if (!writer_participant(publication)) return "";
  const std::string& partition = partition_of_[publication];
  if (partition == group) return "";
  return "participant " + guid_text(*writer_participant(publication)) + " claims deploy group '" + group + "' of run '" +
         run_id_ + "' from DDS partition '" + printable(partition) +
         "': a group's claim is written in the partition of its name, which DDS Security grants to that group's "
         "certificate alone (another group's process, or an outsider)";
}

std::string RunAgreement::claim_conflict(const std::string& group, const std::array<unsigned char, 16>& bound,
                                         std::uint64_t publication) {
  const auto writer = writer_participant(publication);
  if (!writer) return "";
  if (*writer != bound)
    return "participant " + guid_text(*writer) + " repeats the claim of deploy group '" + group + "' of run '" + run_id_ +
           "' that participant " + guid_text(bound) +
           " made: an outside participant copies this run's claims (deploy with DDS Security to keep it out)";
  const auto owner = owner_.find(group);
  if (owner != owner_.end() && owner->second != bound)
    return "participants " + guid_text(owner->second) + " and " + guid_text(bound) + " both claim deploy group '" + group +
           "' of run '" + run_id_ + "'" +
           (group == group_ ? " (the first is this process)" : "") +
           ": each group has one process; another run under the same --run-id, or an outsider (deploy with DDS "
           "Security to keep it out)";
  return "";
}

// During the run only copies are refused: the owners are fixed, so a second
// genuine claim (another run under the same id) is refused by its own
// processes and cannot take an agreed group over.
void RunAgreement::watch_claims() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_watch_ < std::chrono::milliseconds(200)) return;
  last_watch_ = now;
  std::vector<void*> samples(kMaxSamples, nullptr);
  std::vector<dds_sample_info_t> infos(kMaxSamples);
  const dds_return_t n = dds_read(reader_, samples.data(), infos.data(), kMaxSamples, kMaxSamples);
  std::string refusal;
  for (int i = 0; i < n && refusal.empty(); ++i) {
    const auto* c = static_cast<const fn_RunAnnounce*>(samples[i]);
    if (infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE && c->run_id && run_id_ == c->run_id)
      if (const auto writer = writer_participant(infos[i].publication_handle); writer && *writer != bound_of(*c))
        refusal = claim_conflict(c->group ? c->group : "", bound_of(*c), infos[i].publication_handle);
    // An agreed peer that was refused after all (it saw a twin of a group
    // after this process had settled): its last claim says why.
    if (infos[i].valid_data && c->refusal && *c->refusal && c->group && c->run_id && run_id_ == c->run_id)
      if (const auto it = heard_.find(c->group); it != heard_.end() && it->second == c->nonce && c->group != group_ &&
                                                 writer_participant(infos[i].publication_handle) == bound_of(*c))
        peer_refused_.emplace(c->group, c->refusal);
  }
  if (n > 0) dds_return_loan(reader_, samples.data(), n);
  if (!refusal.empty()) throw PeerLost("the run stops: " + refusal);
}

RunAgreement::~RunAgreement() {
  // The claim stays while the process lives (late processes of another run with
  // this id must see it); deleting the writer withdraws it.
  dds_delete(reader_);
  dds_delete(reader_topic_);
  dds_delete(writer_);
}

void RunAgreement::read_claims() {
  std::vector<void*> samples(kMaxSamples, nullptr);
  std::vector<dds_sample_info_t> infos(kMaxSamples);
  // read, not take: the claims are state, kept for the whole agreement.
  const dds_return_t n = dds_read(reader_, samples.data(), infos.data(), kMaxSamples, kMaxSamples);
  if (n < 0) throw std::runtime_error(std::string("reading run announcements: ") + dds_strretcode(n));
  std::string refusal;
  // First a claim copied by another participant, then another process for this
  // process's own group: the plainest reasons, whatever order the claims come in.
  for (int i = 0; i < n && refusal.empty(); ++i) {
    const auto* c = static_cast<const fn_RunAnnounce*>(samples[i]);
    if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE || !c->run_id || run_id_ != c->run_id) continue;
    const auto writer = writer_participant(infos[i].publication_handle);
    if (c->group && writer && *writer != bound_of(*c)) refusal = claim_conflict(c->group, bound_of(*c), infos[i].publication_handle);
  }
  // Whether a claim's nonce is listed by a live process of another group than this one's.
  const auto heard_by_a_peer = [&](std::uint64_t nonce) {
    for (int k = 0; k < n; ++k) {
      const auto* d = static_cast<const fn_RunAnnounce*>(samples[k]);
      if (!infos[k].valid_data || infos[k].instance_state != DDS_IST_ALIVE || !d->run_id || run_id_ != d->run_id ||
          !d->group || group_ == d->group)
        continue;
      for (std::uint32_t j = 0; j < d->heard._length && j < 64; ++j)
        if (d->heard._buffer[j] == nonce) return true;
    }
    return false;
  };
  // Listed by every other group's process, this process is the run's for its group: a twin that
  // none of them has heard came later (it refuses itself on seeing this claim). On a loaded
  // machine a peer can start its episodes while this process still waits out its settling time.
  const bool agreed_by_every_peer = groups_.size() > 1 && acked_.size() + 1 == groups_.size();
  for (int i = 0; i < n && refusal.empty(); ++i) {
    const auto* c = static_cast<const fn_RunAnnounce*>(samples[i]);
    if (infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE && c->nonce != nonce_ && c->run_id &&
        c->group && run_id_ == c->run_id && group_ == c->group &&
        !(agreed_by_every_peer && !heard_by_a_peer(c->nonce))) {
      refusal = "another process already runs deploy group '" + group_ + "' of run '" + run_id_ + "' (participant " +
                guid_text(bound_of(*c)) + "; this process is participant " + guid_text(self_) +
                "): two runs with the same --run-id are never mixed; give this run its own --run-id";
    }
  }
  for (int i = 0; i < n && refusal.empty(); ++i) {
    if (!infos[i].valid_data) continue;
    const auto* c = static_cast<const fn_RunAnnounce*>(samples[i]);
    if (c->nonce == nonce_ || !c->run_id || !c->group || !c->settings || run_id_ != c->run_id) continue;
    const std::string group = c->group;
    // A claim whose process has gone (it was refused, or it stopped) still tells
    // of different settings, so that both sides say why; otherwise it is ignored.
    const bool alive = infos[i].instance_state == DDS_IST_ALIVE;
    const std::string who = alive ? "deploy group '" + group + "'" : "a process for deploy group '" + group + "' (gone)";
    if (alive && std::find(groups_.begin(), groups_.end(), group) == groups_.end()) {
      refusal = "a process of run '" + run_id_ + "' runs deploy group '" + group +
                "', which this graph does not have (another graph under the same --run-id?)";
      break;
    }
    if (alive) {
      refusal = claim_conflict(group, bound_of(*c), infos[i].publication_handle);
      if (refusal.empty()) refusal = partition_conflict(group, infos[i].publication_handle);
      if (!refusal.empty()) break;
    }
    if (auto it = heard_.find(group); alive && it != heard_.end() && it->second != c->nonce) {
      refusal = "two processes run deploy group '" + group + "' of run '" + run_id_ +
                "': two runs with the same --run-id are never mixed; give each run its own --run-id";
      break;
    }
    const RunSettings theirs = parse_settings(c->settings);
    for (std::size_t k = 0; k < settings_.size() && refusal.empty(); ++k) {
      std::string their_value = "(not set)";
      for (const auto& [name, value] : theirs)
        if (name == settings_[k].first) their_value = value;
      if (their_value != settings_[k].second)
        refusal = who + " of run '" + run_id_ + "' runs with " + settings_[k].first + " = " + their_value +
                  ", this process (group '" + group_ + "') with " + settings_[k].first + " = " + settings_[k].second +
                  ": start every group of a run with the same settings";
    }
    if (refusal.empty() && theirs.size() != settings_.size())
      refusal = who + " of run '" + run_id_ + "' compares other settings than this process (another version of feudalnav?)";
    // A process of another group that was refused (alive while it lingers, or
    // gone), unless this process has heard another one for that group: the run
    // cannot start as begun, so this process says why instead of waiting for a
    // group that will not come.
    if (refusal.empty() && c->refusal && *c->refusal && group != group_ &&
        (!heard_.count(group) || heard_[group] == c->nonce) &&
        writer_participant(infos[i].publication_handle) == bound_of(*c))
      refusal = "the process for deploy group '" + group + "' of run '" + run_id_ + "' (participant " +
                guid_text(bound_of(*c)) + ") was refused: " + c->refusal;
    if (refusal.empty() && alive && !heard_.count(group)) {
      // Who the group is: the participant that made this claim, which is its writer's (claim_conflict).
      if (writer_participant(infos[i].publication_handle)) {
        heard_[group] = c->nonce;
        std::memcpy(owner_[group].data(), c->participant, 16);
        claim_writer_[group] = infos[i].publication_handle;
      }
    }
    // The group's process has read this claim (any of its samples says so).
    if (refusal.empty() && alive && heard_.count(group) && heard_[group] == c->nonce)
      for (std::uint32_t k = 0; k < c->heard._length && k < 64; ++k)
        if (c->heard._buffer[k] == nonce_) acked_.insert(group);
  }
  if (n > 0) dds_return_loan(reader_, samples.data(), n);
  if (!refusal.empty()) throw RunRefused(refusal);
  // Claims past kMaxClaims are dropped on arrival: a process's claim may be
  // among them, so the agreement cannot stand (nor blame a missing process).
  std::uint64_t flooded = 0;
  {
    std::lock_guard<std::mutex> lock(admitted_mutex_);
    flooded = flooded_;
  }
  if (flooded > 0) {
    dds_instance_handle_t writers[1024];
    const dds_return_t w = dds_get_matched_publications(reader_, writers, 1024);
    throw RunRefused("the announcements of run '" + run_id_ + "' are flooded: more than " + std::to_string(kMaxClaims) +
                     " claims, from " + std::to_string(std::max<int>(w, 0)) + " writers, so " +
                     std::to_string(flooded) +
                     " were dropped and a process's claim may be among them; an outsider writes claims under this "
                     "--run-id (deploy with DDS Security to keep it out)");
  }
  if (heard_.size() != published_heard_) publish_claim();  // tell the others whom this process has read
}

void RunAgreement::on_liveliness_changed(dds_entity_t, const dds_liveliness_changed_status_t status, void* self) {
  auto* a = static_cast<RunAgreement*>(self);
  std::lock_guard<std::mutex> lock(a->liveliness_mutex_);
  if (status.alive_count_change > 0) a->writer_alive_[status.last_publication_handle] = true;
  if (status.alive_count_change < 0) a->writer_alive_[status.last_publication_handle] = false;
}

void RunAgreement::check_peers() {
  watch_claims();  // a claim copied or made for an agreed group later stops the run too
  std::map<std::string, bool> alive;
  {
    std::lock_guard<std::mutex> lock(liveliness_mutex_);
    for (const auto& [group, writer] : claim_writer_) {
      const auto it = writer_alive_.find(writer);
      alive[group] = it == writer_alive_.end() || it->second;  // not reported yet: it was alive when read
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!peer_refused_.empty())
    throw PeerLost("the process of peer group '" + peer_refused_.begin()->first + "' of run '" + run_id_ +
                   "' was refused after this process had agreed with it: " + peer_refused_.begin()->second);
  const auto now = std::chrono::steady_clock::now();
  for (const auto& [group, is_alive] : alive) {
    if (is_alive) {
      gone_since_.erase(group);
      continue;
    }
    const auto since = gone_since_.emplace(group, now).first->second;
    if (now - since > kGoneGrace)
      throw PeerLost("peer group '" + group + "' of run '" + run_id_ +
                     "' has gone: DDS reports its process's writer not alive (the process exited, or was killed, "
                     "hung or cut off for longer than the " +
                     std::to_string(kLease.count() / 1000.0).substr(0, 3) + " s liveliness lease)");
  }
}

bool RunAgreement::writes_for(const std::string& group, std::int32_t reader, std::uint64_t publication) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto key = std::make_pair(reader, publication);
  auto it = writer_group_.find(key);
  if (it == writer_group_.end()) {
    dds_builtintopic_endpoint_t* ep = dds_get_matched_publication_data(reader, publication);
    if (!ep) return false;  // a writer no longer matched: not one of the run's
    std::string whose;
    for (const auto& [g, guid] : owner_)
      if (guid == guid_bytes(ep->participant_key)) whose = g;
    dds_builtintopic_free_endpoint(ep);
    it = writer_group_.emplace(key, whose).first;
  }
  return it->second == group;
}

namespace {
/// The participants whose readers match `writer` now.
std::set<std::array<unsigned char, 16>> reader_participants(dds_entity_t writer) {
  std::set<std::array<unsigned char, 16>> out;
  dds_instance_handle_t handles[64];
  const dds_return_t n = dds_get_matched_subscriptions(writer, handles, 64);
  for (int i = 0; i < std::min<int>(n, 64); ++i)
    if (dds_builtintopic_endpoint_t* ep = dds_get_matched_subscription_data(writer, handles[i])) {
      out.insert(guid_bytes(ep->participant_key));
      dds_builtintopic_free_endpoint(ep);
    }
  return out;
}
}  // namespace

void RunAgreement::linger_for_peers() {
  // A refused process must not withdraw its claim before the processes it
  // saw have read it: they would wait for its group until their timeout
  // instead of refusing too. Wait (at most 5 s) until a reader of every
  // participant seen on the announce topic matches this claim's writer (by
  // participant, not by count: discovery is per direction, and a reader of
  // an outsider must not stand in for a peer's), then for their
  // acknowledgements.
  std::set<std::array<unsigned char, 16>> seen;
  for (const auto& [publication, participant] : participant_of_)
    if (participant != self_) seen.insert(participant);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (;;) {
    const auto readers = reader_participants(writer_);
    const bool all = std::includes(readers.begin(), readers.end(), seen.begin(), seen.end());
    if (all || std::chrono::steady_clock::now() > until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Acknowledged only once each reader's process has discovered this writer too
  // (discovery runs both ways): that may take a participant announcement's round.
  dds_wait_for_acks(writer_, DDS_SECS(5));
}

std::string RunAgreement::group_of_participant(const dds_guid_t& participant) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [group, guid] : owner_)
    if (guid == guid_bytes(participant)) return group;
  return "";
}

bool RunAgreement::matched_by(const std::string& group, std::int32_t writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto owner = owner_.find(group);
  return owner != owner_.end() && reader_participants(writer).count(owner->second) > 0;
}

void RunAgreement::agree(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    try {
      read_claims();
    } catch (const RunRefused& e) {
      // Say why in the claim, so that the processes that heard it refuse too,
      // naming the reason, rather than wait for or lose this group.
      refusal_ = e.what();
      try {
        publish_claim();
      } catch (const std::runtime_error&) {  // the refusal itself is what matters
      }
      linger_for_peers();
      throw;
    }
    check_peers();  // a process that announced and then went is not waited for
    std::string missing, unacknowledged, holders;
    for (const auto& g : groups_) {
      if (g == group_) continue;
      if (!heard_.count(g)) missing += (missing.empty() ? "" : ", ") + g;
      else if (!acked_.count(g)) {
        unacknowledged += (unacknowledged.empty() ? "" : ", ") + g;
        if (owner_.count(g)) holders += (holders.empty() ? "" : ", ") + guid_text(owner_.at(g));
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (missing.empty() && unacknowledged.empty()) {
      // Agreed. Read on for a moment before starting: two runs started at
      // once under one --run-id could otherwise pair up across runs, each
      // process having found the other run's peer before its own group's twin.
      if (!settled_since_) settled_since_ = now;
      if (now - *settled_since_ >= kSettle) return;
    } else if (now > deadline) {
      if (!missing.empty()) throw groups_not_seen(missing, run_id_, timeout);
      throw PeerLost("the process of deploy group(s) " + unacknowledged + " of run '" + run_id_ +
                     "' has not read this process's claim within " + std::to_string(timeout.count() / 1000) +
                     " s: it runs already, with another process for group '" + group_ +
                     "' (a second run under the same --run-id?), or the claim is an outsider's (participant " +
                     holders + "; deploy with DDS Security to keep outsiders out)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace fn
