// How a tile client retries: each attempt times out, then the next waits an exponentially
// growing, jittered delay; after a number of attempts the fetch is reported failed and rests.
#pragma once

#include <cstdint>

namespace duloc::tile_client {

struct RetryParams {
  /// [s] a request without reply by then counts as lost; long enough for a fleet's cold start
  /// (32 clients x 20 tiles queue at the server for a few seconds).
  double attempt_timeout_s = 4.0;
  double backoff_initial_s = 0.1;  ///< [s] delay before the first retry
  double backoff_max_s = 5.0;      ///< [s] cap of the delay
  double jitter = 0.2;             ///< +- fraction of the delay, so a fleet does not retry in step
  int max_attempts = 6;            ///< then the fetch fails (fallback directory, if any)
  double failed_rest_s = 10.0;     ///< [s] a failed tile is tried again after this
};

/// Throws std::invalid_argument naming the field at fault.
void validate(const RetryParams& params);

/// Time [s] attempt number `attempt` (1 = first) may take: attempt_timeout_s, doubling for each
/// retry up to 4x. An overloaded server answers late rather than never, and constant timeouts
/// would pile duplicate requests onto it.
double attemptTimeout(const RetryParams& params, int attempt);

/// Delay [s] before retry number `retry` (1 = first retry): initial * 2^(retry-1), capped, times
/// (1 + jitter * u) with u in [-1, 1] drawn from `random_state` (advanced; any seed works).
double backoffDelay(const RetryParams& params, int retry, std::uint64_t& random_state);

}  // namespace duloc::tile_client
