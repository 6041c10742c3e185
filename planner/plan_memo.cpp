#include "planner/plan_memo.h"

#include <string_view>

#include "planner/key_words.h"

namespace rcrs::planner {

namespace {

using key::bits;
using key::word;

void add_text(std::vector<std::uint64_t>& w, std::string_view s) {
  w.push_back(s.size());
  std::uint64_t packed = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    packed = packed << 8 | static_cast<unsigned char>(s[i]);
    if (i % 8 == 7) {
      w.push_back(packed);
      packed = 0;
    }
  }
  w.push_back(packed);
}

// A per-vertex vector as (given, then index and bit pattern of every entry that differs from `dflt`), ended
// by a marker no index can take.
template <typename T>
void add_sparse(std::vector<std::uint64_t>& w, const std::vector<T>& v, T dflt) {
  w.push_back(v.empty() ? 0 : 1);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] != dflt) {
      w.push_back(i);
      w.push_back(bits(static_cast<double>(v[i])));
    }
  }
  w.push_back(~std::uint64_t{0});
}

std::size_t bytes_of(const Plan& p) {
  std::size_t b = sizeof(Plan) + p.message.size();
  for (const AgentPlan& a : p.agents) {
    b += sizeof(AgentPlan) + a.targets.size() * sizeof(int);
  }
  return b;
}

}  // namespace

PlanKey::PlanKey(const Planner& planner, const State& state) {
  add_text(words_, planner.name());
  words_.push_back(static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(&planner.world())));
  words_.push_back(word(planner.world().size()));
  for (const ParameterInfo& p : planner.params().list()) {
    add_text(words_, p.name);
    words_.push_back(bits(p.value));
  }
  words_.push_back(state.agent_vertex.size());
  for (const int v : state.agent_vertex) {
    words_.push_back(word(v));
  }
  add_sparse<std::uint8_t>(words_, state.burning, 0);
  add_sparse<double>(words_, state.water_need, 0.0);
  add_sparse<double>(words_, state.fire_weight, 1.0);
  add_sparse<double>(words_, state.fire_value, 0.0);
  add_sparse<int>(words_, state.agent_commitment, -1);
  words_.push_back(word(state.steps_left));
  hash_ = key::hash(words_);
}

PlanMemo::PlanMemo(std::size_t max_bytes) : max_bytes_(max_bytes) {}

PlanMemo::Index::iterator PlanMemo::locate(const PlanKey& key) {
  const auto [lo, hi] = index_.equal_range(key.hash());
  for (auto it = lo; it != hi; ++it) {
    if (it->second->key == key) return it;
  }
  return index_.end();
}

std::optional<Plan> PlanMemo::find(const PlanKey& key) {
  const std::lock_guard lock(mutex_);
  const auto it = locate(key);
  if (it == index_.end()) {
    ++stats_.misses;
    return std::nullopt;
  }
  ++stats_.hits;
  return it->second->plan;
}

void PlanMemo::put(const PlanKey& key, const Plan& plan) {
  const std::lock_guard lock(mutex_);
  if (const auto it = locate(key); it != index_.end()) {
    bytes_ -= it->second->bytes;
    entries_.erase(it->second);
    index_.erase(it);
  }
  const std::size_t b = sizeof(Entry) + key.bytes() + bytes_of(plan);
  entries_.push_front(Entry{key, plan, b});
  index_.emplace(key.hash(), entries_.begin());
  bytes_ += b;
  ++stats_.stored;
  while (bytes_ > max_bytes_ && entries_.size() > 1) {  // the newest plan always stays
    const auto last = std::prev(entries_.end());
    index_.erase(locate(last->key));  // keys are unique in the memo: this is the oldest's own entry
    bytes_ -= last->bytes;
    entries_.erase(last);
    ++stats_.evictions;
  }
}

PlanMemoStats PlanMemo::stats() const {
  const std::lock_guard lock(mutex_);
  PlanMemoStats s = stats_;
  s.entries = entries_.size();
  s.bytes = bytes_;
  return s;
}

}  // namespace rcrs::planner
