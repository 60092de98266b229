// Validation of the estimator's settings.
#include "duloc/core/estimator_params.hpp"

#include <stdexcept>
#include <string>

namespace duloc::core {
namespace {
void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("estimator parameter ") + field + " " + rule);
}
}  // namespace

void EstimatorParams::validate() const {
  require(gravity > 5.0 && gravity < 15.0, "gravity", "must be within (5, 15) m/s^2");
  require(imu_timeout > 0.0, "imu_timeout", "must be > 0 s");
  require(cv_step > 0.0 && cv_step <= 0.1, "cv_step", "must be within (0, 0.1] s");
  require(late_imu_tolerance >= 0.0, "late_imu_tolerance", "must be >= 0 s");
  require(update.max_iterations >= 1, "update.max_iterations", "must be >= 1");
  require(initial_refine_iterations >= 1, "initial_refine_iterations", "must be >= 1");
  require(prior_sigma > 0.0 && local_sigma > 0.0, "prior_sigma/local_sigma", "must be > 0 m");
  require(prior_gate > 0.0 && local_gate > 0.0, "prior_gate/local_gate", "must be > 0 m");
  require(local_neighbours >= 3, "local_neighbours", "must be >= 3");
  require(preprocess.voxel_size > 0.0, "preprocess.voxel_size", "must be > 0 m");
  require(initial_search_radius >= 0.0 && initial_search_radius <= 10.0, "initial_search_radius",
          "must be within 0..10 m");
  require(initial_search_step > 0.05, "initial_search_step", "must be > 0.05 m");
  require(preprocess.max_voxel_size >= preprocess.voxel_size, "preprocess.max_voxel_size",
          "must be >= preprocess.voxel_size");
  require(preprocess.min_range >= 0.0 && preprocess.max_range > preprocess.min_range,
          "preprocess range", "must satisfy 0 <= min_range < max_range");
  require(preprocess.max_range / preprocess.voxel_size < 1.0e5, "preprocess.max_range / voxel_size",
          "must be below 1e5 voxels");
  require(evidence_cell > 0.0, "evidence_cell", "must be > 0 m");
  require(recovery_gap_s > 0.0 && recovery_radius_per_s >= 0.0,
          "recovery_gap_s/recovery_radius_per_s", "must be > 0 s and >= 0 m/s");
  require(recovery_step > 0.05 && recovery_max_radius >= 0.0 && recovery_max_radius <= 20.0,
          "recovery_step/recovery_max_radius", "must be > 0.05 m and within 0..20 m");
  core::validate(imu_noise);
  core::validate(head_calibration);
  local_map.validate();
  local_plane.validate();
}

}  // namespace duloc::core
