#include "replay/page_writer.h"

#include <fmt/format.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "rcrs_protocol/urn.h"
#include "replay/page_assets.h"  // generated from page.js, page.css (kPageJs, kPageCss)

namespace rcrs::replay {
namespace {

// Appends a JSON list of integers.
template <typename Range, typename F>
void ints(std::string& out, const Range& r, F&& each) {
  out += '[';
  bool first = true;
  for (const auto& v : r) {
    if (!first) out += ',';
    first = false;
    each(out, v);
  }
  out += ']';
}

void num(std::string& out, long long v) { fmt::format_to(std::back_inserter(out), "{}", v); }

std::string jstr(const std::string& s) { return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

void building(std::string& o, const BuildingState& b) {
  fmt::format_to(std::back_inserter(o), "{},{},{}", b.id, b.fieryness, b.temperature);
}
void human(std::string& o, const HumanState& h) {
  fmt::format_to(std::back_inserter(o), "{},{},{},{},{},{},{}", h.id, h.urn, h.position, h.x, h.y, h.water, h.hp);
}
void blockade(std::string& o, const Blockade& b) {
  fmt::format_to(std::back_inserter(o), "[{},{},{}", b.id, b.position, b.repair_cost);
  for (std::int32_t v : b.apexes) fmt::format_to(std::back_inserter(o), ",{}", v);
  o += ']';
}

// A flat list: the items' fields one after the other.
template <typename T, typename F>
void flat(std::string& out, const std::vector<T>& items, F&& f) {
  out += '[';
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ',';
    f(out, items[i]);
  }
  out += ']';
}

void decision(std::string& o, const Decision& d, const std::vector<EntityId>* believed_if_changed) {
  o += "{\"a\":";
  num(o, d.agent);
  o += ",\"r\":" + jstr(d.role) + ",\"m\":" + jstr(d.mode) + ",\"act\":" + jstr(d.action);
  o += ",\"tg\":";
  num(o, d.target);
  if (!d.why.empty()) o += ",\"why\":" + jstr(d.why);
  // Own target: the first of the agent's own entry; the station's whole assignment otherwise.
  if (d.role == "station") {
    o += ",\"as\":[";
    bool first = true;
    for (const auto& [fb, list] : d.targets) {
      if (!first) o += ',';
      first = false;
      fmt::format_to(std::back_inserter(o), "{},{}", fb, list.empty() ? 0 : list.front());
    }
    o += ']';
  } else if (auto it = d.targets.find(d.agent); it != d.targets.end()) {
    o += ",\"own\":";
    num(o, it->second.empty() ? 0 : it->second.front());
  }
  if (d.water) fmt::format_to(std::back_inserter(o), ",\"w\":{}", *d.water);
  if (d.position) fmt::format_to(std::back_inserter(o), ",\"p\":{}", *d.position);
  if (believed_if_changed) {
    o += ",\"bf\":";
    ints(o, *believed_if_changed, [](std::string& s, EntityId v) { num(s, v); });
  }
  o += '}';
}

void escape_script_end(std::string& s) {
  // Inside <script>, the only sequence that ends the element early is "</"; JSON allows "<\/".
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  s.swap(out);
}

}  // namespace

std::string page_data_json(const Game& game, const std::string& title) {
  std::string o;
  o.reserve(1 << 20);
  const int steps = static_cast<int>(game.frames.size());
  o += "{\"meta\":{\"title\":" + jstr(title) + ",\"kind\":" + jstr(game.kind) + ",\"source\":" + jstr(game.source) +
       ",\"decisions\":" + jstr(game.decisions_source) + ",\"score_source\":" + jstr(game.score_source) +
       fmt::format(",\"steps\":{}", steps) + "},";
  // Areas: parallel lists.
  o += "\"areas\":{\"id\":";
  ints(o, game.areas, [](std::string& s, const Area& a) { num(s, a.id); });
  o += ",\"urn\":";
  ints(o, game.areas, [](std::string& s, const Area& a) { num(s, a.urn); });
  o += ",\"ground\":";
  ints(o, game.areas, [](std::string& s, const Area& a) { num(s, a.ground_area); });
  o += ",\"total\":";
  ints(o, game.areas, [](std::string& s, const Area& a) { num(s, a.total_area); });
  o += ",\"floors\":";
  ints(o, game.areas, [](std::string& s, const Area& a) { num(s, a.floors); });
  o += ",\"xy\":";
  ints(o, game.areas, [](std::string& s, const Area& a) { fmt::format_to(std::back_inserter(s), "{},{}", a.x, a.y); });
  o += ",\"poly\":";
  ints(o, game.areas, [](std::string& s, const Area& a) {
    ints(s, a.apexes, [](std::string& t, std::int32_t v) { num(t, v); });
  });
  o += "},";
  o += "\"f0\":{\"b\":";
  flat(o, game.initial_buildings, building);
  o += ",\"h\":";
  flat(o, game.initial_humans, human);
  o += ",\"k\":";
  flat(o, game.initial_blockades, blockade);
  o += "},";

  // Decisions grouped by cycle; believed fires only when they changed since the agent's previous line.
  std::map<int, std::vector<const Decision*>> by_cycle;
  for (const Decision& d : game.decisions) by_cycle[d.cycle].push_back(&d);
  std::map<EntityId, const std::vector<EntityId>*> last_believed;

  o += "\"frames\":[";
  for (int i = 0; i < steps; ++i) {
    const Frame& f = game.frames[static_cast<std::size_t>(i)];
    if (i) o += ',';
    fmt::format_to(std::back_inserter(o), "{{\"t\":{}", f.time);
    if (!f.buildings.empty()) {
      o += ",\"b\":";
      flat(o, f.buildings, building);
    }
    if (!f.humans.empty()) {
      o += ",\"h\":";
      flat(o, f.humans, human);
    }
    if (!f.blockades.empty()) {
      o += ",\"k\":";
      flat(o, f.blockades, blockade);
    }
    if (!f.blockades_gone.empty()) {
      o += ",\"kg\":";
      ints(o, f.blockades_gone, [](std::string& s, EntityId v) { num(s, v); });
    }
    if (!f.actions.empty()) {
      o += ",\"x\":[";
      bool first = true;
      for (const Action& a : f.actions) {
        if (a.kind == "rest") continue;
        if (!first) o += ',';
        first = false;
        fmt::format_to(std::back_inserter(o), "[{},{},{},{}]", a.agent, jstr(a.kind), a.target, a.water);
      }
      o += ']';
    }
    if (f.score) fmt::format_to(std::back_inserter(o), ",\"s\":{:.6f}", *f.score);
    if (auto it = by_cycle.find(f.time); it != by_cycle.end()) {
      o += ",\"d\":[";
      bool first = true;
      for (const Decision* d : it->second) {
        if (!first) o += ',';
        first = false;
        const std::vector<EntityId>* changed = nullptr;
        if (d->believed_fires) {
          auto& last = last_believed[d->agent];
          if (last == nullptr || *last != *d->believed_fires) changed = &*d->believed_fires;
          last = &*d->believed_fires;
        }
        decision(o, *d, changed);
      }
      o += ']';
    }
    o += '}';
  }
  o += "]}";
  escape_script_end(o);
  return o;
}

std::string render_page(const Game& game, const std::string& title) {
  std::string page;
  const std::string data = page_data_json(game, title);
  page.reserve(data.size() + kPageJs.size() + kPageCss.size() + 4096);
  page += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>";
  for (char c : title) {
    if (c == '<') page += "&lt;";
    else if (c == '&') page += "&amp;";
    else page += c;
  }
  page += "</title>\n<style>\n";
  page += kPageCss;
  page += "</style></head>\n<body>\n";
  page += kPageHtml;
  page += "\n<script type=\"application/json\" id=\"replay-data\">";
  page += data;
  page += "</script>\n<script>\n";
  page += kPageJs;
  page += "</script>\n</body></html>\n";
  return page;
}

void write_page(const Game& game, const std::string& title, const std::filesystem::path& out) {
  const std::string page = render_page(game, title);
  const std::filesystem::path tmp = out.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw ReplayError(out.string() + ": cannot write the replay page");
    f.write(page.data(), static_cast<std::streamsize>(page.size()));
    if (!f) throw ReplayError(out.string() + ": cannot write the replay page (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, out, ec);
  if (ec) throw ReplayError(out.string() + ": cannot move the replay page into place: " + ec.message());
}

}  // namespace rcrs::replay
