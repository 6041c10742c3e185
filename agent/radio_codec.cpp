#include "agent/radio_codec.h"

#include <algorithm>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

namespace {

constexpr int kTypeReport = 1;
constexpr int kTypeAssignment = 2;

void put_varint(Bytes& out, std::uint32_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

std::size_t varint_size(std::uint32_t v) {
  std::size_t n = 1;
  while (v >= 0x80) {
    v >>= 7;
    ++n;
  }
  return n;
}

/// Bounds-checked reader over the payload (between header and CRC).
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> b) : b_(b) {}
  bool varint(std::uint32_t& v) {
    v = 0;
    for (int shift = 0; shift < 35; shift += 7) {
      if (pos_ >= b_.size()) return false;
      const std::uint8_t byte = b_[pos_++];
      if (shift == 28 && (byte & 0xF0) != 0) return false;  // more than 32 bits
      v |= static_cast<std::uint32_t>(byte & 0x7F) << shift;
      if ((byte & 0x80) == 0) return true;
    }
    return false;
  }
  bool byte(std::uint8_t& v) {
    if (pos_ >= b_.size()) return false;
    v = b_[pos_++];
    return true;
  }
  bool done() const { return pos_ == b_.size(); }

 private:
  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
};

bool is_brigade(std::int32_t t) {
  return t == urn::entity::kFireBrigade;
}
bool is_building(std::int32_t t) {
  return urn::is_building_type(t);
}

}  // namespace

std::uint8_t crc8(std::span<const std::uint8_t> bytes) {
  std::uint8_t crc = 0;
  for (const std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) crc = static_cast<std::uint8_t>((crc & 0x80) ? (crc << 1) ^ 0x07 : crc << 1);
  }
  return crc;
}

RadioCodec::RadioCodec(const EntityTable& world, std::shared_ptr<const map::IdIndex> areas)
    : areas_(areas ? std::move(areas) : map::IdIndex::areas(world)),
      buildings_(map::IdIndex::of(world, is_building)),
      brigades_(map::IdIndex::of(world, is_brigade)) {
  // The fingerprint mixes the list sizes and the id sums, so two different maps rarely agree.
  std::uint32_t h = 2166136261u;
  auto mix = [&h](std::uint32_t v) {
    h ^= v;
    h *= 16777619u;
  };
  mix(static_cast<std::uint32_t>(areas_->size()));
  mix(static_cast<std::uint32_t>(buildings_.size()));
  mix(static_cast<std::uint32_t>(brigades_.size()));
  for (const EntityId id : buildings_.ids()) mix(static_cast<std::uint32_t>(id));
  for (const EntityId id : brigades_.ids()) mix(static_cast<std::uint32_t>(id));
  fingerprint_ = static_cast<std::uint8_t>(h ^ (h >> 8) ^ (h >> 16) ^ (h >> 24));
}

std::optional<std::uint32_t> RadioCodec::building_code(EntityId building) const {
  if (building == 0) return 0;
  const int i = buildings_.index_of(building);
  if (i < 0) return std::nullopt;
  return static_cast<std::uint32_t>(i) + 1;
}

EntityId RadioCodec::building_of_code(std::uint32_t code) const {
  return code == 0 ? 0 : buildings_.id_of(code - 1);
}

