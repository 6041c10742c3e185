#pragma once
/// @file Entities, properties, change sets and the entity table (rcrs-protocol.md §3.3, §3.4, §7).
///
/// This is the agent-side view of the world: kernel entity ids, typed properties that may be defined or
/// undefined, and change-set application exactly as Java's AbstractWorldModel.merge (§7.4). The map importer
/// (agent/) fills the same table from GML, so the kernel's view and the file's view can be compared.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace rcrs {

/// A kernel entity id (the GML face id for areas).
using EntityId = std::int32_t;

/// One edge of an area's polygon (mm); `neighbour` ≤ 0 is a wall (Java writes 0, Python −1), §7.1.
struct Edge {
  std::int32_t start_x = 0;    ///< Start point X, mm.
  std::int32_t start_y = 0;    ///< Start point Y, mm.
  std::int32_t end_x = 0;      ///< End point X, mm.
  std::int32_t end_y = 0;      ///< End point Y, mm.
  EntityId neighbour = 0;      ///< Adjacent area across this edge, ≤ 0 for none.
  /// True when the edge leads to another area.
  bool passable() const { return neighbour > 0; }
  bool operator==(const Edge&) const = default;
};

/// A 2-D point in doubles (the Point2DProto slot; no standard property uses it).
struct Point2D {
  double x = 0;  ///< X.
  double y = 0;  ///< Y.
  bool operator==(const Point2D&) const = default;
};

/// Raw bytes (the byteList slot).
using Bytes = std::vector<std::uint8_t>;
/// A list of int lists (the intMatrix slot).
using IntMatrix = std::vector<std::vector<std::int32_t>>;

/// A property value: one alternative per PropertyProto one-of slot; monostate when undefined.
using PropertyValue = std::variant<std::monostate, std::int32_t, bool, double, Bytes, std::vector<std::int32_t>,
                                   IntMatrix, std::vector<Edge>, Point2D>;

/// One property of an entity: its URN and value; `defined() == false` carries no value.
struct Property {
  std::int32_t urn = 0;   ///< Property URN (§3.4).
  PropertyValue value;    ///< The value; std::monostate means undefined.
  /// True when the property carries a value.
  bool defined() const { return !std::holds_alternative<std::monostate>(value); }
  bool operator==(const Property&) const = default;
};

/// An entity: id, type URN and its properties (defined or explicitly undefined).
///
/// A value type whose properties are shared copy-on-write: a copy shares the property list with the original
/// until either is changed (set() copies a shared list first, and a set() that does not change the value
/// changes nothing), so the agents of one process can share the map's geometry (edges, apexes) of one
/// KAConnectOK while each keeps its own perception (issue 11). Not for concurrent use of one entity.
class Entity {
 public:
  Entity() = default;
  /// An entity of the given id and type with no properties.
  Entity(EntityId id, std::int32_t urn) : id_(id), urn_(urn) {}

  /// The entity id.
  EntityId id() const { return id_; }
  /// The entity type URN (§3.3).
  std::int32_t urn() const { return urn_; }

  /// Sets (or replaces) a property; an undefined value marks it undefined (§7.4).
  void set(std::int32_t prop_urn, PropertyValue value);
  /// Marks a property undefined, keeping the key (as Java's Property.undefine()).
  void undefine(std::int32_t prop_urn) { set(prop_urn, std::monostate{}); }
  /// The property with this URN, or nullptr if the entity has never had it.
  const Property* find(std::int32_t prop_urn) const;
  /// True when the property is present and defined.
  bool is_defined(std::int32_t prop_urn) const;
  /// Every property, defined or not, in insertion order.
  const std::vector<Property>& properties() const;
  /// True when this entity and `other` share one property list (a copy neither has changed since).
  bool shares_properties_with(const Entity& other) const {
    return properties_ != nullptr && properties_ == other.properties_;
  }

