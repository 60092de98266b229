// Exponential backoff with jitter (see retry_policy.hpp).
#include "duloc/tile_client/retry_policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::tile_client {

void validate(const RetryParams& params) {
  const auto positive = [](double value, const char* field) {
    if (!std::isfinite(value) || value <= 0.0) {
      throw std::invalid_argument(std::string("retry: ") + field + " must be > 0");
    }
  };
  positive(params.attempt_timeout_s, "attempt_timeout_s");
  positive(params.backoff_initial_s, "backoff_initial_s");
  positive(params.backoff_max_s, "backoff_max_s");
  positive(params.failed_rest_s, "failed_rest_s");
  if (!(params.jitter >= 0.0 && params.jitter < 1.0)) {
    throw std::invalid_argument("retry: jitter must be in [0, 1)");
  }
  if (params.max_attempts < 1) throw std::invalid_argument("retry: max_attempts must be >= 1");
}

double attemptTimeout(const RetryParams& params, int attempt) {
  return params.attempt_timeout_s * std::ldexp(1.0, std::clamp(attempt - 1, 0, 2));
}

double backoffDelay(const RetryParams& params, int retry, std::uint64_t& random_state) {
  const int exponent = std::clamp(retry - 1, 0, 30);
  const double base =
      std::min(params.backoff_initial_s * std::ldexp(1.0, exponent), params.backoff_max_s);
  // xorshift64*: a tiny private generator, so no shared random state is needed.
  if (random_state == 0) random_state = 0x9E3779B97F4A7C15ull;  // 0 is its fixed point
  random_state ^= random_state >> 12;
  random_state ^= random_state << 25;
  random_state ^= random_state >> 27;
  const std::uint64_t bits = (random_state * 2685821657736338717ull) >> 11;
  const double u = static_cast<double>(bits) / static_cast<double>(1ull << 53) * 2.0 - 1.0;
  return base * (1.0 + params.jitter * u);
}

}  // namespace duloc::tile_client
