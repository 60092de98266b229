// LidarSimulator: per-sweep pose table (one pose per firing cycle), coherent 16-ray packets of
// one laser over 16 neighbouring azimuths, hits turned into head-frame points at their own time.
#include "duloc/sim/world/lidar_simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "normal_table.hpp"
#include "seeded_random.hpp"

namespace duloc::sim {
namespace {

constexpr int kPacket = 16;

/// Flush-to-zero and denormals-are-zero while tracing (Embree's advice), restored afterwards so
/// the caller's floating-point mode is untouched.
class DenormalGuard {
 public:
#if defined(__SSE__)
  DenormalGuard() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040U); }
  ~DenormalGuard() { _mm_setcsr(saved_); }

 private:
  unsigned saved_;
#endif
};

/// Whether a ray from `origin` along `d` meets the box [lo, hi] ahead of the origin (slab test).
bool rayHitsBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                const Eigen::Vector3d& hi) {
  double t_enter = 0.0;
  double t_exit = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) return false;
      continue;
    }
    double t0 = (lo[axis] - origin[axis]) / d[axis];
    double t1 = (hi[axis] - origin[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_exit = std::min(t_exit, t1);
  }
  return t_enter <= t_exit;
}

/// Where one packet's rays come from: origins in `map` and the validity template (self mask).
struct PacketOrigins {
  const float* x;
  const float* y;
  const float* z;
  const int* valid_template;
};

/// Fills 16 rays: beam directions (dx, dy, dz in `lidar`) turned into `map` by each firing's
/// R_map_body (`R`: nine row-major entries, each an array over the packet's firings). Restrict
/// pointers and no branches, so the compiler vectorises the rotation.
void fillPacket(const float* __restrict dx, const float* __restrict dy, const float* __restrict dz,
                const float* const* R, const PacketOrigins& origins, float max_range, int* valid,
                RTCRayHit16& packet) {
  const float* __restrict r0 = R[0];
  const float* __restrict r1 = R[1];
  const float* __restrict r2 = R[2];
  const float* __restrict r3 = R[3];
  const float* __restrict r4 = R[4];
  const float* __restrict r5 = R[5];
  const float* __restrict r6 = R[6];
  const float* __restrict r7 = R[7];
  const float* __restrict r8 = R[8];
  float* __restrict dir_x = packet.ray.dir_x;
  float* __restrict dir_y = packet.ray.dir_y;
  float* __restrict dir_z = packet.ray.dir_z;
  for (int i = 0; i < kPacket; ++i) {
    dir_x[i] = r0[i] * dx[i] + r1[i] * dy[i] + r2[i] * dz[i];
    dir_y[i] = r3[i] * dx[i] + r4[i] * dy[i] + r5[i] * dz[i];
    dir_z[i] = r6[i] * dx[i] + r7[i] * dy[i] + r8[i] * dz[i];
  }
  std::copy_n(origins.valid_template, kPacket, valid);
  std::copy_n(origins.x, kPacket, packet.ray.org_x);
  std::copy_n(origins.y, kPacket, packet.ray.org_y);
  std::copy_n(origins.z, kPacket, packet.ray.org_z);
  std::fill_n(packet.ray.tfar, kPacket, max_range);
  std::fill_n(packet.hit.geomID, kPacket, RTC_INVALID_GEOMETRY_ID);
  std::fill_n(packet.hit.instID[0], kPacket, RTC_INVALID_GEOMETRY_ID);
}

/// An intersection context that also names the instance whose hits the filter drops (Embree
/// hands the filter the context pointer; the context is the first member, so it casts back).
struct OwnInstanceContext {
  RTCIntersectContext context;
  unsigned own_instance = RTC_INVALID_GEOMETRY_ID;
};

void ignoreOwnInstance(const RTCFilterFunctionNArguments* args) {
  const auto* own = reinterpret_cast<const OwnInstanceContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != 0 && RTCHitN_instID(args->hit, args->N, i, 0) == own->own_instance)
      args->valid[i] = 0;
  }
}

/// Uniform in [0, 1) from the SplitMix64 stream `state`.
double uniform01(std::uint64_t& state) {
  return static_cast<double>(detail::splitMix64(state) >> 11) * 0x1.0p-53;
}

/// Time [s] after the sweep start of output slot `index` (slots run firing, laser, head).
double slotTime(std::size_t index) {
  const auto laser = static_cast<int>((index / 2) % vlp16::kLasers);
  const auto firing = static_cast<int>(index / (2 * vlp16::kLasers));
  return vlp16::fireTime(laser, firing);
}

}  // namespace

