// Output forms of an EvalReport: the JSON document duloc-eval writes (units in the key names,
// degrees for angles) and a short human-readable table.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "duloc/eval/evaluation.hpp"

namespace duloc::eval {

/// Keys: ate_mean_m, ate_rmse_m, ate_max_m, lateral_mean_m, lateral_max_m,
/// longitudinal_mean_m, longitudinal_max_m, yaw_mean_deg, yaw_max_deg, availability, poses,
/// plus ate_median_m, ate_std_m, ate_min_m, the skipped counts, the parameters and, when
/// aligned, the alignment (align_translation_m, align_rotation_deg).
nlohmann::json toJson(const EvalReport& report);

/// A few lines of "metric  value unit" for stdout.
std::string formatTable(const EvalReport& report);

}  // namespace duloc::eval
