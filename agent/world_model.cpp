#include "agent/world_model.h"

#include <algorithm>
#include <cmath>

#include "rcrs_protocol/urn.h"

namespace rcrs::agent {

namespace {
std::int64_t cell_key(std::int64_t cx, std::int64_t cy) {
  return (cx << 32) ^ (cy & 0xFFFFFFFF);
}

/// Shoelace area (mm², absolute) of a closed polygon given as x0,y0,x1,y1,...
double polygon_area(const std::vector<double>& xy) {
  const std::size_t n = xy.size() / 2;
  if (n < 3) return 0;
  double a = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    a += xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1];
  }
  return std::abs(a) / 2;
}

/// True when (x, y) lies inside the polygon x0,y0,x1,y1,... (even-odd crossings; a point on an edge may go
/// either way, as it may in traffic3's java.awt test).
bool polygon_contains(const std::vector<std::int32_t>& xy, double x, double y) {
  const std::size_t n = xy.size() / 2;
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = xy[2 * i], yi = xy[2 * i + 1];
    const double xj = xy[2 * j], yj = xy[2 * j + 1];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}
}  // namespace

double distance_mm(std::pair<std::int64_t, std::int64_t> a, std::pair<std::int64_t, std::int64_t> b) {
  const double dx = static_cast<double>(a.first - b.first);
  const double dy = static_cast<double>(a.second - b.second);
  return std::sqrt(dx * dx + dy * dy);
}

WorldModel::WorldModel(EntityId self, const std::vector<Entity>& entities, WorldModelSettings settings)
    : self_(self), settings_(settings) {
  for (const auto& e : entities) table_.insert(e);
  cell_ = std::max<std::int64_t>(1000, static_cast<std::int64_t>(settings_.view_range_mm));
  for (const auto& [id, e] : table_.entities()) {
    const int t = e.urn();
    if (urn::is_building_type(t)) {
      buildings_.push_back(id);
    }
    if (t == urn::entity::kRefuge || t == urn::entity::kHydrant) water_sources_.push_back(id);
    if (t == urn::entity::kFireBrigade) brigades_.push_back(id);
    if (t == urn::entity::kFireStation) stations_.push_back(id);
  }
  std::sort(buildings_.begin(), buildings_.end());
  known_.assign(buildings_.size(), BuildingKnowledge{});
  covered_.assign(buildings_.size(), -1);
  for (std::size_t i = 0; i < buildings_.size(); ++i) known_at_.emplace(buildings_[i], i);
  area_views_ = std::make_shared<AreaViews>();
  std::sort(water_sources_.begin(), water_sources_.end());
  std::sort(brigades_.begin(), brigades_.end());
  std::sort(stations_.begin(), stations_.end());
  for (const EntityId b : buildings_) {
    if (auto p = xy(b)) grid_[cell_key(p->first / cell_, p->second / cell_)].push_back(b);
  }
  for (const EntityId fb : brigades_) {
    const Entity* e = table_.find(fb);
    BrigadeKnowledge k;
    k.position = e->position().value_or(0);
    k.water = e->water().value_or(0);
    k.observed_at = 0;
    brigade_known_[fb] = k;
  }
}

std::optional<std::pair<std::int64_t, std::int64_t>> WorldModel::xy(EntityId id) const {
  const Entity* e = table_.find(id);
  if (e == nullptr) return std::nullopt;
  const auto x = e->x();
  const auto y = e->y();
  if (x && y) return std::make_pair<std::int64_t, std::int64_t>(*x, *y);
  // Humans without X/Y: fall back to their area's centroid.
  if (const auto pos = e->position(); pos && *pos != id) {
    const Entity* a = table_.find(*pos);
    if (a != nullptr && a->x() && a->y()) return std::make_pair<std::int64_t, std::int64_t>(*a->x(), *a->y());
  }
  return std::nullopt;
}

const BuildingKnowledge* WorldModel::building(EntityId id) const {
  const auto i = index_of(id);
  return i ? &known_[*i] : nullptr;
}

std::optional<std::size_t> WorldModel::index_of(EntityId building) const {
  const auto it = known_at_.find(building);
  if (it == known_at_.end()) return std::nullopt;
  return it->second;
}

BuildingKnowledge* WorldModel::known(EntityId b) { return const_cast<BuildingKnowledge*>(building(b)); }

const BrigadeKnowledge* WorldModel::brigade(EntityId id) const {
  const auto it = brigade_known_.find(id);
  return it == brigade_known_.end() ? nullptr : &it->second;
}

