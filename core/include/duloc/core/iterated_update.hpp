// The iterated error-state Kalman update with point-to-plane residuals of BOTH maps stacked in one
// update (paper eq. (7)), with FAST-LIO's state-dimension gain K = (H^T R^-1 H + P^-1)^-1 H^T R^-1:
// a 29 x 29 solve whatever the number of points. Points are re-associated at every iterate.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "duloc/core/point_to_plane.hpp"
#include "duloc/core/state.hpp"

namespace duloc::core {

/// Which map a plane came from.
enum class MapSource : std::uint8_t { kPrior = 0, kLocal = 1 };

/// One sweep point associated with a plane of one of the maps.
struct PlaneMatch {
  Eigen::Vector3d p_lidar =
      Eigen::Vector3d::Zero();  ///< deskewed point in the `lidar` frame at sweep end
  MapPlane plane;
  double sigma = 0.05;  ///< std of the point-to-plane distance [m] (noise of this map and point)
  MapSource source = MapSource::kPrior;
  std::int32_t tag = -1;  ///< caller's label, e.g. the prior-map tile (per-tile change evidence)
};

/// Fills `matches` for the iterate x (cleared by the caller); called once per iteration.
using AssociateFunction = std::function<void(const State& x, std::vector<PlaneMatch>& matches)>;

struct IteratedUpdateParams {
  int max_iterations = 4;               ///< re-associations per sweep
  double converged_rotation = 1e-4;     ///< stop when the step's rotation is below this [rad]
  double converged_translation = 1e-3;  ///< ... and its translation below this [m]
  /// Huber threshold in units of each match's sigma, per MapSource. The prior map is the absolute
  /// anchor: its residuals keep their pull up to 4 sigma, so an estimate that drifted off it
  /// (through an IMU outage, say) is drawn back rather than held by a local map built along the
  /// drift. The local map's residuals are cut early: it also holds moving things seen a moment ago.
  double huber_k[2] = {4.0, 1.5};
};

/// What the update saw: the health signals of one sweep (per map where it matters).
struct UpdateReport {
  int iterations = 0;
  bool converged = false;
  int matches[2] = {0, 0};              ///< per MapSource, at the last iterate
  int inliers[2] = {0, 0};              ///< |r| <= huber_k[source] * sigma, per MapSource
  double residual_rms[2] = {0.0, 0.0};  ///< [m] per MapSource
  /// Smallest eigenvalue of the position block of H^T R^-1 H and its eigenvector: how well the
  /// planes pin the position down (small: degenerate, e.g. an open quay or a long container row).
  double min_position_information = 0.0;  ///< [1/m^2]
  Eigen::Vector3d weakest_direction = Eigen::Vector3d::Zero();
};

/// Updates x and P in place; a sweep without matches leaves them unchanged (report.iterations = 0).
UpdateReport iteratedUpdate(State& x, ErrorMatrix& P, const AssociateFunction& associate,
                            const IteratedUpdateParams& params);

}  // namespace duloc::core