LidarSimulator::LidarSimulator(const PortScene& scene, const VehicleRig& rig,
                               const LidarParams& params)
    : scene_(scene), rig_(rig), params_(params) {
  if (!(params.rate_hz > 0.0))
    throw std::invalid_argument("LidarSimulator: rate_hz must be positive");
  firings_ = vlp16::firingsPerSweep(params.rate_hz);
  padded_firings_ = (static_cast<std::size_t>(firings_) + kPacket - 1) / kPacket * kPacket;
  const VehicleBody& body = rig.body;
  const Eigen::Vector3d body_lo(-0.5 * body.length, -0.5 * body.width, -body.lidar_height);
  const Eigen::Vector3d body_hi(0.5 * body.length, 0.5 * body.width,
                                body.height - body.lidar_height);
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(params.self_mask_margin);
  const std::size_t table = 2U * vlp16::kLasers * padded_firings_;
  d_lidar_.resize(table);
  d_head_.resize(table);
  valid_template_.assign(table, 0);
  for (int head = 0; head < 2; ++head) {
    const Eigen::Vector3d p_head = vlp16::T_lidar_head(rig, head).translation();
    if ((p_head.array() > body_lo.array()).all() && (p_head.array() < body_hi.array()).all()) {
      throw std::invalid_argument("LidarSimulator: head " + std::to_string(head) +
                                  " lies inside the body box");
    }
    p_lidar_head_[static_cast<std::size_t>(head)] = p_head.cast<float>();
    fillDirections(head, vlp16::T_lidar_head(rig, head));
    for (int laser = 0; laser < vlp16::kLasers; ++laser) {
      for (int k = 0; k < firings_; ++k) {
        const std::size_t i = tableIndex(head, laser, k);
        const Eigen::Vector3d d(d_lidar_.x[i], d_lidar_.y[i], d_lidar_.z[i]);
        // The body is rigid in its own frame: a ray that meets it does so in every sweep.
        valid_template_[i] = rayHitsBox(p_head, d, body_lo - margin, body_hi + margin) ? 0 : -1;
      }
    }
  }
  for (std::vector<float>& entry : R_map_body_) entry.resize(padded_firings_);
  for (Vectors& origins : origin_map_) origins.resize(padded_firings_);
  const std::size_t slots = 2U * vlp16::kLasers * static_cast<std::size_t>(firings_);
  slot_points_.resize(slots);
  slot_ids_.resize(slots);
  slot_valid_.resize(slots);
}

void LidarSimulator::fillDirections(int head, const Eigen::Isometry3d& T_lidar_head) {
  const Eigen::Matrix3d R_head_lidar = T_lidar_head.linear().transpose();
  for (int laser = 0; laser < vlp16::kLasers; ++laser) {
    for (int k = 0; k < firings_; ++k) {
      const std::size_t i = tableIndex(head, laser, k);
      Eigen::Vector3d d = vlp16::beamDirectionInLidar(rig_, head, laser, k, params_.rate_hz);
      Eigen::Vector3f d_head = (R_head_lidar * d).cast<float>();
      if (params_.realism) {
        // Cast along the laser's true angles; the driver reports the datasheet's.
        const LaserCalibration& cal =
            params_.realism
                ->lasers[static_cast<std::size_t>(head)][static_cast<std::size_t>(laser)];
        const double azimuth = vlp16::azimuthAt(vlp16::fireTime(laser, k), params_.rate_hz);
        d = T_lidar_head.linear() *
            vlp16::directionInHead(vlp16::elevation(laser) + cal.elevation_offset_rad,
                                   azimuth + cal.azimuth_offset_rad);
        d_head = vlp16::directionInHead(vlp16::elevation(laser), azimuth).cast<float>();
      }
      d_lidar_.x[i] = static_cast<float>(d.x());
      d_lidar_.y[i] = static_cast<float>(d.y());
      d_lidar_.z[i] = static_cast<float>(d.z());
      d_head_.x[i] = d_head.x();
      d_head_.y[i] = d_head.y();
      d_head_.z[i] = d_head.z();
    }
  }
}

float LidarSimulator::realisticRange(const float* ranges, int i, float cos_incidence,
                                     float reflectivity, const LaserCalibration& laser,
                                     std::uint64_t& state) const {
  const LidarErrorModel& m = params_.realism->model;
  const double range = ranges[i];
  if (uniform01(state) >= returnProbability(m, reflectivity, cos_incidence, range)) return -1.0F;
  double mixed = range;
  const double p_mix = mixedPixelProbability(m, 2.0 * M_PI * params_.rate_hz * vlp16::kFiringCycle);
  for (int j : {i - 1, i + 1}) {  // the neighbouring firings of this laser in the packet (Eq. L3)
    if (j < 0 || j >= kPacket || !std::isfinite(ranges[j])) continue;
    if (std::abs(ranges[j] - range) <= m.mixed_pixel_threshold_m) continue;
    const double u = uniform01(state);
    if (u < p_mix) {
      mixed = range + 0.5 * (1.0 - u / p_mix) * (ranges[j] - range);
      break;
    }
  }
  const double sigma = rangeSigma(m, range, cos_incidence);
  return static_cast<float>(mixed + laser.range_offset_m +
                            sigma * detail::NormalTable::get().sample(detail::splitMix64(state)));
}

