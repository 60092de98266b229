// Survey bag access for the map builder.
#include "duloc/mapbuild/survey_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <vector>

#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/bag_reader.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"
#include "duloc/core/head_fusion.hpp"

namespace duloc::mapbuild {
namespace fs = std::filesystem;

namespace {

std::uint64_t messageCount(const bag::BagReader& reader, const std::string& topic) {
  for (const bag::TopicSummary& summary : reader.info().metadata.topics_with_message_count) {
    if (summary.topic.name == topic) return summary.message_count;
  }
  return 0;
}

/// The INS's reported poses and covariances, sorted by stamp, repeated stamps dropped.
struct InsSolution {
  Trajectory poses;
  double position_sigma_m = 0.0;
  double angle_sigma_rad = 0.0;
};

InsSolution readInsOdom(bag::BagReader& reader, const std::string& survey_dir, Logger& logger) {
  reader.setTopicFilter({bag::kInsOdomTopic});
  std::vector<StampedPose> poses;
  double position_var = 0.0;
  double angle_var = 0.0;
  while (true) {
    std::optional<bag::BagMessage> message;
    try {
      message = reader.next();
    } catch (const bag::CorruptMessageError& error) {
      logger.warn("{}", error.what());
      continue;
    }
    if (!message) break;
    try {
      const InsOdom ins = bag::decodeInsOdom(message->data);
      poses.push_back(ins.odom.pose);
      position_var += ins.pose_covariance.diagonal().head<3>().mean();
      angle_var += ins.pose_covariance.diagonal().tail<3>().mean();
    } catch (const bag::BagError& error) {
      logger.warn("{}: skipping a {} message: {}", survey_dir, bag::kInsOdomTopic, error.what());
    }
  }
  InsSolution out;
  const double n = std::max<double>(1.0, static_cast<double>(poses.size()));
  out.position_sigma_m = std::sqrt(position_var / n);
  out.angle_sigma_rad = std::sqrt(angle_var / n);
  std::sort(poses.begin(), poses.end(),
            [](const StampedPose& a, const StampedPose& b) { return a.stamp < b.stamp; });
  poses.erase(
      std::unique(poses.begin(), poses.end(),
                  [](const StampedPose& a, const StampedPose& b) { return a.stamp == b.stamp; }),
      poses.end());
  out.poses = Trajectory(std::move(poses));
  return out;
}

}  // namespace

class SurveyReader::Impl {
 public:
  Impl(const std::string& survey_dir, Logger logger, const VehicleCalibration* calibration)
      : dir_(survey_dir), logger_(std::move(logger)) {
    if (!fs::is_directory(dir_))
      throw SurveyError("survey directory '" + dir_ + "' does not exist");
    try {
      reader_ = std::make_unique<bag::BagReader>(dir_, logger_);
    } catch (const bag::BagError& error) {
      throw SurveyError("cannot read the survey bag '" + dir_ + "': " + error.what());
    }
    selectLidarTopics(calibration);
    loadIns();
  }

  /// Each head's own topic (the calibration's), fused with the calibration; else the fused
  /// /lidar/points of older bags.
  void selectLidarTopics(const VehicleCalibration* calibration) {
    if (calibration != nullptr) {
      for (const LidarHeadCalibration& head : calibration->heads) {
        const std::uint64_t count = messageCount(*reader_, head.topic);
        if (count == 0) continue;
        head_topics_.push_back(head.topic);
        label_topics_.push_back("/ground_truth/" + head.name + "/point_labels");
        has_labels_ = has_labels_ || messageCount(*reader_, label_topics_.back()) > 0;
        sweep_count_ = std::max<std::size_t>(sweep_count_, count);
      }
    }
    if (!head_topics_.empty()) {
      fusion_.emplace(*calibration);
      return;
    }
    sweep_count_ = messageCount(*reader_, bag::kLidarTopic);
    if (reader_->topic(bag::kLidarTopic) == nullptr || sweep_count_ == 0) {
      std::string heads;
      if (calibration != nullptr) {
        for (const LidarHeadCalibration& head : calibration->heads) heads += " " + head.topic;
      }
      throw SurveyError(
          "survey bag '" + dir_ + "' has no sweeps: none of the calibration's head topics (" +
          (heads.empty() ? std::string(" none") : heads) + " ) and no " + bag::kLidarTopic);
    }
    has_labels_ = messageCount(*reader_, bag::kPointLabelsTopic) > 0;
  }

