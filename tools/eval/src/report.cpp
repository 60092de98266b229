// JSON and table forms of an evaluation report.
#include "duloc/eval/report.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include "duloc/common/angles.hpp"

namespace duloc::eval {
nlohmann::json toJson(const EvalReport& report) {
  const Metrics& m = report.metrics;
  nlohmann::json json;
  json["ate_mean_m"] = m.translation_m.mean;
  json["ate_rmse_m"] = m.translation_m.rmse;
  json["ate_max_m"] = m.translation_m.max;
  json["ate_median_m"] = m.translation_m.median;
  json["ate_std_m"] = m.translation_m.std;
  json["ate_min_m"] = m.translation_m.min;
  json["ate_h_mean_m"] = m.horizontal_m.mean;
  json["ate_h_max_m"] = m.horizontal_m.max;
  json["ate_v_mean_m"] = m.vertical_m.mean;
  json["ate_v_max_m"] = m.vertical_m.max;
  json["lateral_mean_m"] = m.lateral_abs_m.mean;
  json["lateral_max_m"] = m.lateral_abs_m.max;
  json["longitudinal_mean_m"] = m.longitudinal_abs_m.mean;
  json["longitudinal_max_m"] = m.longitudinal_abs_m.max;
  json["yaw_mean_deg"] = m.yaw_abs_rad.mean * kDegPerRad;
  json["yaw_max_deg"] = m.yaw_abs_rad.max * kDegPerRad;
  json["availability"] = report.availability.share;
  json["availability_covered_s"] = report.availability.covered_s;
  json["gt_time_s"] = report.availability.gt_time_s;
  json["poses"] = m.poses;
  json["estimate_poses_total"] = report.estimates_total;
  json["skipped_outside_gt"] = report.skipped_outside_gt;
  json["skipped_gt_gap"] = report.skipped_gt_gap;
  json["aligned"] = report.params.align;
  json["availability_threshold_m"] = report.params.threshold_m;
  json["availability_max_dt_s"] = report.params.max_dt_s;
  json["max_gt_gap_s"] = report.params.max_gt_gap_s;
  if (report.params.align) {
    const Eigen::Vector3d t = report.T_map_estmap.translation();
    json["align_translation_m"] = {t.x(), t.y(), t.z()};
    json["align_rotation_deg"] =
        Eigen::AngleAxisd(report.T_map_estmap.rotation()).angle() * kDegPerRad;
  }
  return json;
}

std::string formatTable(const EvalReport& report) {
  const Metrics& m = report.metrics;
  std::string table;
  table += fmt::format("poses scored    {} of {} ({} outside GT, {} in GT gaps){}\n", m.poses,
                       report.estimates_total, report.skipped_outside_gt, report.skipped_gt_gap,
                       report.params.align ? ", SE(3)-aligned" : "");
  table += fmt::format("{:<14}{:>10}{:>10}{:>10}\n", "error", "mean", "rmse", "max");
  table += fmt::format("{:<14}{:>10.4f}{:>10.4f}{:>10.4f}  m\n", "ATE", m.translation_m.mean,
                       m.translation_m.rmse, m.translation_m.max);
  table += fmt::format("{:<14}{:>10.4f}{:>10.4f}{:>10.4f}  m\n", "horizontal", m.horizontal_m.mean,
                       m.horizontal_m.rmse, m.horizontal_m.max);
  table += fmt::format("{:<14}{:>10.4f}{:>10.4f}{:>10.4f}  m\n", "vertical", m.vertical_m.mean,
                       m.vertical_m.rmse, m.vertical_m.max);
  table += fmt::format("{:<14}{:>10.4f}{:>10.4f}{:>10.4f}  m\n", "lateral", m.lateral_abs_m.mean,
                       m.lateral_abs_m.rmse, m.lateral_abs_m.max);
  table +=
      fmt::format("{:<14}{:>10.4f}{:>10.4f}{:>10.4f}  m\n", "longitudinal",
                  m.longitudinal_abs_m.mean, m.longitudinal_abs_m.rmse, m.longitudinal_abs_m.max);
  table += fmt::format("{:<14}{:>10.4f}{:>10.4f}{:>10.4f}  deg\n", "yaw",
                       m.yaw_abs_rad.mean * kDegPerRad, m.yaw_abs_rad.rmse * kDegPerRad,
                       m.yaw_abs_rad.max * kDegPerRad);
  if (report.params.align) {
    const Eigen::Vector3d t = report.T_map_estmap.translation();
    table +=
        fmt::format("alignment       [{:.4f}, {:.4f}, {:.4f}] m, {:.4f} deg\n", t.x(), t.y(), t.z(),
                    Eigen::AngleAxisd(report.T_map_estmap.rotation()).angle() * kDegPerRad);
  }
  table += fmt::format("availability    {:.2f} % of {:.2f} s (error <= {} m)\n",
                       100.0 * report.availability.share, report.availability.gt_time_s,
                       report.params.threshold_m);
  return table;
}

}  // namespace duloc::eval