Bytes RadioCodec::encode(const ReportMessage& msg, std::size_t max_bytes) const {
  const int pos = areas_ ? areas_->index_of(msg.position) : -1;
  if (pos < 0 || msg.time < 0) return {};
  Bytes out;
  out.push_back(static_cast<std::uint8_t>((kVersion << 4) | kTypeReport));
  out.push_back(fingerprint_);
  put_varint(out, static_cast<std::uint32_t>(msg.time));
  put_varint(out, static_cast<std::uint32_t>(pos));
  put_varint(out, static_cast<std::uint32_t>(std::max(0, msg.water) / 100));
  const int sprayed = msg.sprayed != 0 && msg.sprayed_water >= 100 ? buildings_.index_of(msg.sprayed) : -1;
  // The said target (not said when it is not a building of the map).
  const std::optional<std::uint32_t> target = msg.says_target ? building_code(msg.target) : std::nullopt;
  out.push_back(static_cast<std::uint8_t>((msg.immobile ? 1 : 0) | (sprayed >= 0 ? 2 : 0) |
                                          (msg.out_of_play ? 4 : 0) | (target ? 8 : 0)));  // flags
  if (sprayed >= 0) {  // version 3: this cycle's spray
    put_varint(out, static_cast<std::uint32_t>(sprayed));
    put_varint(out, static_cast<std::uint32_t>(msg.sprayed_water / 100));
  }
  if (target) put_varint(out, *target);  // flag 8 (decoders before it drop the whole message)
  // Count first: decide how many entries fit (count varint is ≤ 2 bytes for any sane list).
  struct Entry {
    std::uint32_t index;
    std::uint8_t state;
    std::uint8_t temperature;  // /10, 255 = unknown
  };
  std::vector<Entry> entries;
  std::size_t size = out.size() + 1 /*crc*/;
  for (const auto& f : msg.fires) {
    const int bi = buildings_.index_of(f.building);
    if (bi < 0 || f.fieryness < 0 || f.fieryness > 8) continue;
    const auto b = static_cast<std::uint32_t>(bi);
    const std::size_t need = varint_size(b) + 2;
    if (size + need + varint_size(static_cast<std::uint32_t>(entries.size() + 1)) > max_bytes) break;
    const int age = std::clamp(f.age, 0, kMaxAge);
    const int t10 = f.temperature < 0 ? 255 : std::min(254, f.temperature / 10);
    entries.push_back({b, static_cast<std::uint8_t>((age << 4) | f.fieryness),
                       static_cast<std::uint8_t>(t10)});
    size += need;
  }
  put_varint(out, static_cast<std::uint32_t>(entries.size()));
  for (const Entry& e : entries) {
    put_varint(out, e.index);
    out.push_back(e.state);
    out.push_back(e.temperature);
  }
  out.push_back(crc8(out));
  if (out.size() > max_bytes) return {};
  return out;
}

Bytes RadioCodec::encode(const AssignmentMessage& msg, std::size_t max_bytes) const {
  if (msg.time < 0) return {};
  Bytes out;
  out.push_back(static_cast<std::uint8_t>((kVersion << 4) | kTypeAssignment));
  out.push_back(fingerprint_);
  put_varint(out, static_cast<std::uint32_t>(msg.time));
  std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;
  std::size_t size = out.size() + 1;
  for (const auto& a : msg.assignments) {
    const int bi = brigades_.index_of(a.brigade);
    if (bi < 0) continue;
    const auto b = static_cast<std::uint32_t>(bi);
    const std::optional<std::uint32_t> code = building_code(a.target);
    if (!code) continue;
    const std::uint32_t target = *code;
    const std::size_t need = varint_size(b) + varint_size(target);
    if (size + need + varint_size(static_cast<std::uint32_t>(entries.size() + 1)) > max_bytes) break;
    entries.emplace_back(b, target);
    size += need;
  }
  if (entries.empty()) return {};
  put_varint(out, static_cast<std::uint32_t>(entries.size()));
  for (const auto& [b, t] : entries) {
    put_varint(out, b);
    put_varint(out, t);
  }
  out.push_back(crc8(out));
  if (out.size() > max_bytes) return {};
  return out;
}

std::size_t RadioCodec::assignment_bound(std::size_t brigades) const {
  if (brigades == 0) return 0;
  const auto n = static_cast<std::uint32_t>(brigades);
  const std::size_t brigade =
      varint_size(static_cast<std::uint32_t>(std::max<std::size_t>(1, brigades_.size()) - 1));
  const std::size_t target = varint_size(static_cast<std::uint32_t>(buildings_.size()));  // index + 1
  constexpr std::size_t kTime = 3;  // a decoded time is at most 1,000,000 < 2^21
  return 2 /*type, fingerprint*/ + kTime + varint_size(n) + brigades * (brigade + target) + 1 /*crc*/;
}