void WorldModel::observe(EntityId b, int fieryness, int time, bool own, int temperature) {
  const auto at = index_of(b);
  if (!at) return;
  BuildingKnowledge& k = known_[*at];
  const bool was_burning = k.burning() && k.observed_at >= 0;
  const bool changed = k.fieryness != fieryness || k.observed_at < 0;
  k.fieryness = fieryness;
  k.observed_at = std::max(k.observed_at, time);
  if (temperature >= 0 && time >= k.temperature_at) {
    k.temperature = temperature;
    k.temperature_at = time;
  }
  if (k.burning()) {
    if (!was_burning || k.burning_since < 0) k.burning_since = time;
  } else {
    k.burning_since = -1;
  }
  if (own) {
    k.self_seen_at = time;
    covered_[*at] = std::max(covered_[*at], time);
    if (changed) k.changed_at = time;
  }
}

std::vector<EntityId> WorldModel::in_view(std::int64_t x, std::int64_t y) const {
  std::vector<EntityId> out;
  const double r = settings_.view_range_mm;
  const std::int64_t cx = x / cell_, cy = y / cell_;
  for (std::int64_t i = cx - 1; i <= cx + 1; ++i) {
    for (std::int64_t j = cy - 1; j <= cy + 1; ++j) {
      const auto it = grid_.find(cell_key(i, j));
      if (it == grid_.end()) continue;
      for (const EntityId b : it->second) {
        const auto p = xy(b);
        if (p && distance_mm(*p, {x, y}) <= r) out.push_back(b);
      }
    }
  }
  return out;
}

void WorldModel::mark_covered(const std::vector<EntityId>& buildings, int time) {
  for (const EntityId b : buildings) {
    if (const auto i = index_of(b)) covered_[*i] = std::max(covered_[*i], time);
  }
}

void WorldModel::mark_covered_at(EntityId area, int time) {
  if (!area_views_) return;  // a default-constructed model: no buildings
  pending_cover_.emplace_back(area, time);
  if (pending_cover_.size() >= kPendingCoverMax) flush_cover();
}

void WorldModel::flush_cover() const {
  if (pending_cover_.empty()) return;
  // Newest first within an area, so the first of each area carries its newest time.
  std::sort(pending_cover_.begin(), pending_cover_.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second > b.second;
  });
  for (std::size_t k = 0; k < pending_cover_.size(); ++k) {
    const auto [area, time] = pending_cover_[k];
    if (k > 0 && pending_cover_[k - 1].first == area) continue;
    const auto view = [&, area = area] {
      std::vector<std::size_t> at;  // as indices into covered_: no look-up per building and report
      if (const auto p = xy(area)) {
        for (const EntityId b : in_view(p->first, p->second)) {
          if (const auto i = index_of(b)) at.push_back(*i);
        }
      }
      return at;
    };
    for (const std::size_t i : area_views_->get(settings_.view_range_mm, area, view)) {
      covered_[i] = std::max(covered_[i], time);
    }
  }
  pending_cover_.clear();
}

const std::vector<int>& WorldModel::coverage() const {
  flush_cover();
  return covered_;
}

void WorldModel::apply_sense(int time, const ChangeSet& changes) {
  now_ = time;
  sprays_.forget_before(time - kSprayMemory);
  table_.apply(changes);
  for (const auto& c : changes.changes) {
    const Entity* e = table_.find(c.id);
    if (e == nullptr) continue;
    if (urn::is_building_type(e->urn())) {
      bool has_fieryness = false;
      for (const auto& p : c.properties) has_fieryness |= p.urn == urn::prop::kFieryness;
      if (has_fieryness) {
        observe(c.id, e->fieryness().value_or(0), time, true,
                e->get_int(urn::prop::kTemperature).value_or(-1));
      }
    } else if (e->urn() == urn::entity::kFireBrigade) {
      observe_brigade(c.id, *e, time);
    } else if (e->urn() == urn::entity::kRoad || e->urn() == urn::entity::kHydrant) {
      update_cover(c.id);
    } else if (e->urn() == urn::entity::kBlockade) {
      if (const auto road = e->get_int(urn::prop::kPosition)) update_cover(*road);
    }
  }
  if (!changes.deletes.empty()) {
    // A cleared blockade: recompute the roads known to be blocked.
    std::vector<EntityId> roads;
    for (const auto& [road, share] : cover_) roads.push_back(road);
    for (const EntityId road : roads) update_cover(road);
  }
  if (const auto me = xy(self_)) mark_covered(in_view(me->first, me->second), time);
  update_self_trapped();
}

