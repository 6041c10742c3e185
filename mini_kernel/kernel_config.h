#pragma once
/// @file The mini kernel's configuration: RCRS `.cfg` text (`key: value`, `#` comments) and the filtered
/// agent config of rcrs-protocol.md §9. Parsed by the project's one parser (rcrs_protocol/config.h).

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "rcrs_protocol/config.h"

namespace rcrs::kernel {

/// Counts of controllable entities per type, written into `scenario.agents.*` (§9).
struct AgentCounts {
  int fb = 0;  ///< Fire brigades.
  int fs = 0;  ///< Fire stations.
  int at = 0;  ///< Ambulance teams.
  int ac = 0;  ///< Ambulance centres.
  int pf = 0;  ///< Police forces.
  int po = 0;  ///< Police offices.
};

/// The mini kernel's configuration, a typed view over the one parser (rcrs::Config) holding the RCRS test
/// defaults; typed getters throw rcrs::ConfigError naming the key, the value and its file:line.
class KernelConfig {
 public:
  /// A config holding the defaults of the RCRS test map (§9 table, comms as the capture: voice + 3 radio).
  KernelConfig();

  /// Parses `.cfg` text by the rules of rcrs_protocol/config.h (`key: value` or `key = value`, `#` comments,
  /// `!include` skipped, `key +: value` a plain assignment); it overrides earlier texts. Throws ConfigError
  /// naming `origin` and the line on a line without a separator or a key given twice.
  void parse(std::string_view text, std::string_view origin = "<text>");
  /// Reads and parses a file; throws ConfigError naming the file when it cannot be read.
  void load_file(const std::filesystem::path& file);

  /// Sets one key (origin: a command-line flag, a test).
  void set(const std::string& key, std::string value, std::string origin = {}) {
    config_.set(key, std::move(value), std::move(origin));
  }
  /// True when the key is present.
  bool has(const std::string& key) const { return config_.contains(key); }
  /// The raw value, or `fallback` when absent.
  std::string get(const std::string& key, const std::string& fallback = "") const {
    return config_.get_string(key, fallback);
  }
  /// An integer value; `fallback` when absent; throws ConfigError naming the key when not an integer.
  std::int64_t get_int(const std::string& key, std::int64_t fallback) const {
    return config_.get_int64(key, fallback);
  }
  /// A double value; `fallback` when absent; throws naming the key when not a number.
  double get_double(const std::string& key, double fallback) const { return config_.get_double(key, fallback); }
  /// A boolean (common/value_parse.h spellings); `fallback` when absent; throws naming the key otherwise.
  bool get_bool(const std::string& key, bool fallback) const { return config_.get_bool(key, fallback); }

  /// Every key and value.
  const Config::Map& values() const { return config_.data(); }

  /// The filtered config sent in KAConnectOK (§9): the allow-listed keys only, `scenario.agents.*` set to the
  /// actual counts and `kernel.perception` / `kernel.communication-model` set to the Java class names.
  std::map<std::string, std::string> agent_config(const AgentCounts& counts) const;

 private:
  Config config_;
};

}  // namespace rcrs::kernel
