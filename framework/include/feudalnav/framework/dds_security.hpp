// DDS Security for deployed runs: what a small deployment needs, and the
// participant settings that turn it on.
//
// A security directory holds (made by make_security_dir, i.e.
// `feudalnav security init`):
//   ca.pem, ca.key               the identity and permissions CA (keep ca.key away from the hosts)
//   <identity>.pem, .key         a certificate and private key per deploy group (and per extra identity)
//   governance.xml, .p7s         the domain's rules, signed by the CA
//   <identity>.permissions.xml, .p7s   what each identity may publish and subscribe, signed
// Every process of a secure run must be given the same directory (or copies
// of it holding its own identity). With security on, Cyclone DDS authenticates
// every participant against the CA, refuses those without a certificate,
// checks each writer and reader against the permissions, and encrypts (or
// signs) discovery, liveliness and data as the governance says.
#pragma once

#include <dds/dds.h>

#include <string>
#include <vector>

#include "feudalnav/framework/graph.hpp"

namespace fn {

/// How a secure deployment protects the data of its topics.
enum class DataProtection {
  Encrypt,  ///< AES-GCM: confidential and tamper-proof (the default)
  Sign,     ///< GMAC: tamper-proof, readable on the wire
  None,     ///< authenticated and access-controlled participants, data in the clear
};

/// Parses "encrypt", "sign" or "none"; throws std::invalid_argument otherwise.
DataProtection parse_data_protection(const std::string& text);

/// The longest validity `security init` grants (100 years): openssl and the
/// permissions' dates overflow long before INT_MAX days.
constexpr int kMaxDays = 36500;

/// What `feudalnav security init` makes.
struct SecurityInit {
  std::string dir;                      ///< created if missing; existing files are refused
  std::vector<std::string> observers;   ///< identities that may tap runs (fn_tap_*) but use no channel
  DataProtection protection = DataProtection::Encrypt;
  int days = 365;                       ///< validity of certificates and permissions
};

/// The topic patterns (fnmatch, any run id) that deploy group `group` of
/// `graph` publishes and subscribes: its data channels from and to the
/// group's actors and its actors' taps, in the default partition; and the
/// run's announce and control topics, which it publishes only in the
/// partition of its own name (so its certificate cannot write another
/// group's claim or lockstep records) and reads in every partition.
struct TopicGrants {
  std::vector<std::string> publish, subscribe;  ///< in the default partition
  std::string partition;                        ///< the group's own partition ("": none)
  std::vector<std::string> publish_own;         ///< published only in `partition`
  std::vector<std::string> subscribe_all;       ///< read in every partition ("*")
};
TopicGrants topic_grants(const GraphSpec& graph, const std::string& group);

/// Writes a security directory for every deploy group of `graph` and each
/// observer, with the `openssl` command. Throws std::runtime_error naming the
/// step and file that failed, or the identity that would overwrite another's
/// files (an observer named like a group, `ca`, `governance`, or twice). The
/// directory must be new or empty; on a failure it is left as it was.
void make_security_dir(const GraphSpec& graph, const SecurityInit& init);

/// A participant QoS (delete with dds_delete_qos) that turns DDS Security on
/// for `identity` with the files of `dir`. Throws std::runtime_error naming
/// a missing file or plugin.
dds_qos_t* security_qos(const std::string& dir, const std::string& identity);

}  // namespace fn