void WorldModel::update_self_trapped() {
  self_trapped_ = false;
  const Entity* me = table_.find(self_);
  if (me == nullptr || me->urn() != urn::entity::kFireBrigade) return;
  const auto pos = me->position();
  const auto x = me->get_int(urn::prop::kX);
  const auto y = me->get_int(urn::prop::kY);
  const Entity* road = pos ? table_.find(*pos) : nullptr;
  const auto* list = road != nullptr && x && y ? road->get_int_list(urn::prop::kBlockades) : nullptr;
  if (list != nullptr) {
    for (const EntityId b : *list) {
      const Entity* be = table_.find(b);
      const auto* apexes = be != nullptr ? be->get_int_list(urn::prop::kApexes) : nullptr;
      if (apexes != nullptr && polygon_contains(*apexes, *x, *y)) {
        self_trapped_ = true;
        return;
      }
    }
  }
}

void WorldModel::observe_brigade(EntityId fb, const Entity& e, int time) {
  auto& k = brigade_known_[fb];
  if (std::find(brigades_.begin(), brigades_.end(), fb) == brigades_.end()) {
    brigades_.insert(std::upper_bound(brigades_.begin(), brigades_.end(), fb), fb);
  }
  k.position = e.position().value_or(k.position);
  if (const auto w = e.water()) k.water = *w;
  if (const auto b = e.get_int(urn::prop::kBuriedness)) k.buriedness = *b;
  if (const auto hp = e.get_int(urn::prop::kHp)) k.hp = *hp;
  k.observed_at = time;
}

void WorldModel::update_cover(EntityId road) {
  const Entity* r = table_.find(road);
  const auto* list = r != nullptr ? r->get_int_list(urn::prop::kBlockades) : nullptr;
  if (list == nullptr || list->empty()) {
    cover_.erase(road);
    return;
  }
  std::vector<double> outline;
  for (const Edge& ed : r->edges()) {
    outline.push_back(static_cast<double>(ed.start_x));
    outline.push_back(static_cast<double>(ed.start_y));
  }
  const double road_area = polygon_area(outline);
  double covered = 0;
  for (const EntityId b : *list) {
    const Entity* be = table_.find(b);
    const auto* apexes = be != nullptr ? be->get_int_list(urn::prop::kApexes) : nullptr;
    if (apexes == nullptr) {
      covered += 0.25 * road_area;  // listed but not seen in detail: assume a partial block
      continue;
    }
    covered += polygon_area(std::vector<double>(apexes->begin(), apexes->end()));
  }
  cover_[road] = road_area > 0 ? std::clamp(covered / road_area, 0.01, 1.0) : 1.0;
}

double WorldModel::blockade_cover(EntityId area) const {
  const auto it = cover_.find(area);
  return it == cover_.end() ? 0.0 : it->second;
}

std::vector<EntityId> WorldModel::active_brigades() const {
  std::vector<EntityId> out;
  for (const EntityId fb : brigades_) {
    const BrigadeKnowledge* k = brigade(fb);
    if (k == nullptr || k->in_play()) out.push_back(fb);
  }
  return out;
}

void WorldModel::set_self_out_of_play(bool out) {
  if (!std::binary_search(brigades_.begin(), brigades_.end(), self_)) return;  // a brigade's own finding
  brigade_known_[self_].out_of_play = out;
}

bool WorldModel::self_out_of_play() const {
  const BrigadeKnowledge* k = brigade(self_);
  return k != nullptr && k->out_of_play;
}

bool WorldModel::self_immobile() const {
  const BrigadeKnowledge* k = brigade(self_);
  return k != nullptr && !k->can_act();
}

void WorldModel::apply_teammate(EntityId sender, const TeammateReport& report, int now) {
  if (report.time > now || report.time < 0) return;  // from the future: not trusted
  // A fire brigade of the team (brigades_ holds every FireBrigade entity known: a look-up in the entity table
  // per report cost 2 % of the team's CPU on Sakae).
  if (sender == self_ || !std::binary_search(brigades_.begin(), brigades_.end(), sender)) return;
  auto& bk = brigade_known_[sender];
  hear_position(bk, report);
  if (report.time >= bk.observed_at) {
    bk.position = report.position;
    bk.water = report.water;
    bk.observed_at = report.time;
    if (report.immobile) {
      bk.buriedness = std::max(1, bk.buriedness);
    } else {
      bk.buriedness = 0;  // the sender says it can act
    }
    bk.out_of_play = report.out_of_play;
    mark_covered_at(report.position, report.time);
  }
  if (known(report.sprayed.building) != nullptr) sprays_.note(sender, report.time, report.sprayed);
  if (report.says_target && report.time > bk.said_at) {
    bk.said_target = report.target;
    bk.said_at = report.time;
  }
  merge_sightings(report);
}

void WorldModel::note_own_target(EntityId building) {
  auto& bk = brigade_known_[self_];
  bk.said_target = building;
  bk.said_at = now_;
}

