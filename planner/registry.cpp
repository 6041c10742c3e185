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

namespace {

/// The factory of planner class P.
template <typename P>
PlannerFactory factory() {
  return [](std::shared_ptr<const World> w) { return std::make_unique<P>(std::move(w)); };
}

}  // namespace

const PlannerRegistry& PlannerRegistry::builtin() {
  static const PlannerRegistry registry = [] {
    PlannerRegistry r;
    r.add("random", "random moves", factory<RandomPlanner>());
    r.add("greedy", "nearest burning building, one agent per target", factory<GreedyPlanner>());
    r.add("sa", "single-agent value iteration, fixed horizon", factory<SingleAgentPlanner>());
    r.add("spatap", "single agent + presence mass + static tasks (Claes et al. 2015)",
          factory<SpatapPlanner>());
    r.add("spatap_ext", "SPATAP + clustering, pruning, dynamic horizon, priority order (Asik & Akin 2016)",
          factory<SpatapExtPlanner>());
    r.add("optimal", "exact finite-horizon value iteration of the full MMDP", factory<OptimalPlanner>());
    r.add("dcop_greedy", "DCOP allocation, RMASBench's greedy baseline (Kleiner et al. 2013)",
          factory<DcopGreedyPlanner>());
    r.add("dsa", "DCOP allocation by DSA A/B/C (Fitzpatrick & Meertens 2003)", factory<DsaPlanner>());
    r.add("dsa_distributed",
          "DSA as brigades run it over the radio: one round a step from the values they said",
          factory<DistributedDsaPlanner>());
    r.add("max_sum", "DCOP allocation by Max-Sum (Farinelli et al. 2008)", factory<MaxSumPlanner>());
    r.add("binary_max_sum", "DCOP allocation by binary Max-Sum, cardinality factors (Pujol-Gonzalez 2015)",
          factory<BinaryMaxSumPlanner>());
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
