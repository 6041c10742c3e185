#pragma once
/// @file The mini kernel's configuration: RCRS `.cfg` text (`key: value`, `#` comments) and the filtered
/// agent config of rcrs-protocol.md §9.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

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

/// A string → string configuration with the RCRS test defaults; typed getters throw naming the key.
class KernelConfig {
 public:
  /// A config holding the defaults of the RCRS test map (§9 table, comms as the capture: voice + 3 radio).
  KernelConfig();

  /// Parses `.cfg` text: `key: value` (or `key = value`) lines, `#` starts a comment, `!include` lines are
  /// ignored, values are trimmed; later lines override earlier ones. Throws std::runtime_error naming
  /// `origin` and the line number on a line without a separator.
  void parse(std::string_view text, std::string_view origin = "<text>");
  /// Reads and parses a file; throws std::runtime_error naming the file when it cannot be read.
  void load_file(const std::filesystem::path& file);

  /// Sets one key.
  void set(const std::string& key, std::string value) { values_[key] = std::move(value); }
  /// True when the key is present.
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// The raw value, or `fallback` when absent.
  std::string get(const std::string& key, const std::string& fallback = "") const;
  /// An int value; `fallback` when absent; throws std::runtime_error naming the key when not an integer.
  std::int64_t get_int(const std::string& key, std::int64_t fallback) const;
  /// A double value; `fallback` when absent; throws naming the key when not a number.
  double get_double(const std::string& key, double fallback) const;
  /// A boolean (true/t/yes/y/1, false/f/no/n/0); `fallback` when absent; throws naming the key otherwise.
  bool get_bool(const std::string& key, bool fallback) const;

  /// Every key and value.
  const std::map<std::string, std::string>& values() const { return values_; }

  /// The filtered config sent in KAConnectOK (§9): the allow-listed keys only, `scenario.agents.*` set to the
  /// actual counts and `kernel.perception` / `kernel.communication-model` set to the Java class names.
  std::map<std::string, std::string> agent_config(const AgentCounts& counts) const;

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace rcrs::kernel