void LidarSimulator::setOwnInstance(std::optional<InstanceId> instance) {
  own_instance_ =
      instance.has_value() ? scene_.embreeInstanceId(*instance) : RTC_INVALID_GEOMETRY_ID;
}

std::size_t LidarSimulator::selfMaskedRays() const {
  std::size_t masked = 0;
  for (int head = 0; head < 2; ++head) {
    for (int laser = 0; laser < vlp16::kLasers; ++laser) {
      for (int k = 0; k < firings_; ++k)
        masked += valid_template_[tableIndex(head, laser, k)] == 0 ? 1U : 0U;
    }
  }
  return masked;
}

std::size_t LidarSimulator::raysPerSweep() const {
  std::size_t rays = 0;
  for (int head = 0; head < 2; ++head) {
    if (!params_.head_enabled[static_cast<std::size_t>(head)]) continue;
    for (int laser = 0; laser < vlp16::kLasers; ++laser) {
      for (int k = 0; k < firings_; ++k)
        rays += valid_template_[tableIndex(head, laser, k)] != 0 ? 1U : 0U;
    }
  }
  return rays;
}

std::vector<LidarSweep> LidarSimulator::scan(StampNs sweep_stamp, double sweep_start_s,
                                             const PoseAtTime& T_map_body_at) {
  const DenormalGuard denormal_guard;
  posesForSweep(sweep_start_s, T_map_body_at);
  std::fill(slot_valid_.begin(), slot_valid_.end(), std::uint8_t{0});
  const std::uint64_t sweep_seed =
      detail::mixSeeds(params_.noise_seed, static_cast<std::uint64_t>(sweep_stamp));
  std::vector<LidarSweep> sweeps;
  for (int head = 0; head < 2; ++head) {
    if (params_.head_enabled[static_cast<std::size_t>(head)]) {
      traceHead(head, detail::mixSeeds(sweep_seed, static_cast<std::uint64_t>(head)));
      sweeps.push_back(compact(head, sweep_stamp));
    }
  }
  return sweeps;
}

void LidarSimulator::posesForSweep(double sweep_start_s, const PoseAtTime& T_map_body_at) {
  for (int k = 0; k < firings_; ++k) {
    const Eigen::Isometry3d T_map_body = T_map_body_at(sweep_start_s + k * vlp16::kFiringCycle);
    const Eigen::Matrix3f R = T_map_body.linear().cast<float>();
    const Eigen::Vector3f p = T_map_body.translation().cast<float>();
    const auto kk = static_cast<std::size_t>(k);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R_map_body_[static_cast<std::size_t>(r * 3 + c)][kk] = R(r, c);
    }
    for (std::size_t head = 0; head < 2; ++head) {
      const Eigen::Vector3f origin = R * p_lidar_head_[head] + p;
      origin_map_[head].x[kk] = origin.x();
      origin_map_[head].y[kk] = origin.y();
      origin_map_[head].z[kk] = origin.z();
    }
  }
}

LidarSweep LidarSimulator::compact(int head, StampNs sweep_stamp) const {
  // A head's slots (every other one) run in time order; its first valid one is the sweep's stamp
  // (shared conventions).
  LidarSweep sweep;
  sweep.stamp = sweep_stamp;
  sweep.frame_id = kHeadFrames[static_cast<std::size_t>(head)];
  std::size_t begin = static_cast<std::size_t>(head);
  std::size_t count = 0;
  for (std::size_t i = static_cast<std::size_t>(head); i < slot_valid_.size(); i += 2)
    count += slot_valid_[i];
  if (count == 0) return sweep;
  while (slot_valid_[begin] == 0U) begin += 2;
  const double t0 = slotTime(begin);
  sweep.stamp = sweep_stamp + fromSeconds(t0);
  sweep.points.resize(count);
  sweep.object_ids.resize(count);
  std::size_t out = 0;
  for (std::size_t i = begin; i < slot_valid_.size(); i += 2) {
    if (slot_valid_[i] == 0U) continue;
    sweep.points[out] = slot_points_[i];
    sweep.points[out].time = static_cast<float>(slotTime(i) - t0);
    sweep.object_ids[out] = slot_ids_[i];
    ++out;
  }
  return sweep;
}

