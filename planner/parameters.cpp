#include "planner/parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/value_parse.h"

namespace rcrs::planner {
namespace {

std::string format(const ParameterInfo& p, double v) {
  if (p.type == ParameterType::kBool) {
    return v != 0 ? "true" : "false";
  }
  if (p.type == ParameterType::kInt) {
    return std::to_string(static_cast<std::int64_t>(v));
  }
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

void ParameterSet::declare(ParameterInfo info) {
  if (params_.count(info.name) != 0) {
    throw std::logic_error("parameter '" + info.name + "' declared twice");
  }
  if (!(info.default_value >= info.min && info.default_value <= info.max)) {
    throw std::logic_error("parameter '" + info.name + "': default outside its range");
  }
  info.value = info.default_value;
  std::string name = info.name;
  params_.emplace(std::move(name), std::move(info));
}

void ParameterSet::declare_double(std::string name, double def, double min, double max,
                                  std::string description) {
  declare({std::move(name), ParameterType::kDouble, def, def, min, max, std::move(description)});
}

void ParameterSet::declare_int(std::string name, std::int64_t def, std::int64_t min, std::int64_t max,
                               std::string description) {
  declare({std::move(name), ParameterType::kInt, static_cast<double>(def), static_cast<double>(def),
           static_cast<double>(min), static_cast<double>(max), std::move(description)});
}

void ParameterSet::declare_bool(std::string name, bool def, std::string description) {
  declare({std::move(name), ParameterType::kBool, def ? 1.0 : 0.0, def ? 1.0 : 0.0, 0.0, 1.0,
           std::move(description)});
}

ParameterInfo& ParameterSet::find(std::string_view name) {
  auto it = params_.find(name);
  if (it == params_.end()) {
    std::string known;
    for (const auto& [n, p] : params_) {
      known += (known.empty() ? "" : ", ") + n;
    }
    throw std::invalid_argument("unknown planner parameter '" + std::string(name) + "' (known: " + known +
                                ")");
  }
  return it->second;
}

const ParameterInfo& ParameterSet::find(std::string_view name) const {
  return const_cast<ParameterSet*>(this)->find(name);
}

void ParameterSet::set_double(std::string_view name, double value) {
  ParameterInfo& p = find(name);
  if (p.type == ParameterType::kInt && value != std::floor(value)) {
    throw std::invalid_argument("planner parameter '" + p.name + "' must be an integer");
  }
  if (!(value >= p.min && value <= p.max)) {
    throw std::invalid_argument("planner parameter '" + p.name + "' = " + format(p, value) + " is outside [" +
                                format(p, p.min) + ", " + format(p, p.max) + "]");
  }
  if (p.value != value) {
    p.value = value;
    ++version_;
  }
}

void ParameterSet::set_int(std::string_view name, std::int64_t value) {
  ParameterInfo& p = find(name);
  if (p.type == ParameterType::kBool) {
    throw std::invalid_argument("planner parameter '" + p.name + "' is a switch");
  }
  set_double(name, static_cast<double>(value));
}

void ParameterSet::set_bool(std::string_view name, bool value) {
  ParameterInfo& p = find(name);
  if (p.type != ParameterType::kBool) {
    throw std::invalid_argument("planner parameter '" + p.name + "' is not a switch");
  }
  set_double(name, value ? 1.0 : 0.0);
}

void ParameterSet::set(std::string_view name, std::string_view value) {
  // The project's one value parser (common/value_parse.h): trimmed, whole text, the shared boolean spellings.
  ParameterInfo& p = find(name);
  if (p.type == ParameterType::kBool) {
    const auto b = values::parse_bool(value);
    if (!b) throw std::invalid_argument("planner parameter '" + p.name + "': '" + std::string(value) + "' " + b.error);
    return set_bool(name, *b.value);
  }
  const auto v = values::parse_double(value);
  if (!v) throw std::invalid_argument("planner parameter '" + p.name + "': '" + std::string(value) + "' " + v.error);
  set_double(name, *v.value);
}

void ParameterSet::set_all(const std::map<std::string, std::string>& values) {
  for (const auto& [k, v] : values) {
    set(k, v);
  }
}

double ParameterSet::get_double(std::string_view name) const {
  return find(name).value;
}
std::int64_t ParameterSet::get_int(std::string_view name) const {
  return static_cast<std::int64_t>(std::llround(find(name).value));
}
bool ParameterSet::get_bool(std::string_view name) const {
  return find(name).value != 0;
}
std::string ParameterSet::get_string(std::string_view name) const {
  const ParameterInfo& p = find(name);
  return format(p, p.value);
}
bool ParameterSet::has(std::string_view name) const {
  return params_.find(name) != params_.end();
}

std::vector<ParameterInfo> ParameterSet::list() const {
  std::vector<ParameterInfo> out;
  for (const auto& [n, p] : params_) {
    out.push_back(p);
  }
  return out;
}

}  // namespace rcrs::planner
