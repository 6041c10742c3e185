#pragma once
// A tiny hand-written protobuf writer/reader for tests: builds MessageProto bodies with missing components,
// wrong slots, duplicates or any entry order, independently of the library's encoder.

#include <cstdint>
#include <optional>
#include <vector>

#include "rcrs_protocol/entity.h"

namespace rcrs::test {

inline void put_varint(Bytes& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}
/// A varint of an int32 as protobuf writes it (negative → 10 bytes).
inline void put_int32(Bytes& out, std::int32_t v) {
  put_varint(out, static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
}
inline void put_tag(Bytes& out, int field, int wire_type) {
  put_varint(out, static_cast<std::uint64_t>((field << 3) | wire_type));
}
inline void put_len(Bytes& out, int field, const Bytes& payload) {
  put_tag(out, field, 2);
  put_varint(out, payload.size());
  out.insert(out.end(), payload.begin(), payload.end());
}

/// A MessageComponentProto with an int32 in one-of field `slot` (5 entityID, 9 intValue).
inline Bytes comp_int(int slot, std::int32_t v) {
  Bytes b;
  put_tag(b, slot, 0);
  put_int32(b, v);
  return b;
}
/// A MessageComponentProto with a packed int list in `slot` (6 entityIDList, 10 intList).
inline Bytes comp_list(int slot, const std::vector<std::int32_t>& v) {
  Bytes packed;
  for (auto x : v) put_int32(packed, x);
  Bytes list;
  if (!v.empty()) put_len(list, 1, packed);
  Bytes b;
  put_len(b, slot, list);
  return b;
}
/// A MessageComponentProto with bytes in `slot` (11 rawData, 12 stringValue).
inline Bytes comp_bytes(int slot, const Bytes& v) {
  Bytes b;
  put_len(b, slot, v);
  return b;
}
/// A components map entry (field 2 of MessageProto).
inline Bytes entry(std::int32_t key, const Bytes& component) {
  Bytes e;
  put_tag(e, 1, 0);
  put_int32(e, key);
  put_len(e, 2, component);
  Bytes out;
  put_len(out, 2, e);
  return out;
}
/// A MessageProto body from its URN and already-built entries.
inline Bytes body(std::int32_t urn, const std::vector<Bytes>& entries) {
  Bytes out;
  put_tag(out, 1, 0);
  put_int32(out, urn);
  for (const auto& e : entries) out.insert(out.end(), e.begin(), e.end());
  return out;
}

/// Reads a varint at `p`; advances p.
inline std::optional<std::uint64_t> get_varint(const Bytes& b, std::size_t& p) {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64 && p < b.size(); shift += 7) {
    const auto byte = b[p++];
    v |= std::uint64_t{byte & 0x7fu} << shift;
    if (!(byte & 0x80)) return v;
  }
  return std::nullopt;
}

/// The top-level entries of a MessageProto body: urn and each component entry (raw, with tag), in wire order.
struct SplitBody {
  std::int32_t urn = 0;
  std::vector<std::pair<std::int32_t, Bytes>> entries;  // key, whole entry bytes (tag included)
};
inline SplitBody split(const Bytes& body) {
  SplitBody s;
  std::size_t p = 0;
  while (p < body.size()) {
    const std::size_t start = p;
    const auto tag = *get_varint(body, p);
    if (tag == 0x08) {
      s.urn = static_cast<std::int32_t>(*get_varint(body, p));
    } else if (tag == 0x12) {
      const auto len = *get_varint(body, p);
      const std::size_t inner = p;
      std::size_t q = inner;
      std::int32_t key = 0;
      if (body[q] == 0x08) {
        ++q;
        key = static_cast<std::int32_t>(*get_varint(body, q));
      }
      p = inner + len;
      s.entries.emplace_back(key, Bytes(body.begin() + static_cast<std::ptrdiff_t>(start),
                                        body.begin() + static_cast<std::ptrdiff_t>(p)));
    } else {
      break;
    }
  }
  return s;
}
/// Re-joins a split body.
inline Bytes join(const SplitBody& s) {
  std::vector<Bytes> entries;
  for (const auto& [k, e] : s.entries) entries.push_back(e);
  return body(s.urn, entries);
}

}  // namespace rcrs::test
