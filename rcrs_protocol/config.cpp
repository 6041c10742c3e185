#include "rcrs_protocol/config.h"

#include <fstream>
#include <sstream>

#include "common/value_parse.h"

namespace rcrs {

namespace {

std::string quoted_key(std::string_view key) { return "config key '" + std::string(key) + "'"; }

/// Short enough for one log line.
std::string shown(std::string_view value) {
  return value.size() > 40 ? std::string(value.substr(0, 40)) + "..." : std::string(value);
}

}  // namespace

std::vector<ConfigLine> parse_config_text(std::string_view text, std::string_view source) {
  std::vector<ConfigLine> out;
  std::map<std::string, std::string, std::less<>> first_at;
  std::size_t at = 0;
  for (int lineno = 1; at <= text.size(); ++lineno) {
    const std::size_t nl = std::min(text.find('\n', at), text.size());
    std::string_view line = text.substr(at, nl - at);
    at = nl + 1;
    line = line.substr(0, line.find('#'));
    line = values::trim(line);
    if (line.empty() || line.front() == '!') continue;
    const std::string where = std::string(source) + ":" + std::to_string(lineno);
    const std::size_t sep = line.find_first_of(":=");
    if (sep == std::string_view::npos) {
      throw ConfigError({}, where + ": expected 'key: value', got '" + shown(line) + "'");
    }
    std::string_view key = values::trim(line.substr(0, sep));
    if (!key.empty() && key.back() == '+') key = values::trim(key.substr(0, key.size() - 1));  // "key +: v"
    if (key.empty()) throw ConfigError({}, where + ": empty key in '" + shown(line) + "'");
    if (const auto [it, fresh] = first_at.emplace(std::string(key), where); !fresh) {
      throw ConfigError(std::string(key), where + ": " + quoted_key(key) + " is given again (first at " +
                                              it->second + ")");
    }
    out.push_back({std::string(key), std::string(values::trim(line.substr(sep + 1))), where});
  }
  return out;
}

ConfigLine parse_config_override(std::string_view kv, std::string_view source) {
  const std::size_t eq = kv.find('=');
  const std::string_view key = values::trim(kv.substr(0, eq));
  if (eq == std::string_view::npos || key.empty()) {
    throw ConfigError(std::string(key), std::string(source) + ": '" + std::string(kv) + "' is not key=value");
  }
  return {std::string(key), std::string(values::trim(kv.substr(eq + 1))), std::string(source)};
}

std::string read_config_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError({}, path + ": cannot open config file");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void Config::set(std::string key, std::string value, std::string origin) {
  if (origin.empty()) {
    origins_.erase(key);
  } else {
    origins_.insert_or_assign(key, std::move(origin));
  }
  data_.insert_or_assign(std::move(key), std::move(value));
}

bool Config::erase(std::string_view key) {
  auto it = data_.find(key);
  if (it == data_.end()) return false;
  data_.erase(it);
  if (auto o = origins_.find(key); o != origins_.end()) origins_.erase(o);
  return true;
}

const std::string* Config::find(std::string_view key) const {
  auto it = data_.find(key);
  return it == data_.end() ? nullptr : &it->second;
}

std::string Config::origin(std::string_view key) const {
  if (auto it = origins_.find(key); it != origins_.end()) return it->second;
  return contains(key) ? source_ : std::string();
}

void Config::load_text(std::string_view text, std::string_view source) {
  for (ConfigLine& l : parse_config_text(text, source)) set(std::move(l.key), std::move(l.value), l.origin);
}

void Config::load_file(const std::string& path) { load_text(read_config_file(path), path); }

void Config::apply_override(std::string_view kv, std::string_view source) {
  ConfigLine l = parse_config_override(kv, source);
  set(std::move(l.key), std::move(l.value), std::move(l.origin));
}

void Config::bad_value(std::string_view key, std::string_view why) const {
  const std::string from = origin(key);
  const std::string* v = find(key);
  throw ConfigError(std::string(key), (from.empty() ? "" : from + ": ") + quoted_key(key) + ": value '" +
                                          shown(v ? *v : std::string()) + "' " + std::string(why));
}

void Config::missing(std::string_view key) { throw ConfigError(std::string(key), quoted_key(key) + " is missing"); }

template <class T, class Parse>
T Config::get_parsed(std::string_view key, T def, Parse parse) const {
  const std::string* v = find(key);
  if (!v) return def;
  auto p = parse(*v);
  if (!p) bad_value(key, p.error);
  return static_cast<T>(*p.value);
}

std::string Config::get_string(std::string_view key, std::string_view def) const {
  const std::string* v = find(key);
  return v ? *v : std::string(def);
}

const std::string& Config::require_string(std::string_view key) const {
  const std::string* v = find(key);
  if (!v) missing(key);
  return *v;
}

int Config::get_int(std::string_view key, int def, int lo, int hi) const {
  return get_parsed(key, def, [&](std::string_view t) { return values::parse_int(t, lo, hi); });
}

int Config::require_int(std::string_view key) const {
  if (!contains(key)) missing(key);
  return get_int(key, 0);
}

std::int64_t Config::get_int64(std::string_view key, std::int64_t def) const {
  return get_parsed(key, def, [](std::string_view t) { return values::parse_int(t); });
}

double Config::get_double(std::string_view key, double def, double lo, double hi) const {
  return get_parsed(key, def, [&](std::string_view t) { return values::parse_double(t, lo, hi); });
}

double Config::require_double(std::string_view key) const {
  if (!contains(key)) missing(key);
  return get_double(key, 0);
}

bool Config::get_bool(std::string_view key, bool def) const {
  return get_parsed(key, def, [](std::string_view t) { return values::parse_bool(t); });
}

bool Config::require_bool(std::string_view key) const {
  if (!contains(key)) missing(key);
  return get_bool(key, false);
}

}  // namespace rcrs
