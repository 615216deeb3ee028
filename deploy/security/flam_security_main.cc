// flam-security: the unsigned DDS-Security documents of a run, from the same run file the processes
// read (docs/security.md). deploy/flam signs what it prints with the run's permissions CA
// (deploy/security/pki.sh).
//   flam-security governance  [--config FILE] [--set transport.security.data=sign ...]
//   flam-security permissions --certificate actor-3/cert.pem --role actor [--days N] [--run R]
//   flam-security guid-half   --certificate actor-3/cert.pem      prints low | high
#include <fmt/format.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "common/cli.h"
#include "common/config.h"
#include "common/run_config.h"
#include "transport/security.h"
#include "transport/transport.h"

namespace {

struct SecurityToolConfig {
  flam::transport::TransportConfig transport;
  template <class V>
  void Visit(V& v) {
    v.Section("transport", transport);
    flam::common::IgnoreOtherSections(v, {"transport"});
  }
};

// "YYYY-MM-DDThh:mm:ss" (UTC) of `t`.
std::string UtcTimestamp(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

// What DDS-Security derives from an identity certificate's subject (docs/security.md §3).
struct Subject {
  std::string rfc2253;  // the subject as permissions name it, e.g. "CN=actor-3"
  // Both vendors put 0x80 | (SHA-256(subject DER)[0] >> 1) first in the participant's GUID, so the
  // hash's top bit says in which half of the GUID space the participant falls ("low" / "high").
  bool high = false;
};

Subject ReadSubject(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "r"), &std::fclose);
  if (!file) throw std::runtime_error(fmt::format("certificate '{}': cannot open it", path));
  std::unique_ptr<X509, void (*)(X509*)> cert(PEM_read_X509(file.get(), nullptr, nullptr, nullptr),
                                              &X509_free);
  if (!cert) throw std::runtime_error(fmt::format("certificate '{}': not a PEM certificate", path));
  const X509_NAME* name = X509_get_subject_name(cert.get());
  std::unique_ptr<BIO, int (*)(BIO*)> bio(BIO_new(BIO_s_mem()), &BIO_free);
  if (!bio || X509_NAME_print_ex(bio.get(), name, 0, XN_FLAG_RFC2253) < 0) {
    throw std::runtime_error(fmt::format("certificate '{}': cannot print its subject", path));
  }
  char* text = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &text);
  Subject subject;
  subject.rfc2253.assign(text, static_cast<size_t>(size));
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (X509_NAME_digest(name, EVP_sha256(), md, &length) != 1 || length == 0) {
    throw std::runtime_error(fmt::format("certificate '{}': cannot hash its subject", path));
  }
  subject.high = (md[0] & 0x80) != 0;
  return subject;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flam-security: the governance and permissions documents of a secure FLAM run"};
  flam::common::ProcessFlags flags;
  flam::common::AddProcessFlags(app, flags);
  std::string document, certificate, role;
  int days = 365;
  app.add_option("document", document, "governance | permissions | guid-half")
      ->required()
      ->check(CLI::IsMember({"governance", "permissions", "guid-half"}));
  app.add_option("--certificate", certificate,
                 "permissions, guid-half: the process's identity certificate (PEM)");
  app.add_option("--role", role, "permissions: actor | reward | learner | monitor");
  app.add_option("--days", days, "permissions: days the grant is valid from now")
      ->check(CLI::Range(1, 36500));

  return flam::common::RunProcess("flam-security", argc, argv, app, flags, [&]() -> int {
    SecurityToolConfig cfg;
    flam::common::LoadConfig(cfg, flags.config_path, flags.AllOverrides());
    if (flags.print_config) {
      std::cout << flam::common::DumpConfig(cfg);
      return 0;
    }
    const auto& transport = cfg.transport;
    if (document == "governance") {
      std::cout << flam::transport::GovernanceXml(transport.domain, transport.security);
      return 0;
    }
    if (certificate.empty()) throw std::invalid_argument(document + " needs --certificate");
    const Subject subject = ReadSubject(certificate);
    if (document == "guid-half") {
      std::cout << (subject.high ? "high" : "low") << "\n";
      return 0;
    }
    if (role.empty()) throw std::invalid_argument("permissions needs --role");
    // Valid from an hour ago, so that hosts whose clocks differ a little agree.
    const auto now = std::chrono::system_clock::now();
    std::cout << flam::transport::PermissionsXml(
        subject.rfc2253, flam::transport::ParseRole(role), transport.domain, transport.run,
        UtcTimestamp(now - std::chrono::hours(1)), UtcTimestamp(now + std::chrono::days(days)));
    return 0;
  });
}
