// DDS-Security settings of one process (config section `transport.security`) and the documents a
// run's permissions CA signs: the governance of the run's domain and each process's permissions,
// from the role the process plays (docs/security.md).
//
// Off by default. On, every participant authenticates with its identity certificate (builtin
// PKI-DH), is admitted by the run's signed governance and its own signed permissions (builtin
// Access-Permissions) and protects what the governance says (builtin AES-GCM-GMAC), on both
// vendors. deploy/flam makes the CAs and signs the documents (deploy/security/pki.sh); the
// processes only read the files named here.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/config.h"

namespace flam::transport {

// What a process may publish and subscribe; its permissions grant exactly that on the run's
// partition (RoleGrants).
enum class Role { kActor, kReward, kLearner, kMonitor };

// "actor" | "reward" | "learner" | "monitor"; throws std::invalid_argument naming the allowed
// values otherwise.
Role ParseRole(std::string_view name);
std::string_view RoleName(Role role);

struct SecurityConfig {
  bool enable = false;
  // PEM certificates of the run's two CAs. Two, not one: with a single CA every identity
  // certificate it issued could sign permissions of its own (docs/security.md §2).
  std::string identity_ca;
  std::string permissions_ca;
  // This process's identity: its certificate (issued by identity_ca) and private key (PEM).
  std::string certificate;
  std::string private_key;
  // S/MIME documents signed by permissions_ca: the run's governance and this process's grants.
  std::string governance;
  std::string permissions;
  // Protection the governance asks for, per kind of traffic: none | sign | encrypt. Read by
  // deploy/flam when it writes the governance (flam-security governance); a process follows the
  // signed governance it is given.
  std::string discovery = "encrypt";
  std::string liveliness = "encrypt";
  std::string data = "encrypt";

  template <class V>
  void Visit(V& v) {
    v.Field("enable", enable,
            "DDS-Security: authenticate, admit by signed permissions and protect the traffic");
    v.Field("identity_ca", identity_ca, "PEM certificate of the run's identity CA");
    v.Field("permissions_ca", permissions_ca, "PEM certificate of the run's permissions CA");
    v.Field("certificate", certificate, "PEM identity certificate of this process");
    v.Field("private_key", private_key, "PEM private key of this process's certificate");
    v.Field("governance", governance, "S/MIME governance of the run, signed by permissions_ca");
    v.Field("permissions", permissions,
            "S/MIME permissions of this process, signed by permissions_ca");
    v.Choice("discovery", discovery, "governance: protection of discovery (SEDP)",
             {"none", "sign", "encrypt"});
    v.Choice("liveliness", liveliness, "governance: protection of liveliness messages",
             {"none", "sign", "encrypt"});
    v.Choice("data", data, "governance: protection of every topic's samples",
             {"none", "sign", "encrypt"});
  }
};

// Throws TransportError naming the key when security is enabled and a file is not set or cannot
// be read. Called by Participant::Create before either vendor sees the files.
void CheckSecurityFiles(const SecurityConfig& config);

// Text for the vendors' errors (empty with security off): ", or DDS-Security refused ..." naming
// the files to check. RefusedHint: a participant; DeniedHint: a writer or reader of a topic.
std::string RefusedHint(const SecurityConfig& config);
std::string DeniedHint(const SecurityConfig& config);

// The topics a role publishes and subscribes (the project topics, topics.h).
struct RoleGrants {
  std::vector<std::string_view> publish;
  std::vector<std::string_view> subscribe;
};
RoleGrants GrantsOf(Role role);

// The governance document (unsigned XML) of `domain`: no unauthenticated participant, join and
// every topic's read and write access controlled, protection as `config` says.
std::string GovernanceXml(int domain, const SecurityConfig& config);

// The permissions document (unsigned XML) of one process: `role`'s grants on the partition `run`
// of `domain` for the certificate subject `subject` (RFC 2253, e.g. "CN=actor-3"), valid from
// `not_before` to `not_after` ("YYYY-MM-DDThh:mm:ss", UTC); everything else denied.
std::string PermissionsXml(std::string_view subject, Role role, int domain, std::string_view run,
                           std::string_view not_before, std::string_view not_after);

}  // namespace flam::transport
