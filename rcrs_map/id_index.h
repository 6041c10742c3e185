#pragma once
/// @file One numbering of a set of entity ids: the ids sorted ascending and each one's dense index. The
/// team's areas are numbered once per map (`IdIndex::areas`) and that one index is shared by the planning
/// graph (its vertices), the router (its nodes) and the radio codec (its area field), so the three can never
/// disagree on what index an area has.

#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::map {

class IdIndex {
 public:
  /// An empty index.
  IdIndex() = default;
  /// The index of these ids (sorted and de-duplicated here).
  explicit IdIndex(std::vector<EntityId> ids);
  /// Every entity of `world` whose type passes `keep`.
  static IdIndex of(const EntityTable& world, bool (*keep)(std::int32_t urn));
  /// The areas (roads, buildings and their subtypes) of `world`, shared.
  static std::shared_ptr<const IdIndex> areas(const EntityTable& world);

  /// Number of ids.
  std::size_t size() const { return ids_.size(); }
  /// The dense index of an id, or -1 when it is not in the index.
  int index_of(EntityId id) const {
    const auto it = index_.find(id);
    return it == index_.end() ? -1 : it->second;
  }
  /// True when the id is in the index.
  bool contains(EntityId id) const { return index_.count(id) != 0; }
  /// The id at a dense index (must be < size()).
  EntityId id_of(std::size_t index) const { return ids_[index]; }
  /// All ids by index (ascending).
  std::span<const EntityId> ids() const { return ids_; }

 private:
  std::vector<EntityId> ids_;
  std::unordered_map<EntityId, int> index_;
};

}  // namespace rcrs::map
