// DDS-Security (Fast DDS's builtin.PKI-DH, builtin.Access-Permissions and builtin.AES-GCM-GMAC
// plugins) for one participant: where the files of an identity are in a directory made by
// deploy/security/make-fleet-security.sh, the checks Fast DDS does not report (a missing file,
// an expired certificate, a grant outside its validity or for another subject fail silently or
// with a log line nobody reads), and the participant properties that turn the plugins on. What
// is enforced: deploy/security/README.md.
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

#include "duloc/common/logger.hpp"

namespace duloc::wire {

/// The environment variable every DDS program reads when --security is not given.
constexpr const char* kSecurityDirEnv = "DULOC_SECURITY_DIR";

struct SecurityConfig {
  std::string dir;       ///< made by make-fleet-security.sh; empty: no DDS-Security
  std::string identity;  ///< DIR/identities/<identity>/: "IGV07", "mapserver", "monitor"
  int warn_days = 30;    ///< [days] warn when a certificate or grant expires sooner
};

/// $DULOC_SECURITY_DIR, or empty: the default of every program's --security.
std::string defaultSecurityDir();

/// The absolute paths of one identity's files.
struct SecurityFiles {
  std::string identity_ca;     ///< DIR/ca/identity_ca.cert.pem
  std::string permissions_ca;  ///< DIR/ca/permissions_ca.cert.pem
  std::string governance;      ///< DIR/governance.p7s
  std::string certificate;     ///< DIR/identities/<identity>/cert.pem
  std::string private_key;     ///< DIR/identities/<identity>/key.pem
  std::string permissions;     ///< DIR/identities/<identity>/permissions.p7s
};

/// Throws std::invalid_argument for an empty dir or identity, or an identity that is not a name.
SecurityFiles securityFiles(const SecurityConfig& config);

/// A validity period [unix seconds, UTC].
struct Validity {
  std::int64_t not_before_s = 0;
  std::int64_t not_after_s = 0;
};

/// What checkSecurity() found, for the start-up log.
struct SecurityCheck {
  SecurityFiles files;
  std::string subject;  ///< the certificate's subject, RFC 2253
  Validity certificate;
  Validity grant;
  Validity identity_ca;
  Validity permissions_ca;
};

/// Checks every file of the identity at `now_s` [unix seconds]: present and readable, the
/// certificates in their validity and the identity's issued by the identity CA, a grant for the
/// certificate's exact subject in the permissions file and inside its validity. Throws
/// std::runtime_error naming the file and what is wrong.
SecurityCheck checkSecurity(const SecurityConfig& config, std::int64_t now_s);

/// checkSecurity() at the current time, its result logged (a warning for what expires within
/// warn_days), then the plugin properties set on `qos` with absolute file:// URIs. Does nothing
/// when config.dir is empty.
void applySecurity(const SecurityConfig& config, eprosima::fastdds::dds::DomainParticipantQos& qos,
                   const Logger& logger);

/// Adds --security DIR (default $DULOC_SECURITY_DIR) and --identity NAME (default
/// `default_identity`; empty: the participant's name) to a CLI11 app, the one spelling every DDS
/// program uses. A template so that the wire does not depend on CLI11.
template <typename App>
void addSecurityOptions(App& app, SecurityConfig& security, const std::string& default_identity) {
  security.dir = defaultSecurityDir();
  security.identity = default_identity;
  app.add_option("--security", security.dir,
                 "DDS-Security material (deploy/security/make-fleet-security.sh; default $" +
                     std::string(kSecurityDirEnv) + "; empty: unsecured)");
  app.add_option("--identity", security.identity,
                 default_identity.empty()
                     ? std::string("identity in the security directory (default: the participant "
                                   "name)")
                     : "identity in the security directory (default: " + default_identity + ")");
}

}  // namespace duloc::wire
