// A secured fleet of real processes (duloc-mapserver, duloc-monitor, duloc-tilefetch) and
// participants of this test's own, on a domain of the test's own, with material made by
// deploy/security/make-fleet-security.sh: the fleet works end to end; participants without
// authentication or with a foreign CA receive nothing and cannot write into it; a vehicle's
// certificate cannot publish another vehicle's pose. The monitor's view is read over its HTTP API.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "monitor_processes.hpp"
#include "security_support.hpp"

namespace duloc::security_testing {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class SecureFleet : public monitor::testing::MonitorProcessFixture {
 protected:
  void SetUp() override { makeFleetSecurity(material(), "IGV01,IGV02"); }

  std::filesystem::path material() const { return dir() / "security"; }
  wire::SecurityConfig as(const std::string& identity) const {
    return {material().string(), identity};
  }
  std::vector<std::string> securityArgs(const std::string& identity) const {
    return {"--security", material().string(), "--identity", identity};
  }

  /// Secured map server and monitor; the monitor's HTTP port once it holds the manifest.
  int startSecuredServers() {
    return startMapAndMonitor(securityArgs("monitor"), {}, securityArgs("mapserver"));
  }

  /// The vehicles of the monitor's /api/fleet, by id.
  static std::map<std::string, nlohmann::json> monitorVehicles(int port) {
    httplib::Client http("127.0.0.1", port);
    const auto reply = http.Get("/api/fleet");
    std::map<std::string, nlohmann::json> vehicles;
    if (!reply || reply->status != 200) return vehicles;
    const auto fleet = nlohmann::json::parse(reply->body);
    for (const auto& v : fleet.at("vehicles")) {
      vehicles[v.at("vehicle_id").get<std::string>()] = v;
    }
    return vehicles;
  }

  /// One pose stream: `vehicle_id`'s poses at (x_m, 30 m) on `writer`.
  struct Stream {
    wire::VehiclePublisher* writer;
    std::string vehicle_id;
    double x_m;
  };

