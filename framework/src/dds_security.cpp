// DDS Security: the files of a deployment (made with the openssl command) and
// the participant properties that point Cyclone DDS's plugins at them.
#include "feudalnav/framework/dds_security.hpp"

#include <dlfcn.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <stdexcept>

#include "feudalnav/framework/dds_transport.hpp"

namespace fn {

namespace fs = std::filesystem;

namespace {

/// Runs `openssl ARGS...` without a shell (each argument is passed as it is,
/// so no name or path can be read as a command); throws with its output when it fails.
void openssl(const std::vector<std::string>& args, const std::string& what) {
  int out_pipe[2];
  if (::pipe(out_pipe) != 0) throw std::runtime_error("cannot run openssl to " + what + ": no pipe");
  std::vector<char*> argv;
  std::vector<std::string> owned = {"openssl"};
  owned.insert(owned.end(), args.begin(), args.end());
  for (auto& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 1);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], 2);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "openssl", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  std::string out;
  if (spawned == 0) {
    char buf[512];
    for (ssize_t n; (n = ::read(out_pipe[0], buf, sizeof buf)) != 0;) {
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;
      if (out.size() < 64 * 1024) out.append(buf, std::size_t(n));
    }
  }
  ::close(out_pipe[0]);
  if (spawned != 0) {
    if (spawned == ENOENT)
      throw std::runtime_error("the openssl command is not installed (Debian's openssl package): needed to " + what);
    throw std::runtime_error("cannot run openssl to " + what + ": " + std::strerror(spawned));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("openssl failed to " + what + ": " + out);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string kind_text(DataProtection p) {
  return p == DataProtection::Encrypt ? "ENCRYPT" : p == DataProtection::Sign ? "SIGN" : "NONE";
}

// Every domain id a run may use: Cyclone DDS takes 0-230 (its governance parser refuses a larger max).
const char* kDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

std::string governance_xml(DataProtection protection) {
  const std::string k = kind_text(protection);
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- The rules of a FeudalNav secure deployment (feudalnav security init). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )") + kDomains + R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>)" + k + R"(</metadata_protection_kind>
          <data_protection_kind>)" + k + R"(</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string subject_of(const std::string& identity) { return "CN=" + identity + ",O=FeudalNav"; }

std::string topics_xml(const std::vector<std::string>& topics) {
  std::string out = "<topics>";
  for (const auto& t : topics) out += "<topic>" + t + "</topic>";
  return out + "</topics>";
}

std::string permissions_xml(const std::string& identity, const TopicGrants& grants, int days) {
  // The grant is valid from yesterday (clock skew between hosts) for `days`.
  char from[32], to[32];
  const std::time_t now = std::time(nullptr);
  const std::time_t a = now - 86400, b = now + std::time_t(days) * 86400;
  std::strftime(from, sizeof from, "%Y-%m-%dT%H:%M:%S", std::gmtime(&a));
  std::strftime(to, sizeof to, "%Y-%m-%dT%H:%M:%S", std::gmtime(&b));
  std::string rule = std::string("<allow_rule>") + kDomains;
  if (!grants.publish.empty()) rule += "<publish>" + topics_xml(grants.publish) + "</publish>";
  if (!grants.publish_own.empty())
    rule += "<publish>" + topics_xml(grants.publish_own) + "<partitions><partition>" + grants.partition +
            "</partition></partitions></publish>";
  if (!grants.subscribe.empty()) rule += "<subscribe>" + topics_xml(grants.subscribe) + "</subscribe>";
  if (!grants.subscribe_all.empty())
    rule += "<subscribe>" + topics_xml(grants.subscribe_all) + "<partitions><partition>*</partition></partitions></subscribe>";
  rule += "</allow_rule>";
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- What ')") + identity + R"(' may publish and subscribe (feudalnav security init). -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" + identity + R"(">
      <subject_name>)" + subject_of(identity) + R"(</subject_name>
      <validity><not_before>)" + from + "</not_before><not_after>" + to + R"(</not_after></validity>
      )" + rule + R"(
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

/// Where Debian (and a plain build) put Cyclone's security plugins: beside
/// libddsc, or in its libddsc0debian folder.
std::string plugin_path(const std::string& name) {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&dds_create_participant), &info) && info.dli_fname) {
    const fs::path dir = fs::path(info.dli_fname).parent_path();
    for (const fs::path& p : {dir / "libddsc0debian" / ("lib" + name + ".so"), dir / ("lib" + name + ".so")})
      if (fs::exists(p)) return p.string();
  }
  throw std::runtime_error("Cyclone DDS's security plugin lib" + name +
                           ".so was not found beside libddsc (Debian ships it in libddsc0debian)");
}

}  // namespace

