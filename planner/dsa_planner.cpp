#include "planner/dsa_planner.h"

#include <cmath>
#include <random>

#include "planner/key_words.h"

namespace rcrs::planner {

bool dsa_wants_move(DsaVariant variant, double gain, bool in_conflict) {
  constexpr double kTie = 1e-12;
  if (gain > kTie) {
    return true;
  }
  if (gain < -kTie) {
    return false;
  }
  switch (variant) {
    case DsaVariant::kA:
      return false;
    case DsaVariant::kB:
      return in_conflict;
    case DsaVariant::kC:
      return true;
  }
  return false;
}

namespace {

/// Agent a's slot after a round from x (counts n) when its coin shows `draw`.
int dsa_next(const DcopModel& model, const DsaOptions& o, int a, const std::vector<int>& x,
             const std::vector<int>& n, double draw) {
  const int from = x[static_cast<std::size_t>(a)];
  const auto [alt, gain] = model.best_alternative(a, from, n);
  const int fire = model.domain[static_cast<std::size_t>(a)][static_cast<std::size_t>(from)].fire;
  const bool conflict = model.fire_term(fire, n[static_cast<std::size_t>(fire)]) < 0;
  return alt >= 0 && dsa_wants_move(o.variant, gain, conflict) && draw < o.activation ? alt : from;
}

}  // namespace

std::vector<int> dsa_round(const DcopModel& model, const DsaOptions& o, std::mt19937_64& rng,
                           const std::vector<int>& x) {
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  const std::vector<int> n = model.counts(x);
  std::vector<int> next = x;
  for (int a = 0; a < model.agent_count(); ++a) {
    const double draw = coin(rng);  // drawn for every agent: the sequence does not depend on the values
    next[static_cast<std::size_t>(a)] = dsa_next(model, o, a, x, n, draw);
  }
  return next;
}

std::vector<int> committed_slots(const DcopModel& model, const State& state,
                                 const std::vector<int>& fallback) {
  std::vector<int> x = fallback;
  if (state.agent_commitment.empty()) return x;
  for (int a = 0; a < model.agent_count(); ++a) {
    const auto i = static_cast<std::size_t>(model.agent[static_cast<std::size_t>(a)]);
    const int committed = i < state.agent_commitment.size() ? state.agent_commitment[i] : -1;
    if (committed < 0) continue;
    const auto& domain = model.domain[static_cast<std::size_t>(a)];
    for (std::size_t slot = 0; slot < domain.size(); ++slot) {
      if (model.fire_vertex[static_cast<std::size_t>(domain[slot].fire)] == committed) {
        x[static_cast<std::size_t>(a)] = static_cast<int>(slot);
        break;
      }
    }
  }
  return x;
}

std::vector<int> distributed_dsa_round(const DcopModel& model, const DsaOptions& o, const State& state,
                                       const std::vector<int>& x) {
  const std::vector<int> n = model.counts(x);
  std::vector<int> next = x;
  const auto fires = static_cast<std::uint64_t>(model.fire_count());
  for (int a = 0; a < model.agent_count(); ++a) {
    const int i = model.agent[static_cast<std::size_t>(a)];
    const std::uint64_t words[] = {
        o.seed, static_cast<std::uint64_t>(i),
        static_cast<std::uint64_t>(state.agent_vertex[static_cast<std::size_t>(i)]),
        static_cast<std::uint64_t>(state.steps_left), fires};
    std::mt19937_64 rng(key::hash(words));
    const double draw = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    next[static_cast<std::size_t>(a)] = dsa_next(model, o, a, x, n, draw);
  }
  return next;
}

DcopResult dsa_solve(const DcopModel& model, const DsaOptions& o, const Deadline& deadline,
                     std::vector<int> start) {
  DcopResult best;
  best.slots = start;
  best.value = model.evaluate(start);
  best.iterations = 0;
  std::mt19937_64 rng(o.seed);
  std::vector<int> x = std::move(start);
  const int rounds = o.run_to_deadline ? 100 * o.iterations : o.iterations;
  for (int it = 0; it < rounds; ++it) {
    if (deadline.is_expired()) {
      best.finished = false;
      return best;
    }
    x = dsa_round(model, o, rng, x);
    best.iterations = it + 1;
    best.offer(x, model.evaluate(x));
  }
  return best;
}

namespace {

/// The parameters of one DSA round besides `variant` (an enum, declared and read on its own): `dsa` and
/// `dsa_distributed` share them.
constexpr BoundParameter<DsaOptions> kRoundParameters[] = {
    {"activation", &DsaOptions::activation, 0.5,
     "probability that a brigade allowed to move does (ours: 0.5)", 0.0, 1.0},
};

/// `dsa`'s parameters for how many rounds a plan runs.
constexpr BoundParameter<DsaOptions> kRunParameters[] = {
    {"iterations", &DsaOptions::iterations, 50, "rounds per plan (ours: 50)", 0, 1000000},
    {"run_to_deadline", &DsaOptions::run_to_deadline, false,
     "iterate until the deadline (at most 100 x iterations)"},
};

void declare_round(ParameterSet& params) {
  params.declare_int("variant", 1, 0, 2, "DSA move rule: 0 = A, 1 = B, 2 = C (Zhang et al. 2005; ours: B)");
  declare_bound<DsaOptions>(params, kRoundParameters);
}

DsaOptions read_round(const ParameterSet& params, std::uint64_t seed) {
  DsaOptions o;
  o.variant = static_cast<DsaVariant>(params.get_int("variant"));
  read_bound<DsaOptions>(params, kRoundParameters, o);
  o.seed = seed;
  return o;
}

}  // namespace

DsaPlanner::DsaPlanner(std::shared_ptr<const World> world) : DcopPlanner("dsa", std::move(world)) {
  declare_round(params());
  declare_bound<DsaOptions>(params(), kRunParameters);
}

DcopResult DsaPlanner::allocate(const DcopModel& model, const State& /*state*/, const Deadline& deadline) {
  DsaOptions o = read_round(params(), common().seed);
  read_bound<DsaOptions>(params(), kRunParameters, o);
  return dsa_solve(model, o, deadline, dcop_greedy_assignment(model).slots);
}

DistributedDsaPlanner::DistributedDsaPlanner(std::shared_ptr<const World> world)
    : DcopPlanner("dsa_distributed", std::move(world)) {
  declare_round(params());
}

DcopResult DistributedDsaPlanner::allocate(const DcopModel& model, const State& state,
                                           const Deadline& /*deadline*/) {
  const DsaOptions o = read_round(params(), common().seed);
  const std::vector<int> start = committed_slots(model, state, dcop_greedy_assignment(model).slots);
  DcopResult r;
  r.slots = distributed_dsa_round(model, o, state, start);
  r.value = model.evaluate(r.slots);
  r.iterations = 1;
  return r;
}

}  // namespace rcrs::planner
