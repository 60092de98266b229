// The tiles a client holds, least recently used first out, within a byte budget. Tiles the
// vehicle currently wants are never evicted for the budget's sake; the client asks for no more
// than fit.
#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "duloc/tile_client/held_tile.hpp"

namespace duloc::tile_client {

class TileLru {
 public:
  using Ptr = std::shared_ptr<const HeldTile>;

  /// nullptr when absent; marks it most recently used.
  Ptr get(const std::string& name);
  /// Like get() without touching the order.
  Ptr peek(const std::string& name) const;
  /// Inserts or replaces; the tile becomes most recently used.
  void put(Ptr tile);
  void erase(const std::string& name);

  /// Evicts least recently used tiles not in `keep` until bytes() <= budget; returns their names.
  std::vector<std::string> evict(std::uint64_t budget_bytes,
                                 const std::unordered_set<std::string>& keep);

  std::uint64_t bytes() const { return bytes_; }
  std::size_t size() const { return order_.size(); }
  /// Most recently used first.
  std::vector<Ptr> all() const;

 private:
  std::list<Ptr> order_;  ///< front: most recently used
  std::unordered_map<std::string, std::list<Ptr>::iterator> index_;
  std::uint64_t bytes_ = 0;
};

}  // namespace duloc::tile_client
