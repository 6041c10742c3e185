#include "replay/decisions_reader.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <unordered_set>

namespace rcrs::replay {
namespace {

using nlohmann::json;

std::vector<EntityId> id_list(const json& j, const char* key) {
  if (!j.is_array()) throw std::invalid_argument(fmt::format("'{}' is not a list of ids", key));
  std::vector<EntityId> out;
  out.reserve(j.size());
  for (const json& v : j) {
    if (!v.is_number_integer()) throw std::invalid_argument(fmt::format("'{}' holds a non-integer", key));
    out.push_back(v.get<EntityId>());
  }
  return out;
}

Decision parse_line(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("not a JSON object");
  for (const char* key : {"cycle", "agent"})
    if (!j.contains(key) || !j[key].is_number_integer())
      throw std::invalid_argument(fmt::format("'{}' missing or not an integer", key));
  Decision d;
  d.cycle = j["cycle"].get<int>();
  d.agent = j["agent"].get<EntityId>();
  auto str = [&](const char* key, std::string& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_string()) throw std::invalid_argument(fmt::format("'{}' is not a string", key));
    out = j[key].get<std::string>();
  };
  str("role", d.role);
  str("mode", d.mode);
  str("action", d.action);
  str("why", d.why);
  if (j.contains("target")) {
    if (!j["target"].is_number_integer()) throw std::invalid_argument("'target' is not an integer");
    d.target = j["target"].get<EntityId>();
  }
  if (j.contains("targets")) {
    const json& t = j["targets"];
    if (!t.is_object()) throw std::invalid_argument("'targets' is not an object");
    for (const auto& [k, v] : t.items()) {
      EntityId fb = 0;
      try {
        std::size_t used = 0;
        fb = std::stoi(k, &used);
        if (used != k.size()) throw std::invalid_argument(k);
      } catch (const std::exception&) {
        throw std::invalid_argument(fmt::format("'targets' key '{}' is not an agent id", k));
      }
      d.targets[fb] = id_list(v, "targets");
    }
  }
  if (j.contains("believed_fires")) d.believed_fires = id_list(j["believed_fires"], "believed_fires");
  if (j.contains("water")) {
    if (!j["water"].is_number_integer()) throw std::invalid_argument("'water' is not an integer");
    d.water = j["water"].get<int>();
  }
  if (j.contains("position")) {
    if (!j["position"].is_number_integer()) throw std::invalid_argument("'position' is not an integer");
    d.position = j["position"].get<EntityId>();
  }
  return d;
}

}  // namespace

void read_decisions(const std::filesystem::path& file, Game& game) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ReplayError(file.string() + ": cannot read the decision log");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      game.decisions.push_back(parse_line(json::parse(line)));
    } catch (const json::exception& e) {
      throw ReplayError(fmt::format("{}: line {}: not JSON ({})", file.string(), n, e.what()));
    } catch (const std::invalid_argument& e) {
      throw ReplayError(fmt::format("{}: line {}: {}", file.string(), n, e.what()));
    }
  }
  if (!game.decisions_source.empty()) game.decisions_source += ", ";
  game.decisions_source += file.string();
}

void check_decisions_match(const Game& game) {
  std::unordered_set<EntityId> known;
  for (const HumanState& h : game.initial_humans) known.insert(h.id);
  for (const Frame& f : game.frames)
    for (const HumanState& h : f.humans) known.insert(h.id);
  for (const Area& a : game.areas) known.insert(a.id);
  const int steps = static_cast<int>(game.frames.size());
  for (const Decision& d : game.decisions) {
    if (!known.count(d.agent))
      throw ReplayError(fmt::format("{}: agent {} (cycle {}) is not in the game {}: the decisions are of another game",
                                    game.decisions_source, d.agent, d.cycle, game.source));
    if (d.cycle < 0 || d.cycle > steps)
      throw ReplayError(fmt::format("{}: agent {} decided at cycle {}, but the game {} has steps 1..{}",
                                    game.decisions_source, d.agent, d.cycle, game.source, steps));
  }
}

}  // namespace rcrs::replay
