#include "agent/decision_log.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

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

std::string DecisionLog::to_json(const DecisionRecord& r) {
  nlohmann::json j;
  j["cycle"] = r.cycle;
  j["agent"] = r.agent;
  j["role"] = r.role;
  j["mode"] = r.mode;
  j["status"] = r.status;
  j["plan_ms"] = r.plan_ms;
  j["think_ms"] = r.think_ms;
  j["fires"] = r.fires;
  nlohmann::json t = nlohmann::json::object();
  for (const auto& [fb, list] : r.targets) t[std::to_string(fb)] = list;
  j["targets"] = t;
  j["action"] = r.action;
  j["target"] = r.target;
  j["why"] = r.why;
  j["radio_bytes"] = r.radio_bytes;
  j["believed_fires"] = r.believed_fires;
  if (r.water >= 0) j["water"] = r.water;
  if (r.position != 0) j["position"] = r.position;
  if (r.plan_cluster) j["plan_cluster"] = *r.plan_cluster;
  if (r.plan_fallback) j["plan_fallback"] = *r.plan_fallback;
  if (r.plan_next != 0) j["plan_next"] = r.plan_next;
  if (r.route_next != 0) j["route_next"] = r.route_next;
  if (!r.replan.empty()) j["replan"] = r.replan;
  return j.dump();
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