  void loadIns() {
    if (messageCount(*reader_, bag::kInsOdomTopic) > 0) ins_ = readInsOdom(*reader_, dir_, logger_);
    if (ins_.poses.size() < 2) {
      throw SurveyError(
          "survey bag '" + dir_ + "' has no " + std::string(bag::kInsOdomTopic) +
          " (the survey's RTK-INS, nav_msgs/msg/Odometry; at least two poses): the map is built "
          "from the survey's INS poses, never from ground truth");
    }
    source_ = dir_ + " " + bag::kInsOdomTopic;
  }

  void setCalibration(const VehicleCalibration& calibration) {
    if (!fusion_)
      throw std::invalid_argument("survey '" + dir_ +
                                  "': its sweeps are fused already, not by head");
    for (const std::string& topic : head_topics_) {
      const auto same = [&topic](const LidarHeadCalibration& head) { return head.topic == topic; };
      if (std::none_of(calibration.heads.begin(), calibration.heads.end(), same)) {
        throw std::invalid_argument("survey '" + dir_ + "': the new calibration has no head on " +
                                    topic);
      }
    }
    fusion_.emplace(calibration);
  }

  void forEachSweep(const std::function<void(const LidarSweep&)>& visit) {
    if (fusion_) {
      forEachHeadSweep(visit);
      return;
    }
    reader_->setTopicFilter({bag::kLidarTopic, bag::kPointLabelsTopic});
    stats_.sweeps = 0;
    stats_.labelled_sweeps = 0;
    stats_.mismatched_labels = 0;
    // A plain value and a flag, not std::optional: GCC 12 warns falsely on optional<LidarSweep>.
    LidarSweep pending;
    bool has_pending = false;
    auto flush = [&]() {
      if (!has_pending) return;
      if (!pending.object_ids.empty()) ++stats_.labelled_sweeps;
      ++stats_.sweeps;
      visit(pending);
      has_pending = false;
    };
    while (std::optional<bag::BagMessage> message = nextMessage()) {
      try {
        if (message->topic == bag::kLidarTopic) {
          flush();
          pending = bag::decodeLidarSweep(message->data).sweep;
          has_pending = true;
        } else {
          attachLabels(bag::decodePointLabels(message->data), has_pending ? &pending : nullptr);
        }
      } catch (const bag::BagError& error) {
        ++stats_.skipped_messages;
        logger_.warn("{}: skipping a {} message: {}", dir_, message->topic, error.what());
      }
    }
    flush();
  }

  /// Per-head topics: each head's sweep takes the labels that follow it, then HeadFusion pairs
  /// the heads of each revolution as the agent does.
  void forEachHeadSweep(const std::function<void(const LidarSweep&)>& visit) {
    std::vector<std::string> topics = head_topics_;
    topics.insert(topics.end(), label_topics_.begin(), label_topics_.end());
    reader_->setTopicFilter(topics);
    stats_.sweeps = 0;
    stats_.labelled_sweeps = 0;
    stats_.mismatched_labels = 0;
    core::HeadFusion fusion = *fusion_;         // a fresh pairing state per pass
    std::map<std::string, LidarSweep> pending;  // by frame: the head sweep its labels may follow
    auto deliver = [&](std::vector<LidarSweep> fused) {
      for (const LidarSweep& sweep : fused) {
        if (!sweep.object_ids.empty()) ++stats_.labelled_sweeps;
        ++stats_.sweeps;
        visit(sweep);
      }
    };
    auto release = [&](const std::string& frame) {
      const auto it = pending.find(frame);
      if (it == pending.end()) return;
      LidarSweep sweep = std::move(it->second);
      pending.erase(it);
      deliver(addToFusion(fusion, std::move(sweep)));
    };
    while (std::optional<bag::BagMessage> message = nextMessage()) {
      try {
        if (std::find(head_topics_.begin(), head_topics_.end(), message->topic) !=
            head_topics_.end()) {
          LidarSweep sweep = bag::decodeLidarSweep(message->data).sweep;
          release(sweep.frame_id);
          const std::string frame = sweep.frame_id;
          pending.emplace(frame, std::move(sweep));
        } else {
          bag::PointLabels labels = bag::decodePointLabels(message->data);
          const auto it = pending.find(labels.frame_id);
          attachLabels(std::move(labels), it == pending.end() ? nullptr : &it->second);
        }
      } catch (const bag::BagError& error) {
        ++stats_.skipped_messages;
        logger_.warn("{}: skipping a {} message: {}", dir_, message->topic, error.what());
      }
    }
    while (!pending.empty()) release(pending.begin()->first);
    deliver(fusion.flush());
  }

