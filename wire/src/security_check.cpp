// The checks of an identity's DDS-Security files that Fast DDS does not report clearly (see
// dds_security.hpp): certificates read with OpenSSL, the grant found in the signed permissions.
#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "duloc/wire/dds_security.hpp"

namespace duloc::wire {

namespace {

namespace fs = std::filesystem;

struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
using X509Ptr = std::unique_ptr<X509, X509Free>;

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw std::runtime_error("security: " + file + ": " + what);
}

void requireFile(const std::string& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    fail(file, "missing (make it with deploy/security/make-fleet-security.sh)");
  }
  if (!std::ifstream(file).good()) fail(file, "cannot be read");
}

X509Ptr readCertificate(const std::string& file) {
  requireFile(file);
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new_file(file.c_str(), "r"), &BIO_free);
  X509Ptr cert(bio ? PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!cert) fail(file, "not a PEM certificate");
  return cert;
}

std::int64_t toUnix(const ASN1_TIME* time) {
  std::tm tm{};
  ASN1_TIME_to_tm(time, &tm);
  return static_cast<std::int64_t>(timegm(&tm));
}

std::string isoDate(std::int64_t unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

void requireValid(const std::string& file, const std::string& what, const Validity& v,
                  std::int64_t now_s) {
  if (now_s < v.not_before_s) fail(file, what + " is not valid before " + isoDate(v.not_before_s));
  if (now_s > v.not_after_s) fail(file, what + " expired on " + isoDate(v.not_after_s));
}

Validity validityOf(const X509Ptr& cert) {
  return {toUnix(X509_get0_notBefore(cert.get())), toUnix(X509_get0_notAfter(cert.get()))};
}

Validity checkedCertificate(const std::string& file, const char* what, std::int64_t now_s) {
  const Validity v = validityOf(readCertificate(file));
  requireValid(file, what, v, now_s);
  return v;
}

std::string rfc2253Subject(const X509Ptr& cert) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new(BIO_s_mem()), &BIO_free);
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert.get()), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

/// The text between <tag> and </tag> in `text` from `from`, or npos-marked empty.
std::string element(const std::string& text, const std::string& tag, std::size_t from = 0) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const auto begin = text.find(open, from);
  if (begin == std::string::npos) return {};
  const auto end = text.find(close, begin);
  if (end == std::string::npos) return {};
  return text.substr(begin + open.size(), end - begin - open.size());
}

/// xs:dateTime "2027-12-22T05:17:25" (UTC; a trailing Z or fraction is ignored).
std::int64_t parseDateTime(const std::string& file, const std::string& text) {
  std::tm tm{};
  if (std::sscanf(text.c_str(), "%d-%d-%dT%d:%d:%d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec) != 6) {
    fail(file, "grant validity '" + text + "' is not a date and time (YYYY-MM-DDTHH:MM:SS)");
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return static_cast<std::int64_t>(timegm(&tm));
}

/// The validity of the grant for `subject` in the (S/MIME, clear-text) permissions file.
Validity grantValidity(const std::string& file, const std::string& subject) {
  requireFile(file);
  std::ostringstream buffer;
  buffer << std::ifstream(file).rdbuf();
  const std::string text = buffer.str();
  for (auto at = text.find("<grant"); at != std::string::npos; at = text.find("<grant", at + 1)) {
    if (element(text, "subject_name", at) != subject) continue;
    const std::string validity = element(text, "validity", at);
    return {parseDateTime(file, element(validity, "not_before")),
            parseDateTime(file, element(validity, "not_after"))};
  }
  fail(file, "no grant for the subject '" + subject +
                 "' of the identity's certificate (RFC 2253 names must match exactly)");
}

}  // namespace

SecurityCheck checkSecurity(const SecurityConfig& config, std::int64_t now_s) {
  SecurityCheck check;
  check.files = securityFiles(config);
  const SecurityFiles& f = check.files;
  check.identity_ca = checkedCertificate(f.identity_ca, "the identity CA certificate", now_s);
  check.permissions_ca =
      checkedCertificate(f.permissions_ca, "the permissions CA certificate", now_s);
  requireFile(f.governance);
  const X509Ptr cert = readCertificate(f.certificate);
  requireFile(f.private_key);
  check.certificate = validityOf(cert);
  requireValid(f.certificate, "the certificate of '" + config.identity + "'", check.certificate,
               now_s);
  const X509Ptr ca = readCertificate(f.identity_ca);
  if (X509_verify(cert.get(), X509_get0_pubkey(ca.get())) != 1) {
    fail(f.certificate, "not issued by the identity CA " + f.identity_ca);
  }
  check.subject = rfc2253Subject(cert);
  check.grant = grantValidity(f.permissions, check.subject);
  requireValid(f.permissions, "the grant of '" + check.subject + "'", check.grant, now_s);
  return check;
}

}  // namespace duloc::wire
