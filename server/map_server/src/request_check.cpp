// Request validation of the map server (see request_check.hpp).
#include "duloc/map_service/request_check.hpp"

#include <fmt/format.h>

namespace duloc::map_service {

namespace {

bool safeChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '+' || c == '-';
}

std::string idProblem(const std::string& id, const char* field, bool may_be_empty) {
  if (id.empty()) return may_be_empty ? std::string() : fmt::format("{} is empty", field);
  if (id.size() > kMaxIdLength) return fmt::format("{} longer than {} chars", field, kMaxIdLength);
  for (const char c : id) {
    if (!safeChar(c)) return fmt::format("{} has a character outside [A-Za-z0-9_.+-]", field);
  }
  return {};
}

}  // namespace

std::string malformedReason(const msg::TileRequest& request) {
  if (request.request_id() == 0) return "request_id is 0";
  if (auto why = idProblem(request.client_id(), "client_id", false); !why.empty()) return why;
  if (auto why = idProblem(request.tile_id(), "tile_id", false); !why.empty()) return why;
  return idProblem(request.map_id(), "map_id", true);
}

RequestVerdict checkRequest(const msg::TileRequest& request,
                            const map_tiles::TileCatalog& catalog) {
  RequestVerdict verdict;
  if (!request.map_id().empty() && request.map_id() != catalog.map_id) {
    verdict.status = msg::TILE_BAD_REQUEST;
    verdict.message = fmt::format("map '{}' asked for, this server serves '{}'", request.map_id(),
                                  catalog.map_id);
    return verdict;
  }
  const map_tiles::TileCatalogEntry* entry = catalog.find(request.tile_id());
  if (entry == nullptr) {
    verdict.status = msg::TILE_NOT_FOUND;
    verdict.message = fmt::format("tile {} is not in manifest version {} of map '{}'",
                                  request.tile_id(), catalog.manifest_version, catalog.map_id);
    return verdict;
  }
  if (request.version() > entry->version) {
    verdict.status = msg::TILE_NOT_FOUND;
    verdict.message = fmt::format("tile {} version {} asked for, latest is {}", request.tile_id(),
                                  request.version(), entry->version);
    return verdict;
  }
  verdict.entry = entry;
  return verdict;
}

}  // namespace duloc::map_service