  /// An int property, or nullopt when absent, undefined or not an int.
  std::optional<std::int32_t> get_int(std::int32_t prop_urn) const;
  /// A bool property, or nullopt.
  std::optional<bool> get_bool(std::int32_t prop_urn) const;
  /// An int-list property, or nullptr.
  const std::vector<std::int32_t>* get_int_list(std::int32_t prop_urn) const;
  /// An edge-list property, or nullptr.
  const std::vector<Edge>* get_edges(std::int32_t prop_urn) const;

  // Standard accessors (§7.1). Each is nullopt/empty when the property is undefined.
  /// X of the centroid or position, mm.
  std::optional<std::int32_t> x() const;
  /// Y of the centroid or position, mm.
  std::optional<std::int32_t> y() const;
  /// Building fieryness 0..8.
  std::optional<std::int32_t> fieryness() const;
  /// True when fieryness is 1..3 (Java's isOnFire()).
  bool on_fire() const;
  /// Ground area, m².
  std::optional<std::int32_t> ground_area() const;
  /// Total area, m².
  std::optional<std::int32_t> total_area() const;
  /// POSITION of a human: an area id.
  std::optional<EntityId> position() const;
  /// WATER_QUANTITY of a fire brigade.
  std::optional<std::int32_t> water() const;
  /// The area's edges (empty when undefined).
  std::span<const Edge> edges() const;
  /// Ids of the areas across passable edges, in edge order, without duplicates.
  std::vector<EntityId> neighbours() const;

  /// Same id, type and properties (in order).
  bool operator==(const Entity& other) const;

 private:
  /// The property list for writing: this entity's own (copied first when shared).
  std::vector<Property>& own_properties();

  EntityId id_ = 0;
  std::int32_t urn_ = 0;
  std::shared_ptr<std::vector<Property>> properties_;  // null: none; shared between copies until a write
};

/// One entity's changes in a change set (ChangeSetProto.EntityChangeProto).
struct EntityChange {
  EntityId id = 0;                     ///< Entity id.
  std::int32_t urn = 0;                ///< Entity type URN.
  std::vector<Property> properties;    ///< Changed properties (undefined ones mark undefined).
  bool operator==(const EntityChange&) const = default;
};

/// A change set (ChangeSetProto): changes, then deletes.
struct ChangeSet {
  std::vector<EntityChange> changes;  ///< Per-entity changes.
  std::vector<EntityId> deletes;      ///< Ids removed after the changes are applied.
  bool operator==(const ChangeSet&) const = default;
};

/// Counters of what one change-set application did.
struct ApplyStats {
  std::size_t created = 0;               ///< Entities created from a change.
  std::size_t updated = 0;               ///< Existing entities changed.
  std::size_t deleted = 0;               ///< Entities removed by `deletes`.
  std::size_t skipped_unknown_type = 0;  ///< Changes for unknown entities of an unknown type, skipped.
};

/// The world as id → entity, filled from KAConnectOK (or GML) and merged with each KASense (§7.4).
class EntityTable {
 public:
  /// Adds or replaces an entity whole (KAConnectOK entities, map import).
  void insert(Entity entity);
  /// Applies a change set as §7.4: create unknown entities from the change's URN (skip unknown types),
  /// defined → set, undefined → mark undefined, lists replace, then remove the deletes.
  ApplyStats apply(const ChangeSet& changes);
  /// The entity, or nullptr.
  const Entity* find(EntityId id) const;
  /// The entity for modification, or nullptr.
  Entity* find_mutable(EntityId id);
  /// Removes an entity; true if it was there.
  bool erase(EntityId id);
  /// Number of entities.
  std::size_t size() const { return entities_.size(); }
  /// All entities (unordered).
  const std::unordered_map<EntityId, Entity>& entities() const { return entities_; }
  /// Ids of every entity of one type, ascending.
  std::vector<EntityId> ids_of_type(std::int32_t urn) const;
  /// Total changes skipped so far because their entity type was unknown.
  std::size_t skipped_unknown_total() const { return skipped_unknown_total_; }

 private:
  std::unordered_map<EntityId, Entity> entities_;
  std::size_t skipped_unknown_total_ = 0;
};

}  // namespace rcrs
