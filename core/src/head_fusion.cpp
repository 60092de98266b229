// HeadFusion: revolutions by overlapping spans on the IMU clock, fused into `lidar`.
#include "duloc/core/head_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace duloc::core {
namespace {

/// Each head's points are in time order; the fused sweep keeps that order over every head.
void mergeByTime(std::vector<LidarPoint>& points, std::size_t begin) {
  const auto by_time = [](const LidarPoint& a, const LidarPoint& b) { return a.time < b.time; };
  std::inplace_merge(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(begin),
                     points.end(), by_time);
}

/// The same merge, with each point's source index moved along (for the labels).
void mergeByTime(std::vector<LidarPoint>& points, std::vector<std::uint32_t>& order,
                 std::size_t begin) {
  struct Tagged {
    LidarPoint point;
    std::uint32_t index;
  };
  std::vector<Tagged> tagged(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) tagged[i] = {points[i], order[i]};
  const auto by_time = [](const Tagged& a, const Tagged& b) { return a.point.time < b.point.time; };
  std::inplace_merge(tagged.begin(), tagged.begin() + static_cast<std::ptrdiff_t>(begin),
                     tagged.end(), by_time);
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = tagged[i].point;
    order[i] = tagged[i].index;
  }
}

/// [ns] overlap of [a0, a1] and [b0, b1]; negative when apart.
StampNs overlap(StampNs a0, StampNs a1, StampNs b0, StampNs b1) {
  return std::min(a1, b1) - std::max(a0, b0);
}

}  // namespace

bool HeadFusion::Revolution::has(std::size_t head) const {
  return std::any_of(heads.begin(), heads.end(),
                     [head](const HeadSweep& h) { return h.head == head; });
}

HeadFusion::HeadFusion(const VehicleCalibration& calibration, HeadFusionParams params)
    : calibration_(calibration), params_(std::move(params)) {
  std::uint16_t rings = 0;
  for (std::size_t h = 0; h < calibration_.heads.size(); ++h) {
    const LidarHeadCalibration& head = calibration_.heads[h];
    if (calibration_.headByFrame(head.frame_id) != &head) {
      throw std::invalid_argument("HeadFusion: two heads publish in frame '" + head.frame_id + "'");
    }
    ring_offsets_.push_back(rings);
    rings = static_cast<std::uint16_t>(rings + head.rings);
  }
}

std::size_t HeadFusion::headOf(const std::string& frame_id) const {
  for (std::size_t h = 0; h < calibration_.heads.size(); ++h) {
    if (calibration_.heads[h].frame_id == frame_id) return h;
  }
  throw std::invalid_argument(
      "HeadFusion: a sweep in frame '" + frame_id +
      "', which is no head of the vehicle calibration (no mount configured for it "
      "and none in /tf_static)");
}

HeadFusion::HeadSweep HeadFusion::onImuClock(std::size_t head, LidarSweep sweep) const {
  HeadSweep out;
  out.head = head;
  // t_imu = t_head - offset (VehicleCalibration).
  out.start = sweep.stamp -
              static_cast<StampNs>(std::llround(calibration_.heads[head].time_offset_s * 1e9));
  float first = 0.0F;
  float last = 0.0F;
  if (!sweep.points.empty()) {
    first = sweep.points.front().time;
    last = first;
    for (const LidarPoint& p : sweep.points) {
      first = std::min(first, p.time);
      last = std::max(last, p.time);
    }
  }
  out.end = out.start + fromSeconds(static_cast<double>(last));
  out.start += fromSeconds(static_cast<double>(first));
  out.sweep = std::move(sweep);
  return out;
}

std::vector<LidarSweep> HeadFusion::add(LidarSweep sweep) {
  std::vector<LidarSweep> out;
  if (sweep.frame_id == params_.fused_frame) {
    std::vector<LidarSweep> flushed = flush();
    flushed.push_back(std::move(sweep));
    return flushed;
  }
  const std::size_t head = headOf(sweep.frame_id);  // before the sweep is moved from
  HeadSweep head_sweep = onImuClock(head, std::move(sweep));
  const StampNs newest_end = head_sweep.end;
  place(std::move(head_sweep), out);
  emitReady(newest_end, out);
  return out;
}

