#include "agent/decision_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "agent/world_model.h"

namespace rcrs::agent {

DecisionLog::DecisionLog(const std::string& path) : out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot open the decision log for writing");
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
  void key(std::string_view k) {
    out_ += first_ ? "{\"" : ",\"";
    first_ = false;
    out_ += k;
    out_ += "\":";
  }
  void number(long long v) { fmt::format_to(std::back_inserter(out_), "{}", v); }
  void real(double v) { out_ += nlohmann::json(v).dump(); }
  void text(const std::string& v) { out_ += nlohmann::json(v).dump(); }
  void boolean(bool v) { out_ += v ? "true" : "false"; }
  void ids(const std::vector<EntityId>& v) {
    out_ += '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i > 0) out_ += ',';
      number(v[i]);
    }
    out_ += ']';
  }
  std::string& raw() { return out_; }
  std::string done() {
    out_ += first_ ? "{}" : "}";
    return std::move(out_);
  }

 private:
  std::string out_;
  bool first_ = true;
};

}  // namespace

std::string DecisionLog::to_json(const DecisionRecord& r) {
  Line j;
  j.raw().reserve(256 + 24 * r.targets.size() + 12 * r.believed_fires.size());
  j.key("action");
  j.text(r.action);
  j.key("agent");
  j.number(r.agent);
  j.key("believed_fires");
  j.ids(r.believed_fires);
  j.key("cycle");
  j.number(r.cycle);
  j.key("fires");
  j.number(r.fires);
  j.key("mode");
  j.text(r.mode);
  if (r.plan_cluster) {
    j.key("plan_cluster");
    j.number(*r.plan_cluster);
  }
  if (r.plan_fallback) {
    j.key("plan_fallback");
    j.boolean(*r.plan_fallback);
  }
  j.key("plan_ms");
  j.real(r.plan_ms);
  if (r.plan_next != 0) {
    j.key("plan_next");
    j.number(r.plan_next);
  }
  if (r.position != 0) {
    j.key("position");
    j.number(r.position);
  }
  j.key("radio_bytes");
  j.number(r.radio_bytes);
  if (!r.replan.empty()) {
    j.key("replan");
    j.text(r.replan);
  }
  j.key("role");
  j.text(r.role);
  if (r.route_next != 0) {
    j.key("route_next");
    j.number(r.route_next);
  }
  j.key("status");
  j.text(r.status);
  j.key("target");
  j.number(r.target);
  j.key("targets");
  std::vector<std::pair<std::string, const std::vector<EntityId>*>> targets;
  targets.reserve(r.targets.size());
  for (const auto& [fb, list] : r.targets) targets.emplace_back(std::to_string(fb), &list);
  std::sort(targets.begin(), targets.end());
  j.raw() += '{';
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (i > 0) j.raw() += ',';
    j.raw() += '"';
    j.raw() += targets[i].first;
    j.raw() += "\":";
    j.ids(*targets[i].second);
  }
  j.raw() += '}';
  j.key("think_ms");
  j.real(r.think_ms);
  if (r.water >= 0) {
    j.key("water");
    j.number(r.water);
  }
  j.key("why");
  j.text(r.why);
  return j.done();
}

void DecisionLog::write(const DecisionRecord& record) {
  std::string line = to_json(record);  // outside the lock
  line += '\n';
  const std::lock_guard lock(mutex_);
  out_ << line;
  out_.flush();
  ++lines_;
}

std::size_t DecisionLog::lines() const {
  const std::lock_guard lock(mutex_);
  return lines_;
}

}  // namespace rcrs::agent