std::size_t RadioCodec::report_floor(int time, int fires) const {
  const auto last = [](std::size_t n) { return static_cast<std::uint32_t>(std::max<std::size_t>(1, n) - 1); };
  const std::size_t area = varint_size(last(areas_ ? areas_->size() : 0));
  const std::size_t building = varint_size(last(buildings_.size()));
  constexpr std::size_t kWater = 2;  // up to 1,638,300 litres (hundreds, as a varint)
  return 2 /*type, fingerprint*/ + varint_size(static_cast<std::uint32_t>(std::max(0, time))) + area +
         kWater + 1 /*flags*/ + 1 /*count*/ +
         static_cast<std::size_t>(std::max(1, fires)) * (building + 2 /*state, temperature*/) + 1 /*crc*/;
}

std::optional<RadioMessage> RadioCodec::decode(std::span<const std::uint8_t> bytes) const {
  if (bytes.size() < kOverhead + 1) return std::nullopt;
  const std::span<const std::uint8_t> body = bytes.first(bytes.size() - 1);
  if (crc8(body) != bytes.back()) return std::nullopt;
  const int version = bytes[0] >> 4;
  const int type = bytes[0] & 0x0F;
  if (version != kVersion || bytes[1] != fingerprint_) return std::nullopt;
  Reader r(body.subspan(2));
  std::uint32_t time = 0;
  if (!r.varint(time) || time > 1000000) return std::nullopt;
  if (type == kTypeReport) {
    ReportMessage m;
    m.time = static_cast<int>(time);
    std::uint32_t pos = 0, water = 0, n = 0;
    std::uint8_t flags = 0;
    if (!r.varint(pos) || !areas_ || pos >= areas_->size() || !r.varint(water) || water > 10000000 ||
        !r.byte(flags) || flags > 15) {
      return std::nullopt;
    }
    m.immobile = (flags & 1) != 0;
    m.out_of_play = (flags & 4) != 0;
    if ((flags & 2) != 0) {
      std::uint32_t sb = 0, sw = 0;
      if (!r.varint(sb) || sb >= buildings_.size() || !r.varint(sw) || sw == 0 || sw > 100000) return std::nullopt;
      m.sprayed = buildings_.id_of(sb);
      m.sprayed_water = static_cast<int>(sw) * 100;
    }
    if ((flags & 8) != 0) {
      std::uint32_t tb = 0;
      if (!r.varint(tb) || tb > buildings_.size()) return std::nullopt;
      m.says_target = true;
      m.target = building_of_code(tb);
    }
    if (!r.varint(n)) return std::nullopt;
    if (n > buildings_.size()) return std::nullopt;
    m.position = areas_->id_of(pos);
    m.water = static_cast<int>(water) * 100;
    m.fires.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      std::uint32_t b = 0;
      std::uint8_t state = 0, t10 = 0;
      if (!r.varint(b) || b >= buildings_.size() || !r.byte(state) || !r.byte(t10)) return std::nullopt;
      const int fieryness = state & 0x0F;
      if (fieryness > 8) return std::nullopt;
      m.fires.push_back({buildings_.id_of(b), fieryness, state >> 4, t10 == 255 ? -1 : t10 * 10});
    }
    if (!r.done()) return std::nullopt;
    return RadioMessage{std::move(m)};
  }
  if (type == kTypeAssignment) {
    AssignmentMessage m;
    m.time = static_cast<int>(time);
    std::uint32_t n = 0;
    if (!r.varint(n) || n == 0 || n > brigades_.size()) return std::nullopt;
    m.assignments.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      std::uint32_t b = 0, t = 0;
      if (!r.varint(b) || b >= brigades_.size() || !r.varint(t) || t > buildings_.size()) return std::nullopt;
      m.assignments.push_back({brigades_.id_of(b), building_of_code(t)});
    }
    if (!r.done()) return std::nullopt;
    return RadioMessage{std::move(m)};
  }
  return std::nullopt;
}

}  // namespace rcrs::agent
