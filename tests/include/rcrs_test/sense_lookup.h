#pragma once
/// @file Looking into a KASense in tests: the change of one entity, and one property of a change.

#include <cstdint>

#include "rcrs_protocol/messages.h"

namespace rcrs::test {

/// The change of entity `id` in the sense's updates, or nullptr.
inline const EntityChange* change_of(const KASense& s, EntityId id) {
  for (const auto& c : s.updates.changes) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

/// Property `urn` of a change, or nullptr.
inline const Property* prop_of(const EntityChange& c, std::int32_t urn) {
  for (const auto& p : c.properties) {
    if (p.urn == urn) return &p;
  }
  return nullptr;
}

}  // namespace rcrs::test
