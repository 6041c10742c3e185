#include "mini_kernel/kernel_counters.h"

#include <sstream>

namespace rcrs::kernel {

void RejectCounters::add(std::string_view why, EntityId agent, std::int64_t n) {
  auto it = by_reason_.find(why);
  if (it == by_reason_.end()) it = by_reason_.emplace(std::string(why), 0).first;
  it->second += n;
  if (agent != 0) {
    auto& m = by_agent_[agent];
    auto jt = m.find(why);
    if (jt == m.end()) jt = m.emplace(std::string(why), 0).first;
    jt->second += n;
  }
}

std::int64_t RejectCounters::count(std::string_view why) const {
  auto it = by_reason_.find(why);
  return it == by_reason_.end() ? 0 : it->second;
}

std::int64_t RejectCounters::count(std::string_view why, EntityId agent) const {
  auto it = by_agent_.find(agent);
  if (it == by_agent_.end()) return 0;
  auto jt = it->second.find(why);
  return jt == it->second.end() ? 0 : jt->second;
}

std::int64_t RejectCounters::total() const {
  std::int64_t t = 0;
  for (const auto& [k, v] : by_reason_) t += v;
  return t;
}

std::string RejectCounters::to_text() const {
  std::ostringstream os;
  if (by_reason_.empty()) os << "  (none)\n";
  for (const auto& [k, v] : by_reason_) os << "  " << k << ": " << v << "\n";
  return os.str();
}

}  // namespace rcrs::kernel
