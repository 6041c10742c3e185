#pragma once
/// @file Named, typed planner parameters with defaults and ranges (OMPL's ParamSet, simplified).
///
/// Contract: a planner declares its parameters in its constructor; callers set them by name, typed or from a
/// string (config files, command line). Unknown names, unparsable strings and out-of-range values throw
/// std::invalid_argument with a message naming the parameter. Values are read by the planner at the start of
/// every plan() call, so a change takes effect at the next plan.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rcrs::planner {

/// The RCRS fire rule `fire.extinguish.max-sum`: the water one brigade delivers per step (kernel default).
inline constexpr int kRcrsWaterPerAgentStep = 3000;

/// The type of a parameter.
enum class ParameterType : std::uint8_t { kDouble, kInt, kBool };

/// Description of one parameter.
struct ParameterInfo {
  std::string name;          ///< Name, as set from config files.
  ParameterType type{};      ///< Type.
  double value = 0;          ///< Current value (bools as 0/1).
  double default_value = 0;  ///< Default value.
  double min = 0;            ///< Smallest allowed value (inclusive).
  double max = 0;            ///< Largest allowed value (inclusive).
  std::string description;   ///< One line, with the source of the default.
};

/// A set of named parameters.
class ParameterSet {
 public:
  /// Declares a double parameter (throws std::logic_error when the name exists or default is out of range).
  void declare_double(std::string name, double def, double min, double max, std::string description);
  /// Declares an integer parameter.
  void declare_int(std::string name, std::int64_t def, std::int64_t min, std::int64_t max,
                   std::string description);
  /// Declares a boolean switch.
  void declare_bool(std::string name, bool def, std::string description);

  /// Sets a parameter from a string ("0.9", "3", a boolean spelling of common/value_parse.h); throws naming it.
  void set(std::string_view name, std::string_view value);
  /// Sets a double (or int, when integral) parameter; throws naming it when unknown / out of range.
  void set_double(std::string_view name, double value);
  /// Sets an integer parameter.
  void set_int(std::string_view name, std::int64_t value);
  /// Sets a boolean parameter.
  void set_bool(std::string_view name, bool value);
  /// Applies several `name -> value` strings.
  void set_all(const std::map<std::string, std::string>& values);

  /// Reads a double parameter (throws std::invalid_argument when unknown).
  double get_double(std::string_view name) const;
  /// Reads an integer parameter.
  std::int64_t get_int(std::string_view name) const;
  /// Reads a boolean parameter.
  bool get_bool(std::string_view name) const;
  /// The value as a string.
  std::string get_string(std::string_view name) const;
  /// True when declared.
  bool has(std::string_view name) const;
  /// All parameters, sorted by name.
  std::vector<ParameterInfo> list() const;
  /// Increases whenever a value changes (planners use it to rebuild caches).
  std::uint64_t version() const { return version_; }

 private:
  ParameterInfo& find(std::string_view name);
  const ParameterInfo& find(std::string_view name) const;
  void declare(ParameterInfo info);
  std::map<std::string, ParameterInfo, std::less<>> params_;
  std::uint64_t version_ = 0;
};

}  // namespace rcrs::planner
