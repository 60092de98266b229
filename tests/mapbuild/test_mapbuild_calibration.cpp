// duloc-mapbuild's head calibration as a user runs it: a yard survey whose vehicle's true mounts
// differ from vehicle.yaml (--realism calibration). The estimated corrections are checked against
// the simulator's truth in world.json (read by this test only, never by the builder), the map
// against the true surfaces (duloc-mapscore), and the calibrated vehicle.yaml it writes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "duloc/common/angles.hpp"
#include "duloc/config/vehicle_config.hpp"
#include "duloc/core/so3.hpp"
#include "mapbuild_cli.hpp"

namespace duloc::mapbuild {
namespace {
namespace fs = std::filesystem;
using testing::readJson;
using testing::runProcess;

Eigen::Vector3d vec(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

/// A world.json mount: the true pose and (its error) the nominal one, T_true = T_nominal *
/// (Exp(rot), trans).
struct Mount {
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d nominal = Eigen::Isometry3d::Identity();
};

Mount mountOf(const nlohmann::json& j) {
  Mount m;
  const Eigen::Vector4d q =
      Eigen::Vector4d(j.at("q_xyzw")[0], j.at("q_xyzw")[1], j.at("q_xyzw")[2], j.at("q_xyzw")[3]);
  m.truth.linear() = Eigen::Quaterniond(q(3), q(0), q(1), q(2)).toRotationMatrix();
  m.truth.translation() = vec(j.at("t_m"));
  Eigen::Isometry3d error = Eigen::Isometry3d::Identity();
  error.linear() = core::expSO3(vec(j.at("error_rotation_vector_rad")));
  error.translation() = vec(j.at("error_translation_m"));
  m.nominal = m.truth * error.inverse();
  return m;
}

/// What the calibration can recover per head: the head's true pose relative to the IMU against
/// the nominal one, in the head frame (the INS gives the IMU's pose, so the IMU's own mount error
/// is in it too).
std::vector<Eigen::Isometry3d> trueCorrections(const nlohmann::json& world) {
  const nlohmann::json& sensors = world.at("fleet").at(0).at("sensors");
  const Mount imu = mountOf(sensors.at("T_lidar_imu"));
  std::vector<Eigen::Isometry3d> out;
  for (const nlohmann::json& head : sensors.at("heads")) {
    const Mount h = mountOf(head.at("T_lidar_head"));
    out.push_back((imu.nominal.inverse() * h.nominal).inverse() * (imu.truth.inverse() * h.truth));
  }
  return out;
}

double mapP95(const fs::path& dir, const std::string& map) {
  std::string output;
  EXPECT_EQ(runProcess(std::string(DULOC_MAPSCORE_BIN) +
                           " --world yard --seed 7 --realism calibration --map " +
                           (dir / map).string() + " --report " + (dir / (map + ".json")).string(),
                       &output),
            0)
      << output;
  return readJson(dir / (map + ".json")).at("p95_m").get<double>();
}

void checkCorrections(const nlohmann::json& calibration,
                      const std::vector<Eigen::Isometry3d>& truth) {
  ASSERT_EQ(calibration.at("heads").size(), truth.size());
  EXPECT_TRUE(calibration.at("converged").get<bool>());
  EXPECT_EQ(calibration.at("observed_dofs").get<int>(), 11) << "all but the heads' common height";
  std::vector<double> z;
  std::vector<double> true_z;
  for (std::size_t h = 0; h < truth.size(); ++h) {
    const nlohmann::json& head = calibration.at("heads").at(h);
    const Eigen::Vector3d rotation = vec(head.at("rotation_rad"));
    const Eigen::Vector3d true_rotation = core::logSO3(truth[h].linear());
    ASSERT_GT(true_rotation.norm(), 0.3 * kRadPerDeg)
        << "the survey must need a calibration for this test to mean something";
    // Measured: within 0.045 deg per axis (120 s of survey), 1-2 jackknife sigmas.
    EXPECT_LT((rotation - true_rotation).cwiseAbs().maxCoeff(), 0.1 * kRadPerDeg)
        << "head " << h << ": " << rotation.transpose() / kRadPerDeg << " deg, true "
        << true_rotation.transpose() / kRadPerDeg;
    const Eigen::Vector3d sigma = vec(head.at("rotation_sigma_rad"));
    EXPECT_GT(sigma.minCoeff(), 0.0);
    EXPECT_LT(sigma.maxCoeff(), 0.1 * kRadPerDeg);
    const Eigen::Vector3d translation = vec(head.at("translation_m"));
    EXPECT_LT((translation - truth[h].translation()).head<2>().cwiseAbs().maxCoeff(), 0.02)
        << "head " << h;
    z.push_back(translation.z());
    true_z.push_back(truth[h].translation().z());
  }
  // Only the heads' height difference is observed; their mean stays nominal.
  EXPECT_NEAR(z[0] - z[1], true_z[0] - true_z[1], 0.02);
  EXPECT_NEAR(z[0] + z[1], 0.0, 1e-3);
}

void checkCalibrationFile(const fs::path& dir, const nlohmann::json& calibration) {
  const VehicleCalibration nominal =
      config::readVehicleCalibration((dir / "survey" / "vehicle.yaml").string());
  const VehicleCalibration calibrated =
      config::readVehicleCalibration((dir / "calibrated.yaml").string());
  ASSERT_EQ(calibrated.heads.size(), nominal.heads.size());
  for (std::size_t h = 0; h < nominal.heads.size(); ++h) {
    const nlohmann::json& head = calibration.at("heads").at(h);
    Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
    correction.linear() = core::expSO3(vec(head.at("rotation_rad")));
    correction.translation() = vec(head.at("translation_m"));
    const Eigen::Isometry3d expected = nominal.heads[h].T_base_head * correction;
    EXPECT_LT((calibrated.heads[h].T_base_head.translation() - expected.translation()).norm(),
              1e-6);
    EXPECT_LT(core::logSO3(calibrated.heads[h].T_base_head.linear().transpose() * expected.linear())
                  .norm(),
              1e-8);
    EXPECT_EQ(calibrated.heads[h].topic, nominal.heads[h].topic);
  }
  EXPECT_TRUE(calibrated.imu.T_base_imu.isApprox(nominal.imu.T_base_imu))
      << "only the heads are calibrated";
}

// 120 s of the yard at 1 sweep/s, no traffic, the survey vehicle's mounts off by the build
// tolerance (0.5 deg relative to the IMU here): one test, so the survey is simulated once.
TEST(MapbuildCalibration, RecoversTheSurveyVehiclesHeadMountsAndUnwarpsTheMap) {
  const testing::ScratchSurvey survey("duloc_mapbuild_calibration");
  const fs::path& dir = survey.dir();
  std::string output;
  ASSERT_EQ(runProcess(std::string(DULOC_SIM_BIN) +
                           " survey --world yard --seed 7 --duration 120 --sweep-rate 1 "
                           "--realism calibration --no-labels --log-level warn --out " +
                           dir.string(),
                       &output),
            0)
      << output;
  const std::string mapbuild =
      std::string(DULOC_MAPBUILD_BIN) + " --survey " + (dir / "survey").string();
  ASSERT_EQ(runProcess(mapbuild + " --out " + (dir / "map.pcd").string() + " --report " +
                           (dir / "report.json").string() + " --calibration-out " +
                           (dir / "calibrated.yaml").string(),
                       &output),
            0)
      << output;
  EXPECT_NE(output.find("head front_left: rotation"), std::string::npos)
      << "the corrections are logged";
  ASSERT_EQ(runProcess(mapbuild + " --no-calibrate-heads --out " + (dir / "nominal.pcd").string() +
                           " --report " + (dir / "nominal.json").string(),
                       &output),
            0)
      << output;
  const nlohmann::json report = readJson(dir / "report.json");
  {
    SCOPED_TRACE("corrections against the truth");
    checkCorrections(report.at("head_calibration"), trueCorrections(readJson(dir / "world.json")));
  }
  {
    SCOPED_TRACE("calibrated vehicle.yaml");
    checkCalibrationFile(dir, report.at("head_calibration"));
  }
  EXPECT_GT(report.at("timing").at("head_calibration_s").get<double>(), 0.0);
  EXPECT_FALSE(readJson(dir / "nominal.json").at("head_calibration").at("enabled").get<bool>());
  // Measured p95 0.436 m with the nominal mounts, 0.065 m calibrated.
  const double p95_nominal = mapP95(dir, "nominal.pcd");
  const double p95_calibrated = mapP95(dir, "map.pcd");
  EXPECT_GT(p95_nominal, 0.2);
  EXPECT_LT(p95_calibrated, 0.1);
}

}  // namespace
}  // namespace duloc::mapbuild
