// Per-pose health to CSV (see health_csv.hpp).
#include "health_csv.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace duloc::agent_app {

const char* toCsvName(core::HealthState state) {
  // The file's one short name: CV_FALLBACK (core::toString, the wire and the logs) is CV here.
  return state == core::HealthState::kCvFallback ? "CV" : core::toString(state);
}

void writeHealthCsv(const std::string& path, const std::vector<localization::PoseHealth>& rows) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot open '" + path + "' for the per-pose health");
  out << "stamp_ns,state,sigma_h_m,sigma_v_m\n";
  for (const localization::PoseHealth& row : rows) {
    out << fmt::format("{},{},{:.4f},{:.4f}\n", row.stamp, toCsvName(row.state), row.sigma_h_m,
                       row.sigma_v_m);
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace duloc::agent_app
