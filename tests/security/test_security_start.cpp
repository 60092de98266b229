// The start-up checks of DDS-Security (wire::checkSecurity) on material made by the real script,
// and the programs' clear errors: an expired certificate, an expired grant (which Fast DDS
// itself refuses silently), a missing file, a certificate of another CA. Also: the script is
// idempotent and writes grants for the certificates' exact RFC 2253 subjects.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "map_service_support.hpp"
#include "security_support.hpp"

namespace duloc::security_testing {
namespace {

namespace fs = std::filesystem;
namespace mst = map_service::testing;

std::string readFile(const fs::path& path) {
  std::ostringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

/// What checkSecurity() throws, or "" when it does not.
std::string checkError(const wire::SecurityConfig& config, std::int64_t now_s) {
  try {
    wire::checkSecurity(config, now_s);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

constexpr std::int64_t kYear2020 = 1577836800;  // 2020-01-01T00:00:00Z

class SecurityStart : public ::testing::Test {
 protected:
  void SetUp() override { makeFleetSecurity(material(), "IGV01"); }
  fs::path material() const { return dir_.path() / "security"; }
  fs::path identity(const std::string& name) const { return material() / "identities" / name; }
  wire::SecurityConfig as(const std::string& name) const { return {material().string(), name}; }
  static std::int64_t now() { return static_cast<std::int64_t>(std::time(nullptr)); }

  /// duloc-mapserver on a small store with `security_dir`.
  ProgramRun startMapServer(const fs::path& security_dir) const {
    const fs::path tiles = dir_.path() / "tiles";
    mst::SyntheticStoreParams params;
    params.points_per_tile = 100;
    mst::writeSyntheticStore(tiles, params);
    return runProgram({DULOC_MAPSERVER_BIN, "--tiles", tiles.string(), "--domain",
                       std::to_string(mst::testDomain()), "--security", security_dir.string()},
                      30.0);
  }

  mst::TempDir dir_{"security_start"};
};

TEST_F(SecurityStart, TheScriptIsIdempotentAndNamesSubjectsInRfc2253) {
  const std::string cert = readFile(identity("IGV01") / "cert.pem");
  const std::string permissions = readFile(identity("IGV01") / "permissions.p7s");
  const std::string governance = readFile(material() / "governance.p7s");
  makeFleetSecurity(material(), "IGV01");
  EXPECT_EQ(readFile(identity("IGV01") / "cert.pem"), cert);
  EXPECT_EQ(readFile(identity("IGV01") / "permissions.p7s"), permissions);
  EXPECT_EQ(readFile(material() / "governance.p7s"), governance);
  EXPECT_NE(permissions.find("<subject_name>CN=IGV01,O=DuLoc Fleet,C=DE</subject_name>"),
            std::string::npos);
  const auto check = wire::checkSecurity(as("IGV01"), now());
  EXPECT_EQ(check.subject, "CN=IGV01,O=DuLoc Fleet,C=DE");
  EXPECT_GT(check.grant.not_after_s, now() + 300 * 86400);
  // A vehicle added later gets its identity; the others keep theirs.
  makeFleetSecurity(material(), "IGV01,IGV02");
  EXPECT_EQ(readFile(identity("IGV01") / "cert.pem"), cert);
  EXPECT_EQ(checkError(as("IGV02"), now()), "");
}

TEST_F(SecurityStart, AnExpiredCertificateIsNamedByEveryCheck) {
  const std::string at_2030 = checkError(as("IGV01"), kYear2020 + 10 * 366 * 86400LL);
  EXPECT_NE(at_2030.find((identity("IGV01") / "cert.pem").string()), std::string::npos) << at_2030;
  EXPECT_NE(at_2030.find("expired"), std::string::npos) << at_2030;
  const std::string at_2020 = checkError(as("IGV01"), kYear2020);
  EXPECT_NE(at_2020.find("not valid before"), std::string::npos) << at_2020;

  const fs::path old = dir_.path() / "old";
  makeFleetSecurity(old, "IGV01", {"--valid-from", "2020-01-01", "--valid-to", "2021-01-01"});
  const ProgramRun run = startMapServer(old);
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find((old / "identities" / "mapserver" / "cert.pem").string()),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("expired on 2021-01-01"), std::string::npos) << run.output;
}

TEST_F(SecurityStart, AnExpiredGrantIsAClearErrorAtStart) {
  // The grant ends before its certificate: re-signed by the permissions CA, so only the date is
  // wrong (Fast DDS would refuse the participant without saying why).
  const fs::path xml = identity("mapserver") / "permissions.xml";
  std::string text = readFile(xml);
  text = std::regex_replace(text, std::regex("<not_after>[^<]*</not_after>"),
                            "<not_after>2021-06-30T00:00:00</not_after>");
  std::ofstream(xml) << text;
  const fs::path ca = material() / "ca";
  const ProgramRun sign =
      runProgram({"/usr/bin/openssl", "smime", "-sign", "-in", xml.string(), "-text", "-out",
                  (identity("mapserver") / "permissions.p7s").string(), "-signer",
                  (ca / "permissions_ca.cert.pem").string(), "-inkey",
                  (ca / "permissions_ca.key.pem").string()});
  ASSERT_EQ(sign.exit_code, 0) << sign.output;

  const ProgramRun run = startMapServer(material());
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find((identity("mapserver") / "permissions.p7s").string()),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("grant of 'CN=mapserver,O=DuLoc Fleet,C=DE' expired on 2021-06-30"),
            std::string::npos)
      << run.output;
}

TEST_F(SecurityStart, AMissingFileIsNamed) {
  fs::remove(identity("IGV01") / "key.pem");
  const std::string error = checkError(as("IGV01"), now());
  EXPECT_NE(error.find((identity("IGV01") / "key.pem").string() + ": missing"), std::string::npos)
      << error;
  EXPECT_NE(checkError(as("IGV07"), now()).find("IGV07/cert.pem"), std::string::npos)
      << "an identity the material does not hold";
}

TEST_F(SecurityStart, ACertificateOfAnotherCaIsRefused) {
  const fs::path other = dir_.path() / "other";
  makeFleetSecurity(other, "IGV01");
  fs::copy_file(other / "identities" / "IGV01" / "cert.pem", identity("IGV01") / "cert.pem",
                fs::copy_options::overwrite_existing);
  const std::string error = checkError(as("IGV01"), now());
  EXPECT_NE(error.find("not issued by the identity CA"), std::string::npos) << error;
}

}  // namespace
}  // namespace duloc::security_testing