void LidarSimulator::traceHead(int head, std::uint64_t sweep_seed) {
  std::uint64_t noise_state = sweep_seed;
  const detail::NormalTable& normal = detail::NormalTable::get();
  RTCScene scene = scene_.rtcScene();
  OwnInstanceContext own;
  rtcInitIntersectContext(&own.context);
  own.context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  if (own_instance_ != RTC_INVALID_GEOMETRY_ID) {
    own.context.filter = ignoreOwnInstance;
    own.own_instance = own_instance_;
  }
  alignas(64) RTCRayHit16 packet{};
  alignas(64) int valid[kPacket];
  for (int i = 0; i < kPacket; ++i) {  // fields Embree does not write
    packet.ray.tnear[i] = 0.0F;
    packet.ray.mask[i] = 0xFFFFFFFFU;
    packet.ray.id[i] = static_cast<unsigned>(i);
  }
  const auto h = static_cast<std::size_t>(head);
  const auto min_range = static_cast<float>(rig_.lidar.min_range);
  const auto max_range = static_cast<float>(rig_.lidar.max_range);
  const auto sigma = static_cast<float>(rig_.lidar.range_sigma);
  const HeadLaserCalibration* lasers = params_.realism ? &params_.realism->lasers[h] : nullptr;
  std::uint64_t realism_state = detail::mixSeeds(sweep_seed, 0x4ea1ULL);
  for (int laser = 0; laser < vlp16::kLasers; ++laser) {
    const auto ring = static_cast<std::uint16_t>(vlp16::ringOf(laser));
    for (std::size_t k0 = 0; k0 < padded_firings_; k0 += kPacket) {
      const std::size_t base = tableIndex(head, laser, 0) + k0;
      const int* templ = &valid_template_[base];
      if (std::none_of(templ, templ + kPacket, [](int v) { return v != 0; })) continue;
      const float* R[9];
      for (std::size_t e = 0; e < 9; ++e) R[e] = &R_map_body_[e][k0];
      const Vectors& o = origin_map_[h];
      fillPacket(&d_lidar_.x[base], &d_lidar_.y[base], &d_lidar_.z[base], R,
                 PacketOrigins{&o.x[k0], &o.y[k0], &o.z[k0], templ}, max_range, valid, packet);
      rtcIntersect16(valid, scene, &own.context, &packet);
      alignas(64) float ranges[kPacket];
      for (int i = 0; i < kPacket; ++i) {
        const bool hit = valid[i] != 0 && packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        ranges[i] = hit ? packet.ray.tfar[i] : std::numeric_limits<float>::infinity();
      }
      for (int i = 0; i < kPacket; ++i) {
        if (valid[i] == 0 || packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
        const float range = packet.ray.tfar[i];
        if (range < min_range) continue;
        const unsigned inst = packet.hit.instID[0][i];
        const HitLabel label = scene_.label(inst, packet.hit.geomID[i], packet.hit.primID[i]);
        const Eigen::Vector3f n = scene_.normalToMap(
            inst, Eigen::Vector3f(packet.hit.Ng_x[i], packet.hit.Ng_y[i], packet.hit.Ng_z[i]));
        const Eigen::Vector3f d_map(packet.ray.dir_x[i], packet.ray.dir_y[i], packet.ray.dir_z[i]);
        const float n_norm = n.norm();
        const float cos_incidence = n_norm > 0.0F ? std::abs(n.dot(d_map)) / n_norm : 0.0F;
        const float reflectivity = params_.reflectivity[static_cast<std::size_t>(label.kind)];
        const float noisy =
            lasers != nullptr
                ? realisticRange(ranges, i, cos_incidence, reflectivity,
                                 (*lasers)[static_cast<std::size_t>(laser)], realism_state)
                : range + sigma * normal.sample(detail::splitMix64(noise_state));
        if (noisy <= 0.0F) continue;
        const float intensity = 255.0F * reflectivity * cos_incidence;
        const std::size_t t = base + static_cast<std::size_t>(i);
        const int k = static_cast<int>(k0) + i;
        const std::size_t slot = slotIndex(head, laser, k);
        LidarPoint& point = slot_points_[slot];
        point.x = d_head_.x[t] * noisy;
        point.y = d_head_.y[t] * noisy;
        point.z = d_head_.z[t] * noisy;
        point.intensity = std::min(intensity, 255.0F);
        point.ring = ring;
        slot_ids_[slot] = label.object_id;
        slot_valid_[slot] = 1U;
      }
    }
  }
}

}  // namespace duloc::sim
