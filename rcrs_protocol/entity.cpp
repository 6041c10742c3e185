#include "rcrs_protocol/entity.h"

#include <algorithm>

#include "rcrs_protocol/urn.h"

namespace rcrs {

namespace {
const std::vector<Property>& no_properties() {
  static const std::vector<Property> none;
  return none;
}
}  // namespace

const std::vector<Property>& Entity::properties() const {
  return properties_ != nullptr ? *properties_ : no_properties();
}

std::vector<Property>& Entity::own_properties() {
  if (properties_ == nullptr) {
    properties_ = std::make_shared<std::vector<Property>>();
  } else if (properties_.use_count() > 1) {
    properties_ = std::make_shared<std::vector<Property>>(*properties_);  // copy on write
  }
  return *properties_;
}

bool Entity::operator==(const Entity& other) const {
  return id_ == other.id_ && urn_ == other.urn_ &&
         (properties_ == other.properties_ || properties() == other.properties());
}

void Entity::set(std::int32_t prop_urn, PropertyValue value) {
  const auto& current = properties();
  for (std::size_t i = 0; i < current.size(); ++i) {
    if (current[i].urn == prop_urn) {
      if (current[i].value == value) return;  // unchanged: a shared list stays shared
      own_properties()[i].value = std::move(value);
      return;
    }
  }
  own_properties().push_back(Property{prop_urn, std::move(value)});
}

const Property* Entity::find(std::int32_t prop_urn) const {
  for (const auto& p : properties()) {
    if (p.urn == prop_urn) return &p;
  }
  return nullptr;
}

bool Entity::is_defined(std::int32_t prop_urn) const {
  const Property* p = find(prop_urn);
  return p != nullptr && p->defined();
}

namespace {
template <typename T>
const T* get_alt(const Entity& e, std::int32_t prop_urn) {
  const Property* p = e.find(prop_urn);
  return p == nullptr ? nullptr : std::get_if<T>(&p->value);
}
}  // namespace

std::optional<std::int32_t> Entity::get_int(std::int32_t prop_urn) const {
  const auto* v = get_alt<std::int32_t>(*this, prop_urn);
  return v ? std::optional<std::int32_t>(*v) : std::nullopt;
}

std::optional<bool> Entity::get_bool(std::int32_t prop_urn) const {
  const auto* v = get_alt<bool>(*this, prop_urn);
  return v ? std::optional<bool>(*v) : std::nullopt;
}

const std::vector<std::int32_t>* Entity::get_int_list(std::int32_t prop_urn) const {
  return get_alt<std::vector<std::int32_t>>(*this, prop_urn);
}

const std::vector<Edge>* Entity::get_edges(std::int32_t prop_urn) const {
  return get_alt<std::vector<Edge>>(*this, prop_urn);
}

std::optional<std::int32_t> Entity::x() const { return get_int(urn::prop::kX); }
std::optional<std::int32_t> Entity::y() const { return get_int(urn::prop::kY); }
std::optional<std::int32_t> Entity::fieryness() const { return get_int(urn::prop::kFieryness); }
bool Entity::on_fire() const {
  const auto f = fieryness();
  return f && *f >= 1 && *f <= 3;
}
std::optional<std::int32_t> Entity::ground_area() const { return get_int(urn::prop::kBuildingAreaGround); }
std::optional<std::int32_t> Entity::total_area() const { return get_int(urn::prop::kBuildingAreaTotal); }
std::optional<EntityId> Entity::position() const { return get_int(urn::prop::kPosition); }
std::optional<std::int32_t> Entity::water() const { return get_int(urn::prop::kWaterQuantity); }

std::span<const Edge> Entity::edges() const {
  const auto* e = get_edges(urn::prop::kEdges);
  return e ? std::span<const Edge>(*e) : std::span<const Edge>();
}

std::vector<EntityId> Entity::neighbours() const {
  std::vector<EntityId> out;
  for (const Edge& e : edges()) {
    if (e.passable() && std::find(out.begin(), out.end(), e.neighbour) == out.end()) out.push_back(e.neighbour);
  }
  return out;
}

void EntityTable::insert(Entity entity) {
  const EntityId id = entity.id();
  entities_.insert_or_assign(id, std::move(entity));
}

ApplyStats EntityTable::apply(const ChangeSet& changes) {
  ApplyStats stats;
  for (const EntityChange& change : changes.changes) {
    auto it = entities_.find(change.id);
    if (it == entities_.end()) {
      if (!urn::is_known_entity_type(change.urn)) {
        ++stats.skipped_unknown_type;
        continue;
      }
      it = entities_.emplace(change.id, Entity(change.id, change.urn)).first;
      ++stats.created;
    } else {
      ++stats.updated;
    }
    for (const Property& p : change.properties) it->second.set(p.urn, p.value);
  }
  for (EntityId id : changes.deletes) stats.deleted += entities_.erase(id);
  skipped_unknown_total_ += stats.skipped_unknown_type;
  return stats;
}

const Entity* EntityTable::find(EntityId id) const {
  auto it = entities_.find(id);
  return it == entities_.end() ? nullptr : &it->second;
}

Entity* EntityTable::find_mutable(EntityId id) {
  auto it = entities_.find(id);
  return it == entities_.end() ? nullptr : &it->second;
}

bool EntityTable::erase(EntityId id) { return entities_.erase(id) > 0; }

std::vector<EntityId> EntityTable::ids_of_type(std::int32_t type) const {
  std::vector<EntityId> out;
  for (const auto& [id, e] : entities_) {
    if (e.urn() == type) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace rcrs
