#pragma once
/// @file The agent config of KAConnectOK `AgentConfig` (rcrs-protocol.md §9): string keys to string values,
/// with typed getters.
///
/// Getter families, for int, double, bool and string:
///  * `get_int(key, def)`: `def` when the key is absent; throws ConfigError naming the key when the value is
///    present but malformed (misuse / bad configuration is a start-up error).
///  * `require_int(key)`: throws ConfigError when absent or malformed.
///  * `try_int(key)`: nullopt when absent or malformed; never throws.
/// Booleans are true/t/yes/y/1 and false/f/no/n/0, case-insensitive (§9); values are trimmed before parsing.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace rcrs {

/// A bad or missing config value; the message names the key and the value.
class ConfigError : public std::runtime_error {
 public:
  /// An error about `key`.
  ConfigError(std::string key, const std::string& what) : std::runtime_error(what), key_(std::move(key)) {}
  /// The offending key.
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// A typed view over the kernel's string → string config.
class Config {
 public:
  /// The underlying map type.
  using Map = std::map<std::string, std::string, std::less<>>;

  Config() = default;
  /// A config over these entries.
  explicit Config(Map data) : data_(std::move(data)) {}

  /// Every entry, sorted by key.
  const Map& data() const { return data_; }
  /// Number of keys.
  std::size_t size() const { return data_.size(); }
  /// True when the key is present.
  bool contains(std::string_view key) const { return data_.find(key) != data_.end(); }
  /// Sets (or replaces) one entry.
  void set(std::string key, std::string value) { data_.insert_or_assign(std::move(key), std::move(value)); }
  /// Removes one entry; true when it was present.
  bool erase(std::string_view key);
  /// The raw value, or nullptr when absent.
  const std::string* find(std::string_view key) const;

  /// The raw value, or `def` when absent.
  std::string get_string(std::string_view key, std::string_view def = {}) const;
  /// The raw value; throws ConfigError when absent.
  const std::string& require_string(std::string_view key) const;

  /// An int value, or `def` when absent; throws ConfigError when malformed or out of int range.
  int get_int(std::string_view key, int def) const;
  /// An int value; throws ConfigError when absent or malformed.
  int require_int(std::string_view key) const;
  /// An int value, or nullopt when absent or malformed.
  std::optional<int> try_int(std::string_view key) const;

  /// A double value, or `def` when absent; throws ConfigError when malformed.
  double get_double(std::string_view key, double def) const;
  /// A double value; throws ConfigError when absent or malformed.
  double require_double(std::string_view key) const;
  /// A double value, or nullopt when absent or malformed.
  std::optional<double> try_double(std::string_view key) const;

  /// A boolean (true/t/yes/y/1, false/f/no/n/0), or `def` when absent; throws ConfigError when malformed.
  bool get_bool(std::string_view key, bool def) const;
  /// A boolean; throws ConfigError when absent or malformed.
  bool require_bool(std::string_view key) const;
  /// A boolean, or nullopt when absent or malformed.
  std::optional<bool> try_bool(std::string_view key) const;

  bool operator==(const Config&) const = default;

  /// Parses an int as the getters do (trimmed, whole string, int range); nullopt when malformed.
  static std::optional<int> parse_int(std::string_view text);
  /// Parses a double as the getters do; nullopt when malformed.
  static std::optional<double> parse_double(std::string_view text);
  /// Parses a boolean as the getters do (§9 spellings, case-insensitive); nullopt when malformed.
  static std::optional<bool> parse_bool(std::string_view text);

 private:
  Map data_;
};

}  // namespace rcrs
