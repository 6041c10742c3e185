#pragma once
/// @file The project's one configuration parser: `key: value` text (the RCRS `.cfg` style of config files)
/// and `key=value` overrides (`--set`), into a string → string map that remembers where each value came
/// from; typed getters over it. The agent config of KAConnectOK (rcrs-protocol.md §9) is one too.
///
/// Text rules (the same for every file: agent, mini kernel): one `key: value` (or `key = value`) per line;
/// `#` starts a comment; blank lines and `!` directives (`!include`) are skipped; `key +: value` is a plain
/// assignment; keys and values are trimmed. A key twice in one text is an error naming both lines; a later
/// text or an override replaces an earlier value.
///
/// Values are parsed by rcrs::values (common/value_parse.h): booleans true/false, yes/no, on/off, 1/0, t/f,
/// y/n in any case; integers and doubles whole, trimmed and in range. Getters, for int, double and bool:
///  * `get_int(key, def)`: `def` when the key is absent; throws ConfigError when the value is present but
///    malformed or out of range. The message names the key, the value and where it came from, e.g.
///    `agent.cfg:3: config key 'kernel.port': value '12ab' is not an integer`.
///  * `require_int(key)`: throws ConfigError when absent, malformed or out of range.

#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rcrs {

/// A bad or missing config value, or bad config text; the message names the key (when there is one), the
/// value and where it came from.
class ConfigError : public std::runtime_error {
 public:
  /// An error about `key` (empty when the text has no key, e.g. a line without a separator).
  ConfigError(std::string key, const std::string& what) : std::runtime_error(what), key_(std::move(key)) {}
  /// The offending key.
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// One entry of configuration text or of an override.
struct ConfigLine {
  std::string key;     ///< Trimmed key.
  std::string value;   ///< Trimmed value.
  std::string origin;  ///< Where it came from: "file:line" or the override's source ("--set").
};

/// Parses `key: value` text (rules in the file comment); `source` names it in `origin` and in errors.
/// Throws ConfigError naming `source:line` for a line without a separator, an empty key or a repeated key.
std::vector<ConfigLine> parse_config_text(std::string_view text, std::string_view source);
/// Parses one `key=value` override; throws ConfigError naming `source` when there is no '=' or no key.
ConfigLine parse_config_override(std::string_view key_equals_value, std::string_view source = "--set");
/// The whole text of a config file; throws ConfigError naming the file when it cannot be read.
std::string read_config_file(const std::string& path);

/// A typed view over string → string configuration, with each value's origin.
class Config {
 public:
  /// The underlying map type.
  using Map = std::map<std::string, std::string, std::less<>>;

  Config() = default;
  /// A config over these entries; `source` (e.g. "KAConnectOK") is where every entry came from.
  explicit Config(Map data, std::string source = {}) : data_(std::move(data)), source_(std::move(source)) {}

  /// Every entry, sorted by key.
  const Map& data() const { return data_; }
  /// Number of keys.
  std::size_t size() const { return data_.size(); }
  /// True when the key is present.
  bool contains(std::string_view key) const { return data_.find(key) != data_.end(); }
  /// Sets (or replaces) one entry; `origin` says where it came from (empty: this config's source).
  void set(std::string key, std::string value, std::string origin = {});
  /// Removes one entry; true when it was present.
  bool erase(std::string_view key);
  /// The raw value, or nullptr when absent.
  const std::string* find(std::string_view key) const;
  /// Where the key's value came from ("file:line", "--set", "KAConnectOK"); empty when not known.
  std::string origin(std::string_view key) const;

  /// Reads `key: value` text over this config (later texts override earlier ones); throws ConfigError.
  void load_text(std::string_view text, std::string_view source);
  /// Reads a config file; throws ConfigError naming the file (and line) on any problem.
  void load_file(const std::string& path);
  /// Applies a `key=value` override; throws ConfigError when it is not one.
  void apply_override(std::string_view key_equals_value, std::string_view source = "--set");

  /// The raw value, or `def` when absent.
  std::string get_string(std::string_view key, std::string_view def = {}) const;
  /// The raw value; throws ConfigError when absent.
  const std::string& require_string(std::string_view key) const;

  /// An int value, or `def` when absent; throws ConfigError when malformed or outside [lo, hi].
  int get_int(std::string_view key, int def, int lo = std::numeric_limits<int>::min(),
              int hi = std::numeric_limits<int>::max()) const;
  /// An int value; throws ConfigError when absent, malformed or out of int range.
  int require_int(std::string_view key) const;
  /// A 64-bit integer value, or `def` when absent; throws ConfigError when malformed.
  std::int64_t get_int64(std::string_view key, std::int64_t def) const;

  /// A double value, or `def` when absent; throws ConfigError when malformed or outside [lo, hi].
  double get_double(std::string_view key, double def, double lo = -std::numeric_limits<double>::max(),
                    double hi = std::numeric_limits<double>::max()) const;
  /// A double value; throws ConfigError when absent or malformed.
  double require_double(std::string_view key) const;

  /// A boolean (rcrs::values spellings), or `def` when absent; throws ConfigError when malformed.
  bool get_bool(std::string_view key, bool def) const;
  /// A boolean; throws ConfigError when absent or malformed.
  bool require_bool(std::string_view key) const;

  /// The error for a present value that cannot be used: `<origin>: config key 'K': value 'V' <why>`.
  [[noreturn]] void bad_value(std::string_view key, std::string_view why) const;
  /// The error for an absent key: `config key 'K' is missing`.
  [[noreturn]] static void missing(std::string_view key);

  /// Equal entries (origins are not compared).
  bool operator==(const Config& other) const { return data_ == other.data_; }

 private:
  /// The value of a present key parsed by `parse` (a values::parse_*), or `def` when absent.
  template <class T, class Parse>
  T get_parsed(std::string_view key, T def, Parse parse) const;

  Map data_;
  Map origins_;         // per-key origin, when set with one
  std::string source_;  // the origin of entries without their own
};

}  // namespace rcrs
