// A bag's damage as JSON, for the reports of the programs that read bags (duloc-agent's --stats,
// duloc-mapbuild's --report): one layout, units in the key names. Target duloc_bag_json.
#pragma once

#include <nlohmann/json.hpp>

#include "duloc/bag/bag_damage.hpp"

namespace duloc::bag {

/// {"damaged", "messages_unreadable", "loss_known", "damaged_ranges", "damaged_span_s",
///  "files": [{"file", "reason", "missing_bytes", "ranges": [{"first_id", "last_id",
///  "messages", "to_end", "before_stamp_ns", "after_stamp_ns", "span_s"}],
///  "unreadable_data": [{"id", "topic", "stamp_ns"}]}]}; unknown values are null.
nlohmann::json bagDamageJson(const BagDamage& damage);

}  // namespace duloc::bag
