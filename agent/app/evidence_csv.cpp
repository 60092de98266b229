// Per-sweep change evidence to CSV (see evidence_csv.hpp).
#include "evidence_csv.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace duloc::agent_app {

void writeEvidenceCsv(const std::string& path, const std::vector<core::SweepReport>& reports,
                      double cell_m) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot open '" + path + "' for the change evidence");
  out << "stamp_ns,cell_m,ix,iy,points,unexplained,unoccupied\n";
  for (const core::SweepReport& report : reports) {
    for (const auto& [cell, evidence] : report.change_evidence) {
      out << fmt::format("{},{},{},{},{},{},{}\n", report.end_stamp, cell_m, cell.first,
                         cell.second, evidence.local_matched, evidence.prior_unexplained,
                         evidence.prior_unoccupied);
    }
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace duloc::agent_app
