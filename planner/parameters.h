#pragma once
/// @file Named, typed planner parameters with defaults and ranges (OMPL's ParamSet, simplified).
///
/// Contract: a planner declares its parameters in its constructor; callers set them by name, typed or from a
/// string (config files, command line). Unknown names, unparsable strings and out-of-range values throw
/// std::invalid_argument with a message naming the parameter. Values are read by the planner at the start of
/// every plan() call, so a change takes effect at the next plan.

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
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

/// A parameter bound to an int, double or bool field of a planner's options struct: described once (name,
/// default, description, range; bools have no range), declared in the constructor and read into the field at
/// every plan.
template <typename Options>
struct BoundParameter {
  std::string_view name;                                                   ///< Parameter name.
  std::variant<int Options::*, double Options::*, bool Options::*> field;  ///< Where its value goes.
  double default_value;                                                    ///< Default (bools: 0 / 1).
  std::string_view description;                                            ///< As for declare_*.
  double min = 0;                                                          ///< Smallest value (not bools).
  double max = 0;                                                          ///< Largest value (not bools).
};

/// Declares every bound parameter in `set` (declare_int / declare_double / declare_bool by the field's type).
template <typename Options>
void declare_bound(ParameterSet& set, std::span<const BoundParameter<Options>> bound) {
  for (const BoundParameter<Options>& b : bound) {
    std::visit(
        [&](auto field) {
          using T = std::remove_cvref_t<decltype(std::declval<Options&>().*field)>;
          std::string name(b.name), description(b.description);
          if constexpr (std::is_same_v<T, bool>) {
            set.declare_bool(std::move(name), b.default_value != 0, std::move(description));
          } else if constexpr (std::is_same_v<T, int>) {
            set.declare_int(std::move(name), static_cast<std::int64_t>(b.default_value),
                            static_cast<std::int64_t>(b.min), static_cast<std::int64_t>(b.max),
                            std::move(description));
          } else {
            set.declare_double(std::move(name), b.default_value, b.min, b.max, std::move(description));
          }
        },
        b.field);
  }
}

/// Reads every bound parameter from `set` into its field of `out`.
template <typename Options>
void read_bound(const ParameterSet& set, std::span<const BoundParameter<Options>> bound, Options& out) {
  for (const BoundParameter<Options>& b : bound) {
    std::visit(
        [&](auto field) {
          using T = std::remove_cvref_t<decltype(out.*field)>;
          if constexpr (std::is_same_v<T, bool>) {
            out.*field = set.get_bool(b.name);
          } else if constexpr (std::is_same_v<T, int>) {
            out.*field = static_cast<int>(set.get_int(b.name));
          } else {
            out.*field = set.get_double(b.name);
          }
        },
        b.field);
  }
}

}  // namespace rcrs::planner
