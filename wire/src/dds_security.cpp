// DDS-Security of a participant: file layout, start-up log and plugin properties (see
// dds_security.hpp).
#include "duloc/wire/dds_security.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace duloc::wire {

namespace {

namespace fs = std::filesystem;

void requireName(const std::string& identity) {
  if (identity.empty()) throw std::invalid_argument("security: empty identity");
  for (const char c : identity) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) throw std::invalid_argument("security: identity '" + identity + "' is not a name");
  }
}

double daysLeft(const Validity& v, std::int64_t now_s) {
  return static_cast<double>(v.not_after_s - now_s) / 86400.0;
}

void logExpiry(const Logger& logger, int warn_days, const std::string& what,
               const std::string& file, const Validity& v, std::int64_t now_s) {
  const double days = daysLeft(v, now_s);
  if (days < warn_days) {
    logger.warn("security: {} expires in {:.1f} days ({})", what, days, file);
  } else {
    logger.info("security: {} valid for {:.0f} more days ({})", what, days, file);
  }
}

}  // namespace

std::string defaultSecurityDir() {
  const char* env = std::getenv(kSecurityDirEnv);
  return env == nullptr ? std::string() : std::string(env);
}

SecurityFiles securityFiles(const SecurityConfig& config) {
  if (config.dir.empty()) throw std::invalid_argument("security: no directory given");
  requireName(config.identity);
  const fs::path dir = fs::absolute(config.dir).lexically_normal();
  const fs::path id = dir / "identities" / config.identity;
  return {(dir / "ca" / "identity_ca.cert.pem").string(),
          (dir / "ca" / "permissions_ca.cert.pem").string(),
          (dir / "governance.p7s").string(),
          (id / "cert.pem").string(),
          (id / "key.pem").string(),
          (id / "permissions.p7s").string()};
}

void applySecurity(const SecurityConfig& config, eprosima::fastdds::dds::DomainParticipantQos& qos,
                   const Logger& logger) {
  if (config.dir.empty()) return;
  const std::int64_t now_s = std::chrono::duration_cast<std::chrono::seconds>(
                                 std::chrono::system_clock::now().time_since_epoch())
                                 .count();
  const SecurityCheck check = checkSecurity(config, now_s);
  const SecurityFiles& f = check.files;
  logger.info("security: identity '{}' ({}) from {}", config.identity, check.subject, config.dir);
  logExpiry(logger, config.warn_days, "certificate", f.certificate, check.certificate, now_s);
  logExpiry(logger, config.warn_days, "grant", f.permissions, check.grant, now_s);
  logExpiry(logger, config.warn_days, "identity CA", f.identity_ca, check.identity_ca, now_s);
  logExpiry(logger, config.warn_days, "permissions CA", f.permissions_ca, check.permissions_ca,
            now_s);
  auto& properties = qos.properties().properties();
  const auto set = [&properties](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  // Fast DDS 2.9 reads only absolute file:// URIs.
  const auto uri = [](const std::string& path) { return "file://" + path; };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set(auth + "identity_ca", uri(f.identity_ca));
  set(auth + "identity_certificate", uri(f.certificate));
  set(auth + "private_key", uri(f.private_key));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set(access + "permissions_ca", uri(f.permissions_ca));
  set(access + "governance", uri(f.governance));
  set(access + "permissions", uri(f.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace duloc::wire
