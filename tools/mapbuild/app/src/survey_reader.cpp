// Survey bag access for the map builder.
#include "duloc/mapbuild/survey_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/bag_reader.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"
#include "duloc/common/tum.hpp"

namespace duloc::mapbuild {
namespace fs = std::filesystem;

namespace {

std::uint64_t messageCount(const bag::BagReader& reader, const std::string& topic) {
  for (const bag::TopicSummary& summary : reader.info().metadata.topics_with_message_count) {
    if (summary.topic.name == topic) return summary.message_count;
  }
  return 0;
}

/// The odometry topic as a trajectory: sorted by stamp, repeated stamps dropped.
Trajectory trajectoryFromOdom(bag::BagReader& reader, const std::string& survey_dir, Logger& logger) {
  reader.setTopicFilter({bag::kGroundTruthOdomTopic});
  std::vector<StampedPose> poses;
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
      poses.push_back(bag::decodeGroundTruthOdom(message->data).pose);
    } catch (const bag::BagError& error) {
      logger.warn("{}: skipping a ground-truth message: {}", survey_dir, error.what());
    }
  }
  std::sort(poses.begin(), poses.end(), [](const StampedPose& a, const StampedPose& b) { return a.stamp < b.stamp; });
  poses.erase(std::unique(poses.begin(), poses.end(),
                          [](const StampedPose& a, const StampedPose& b) { return a.stamp == b.stamp; }),
              poses.end());
  return Trajectory(std::move(poses));
}

}  // namespace

class SurveyReader::Impl {
 public:
  Impl(const std::string& survey_dir, Logger logger) : dir_(survey_dir), logger_(std::move(logger)) {
    if (!fs::is_directory(dir_)) throw SurveyError("survey directory '" + dir_ + "' does not exist");
    try {
      reader_ = std::make_unique<bag::BagReader>(dir_, logger_);
    } catch (const bag::BagError& error) {
      throw SurveyError("cannot read the survey bag '" + dir_ + "': " + error.what());
    }
    sweep_count_ = messageCount(*reader_, bag::kLidarTopic);
    if (reader_->topic(bag::kLidarTopic) == nullptr || sweep_count_ == 0) {
      throw SurveyError("survey bag '" + dir_ + "' has no " + std::string(bag::kLidarTopic) + " messages");
    }
    has_labels_ = messageCount(*reader_, bag::kPointLabelsTopic) > 0;
    loadGroundTruth();
  }

  void loadGroundTruth() {
    const fs::path tum = fs::path(dir_) / "ground_truth.tum";
    if (fs::exists(tum)) {
      try {
        ground_truth_ = readTum(tum.string());
      } catch (const std::exception& error) {
        throw SurveyError(std::string("bad ground truth: ") + error.what());
      }
      source_ = tum.string();
    } else if (messageCount(*reader_, bag::kGroundTruthOdomTopic) > 0) {
      ground_truth_ = trajectoryFromOdom(*reader_, dir_, logger_);
      source_ = dir_ + " " + bag::kGroundTruthOdomTopic;
    }
    if (ground_truth_.size() < 2) {
      throw SurveyError("survey '" + dir_ + "' has no ground truth: neither ground_truth.tum nor " +
                        std::string(bag::kGroundTruthOdomTopic) + " messages (need at least two poses)");
    }
  }

  void forEachSweep(const std::function<void(const LidarSweep&)>& visit) {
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
    if (!sweep || labels.stamp != sweep->stamp || labels.object_ids.size() != sweep->points.size() ||
        !sweep->object_ids.empty()) {
      ++stats_.mismatched_labels;
      return;
    }
    sweep->object_ids = std::move(labels.object_ids);
  }

  std::string dir_;
  Logger logger_;
  std::unique_ptr<bag::BagReader> reader_;
  Trajectory ground_truth_;
  std::string source_;
  std::size_t sweep_count_ = 0;
  bool has_labels_ = false;
  SurveyReadStats stats_;
};

SurveyReader::SurveyReader(const std::string& survey_dir, Logger logger)
    : impl_(std::make_unique<Impl>(survey_dir, std::move(logger))) {}
SurveyReader::~SurveyReader() = default;
const Trajectory& SurveyReader::groundTruth() const { return impl_->ground_truth_; }
const std::string& SurveyReader::groundTruthSource() const { return impl_->source_; }
std::size_t SurveyReader::sweepCount() const { return impl_->sweep_count_; }
bool SurveyReader::hasLabels() const { return impl_->has_labels_; }
void SurveyReader::forEachSweep(const std::function<void(const LidarSweep&)>& visit) { impl_->forEachSweep(visit); }
const SurveyReadStats& SurveyReader::stats() const { return impl_->stats_; }

}  // namespace duloc::mapbuild
