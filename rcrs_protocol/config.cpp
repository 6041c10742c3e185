#include "rcrs_protocol/config.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace rcrs {

namespace {

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

[[noreturn]] void bad_value(std::string_view key, const std::string& value, std::string_view kind) {
  throw ConfigError(std::string(key), "config key '" + std::string(key) + "': value '" + value + "' is not " +
                                          std::string(kind));
}

[[noreturn]] void missing(std::string_view key) {
  throw ConfigError(std::string(key), "config key '" + std::string(key) + "' is missing");
}

}  // namespace

bool Config::erase(std::string_view key) {
  auto it = data_.find(key);
  if (it == data_.end()) return false;
  data_.erase(it);
  return true;
}

const std::string* Config::find(std::string_view key) const {
  auto it = data_.find(key);
  return it == data_.end() ? nullptr : &it->second;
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

std::optional<int> Config::parse_int(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  long long v = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) return std::nullopt;
  return static_cast<int>(v);
}

std::optional<double> Config::parse_double(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<bool> Config::parse_bool(std::string_view text) {
  text = trim(text);
  std::string s(text);
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (s == "true" || s == "t" || s == "yes" || s == "y" || s == "1") return true;
  if (s == "false" || s == "f" || s == "no" || s == "n" || s == "0") return false;
  return std::nullopt;
}

int Config::get_int(std::string_view key, int def) const {
  const std::string* v = find(key);
  if (!v) return def;
  auto p = parse_int(*v);
  if (!p) bad_value(key, *v, "an int");
  return *p;
}

int Config::require_int(std::string_view key) const {
  if (!contains(key)) missing(key);
  return get_int(key, 0);
}

std::optional<int> Config::try_int(std::string_view key) const {
  const std::string* v = find(key);
  return v ? parse_int(*v) : std::nullopt;
}

double Config::get_double(std::string_view key, double def) const {
  const std::string* v = find(key);
  if (!v) return def;
  auto p = parse_double(*v);
  if (!p) bad_value(key, *v, "a number");
  return *p;
}

double Config::require_double(std::string_view key) const {
  if (!contains(key)) missing(key);
  return get_double(key, 0);
}

std::optional<double> Config::try_double(std::string_view key) const {
  const std::string* v = find(key);
  return v ? parse_double(*v) : std::nullopt;
}

bool Config::get_bool(std::string_view key, bool def) const {
  const std::string* v = find(key);
  if (!v) return def;
  auto p = parse_bool(*v);
  if (!p) bad_value(key, *v, "a boolean (true/t/yes/y/1 or false/f/no/n/0)");
  return *p;
}

bool Config::require_bool(std::string_view key) const {
  if (!contains(key)) missing(key);
  return get_bool(key, false);
}

std::optional<bool> Config::try_bool(std::string_view key) const {
  const std::string* v = find(key);
  return v ? parse_bool(*v) : std::nullopt;
}

}  // namespace rcrs