void HeadFusion::place(HeadSweep sweep, std::vector<LidarSweep>& out) {
  if (emitted_any_ && sweep.start < emitted_start_) {
    ++late_;  // its revolution is gone: fusing it now would send the estimator back in time
    return;
  }
  // A revolution that already holds this head is complete once the head's next sweep comes.
  while (!pending_.empty() && pending_.front().has(sweep.head) &&
         pending_.front().end < sweep.end) {
    emitFront(out);
  }
  Revolution* best = nullptr;
  StampNs best_overlap = 0;
  for (Revolution& revolution : pending_) {
    const StampNs shared = overlap(revolution.start, revolution.end, sweep.start, sweep.end);
    if (!revolution.has(sweep.head) && shared >= 0 && (best == nullptr || shared > best_overlap)) {
      best = &revolution;
      best_overlap = shared;
    }
  }
  if (best == nullptr) {
    Revolution revolution;
    revolution.start = sweep.start;
    revolution.end = sweep.end;
    revolution.heads.push_back(std::move(sweep));
    const auto at =
        std::find_if(pending_.begin(), pending_.end(),
                     [&revolution](const Revolution& r) { return r.start > revolution.start; });
    pending_.insert(at, std::move(revolution));
    return;
  }
  best->start = std::min(best->start, sweep.start);
  best->end = std::max(best->end, sweep.end);
  best->heads.push_back(std::move(sweep));
}

void HeadFusion::emitReady(StampNs newest_end, std::vector<LidarSweep>& out) {
  const StampNs wait = fromSeconds(params_.max_wait_s);
  while (!pending_.empty()) {
    const Revolution& front = pending_.front();
    const bool complete = front.heads.size() == calibration_.heads.size();
    if (!complete && newest_end <= front.end + wait) break;
    emitFront(out);
  }
}

std::vector<LidarSweep> HeadFusion::flush() {
  std::vector<LidarSweep> out;
  while (!pending_.empty()) emitFront(out);
  return out;
}

void HeadFusion::emitFront(std::vector<LidarSweep>& out) {
  emitted_start_ =
      emitted_any_ ? std::max(emitted_start_, pending_.front().start) : pending_.front().start;
  emitted_any_ = true;
  out.push_back(fuse(std::move(pending_.front())));
  pending_.pop_front();
}

LidarSweep HeadFusion::fuse(Revolution revolution) const {
  std::sort(revolution.heads.begin(), revolution.heads.end(),
            [](const HeadSweep& a, const HeadSweep& b) { return a.head < b.head; });
  LidarSweep fused;
  fused.frame_id = params_.fused_frame;
  fused.stamp = revolution.start;
  std::size_t count = 0;
  bool labelled = false;
  for (const HeadSweep& h : revolution.heads) {
    count += h.sweep.points.size();
    labelled = labelled || !h.sweep.object_ids.empty();
  }
  // Labels (simulator only) ride along when every head has one per point.
  for (const HeadSweep& h : revolution.heads)
    labelled = labelled && h.sweep.object_ids.size() == h.sweep.points.size();
  fused.points.reserve(count);
  std::vector<std::uint32_t> order;  // per fused point: its index in the heads' concatenation
  if (labelled) order.reserve(count);
  std::vector<std::uint32_t> all_ids;
  for (const HeadSweep& h : revolution.heads) {
    const LidarHeadCalibration& head = calibration_.heads[h.head];
    const Eigen::Isometry3f T_base_head = head.T_base_head.cast<float>();
    // Point time relative to the fused stamp: (head stamp - offset) - fused stamp + point time.
    const StampNs head_start_imu =
        h.sweep.stamp - static_cast<StampNs>(std::llround(head.time_offset_s * 1e9));
    const double shift_s = toSeconds(head_start_imu - fused.stamp);
    const std::size_t begin = fused.points.size();
    for (const LidarPoint& p : h.sweep.points) {
      LidarPoint q = p;
      const Eigen::Vector3f p_base = T_base_head * Eigen::Vector3f(p.x, p.y, p.z);
      q.x = p_base.x();
      q.y = p_base.y();
      q.z = p_base.z();
      q.ring = static_cast<std::uint16_t>(p.ring + ring_offsets_[h.head]);
      q.time = static_cast<float>(shift_s + static_cast<double>(p.time));
      fused.points.push_back(q);
    }
    if (labelled) {
      all_ids.insert(all_ids.end(), h.sweep.object_ids.begin(), h.sweep.object_ids.end());
      for (std::size_t i = begin; i < fused.points.size(); ++i)
        order.push_back(static_cast<std::uint32_t>(i));
      mergeByTime(fused.points, order, begin);
    } else {
      mergeByTime(fused.points, begin);
    }
  }
  if (labelled) {
    fused.object_ids.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) fused.object_ids[i] = all_ids[order[i]];
  }
  return fused;
}

}  // namespace duloc::core
