#include "planner/registry.h"

#include <stdexcept>

#include "planner/binary_max_sum_planner.h"
#include "planner/dcop_model.h"
#include "planner/dsa_planner.h"
#include "planner/greedy_planner.h"
#include "planner/max_sum_planner.h"
#include "planner/optimal_planner.h"
#include "planner/random_planner.h"
#include "planner/spatap_ext_planner.h"
#include "planner/spatap_planner.h"

namespace rcrs::planner {

const PlannerRegistry& PlannerRegistry::builtin() {
  static const PlannerRegistry registry = [] {
    PlannerRegistry r;
    r.add("random", "random moves",
          [](std::shared_ptr<const World> w) { return std::make_unique<RandomPlanner>(std::move(w)); });
    r.add("greedy", "nearest burning building, one agent per target",
          [](std::shared_ptr<const World> w) { return std::make_unique<GreedyPlanner>(std::move(w)); });
    r.add("sa", "single-agent value iteration, fixed horizon",
          [](std::shared_ptr<const World> w) { return std::make_unique<SingleAgentPlanner>(std::move(w)); });
    r.add("spatap", "single agent + presence mass + static tasks (Claes et al. 2015)",
          [](std::shared_ptr<const World> w) { return std::make_unique<SpatapPlanner>(std::move(w)); });
    r.add("spatap_ext", "SPATAP + clustering, pruning, dynamic horizon, priority order (Asik & Akin 2016)",
          [](std::shared_ptr<const World> w) { return std::make_unique<SpatapExtPlanner>(std::move(w)); });
    r.add("optimal", "exact finite-horizon value iteration of the full MMDP",
          [](std::shared_ptr<const World> w) { return std::make_unique<OptimalPlanner>(std::move(w)); });
    r.add("dcop_greedy", "DCOP allocation, RMASBench's greedy baseline (Kleiner et al. 2013)",
          [](std::shared_ptr<const World> w) { return std::make_unique<DcopGreedyPlanner>(std::move(w)); });
    r.add("dsa", "DCOP allocation by DSA A/B/C (Fitzpatrick & Meertens 2003)",
          [](std::shared_ptr<const World> w) { return std::make_unique<DsaPlanner>(std::move(w)); });
    r.add("max_sum", "DCOP allocation by Max-Sum (Farinelli et al. 2008)",
          [](std::shared_ptr<const World> w) { return std::make_unique<MaxSumPlanner>(std::move(w)); });
    r.add("binary_max_sum", "DCOP allocation by binary Max-Sum, cardinality factors (Pujol-Gonzalez 2015)",
          [](std::shared_ptr<const World> w) { return std::make_unique<BinaryMaxSumPlanner>(std::move(w)); });
    return r;
  }();
  return registry;
}

void PlannerRegistry::add(std::string name, std::string description, PlannerFactory factory) {
  if (contains(name)) {
    throw std::logic_error("planner '" + name + "' registered twice");
  }
  entries_.push_back({std::move(name), std::move(description), std::move(factory)});
}

const PlannerRegistry::Entry& PlannerRegistry::entry(std::string_view name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) {
      return e;
    }
  }
  std::string known;
  for (const Entry& e : entries_) {
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

std::unique_ptr<Planner> PlannerRegistry::create(std::string_view name, std::shared_ptr<const World> world,
                                                 const std::map<std::string, std::string>& overrides) const {
  std::unique_ptr<Planner> p = entry(name).factory(std::move(world));
  try {
    p->params().set_all(overrides);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("planner '" + std::string(name) + "': " + e.what());
  }
  return p;
}

std::vector<std::string> PlannerRegistry::names() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    out.push_back(e.name);
  }
  return out;
}

const std::string& PlannerRegistry::description(std::string_view name) const {
  return entry(name).description;
}

bool PlannerRegistry::contains(std::string_view name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) {
      return true;
    }
  }
  return false;
}

std::unique_ptr<Planner> make_planner(std::string_view name, std::shared_ptr<const World> world,
                                      const std::map<std::string, std::string>& overrides) {
  return PlannerRegistry::builtin().create(name, std::move(world), overrides);
}

}  // namespace rcrs::planner
