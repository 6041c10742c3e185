#pragma once
/// @file The project's one set of value parsers for configuration text: trimming, booleans, integers and
/// doubles with range checks. Header-only and standard-library-only, so every layer may use it — the protocol
/// library (`rcrs::Config`), the agent's and the mini kernel's typed views over it, and the planner's
/// ParameterSet, which may depend on nothing but Eigen (architecture.md).
///
/// A parser answers a value or the reason there is none, as the tail of a sentence ("is not an integer",
/// "is outside [1, 65535]"); the caller puts the key, the value and where it came from in front.

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

namespace rcrs::values {

/// A parsed value, or why the text is not one.
template <class T>
struct Parsed {
  std::optional<T> value;  ///< The value; empty when the text is not one.
  std::string error;       ///< Why not, e.g. "is not an integer"; empty when there is a value.
  /// True when there is a value.
  explicit operator bool() const { return value.has_value(); }
};

/// The accepted boolean spellings, as error messages and help text name them.
inline constexpr std::string_view kBoolSpellings = "true/false, yes/no, on/off, 1/0, t/f, y/n (any case)";

/// `s` without leading and trailing white space (the one trim of all configuration text).
inline std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

/// A number as configuration text and messages write it (up to 12 significant digits, no trailing zeros).
inline std::string format_number(double v) {
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}

/// A boolean: true/yes/on/1/t/y or false/no/off/0/f/n, case-insensitive, trimmed. (t/y/f/n are the RCRS
/// kernel's own spellings, rcrs-protocol.md §9.)
inline Parsed<bool> parse_bool(std::string_view text) {
  text = trim(text);
  std::string s(text);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "true" || s == "yes" || s == "on" || s == "1" || s == "t" || s == "y") return {true, {}};
  if (s == "false" || s == "no" || s == "off" || s == "0" || s == "f" || s == "n") return {false, {}};
  return {std::nullopt, "is not a boolean (" + std::string(kBoolSpellings) + ")"};
}

/// The range part of an error: "is outside [lo, hi]".
inline std::string outside(double lo, double hi) {
  return "is outside [" + format_number(lo) + ", " + format_number(hi) + "]";
}

/// A decimal integer (optional sign, trimmed, the whole text) within [lo, hi].
inline Parsed<std::int64_t> parse_int(std::string_view text,
                                      std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                                      std::int64_t hi = std::numeric_limits<std::int64_t>::max()) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && text.front() == '-') return {std::nullopt, "is not an integer"};
  }
  std::int64_t v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec == std::errc::result_out_of_range) return {std::nullopt, "is outside the 64-bit integer range"};
  if (text.empty() || ec != std::errc() || ptr != end) return {std::nullopt, "is not an integer"};
  if (v < lo || v > hi) {
    return {std::nullopt, "is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
  }
  return {v, {}};
}

/// A finite number (decimal or exponent notation, trimmed, the whole text) within [lo, hi].
inline Parsed<double> parse_double(std::string_view text, double lo = -std::numeric_limits<double>::max(),
                                   double hi = std::numeric_limits<double>::max()) {
  text = trim(text);
  const std::string s(text);
  char* end = nullptr;
  const double v = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || std::isnan(v)) return {std::nullopt, "is not a number"};
  if (!std::isfinite(v)) return {std::nullopt, "is outside the double range"};  // "1e999", "inf"
  if (!(v >= lo && v <= hi)) return {std::nullopt, outside(lo, hi)};
  return {v, {}};
}

}  // namespace rcrs::values