  /// Publishes a pose on every stream every 50 ms (a vehicle's 20 Hz) until `done()` or
  /// `timeout`; returns done().
  template <typename Done>
  static bool publishUntil(const std::vector<Stream>& streams, Done&& done, milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    for (std::uint64_t seq = 1; !done(); ++seq) {
      if (Clock::now() > deadline) return false;
      for (const Stream& stream : streams) {
        auto pose = poseAt(stream.vehicle_id, seq, stream.x_m, 30.0);
        stream.writer->publish(pose);
      }
      std::this_thread::sleep_for(milliseconds(50));
    }
    return true;
  }
};

TEST_F(SecureFleet, AVehicleTheMapServerAndTheMonitorWorkTogether) {
  const int port = startSecuredServers();
  ASSERT_GT(port, 0) << "the secured monitor never held the secured server's manifest:\n"
                     << monitor()->errors();
  EXPECT_NE(monitor()->errors().find("security: identity 'monitor'"), std::string::npos);

  auto& fetch = spawn("tilefetch", {DULOC_TILEFETCH_BIN, "--client-id", "IGV01", "--tiles", "all",
                                    "--timeout", "30", "--security", material().string()});
  ASSERT_EQ(fetch.waitForExit(60.0), 0) << fetch.errors();
  const auto report = nlohmann::json::parse(fetch.output());
  ASSERT_EQ(report.at("tiles").size(), 8u) << report.dump();
  for (const auto& t : report.at("tiles")) EXPECT_TRUE(t.at("intact").get<bool>()) << t.dump();

  wire::MapParticipant vehicle(participantConfig(domain(), "IGV01", as("IGV01")));
  wire::VehiclePublisher publisher(vehicle.participant(), {"IGV01", true});
  const bool seen = publishUntil(
      {{&publisher, "IGV01", 40.0}},
      [&] {
        const auto vehicles = monitorVehicles(port);
        const auto it = vehicles.find("IGV01");
        return it != vehicles.end() && it->second.at("has_pose").get<bool>();
      },
      milliseconds(30000));
  EXPECT_TRUE(seen) << "the monitor never saw IGV01's secured poses:\n" << monitor()->errors();
  EXPECT_NEAR(monitorVehicles(port).at("IGV01").at("x_m").get<double>(), 40.0, 1e-6);
}

TEST_F(SecureFleet, OutsidersReceiveNothingAndCannotWriteIntoIt) {
  makeFleetSecurity(dir() / "foreign", "IGV02");  // the same names under another CA
  const int port = startSecuredServers();
  ASSERT_GT(port, 0) << monitor()->errors();

  const wire::SecurityConfig foreign{(dir() / "foreign").string(), "observer"};
  PoseCounter insider(domain(), "observer", as("observer"));
  PoseCounter unauthenticated(domain(), "outsider", {});
  PoseCounter foreign_reader(domain(), "observer", foreign);
  wire::MapParticipant plain(participantConfig(domain(), "IGV09", {}));
  wire::VehiclePublisher plain_writer(plain.participant(), {"IGV09", false});
  wire::MapParticipant impostor(
      participantConfig(domain(), "IGV02", {(dir() / "foreign").string(), "IGV02"}));
  wire::VehiclePublisher impostor_writer(impostor.participant(), {"IGV02", false});
  wire::MapParticipant vehicle(participantConfig(domain(), "IGV01", as("IGV01")));
  wire::VehiclePublisher vehicle_writer(vehicle.participant(), {"IGV01", false});

  const bool flowing = publishUntil(
      {{&vehicle_writer, "IGV01", 40.0},
       {&plain_writer, "IGV09", 60.0},
       {&impostor_writer, "IGV02", 80.0}},
      // Three seconds of the fleet's own poses at the insider, and the monitor has them: the
      // outsiders had that long too.
      [&] { return insider.counts()["IGV01"] >= 60 && monitorVehicles(port).count("IGV01") > 0; },
      milliseconds(40000));
  ASSERT_TRUE(flowing) << "the secured fleet itself did not work:\n" << monitor()->errors();

  // Each outsider reads its own kind (so it is alive and listening), never the fleet's vehicle.
  const auto at_unauthenticated = unauthenticated.counts();
  const auto at_foreign = foreign_reader.counts();
  EXPECT_EQ(at_unauthenticated.count("IGV01"), 0u) << "an unauthenticated participant read it";
  EXPECT_EQ(at_foreign.count("IGV01"), 0u) << "a participant of a foreign CA read the fleet";
  EXPECT_GT(at_unauthenticated.count("IGV09"), 0u);
  EXPECT_GT(at_foreign.count("IGV02"), 0u);
  const auto at_insider = insider.counts();
  EXPECT_EQ(at_insider.count("IGV09"), 0u) << "an unauthenticated writer got into the fleet";
  EXPECT_EQ(at_insider.count("IGV02"), 0u) << "a writer of a foreign CA got into the fleet";
  const auto at_monitor = monitorVehicles(port);
  EXPECT_EQ(at_monitor.count("IGV09"), 0u);
  EXPECT_EQ(at_monitor.count("IGV02"), 0u);
}

TEST_F(SecureFleet, AVehicleCertificateCannotPublishAnotherVehiclesPose) {
  const int port = startSecuredServers();
  ASSERT_GT(port, 0) << monitor()->errors();
  wire::MapParticipant igv02(participantConfig(domain(), "IGV02", as("IGV02")));

  // In IGV01's partition: access control refuses the writers.
  EXPECT_THROW(wire::VehiclePublisher(igv02.participant(), {"IGV01", false}), std::runtime_error);
  EXPECT_THROW(wire::VehiclePublisher(igv02.participant(), {"IGV01", true}), std::runtime_error);

  // In its own partition, with IGV01's id inside: the monitor drops the forgery.
  wire::VehiclePublisher writer(igv02.participant(), {"IGV02", false});
  const bool done = publishUntil(
      {{&writer, "IGV02", 40.0}, {&writer, "IGV01", 999.0}},
      [&] {
        return monitorVehicles(port).count("IGV02") > 0 &&
               monitor()->errors().find("dropped a sample for IGV01") != std::string::npos;
      },
      milliseconds(30000));
  ASSERT_TRUE(done) << monitor()->errors();
  EXPECT_EQ(monitorVehicles(port).count("IGV01"), 0u) << "the monitor took the forged pose";
}

}  // namespace
}  // namespace duloc::security_testing
