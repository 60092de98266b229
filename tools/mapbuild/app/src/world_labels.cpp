// world.json reading for removal scoring.
#include "duloc/mapbuild/world_labels.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace duloc::mapbuild {
namespace {

std::uint32_t idField(const nlohmann::json& entry, const char* key, const std::string& where) {
  if (!entry.is_object() || !entry.contains(key) || !entry.at(key).is_number_unsigned()) {
    throw std::runtime_error(where + ": missing or non-integral '" + key + "'");
  }
  return entry.at(key).get<std::uint32_t>();
}

}  // namespace

void WorldLabels::addObject(std::uint32_t object_id, std::string kind, bool moving) {
  kind_[object_id] = std::move(kind);
  if (moving) moving_.insert(object_id);
}

std::string WorldLabels::kindOf(std::uint32_t object_id) const {
  if (object_id == 0) return "none";
  const auto it = kind_.find(object_id);
  return it == kind_.end() ? "unknown" : it->second;
}

WorldLabels WorldLabels::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open world description '" + path + "'");
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error("world description '" + path + "' is not valid JSON: " + error.what());
  }
  if (!root.is_object() || !root.contains("objects") || !root.at("objects").is_array()) {
    throw std::runtime_error("world description '" + path + "' has no 'objects' array");
  }
  WorldLabels labels;
  for (const nlohmann::json& object : root.at("objects")) {
    const std::uint32_t id = idField(object, "id", path + " objects[]");
    labels.addObject(id, object.value("kind", std::string("unknown")), false);
  }
  for (const char* list : {"fleet", "traffic", "working_cranes_and_loads"}) {
    if (!root.contains(list)) continue;
    if (!root.at(list).is_array())
      throw std::runtime_error(path + ": '" + list + "' is not an array");
    for (const nlohmann::json& entry : root.at(list)) {
      const std::uint32_t id = idField(entry, "object_id", path + " " + list + "[]");
      std::string kind = entry.value(
          "kind", std::string(list) == "fleet" ? std::string("igv") : labels.kindOf(id));
      labels.addObject(id, std::move(kind), true);
    }
  }
  return labels;
}

}  // namespace duloc::mapbuild
