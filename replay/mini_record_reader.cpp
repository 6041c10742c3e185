#include "replay/mini_record_reader.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "rcrs_protocol/urn.h"
#include "replay/map_areas.h"

namespace rcrs::replay {
namespace {

using nlohmann::json;

const json& field(const json& j, const char* key) {
  if (!j.contains(key)) throw std::invalid_argument(fmt::format("'{}' missing", key));
  return j[key];
}

int as_int(const json& v, const char* what) {
  if (!v.is_number_integer()) throw std::invalid_argument(fmt::format("{}: not an integer", what));
  return v.get<int>();
}

// A list of fixed-size integer rows.
template <typename F>
void rows(const json& j, const char* key, std::size_t width, F&& each) {
  const json& list = field(j, key);
  if (!list.is_array()) throw std::invalid_argument(fmt::format("'{}' is not a list", key));
  for (const json& r : list) {
    if (!r.is_array() || r.size() != width)
      throw std::invalid_argument(fmt::format("'{}' entry is not a list of {} values", key, width));
    each(r);
  }
}

BuildingState building_row(const json& r) {
  return {as_int(r[0], "building id"), as_int(r[1], "fieryness"), as_int(r[2], "temperature")};
}

HumanState human_row(const json& r) {
  return {as_int(r[0], "human id"), as_int(r[1], "urn"), as_int(r[2], "position"), as_int(r[3], "x"),
          as_int(r[4], "y"), as_int(r[5], "water"), as_int(r[6], "hp")};
}

}  // namespace

Game read_mini_record(const std::filesystem::path& file, const std::filesystem::path& map) {
  const std::string fname = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ReplayError(fname + ": cannot read the mini kernel record");
  Game game;
  game.source = fname;
  game.kind = "mini kernel record";
  game.score_source = "mini kernel (building damage)";
  std::string line;
  int n = 0;
  bool ended = false;
  int declared_steps = -1;
  std::filesystem::path map_path = map;
  try {
    while (std::getline(in, line)) {
      ++n;
      if (line.empty()) continue;
      if (ended) throw std::invalid_argument("a line after the end line");
      const json j = json::parse(line);
      if (!j.is_object()) throw std::invalid_argument("not a JSON object");
      if (n == 1) {
        if (!j.contains("format") || j["format"] != "rcrs-mini-kernel-record")
          throw std::invalid_argument("not a mini kernel record (no \"format\":\"rcrs-mini-kernel-record\")");
        if (as_int(field(j, "version"), "version") != 1) throw std::invalid_argument("unknown version");
        declared_steps = as_int(field(j, "steps"), "steps");
        if (map_path.empty()) {
          if (!field(j, "map").is_string()) throw std::invalid_argument("'map' is not a string");
          map_path = j["map"].get<std::string>();
        }
        try {
          game.areas = load_map_areas(map_path);
        } catch (const ReplayError& e) {
          throw ReplayError(fmt::format("{}: the record's map: {}", fname, e.what()));
        }
        std::unordered_map<EntityId, Area*> by_id;
        for (Area& a : game.areas) by_id[a.id] = &a;
        rows(j, "types", 2, [&](const json& r) {
          const EntityId id = as_int(r[0], "area id");
          auto it = by_id.find(id);
          if (it == by_id.end())
            throw std::invalid_argument(fmt::format("area {} is not in the map {}", id, map_path.string()));
          it->second->urn = as_int(r[1], "urn");
        });
        rows(j, "buildings", 3, [&](const json& r) {
          BuildingState b = building_row(r);
          auto it = by_id.find(b.id);
          if (it == by_id.end() || !urn::is_building_type(it->second->urn))
            throw std::invalid_argument(fmt::format("building {} is not a building of the map {}", b.id, map_path.string()));
          game.initial_buildings.push_back(b);
        });
        rows(j, "humans", 7, [&](const json& r) { game.initial_humans.push_back(human_row(r)); });
        continue;
      }
      if (j.contains("end")) {
        if (as_int(field(j, "steps"), "steps") != static_cast<int>(game.frames.size()))
          throw std::invalid_argument("the end line's step count disagrees with the steps recorded");
        ended = true;
        continue;
      }
      Frame f;
      f.time = as_int(field(j, "t"), "t");
      if (f.time != static_cast<int>(game.frames.size()) + 1)
        throw std::invalid_argument(fmt::format("step {} after step {}", f.time, game.frames.size()));
      if (!field(j, "score").is_number()) throw std::invalid_argument("'score' is not a number");
      f.score = j["score"].get<double>();
      rows(j, "buildings", 3, [&](const json& r) { f.buildings.push_back(building_row(r)); });
      rows(j, "humans", 7, [&](const json& r) { f.humans.push_back(human_row(r)); });
      const json& acts = field(j, "actions");
      if (!acts.is_array()) throw std::invalid_argument("'actions' is not a list");
      for (const json& a : acts) {
        if (!a.is_array() || a.size() != 4 || !a[1].is_string())
          throw std::invalid_argument("'actions' entry is not [agent, kind, target, water]");
        f.actions.push_back({as_int(a[0], "agent"), a[1].get<std::string>(), as_int(a[2], "target"), as_int(a[3], "water")});
      }
      game.frames.push_back(std::move(f));
    }
  } catch (const json::exception& e) {
    throw ReplayError(fmt::format("{}: line {}: not JSON ({})", fname, n, e.what()));
  } catch (const std::invalid_argument& e) {
    throw ReplayError(fmt::format("{}: line {}: {}", fname, n, e.what()));
  }
  if (n == 0) throw ReplayError(fname + ": empty record");
  if (!ended)
    throw ReplayError(fmt::format("{}: no end line after line {} ({} of {} steps): the run did not finish or the "
                                  "record is truncated",
                                  fname, n, game.frames.size(), declared_steps));
  return game;
}

}  // namespace rcrs::replay