DataProtection parse_data_protection(const std::string& text) {
  if (text == "encrypt") return DataProtection::Encrypt;
  if (text == "sign") return DataProtection::Sign;
  if (text == "none") return DataProtection::None;
  throw std::invalid_argument("data protection must be encrypt, sign or none, not '" + text + "'");
}

TopicGrants topic_grants(const GraphSpec& graph, const std::string& group) {
  std::set<std::string> pub, sub;
  for (const auto& c : graph.connections) {
    const std::string from = graph.group_of(c.from.actor), to = graph.group_of(c.to.actor);
    if (from == to && c.transport != "dds") continue;  // in-process only
    const std::string topic =
        "fn_*_p*_" + topic_safe(c.from.actor + "_" + c.from.port + "_to_" + c.to.actor + "_" + c.to.port);
    if (from == group) pub.insert(topic);
    if (to == group) sub.insert(topic);
  }
  for (const auto& a : graph.actors)
    if (graph.group_of(a.name) == group) pub.insert("fn_tap_*_" + topic_safe(a.name) + "_*");
  const std::vector<std::string> run_topics{"fn_*_announce", "fn_*_p*_control"};
  return {{pub.begin(), pub.end()}, {sub.begin(), sub.end()}, group, run_topics, run_topics};
}

namespace {

/// The identities a deployment's files are named after: the graph's deploy
/// groups, then the observers. Refused when two would share files, or one
/// would overwrite the CA's or the governance's.
std::vector<std::string> security_identities(const GraphSpec& graph, const SecurityInit& init) {
  std::vector<std::string> identities = graph.groups();
  if (identities.size() < 2)
    throw std::runtime_error("graph " + graph.file + " has no deploy groups: nothing to secure");
  for (const auto& group : identities)  // the loader refuses these too; a GraphSpec may come from elsewhere
    if (const std::string problem = identity_name_problem(group); !problem.empty())
      throw std::runtime_error("deploy group name '" + printable(group) + "' " + problem);
  for (const auto& o : init.observers) {
    if (const std::string problem = identity_name_problem(o); !problem.empty())
      throw std::runtime_error("observer name '" + printable(o) + "' " + problem);
    identities.push_back(o);
  }
  std::set<std::string> seen;
  for (const auto& id : identities) {
    if (id == "ca" || id == "governance")  // ca.key, ca.pem; governance.* beside governance.xml would confuse
      throw std::runtime_error("identity '" + id + "' is reserved for the deployment's own " + id +
                               " files: name the deploy group or observer otherwise");
    if (!seen.insert(id).second)
      throw std::runtime_error("identity '" + id + "' is named twice (deploy groups and --observer " +
                               "names share one directory): choose another observer name");
  }
  return identities;
}

/// Every file of the deployment, written into `dir` (an empty directory).
void write_security_files(const fs::path& dir, const GraphSpec& graph, const SecurityInit& init,
                          const std::vector<std::string>& identities) {
  const std::string days = std::to_string(init.days);
  const std::string ca = (dir / "ca.pem").string(), ca_key = (dir / "ca.key").string();
  openssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", ca_key}, "make the CA's key");
  openssl({"req", "-x509", "-new", "-sha256", "-key", ca_key, "-days", days, "-subj", "/O=FeudalNav/CN=FeudalNav CA",
           "-out", ca},
          "make the CA certificate");
  auto sign = [&](const fs::path& in, const fs::path& out) {
    openssl({"smime", "-sign", "-text", "-in", in.string(), "-out", out.string(), "-signer", ca, "-inkey", ca_key},
            "sign " + in.filename().string());
  };
  write_text(dir / "governance.xml", governance_xml(init.protection));
  sign(dir / "governance.xml", dir / "governance.p7s");
  for (const auto& id : identities) {
    const fs::path key = dir / (id + ".key"), csr = dir / (id + ".csr"), cert = dir / (id + ".pem");
    openssl({"ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key.string()}, "make " + id + "'s key");
    openssl({"req", "-new", "-sha256", "-key", key.string(), "-subj", "/O=FeudalNav/CN=" + id, "-out", csr.string()},
            "make " + id + "'s certificate request");
    openssl({"x509", "-req", "-sha256", "-in", csr.string(), "-CA", ca, "-CAkey", ca_key, "-CAcreateserial", "-days", days,
             "-out", cert.string()},
            "sign " + id + "'s certificate");
    fs::remove(csr);
    const bool observer = std::find(init.observers.begin(), init.observers.end(), id) != init.observers.end();
    // An observer joins the domain and may see that runs exist (their announcements)
    // and tap them (`feudalnav tap --as`), but reads no channel and writes nothing.
    const TopicGrants grants =
        observer ? TopicGrants{{}, {"fn_tap_*"}, "", {}, {"fn_*_announce"}} : topic_grants(graph, id);
    const fs::path xml = dir / (id + ".permissions.xml");
    write_text(xml, permissions_xml(id, grants, init.days));
    sign(xml, dir / (id + ".permissions.p7s"));
  }
  fs::remove(dir / "ca.srl");
  std::error_code ec;
  fs::permissions(dir / "ca.key", fs::perms::owner_read | fs::perms::owner_write, ec);
  for (const auto& id : identities)
    fs::permissions(dir / (id + ".key"), fs::perms::owner_read | fs::perms::owner_write, ec);
}

}  // namespace

void make_security_dir(const GraphSpec& graph, const SecurityInit& init) {
  if (init.dir.empty()) throw std::runtime_error("the security directory is empty: name a new or empty directory");
  if (init.days < 1 || init.days > kMaxDays)
    throw std::runtime_error("certificates must be valid for 1 to " + std::to_string(kMaxDays) + " days, not " +
                             std::to_string(init.days));
  fs::path dir = fs::absolute(init.dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // DIR/ names DIR
  if (dir.filename().empty() || dir == dir.root_path())
    throw std::runtime_error(init.dir + " cannot hold a deployment: name a new or empty directory below it");
  std::error_code ec;
  if (fs::exists(dir / "ca.pem"))
    throw std::runtime_error(init.dir + " already holds a deployment (ca.pem); choose an empty directory");
  if (fs::exists(dir) && (!fs::is_directory(dir) || !fs::is_empty(dir, ec)))
    throw std::runtime_error(init.dir + " is not an empty directory: a deployment's files go into a new or empty one");
  const std::vector<std::string> identities = security_identities(graph, init);
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  // Made whole in a staging directory beside it, then renamed into place in one
  // step: a failed openssl step leaves nothing, so the same command can be run again.
  std::string pattern = (dir.parent_path() / ("." + dir.filename().string() + ".partial-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a staging directory beside " + init.dir);
  const fs::path staging = pattern;
  try {
    write_security_files(staging, graph, init, identities);
    fs::rename(staging, dir);  // replaces an empty directory
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
}

dds_qos_t* security_qos(const std::string& dir, const std::string& identity) {
  const fs::path d = dir;
  const std::vector<std::pair<const char*, fs::path>> files = {
      {"dds.sec.auth.identity_ca", d / "ca.pem"},
      {"dds.sec.auth.identity_certificate", d / (identity + ".pem")},
      {"dds.sec.auth.private_key", d / (identity + ".key")},
      {"dds.sec.access.permissions_ca", d / "ca.pem"},
      {"dds.sec.access.governance", d / "governance.p7s"},
      {"dds.sec.access.permissions", d / (identity + ".permissions.p7s")}};
  for (const auto& [prop, path] : files) {
    if (!fs::is_regular_file(path))
      throw std::runtime_error("DDS Security: " + path.string() + " is missing (for '" + identity +
                               "'; make the directory with `feudalnav security init`)");
  }
  // A private key others can read is a key others may have copied: say so (it still works).
  std::error_code ec;
  const fs::path key = d / (identity + ".key");
  const fs::perms p = fs::status(key, ec).permissions();
  if (!ec && (p & (fs::perms::group_all | fs::perms::others_all)) != fs::perms::none) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%03o", unsigned(p) & 0777u);
    std::cerr << "warning: DDS Security: private key " << key.string() << " has mode " << mode
              << ": other users can read it; `chmod 600` it (security init writes keys so)\n";
  }
  dds_qos_t* qos = dds_create_qos();
  const std::pair<const char*, const char*> plugins[] = {{"auth", "dds_security_auth"},
                                                         {"crypto", "dds_security_crypto"},
                                                         {"access", "dds_security_ac"}};
  const char* init_names[] = {"init_authentication", "init_crypto", "init_access_control"};
  const char* finalize_names[] = {"finalize_authentication", "finalize_crypto", "finalize_access_control"};
  try {
    for (int i = 0; i < 3; ++i) {
      const std::string base = std::string("dds.sec.") + plugins[i].first + ".library.";
      dds_qset_prop(qos, (base + "path").c_str(), plugin_path(plugins[i].second).c_str());
      dds_qset_prop(qos, (base + "init").c_str(), init_names[i]);
      dds_qset_prop(qos, (base + "finalize").c_str(), finalize_names[i]);
    }
  } catch (...) {
    dds_delete_qos(qos);
    throw;
  }
  for (const auto& [prop, path] : files)
    dds_qset_prop(qos, prop, ("file:" + fs::absolute(path).lexically_normal().string()).c_str());
  return qos;
}

}  // namespace fn
