// duloc-mapscore: how far each point of a prior map lies from the true surfaces of the simulated
// survey-day world (rebuilt from --world/--seed as duloc-sim builds it).
#include <fmt/format.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "duloc/sim/mapscore/map_score.hpp"
#include "duloc/sim/scenario_setup.hpp"
#include "duloc/sim/world/world_generator.hpp"
#include "duloc/sim/world/world_layout.hpp"

namespace {

std::vector<Eigen::Vector3d> readMap(const std::string& path) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (!std::filesystem::exists(path) || pcl::io::loadPCDFile(path, cloud) != 0) {
    throw std::runtime_error("cannot read the map '" + path + "'");
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(cloud.size());
  for (const pcl::PointXYZ& p : cloud) points.emplace_back(p.x, p.y, p.z);
  return points;
}

void writeReport(const std::string& path, const nlohmann::json& report) {
  std::ofstream out(path);
  out << report.dump(1) << '\n';
  if (!out) throw std::runtime_error("cannot write the report '" + path + "'");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "duloc-mapscore: distance of each prior-map point to the nearest true surface of the "
      "simulated survey-day world (p50 / p95 / p99, share within 5 and 10 cm)"};
  std::string map_pcd;
  std::string world = "yard";
  std::uint64_t seed = 1;
  std::string report_path;
  std::string realism = "real";
  app.add_option("--map", map_pcd, "the map to score (PCD, map frame)")->required();
  app.add_option("--world", world, "world preset the survey ran in: yard or port")
      ->capture_default_str();
  app.add_option("--seed", seed, "world seed the survey ran with")->capture_default_str();
  app.add_option("--report", report_path, "write the score as JSON");
  app.add_option("--realism", realism,
                 "duloc-sim --realism of the survey (its port features shape the world)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const duloc::sim::World truth =
        duloc::sim::generateWorld(duloc::sim::parsePreset(world), seed,
                                  duloc::sim::portFeatures(duloc::sim::parseRealism(realism)));
    const duloc::sim::SurfaceDistance surfaces(truth);
    const duloc::sim::MapScore score = duloc::sim::scoreMap(readMap(map_pcd), surfaces);
    nlohmann::json report = score.toJson();
    report["map"] = map_pcd;
    report["world"] = world;
    report["seed"] = seed;
    report["realism"] = realism;
    if (!report_path.empty()) writeReport(report_path, report);
    std::cout << fmt::format(
        "map {}: {} points, distance to the true surfaces p50 {:.3f} m, p95 {:.3f} m, "
        "p99 {:.3f} m; {:.1f} % within 5 cm, {:.1f} % within 10 cm\n",
        map_pcd, score.points, score.p50_m, score.p95_m, score.p99_m, 100.0 * score.within_5cm,
        100.0 * score.within_10cm);
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "duloc-mapscore: " << error.what() << '\n';
    return 1;
  }
}