EntityId WorldModel::said_target(EntityId brigade, int max_age) const {
  const auto it = brigade_known_.find(brigade);
  if (it == brigade_known_.end() || it->second.said_at < 0 || now_ - it->second.said_at > max_age) return 0;
  return building(it->second.said_target) != nullptr ? it->second.said_target : 0;
}

void WorldModel::apply_relay(const TeammateReport& report, int now) {
  if (report.time > now || report.time < 0) return;  // from the future: not trusted
  merge_sightings(report);
}

void WorldModel::merge_sightings(const TeammateReport& report) {
  for (const BuildingSighting& f : report.sightings) {
    const BuildingKnowledge* k = known(f.building);
    if (k == nullptr || f.seen_at > report.time) continue;  // a sighting after the report's own time: garbled
    note_heard(f.building, f.fieryness, f.seen_at, f.temperature);
    if (f.seen_at <= k->observed_at) continue;
    observe(f.building, f.fieryness, f.seen_at, false, f.temperature);
  }
}

void WorldModel::note_heard(EntityId b, int fieryness, int time, int temperature) {
  BuildingKnowledge* found = known(b);
  if (found == nullptr || time < 0 || time <= found->heard_at) return;
  BuildingKnowledge& k = *found;
  const bool was_burning = k.heard_at >= 0 && k.heard_burning();
  k.heard_fieryness = fieryness;
  k.heard_at = time;
  k.heard_temperature = temperature;
  if (!k.heard_burning()) {
    k.heard_since = -1;
  } else if (!was_burning || k.heard_since < 0) {
    k.heard_since = time;
  }
}

void WorldModel::hear_position(BrigadeKnowledge& k, const TeammateReport& report) {
  if (report.time < k.heard_at) return;
  k.heard_position = report.position;
  k.heard_at = report.time;
}

void WorldModel::apply_own_report(const TeammateReport& report, int now) {
  if (report.time > now || report.time < 0) return;
  if (const auto it = brigade_known_.find(self_); it != brigade_known_.end()) hear_position(it->second, report);
  for (const BuildingSighting& f : report.sightings) note_heard(f.building, f.fieryness, f.seen_at, f.temperature);
}

double WorldModel::confidence(EntityId building) const {
  const BuildingKnowledge* k = this->building(building);
  return k == nullptr ? 0.0 : confidence_of(*k);
}

double WorldModel::confidence_of(const BuildingKnowledge& k) const {
  if (k.observed_at < 0) return 0.0;
  const double age = std::max(0, now_ - k.observed_at);
  return std::pow(0.5, age / settings_.confidence_half_life);
}

std::optional<KnownFire> WorldModel::own_fire(EntityId b, const BuildingKnowledge& k, double min_confidence) const {
  if (!k.burning() || k.observed_at < 0) return std::nullopt;
  const int age = now_ - k.observed_at;
  if (age > settings_.report_max_age) return std::nullopt;
  const double c = confidence_of(k);
  if (c < min_confidence) return std::nullopt;
  return KnownFire{b, k.fieryness, age, k.burning_since >= 0 ? now_ - k.burning_since : 0, c, k.temperature,
                   k.temperature_at >= 0 ? now_ - k.temperature_at : 0};
}

std::vector<KnownFire> WorldModel::fires(double min_confidence) const {
  std::vector<KnownFire> out;
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    if (auto f = own_fire(buildings_[i], known_[i], min_confidence)) out.push_back(*f);
  }
  return out;
}

std::optional<KnownFire> WorldModel::fire(EntityId b, double min_confidence) const {
  const BuildingKnowledge* k = building(b);
  return k != nullptr ? own_fire(b, *k, min_confidence) : std::nullopt;
}

std::vector<KnownFire> WorldModel::common_fires(double min_confidence) const {
  std::vector<KnownFire> out;
  for (std::size_t i = 0; i < buildings_.size(); ++i) {
    const EntityId b = buildings_[i];
    const BuildingKnowledge& k = known_[i];
    if (k.heard_at < 0) {  // never heard of: as this agent knows it
      if (auto f = own_fire(b, k, min_confidence)) out.push_back(*f);
      continue;
    }
    if (!k.heard_burning()) continue;
    const int age = std::max(0, now_ - k.heard_at);
    const double c = std::pow(0.5, age / settings_.confidence_half_life);
    if (age > settings_.report_max_age || c < min_confidence) continue;
    out.push_back({b, k.heard_fieryness, age, k.heard_since >= 0 ? now_ - k.heard_since : 0, c,
                   k.heard_temperature, k.heard_temperature >= 0 ? age : 0});
  }
  return out;
}

int WorldModel::common_fieryness(EntityId building) const {
  const BuildingKnowledge* k = this->building(building);
  if (k == nullptr) return 0;
  return k->heard_at >= 0 ? k->heard_fieryness : k->fieryness;
}

}  // namespace rcrs::agent
