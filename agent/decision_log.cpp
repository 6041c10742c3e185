#include "agent/decision_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "agent/world_model.h"

namespace rcrs::agent {

DecisionLog::DecisionLog(const std::string& path, std::chrono::milliseconds flush_every)
    : flush_every_(flush_every), out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot open the decision log for writing");
  writer_ = std::thread([this] { run_writer(); });
}

DecisionLog::~DecisionLog() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_one();
  writer_.join();
  flush();
}

void note_beliefs(DecisionRecord& r, const WorldModel& world) {
  r.believed_fires.clear();
  for (const KnownFire& f : world.fires(0.0)) r.believed_fires.push_back(f.building);
  std::sort(r.believed_fires.begin(), r.believed_fires.end());
  if (const Entity* me = world.entity(r.agent)) {
    r.water = me->water().value_or(-1);
    r.position = me->position().value_or(0);
  }
}

namespace {

/// Appends JSON text to a line: the record's layout by hand (it is written once per agent and cycle, 4,704
/// times in a Sakae game, and building a json object for it cost 7 % of the team's CPU there), its strings and
/// doubles by nlohmann::json, so the text is byte for byte what a json object of the record dumps (keys in
/// alphabetical order, a target map's keys as strings in string order).
class Line {
 public:
  explicit Line(std::size_t reserve) { out_.reserve(reserve); }
  void integer(std::string_view k, long long v) {
    key(k);
    fmt::format_to(std::back_inserter(out_), "{}", v);
  }
  void real(std::string_view k, double v) {
    key(k);
    out_ += nlohmann::json(v).dump();
  }
  void text(std::string_view k, const std::string& v) {
    key(k);
    out_ += nlohmann::json(v).dump();
  }
  void boolean(std::string_view k, bool v) {
    key(k);
    out_ += v ? "true" : "false";
  }
  void ids(std::string_view k, const std::vector<EntityId>& v) {
    key(k);
    ids(v);
  }
  /// A map of brigade → ids, its keys as strings in string order.
  void id_lists(std::string_view k, const std::map<EntityId, std::vector<EntityId>>& m) {
    key(k);
    std::vector<std::pair<std::string, const std::vector<EntityId>*>> sorted;
    sorted.reserve(m.size());
    for (const auto& [id, list] : m) sorted.emplace_back(std::to_string(id), &list);
    std::sort(sorted.begin(), sorted.end());
    out_ += '{';
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      if (i > 0) out_ += ',';
      out_ += '"';
      out_ += sorted[i].first;
      out_ += "\":";
      ids(*sorted[i].second);
    }
    out_ += '}';
  }
  std::string done() {
    out_ += first_ ? "{}" : "}";
    return std::move(out_);
  }

 private:
  void key(std::string_view k) {
    out_ += first_ ? "{\"" : ",\"";
    first_ = false;
    out_ += k;
    out_ += "\":";
  }
  void ids(const std::vector<EntityId>& v) {
    out_ += '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i > 0) out_ += ',';
      fmt::format_to(std::back_inserter(out_), "{}", v[i]);
    }
    out_ += ']';
  }

  std::string out_;
  bool first_ = true;
};

}  // namespace

std::string DecisionLog::to_json(const DecisionRecord& r) {
  Line j(256 + 24 * (r.targets != nullptr ? r.targets->size() : 0) + 12 * r.believed_fires.size());
  j.text("action", r.action);
  j.integer("agent", r.agent);
  j.ids("believed_fires", r.believed_fires);
  j.integer("cycle", r.cycle);
  j.integer("fires", r.fires);
  j.text("mode", r.mode);
  if (r.plan_cluster) j.integer("plan_cluster", *r.plan_cluster);
  if (r.plan_fallback) j.boolean("plan_fallback", *r.plan_fallback);
  j.real("plan_ms", r.plan_ms);
  if (r.plan_next != 0) j.integer("plan_next", r.plan_next);
  if (r.position != 0) j.integer("position", r.position);
  j.integer("radio_bytes", r.radio_bytes);
  if (!r.replan.empty()) j.text("replan", r.replan);
  j.text("role", r.role);
  if (r.route_next != 0) j.integer("route_next", r.route_next);
  if (r.shot > 0) j.integer("shot", r.shot);
  j.text("status", r.status);
  j.integer("target", r.target);
  j.id_lists("targets", r.targets != nullptr ? *r.targets : TeamTargets{});
  j.real("think_ms", r.think_ms);
  if (r.water >= 0) j.integer("water", r.water);
  j.text("why", r.why);
  return j.done();
}

void DecisionLog::write(DecisionRecord record) {
  bool wake = false;
  {
    const std::lock_guard lock(mutex_);
    queue_.push_back(std::move(record));
    ++lines_;
    if (queue_.size() >= kBatchRecords && !wake_) wake = wake_ = true;  // a full batch: wake the writer once
  }
  if (wake) cv_.notify_one();
}

void DecisionLog::flush() {
  const std::lock_guard io(io_mutex_);
  write_batch();
}

void DecisionLog::run_writer() {
  std::unique_lock lock(mutex_);
  while (!stop_) {
    cv_.wait_for(lock, flush_every_, [this] { return stop_ || wake_; });
    if (stop_) break;
    wake_ = false;
    lock.unlock();
    {
      const std::lock_guard io(io_mutex_);
      write_batch();
    }
    lock.lock();
  }
}

void DecisionLog::write_batch() {
  std::vector<DecisionRecord> batch;
  {
    const std::lock_guard lock(mutex_);
    batch.swap(queue_);
  }
  if (batch.empty()) return;
  text_.clear();
  for (const DecisionRecord& r : batch) {
    text_ += to_json(r);
    text_ += '\n';
  }
  out_ << text_;
  out_.flush();
}

std::size_t DecisionLog::lines() const {
  const std::lock_guard lock(mutex_);
  return lines_;
}

}  // namespace rcrs::agent