  std::vector<LidarSweep> addToFusion(core::HeadFusion& fusion, LidarSweep sweep) {
    try {
      return fusion.add(std::move(sweep));
    } catch (const std::invalid_argument& error) {
      ++stats_.skipped_messages;
      logger_.warn("{}: skipping a sweep: {}", dir_, error.what());
      return {};
    }
  }

  std::optional<bag::BagMessage> nextMessage() {
    while (true) {
      try {
        return reader_->next();
      } catch (const bag::CorruptMessageError& error) {
        ++stats_.skipped_messages;
        logger_.warn("{}", error.what());
      } catch (const bag::BagError& error) {
        throw SurveyError("survey bag '" + dir_ + "' is damaged: " + error.what());
      }
    }
  }

  void attachLabels(bag::PointLabels&& labels, LidarSweep* sweep) {
    // Labels are parallel to the points only if no point was dropped while decoding.
    if (!sweep || labels.stamp != sweep->stamp ||
        labels.object_ids.size() != sweep->points.size() || !sweep->object_ids.empty()) {
      ++stats_.mismatched_labels;
      return;
    }
    sweep->object_ids = std::move(labels.object_ids);
  }

  std::string dir_;
  Logger logger_;
  std::unique_ptr<bag::BagReader> reader_;
  InsSolution ins_;
  std::string source_;
  std::size_t sweep_count_ = 0;
  bool has_labels_ = false;
  std::vector<std::string> head_topics_;   ///< per-head sweeps (empty: the fused /lidar/points)
  std::vector<std::string> label_topics_;  ///< their labels, parallel to head_topics_
  std::optional<core::HeadFusion> fusion_;
  SurveyReadStats stats_;
};

SurveyReader::SurveyReader(const std::string& survey_dir, Logger logger,
                           const VehicleCalibration* calibration)
    : impl_(std::make_unique<Impl>(survey_dir, std::move(logger), calibration)) {}
SurveyReader::~SurveyReader() = default;
const Trajectory& SurveyReader::insTrajectory() const { return impl_->ins_.poses; }
const std::string& SurveyReader::insSource() const { return impl_->source_; }
double SurveyReader::insPositionSigma() const { return impl_->ins_.position_sigma_m; }
double SurveyReader::insAngleSigma() const { return impl_->ins_.angle_sigma_rad; }
std::size_t SurveyReader::sweepCount() const { return impl_->sweep_count_; }
bool SurveyReader::hasLabels() const { return impl_->has_labels_; }
bool SurveyReader::fusesHeads() const { return impl_->fusion_.has_value(); }
void SurveyReader::setCalibration(const VehicleCalibration& calibration) {
  impl_->setCalibration(calibration);
}
void SurveyReader::forEachSweep(const std::function<void(const LidarSweep&)>& visit) {
  impl_->forEachSweep(visit);
}
const SurveyReadStats& SurveyReader::stats() const { return impl_->stats_; }
bag::BagDamage SurveyReader::damage() const { return impl_->reader_->damage(); }
StampNs SurveyReader::bagStart() const { return impl_->reader_->info().metadata.starting_time; }

}  // namespace duloc::mapbuild
