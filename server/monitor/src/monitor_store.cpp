// Checks of the store's parameters (see monitor_store.hpp).
#include "duloc/monitor/monitor_store.hpp"

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const RetentionParams& params) {
  detail::requireNonNegative(params.retention_days, "retention_days");
}

}  // namespace duloc::monitor
