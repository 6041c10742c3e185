#include "agent/decision_log.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace rcrs::agent {

DecisionLog::DecisionLog(const std::string& path) : out_(path, std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot open the decision log for writing");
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
  return j.dump();
}

void DecisionLog::write(const DecisionRecord& record) {
  out_ << to_json(record) << '\n';
  out_.flush();
  ++lines_;
}

}  // namespace rcrs::agent
