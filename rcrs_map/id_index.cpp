#include "rcrs_map/id_index.h"

#include <algorithm>

#include "rcrs_protocol/urn.h"

namespace rcrs::map {

IdIndex::IdIndex(std::vector<EntityId> ids) : ids_(std::move(ids)) {
  std::sort(ids_.begin(), ids_.end());
  ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
  index_.reserve(ids_.size());
  for (std::size_t i = 0; i < ids_.size(); ++i) index_.emplace(ids_[i], static_cast<int>(i));
}

IdIndex IdIndex::of(const EntityTable& world, bool (*keep)(std::int32_t urn)) {
  std::vector<EntityId> ids;
  for (const auto& [id, e] : world.entities()) {
    if (keep(e.urn())) ids.push_back(id);
  }
  return IdIndex(std::move(ids));
}

std::shared_ptr<const IdIndex> IdIndex::areas(const EntityTable& world) {
  return std::make_shared<const IdIndex>(of(world, [](std::int32_t t) { return urn::is_area_type(t); }));
}

}  // namespace rcrs::map
