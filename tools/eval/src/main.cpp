// duloc-eval: scores an estimated T_map_imu trajectory against ground truth (TUM files) and
// writes the metrics as JSON; a front end to duloc::eval::evaluate().
#include <CLI/CLI.hpp>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/common/tum.hpp"
#include "duloc/eval/evaluation.hpp"
#include "duloc/eval/report.hpp"

namespace {

struct CliOptions {
  std::string gt_path;
  std::string est_path;
  std::string json_path;
  std::string log_level = "warn";
  duloc::eval::EvalParams params;
};

void writeJson(const std::string& path, const nlohmann::json& json) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write JSON report '" + path + "'");
  out << json.dump(2) << '\n';
  if (!out) throw std::runtime_error("error while writing JSON report '" + path + "'");
}

int run(const CliOptions& options) {
  const duloc::Logger logger(duloc::makeStderrSink(), "duloc-eval",
                             duloc::parseLogLevel(options.log_level));
  const duloc::Trajectory gt = duloc::readTum(options.gt_path);
  const duloc::Trajectory est = duloc::readTum(options.est_path);
  const duloc::eval::EvalReport report = duloc::eval::evaluate(gt, est, options.params, logger);
  writeJson(options.json_path, duloc::eval::toJson(report));
  std::cout << duloc::eval::formatTable(report);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CliOptions options;
  CLI::App app{
      "Scores an estimated trajectory against ground truth (both T_map_imu, TUM format): ATE, "
      "lateral/longitudinal and yaw error, availability. Metrics follow evo_ape's translation "
      "part; the ground truth is interpolated at each estimate stamp.",
      "duloc-eval"};
  app.add_option("--gt", options.gt_path, "ground-truth trajectory (TUM)")->required();
  app.add_option("--est", options.est_path, "estimated trajectory (TUM)")->required();
  app.add_option("--json", options.json_path, "output JSON report")->required();
  app.add_flag("--align", options.params.align,
               "SE(3) Umeyama alignment of the estimate onto the ground truth (as evo's -a)");
  app.add_option("--max-dt", options.params.max_dt_s,
                 "availability: how far [s] outside a ground-truth interval a good estimate "
                 "may lie and still cover it")
      ->capture_default_str();
  app.add_option("--max-gt-gap", options.params.max_gt_gap_s,
                 "longest ground-truth interval [s] interpolated across; estimates in longer "
                 "gaps are skipped")
      ->capture_default_str();
  app.add_option("--threshold", options.params.threshold_m,
                 "availability: largest translation error [m] that counts as localized")
      ->capture_default_str();
  app.add_option("--log-level", options.log_level, "debug, info, warn or error")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::cerr << "duloc-eval: error: " << error.what() << '\n';
    return 1;
  }
}
