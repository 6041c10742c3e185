#include "planner/dcop_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planner/greedy_planner.h"
#include "planner/spatap_planner.h"

namespace rcrs::planner {

namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kTie = 1e-12;
}  // namespace

void DcopModel::index() {
  members.assign(fire_vertex.size(), {});
  for (int a = 0; a < agent_count(); ++a) {
    const auto& d = domain[static_cast<std::size_t>(a)];
    for (int s = 0; s < static_cast<int>(d.size()); ++s) {
      members[static_cast<std::size_t>(d[static_cast<std::size_t>(s)].fire)].emplace_back(a, s);
    }
  }
}

double DcopModel::fire_term(int f, int n) const {
  const auto i = static_cast<std::size_t>(f);
  const int c = capacity[i];
  double t = 0;
  if (n > c) {
    t -= over_penalty * value[i] * (n - c);
  } else if (n > 0 && n < c) {
    t -= under_penalty * value[i] * (c - n);
  }
  return t;
}

std::vector<int> DcopModel::counts(const std::vector<int>& slots) const {
  std::vector<int> n(fire_vertex.size(), 0);
  for (int a = 0; a < agent_count(); ++a) {
    const int s = slots[static_cast<std::size_t>(a)];
    ++n[static_cast<std::size_t>(domain[static_cast<std::size_t>(a)][static_cast<std::size_t>(s)].fire)];
  }
  return n;
}

double DcopModel::evaluate(const std::vector<int>& slots) const {
  double g = 0;
  for (int a = 0; a < agent_count(); ++a) {
    g += domain[static_cast<std::size_t>(a)][static_cast<std::size_t>(slots[static_cast<std::size_t>(a)])]
             .utility;
  }
  const std::vector<int> n = counts(slots);
  for (int f = 0; f < fire_count(); ++f) {
    g += fire_term(f, n[static_cast<std::size_t>(f)]);
  }
  return g;
}

double DcopModel::move_gain(int a, int from, int to, const std::vector<int>& n) const {
  if (from == to) {
    return 0.0;
  }
  const auto& d = domain[static_cast<std::size_t>(a)];
  const DcopCandidate& x = d[static_cast<std::size_t>(from)];
  const DcopCandidate& y = d[static_cast<std::size_t>(to)];
  const int nx = n[static_cast<std::size_t>(x.fire)];
  const int ny = n[static_cast<std::size_t>(y.fire)];
  return y.utility - x.utility + fire_term(y.fire, ny + 1) - fire_term(y.fire, ny) +
         fire_term(x.fire, nx - 1) - fire_term(x.fire, nx);
}

std::pair<int, double> DcopModel::best_alternative(int a, int from, const std::vector<int>& n) const {
  std::pair<int, double> best{-1, kNegInf};
  const int size = static_cast<int>(domain[static_cast<std::size_t>(a)].size());
  for (int s = 0; s < size; ++s) {
    if (s == from) {
      continue;
    }
    const double g = move_gain(a, from, s, n);
    if (g > best.second + kTie) {
      best = {s, g};
    }
  }
  return best;
}

DcopModelBuilder::DcopModelBuilder(const World& world)
    : world_(&world), search_(world), fire_of_vertex_(static_cast<std::size_t>(world.size()), -1) {}

void DcopModelBuilder::search(const State& state, int agent, const DcopOptions& o,
                              std::vector<Found>& found) {
  const auto scan = static_cast<std::size_t>(2 * std::max(1, o.domain_size));
  found.clear();
  search_.reset(state.agent_vertex[static_cast<std::size_t>(agent)]);
  for (int v = search_.next(); v != -1 && found.size() < scan; v = search_.next()) {
    if (!state.is_burning(v) || state.weight(v) <= 0) {
      continue;
    }
    const double u = task_reward(*world_, state, v) * std::pow(o.travel_discount, search_.hops_to(v));
    found.push_back({v, u, search_.distance(v), search_.first_step_to(v)});
  }
  std::stable_sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    return a.utility > b.utility || (a.utility == b.utility && a.distance < b.distance);
  });
  found.resize(std::min(found.size(), static_cast<std::size_t>(std::max(1, o.domain_size))));
}

DcopModel DcopModelBuilder::build(const State& state, const DcopOptions& o, const Deadline& deadline,
                                  std::vector<std::uint8_t>& searched) {
  DcopModel m;
  m.over_penalty = o.over_penalty;
  m.under_penalty = o.under_penalty;
  const int n = state.agent_count();
  searched.assign(static_cast<std::size_t>(n), 0);
  std::vector<Found> found;
  for (int i = 0; i < n && !deadline.is_expired(); ++i) {
    searched[static_cast<std::size_t>(i)] = 1;
    search(state, i, o, found);
    if (found.empty()) {
      continue;
    }
    std::vector<DcopCandidate> domain;
    for (const Found& f : found) {
      int& fire = fire_of_vertex_[static_cast<std::size_t>(f.vertex)];
      if (fire == -1) {
        fire = m.fire_count();
        m.fire_vertex.push_back(f.vertex);
        m.value.push_back(0.0);  // set below
        m.capacity.push_back(target_capacity(state, f.vertex, o.multi_agent_targets, o.water_per_agent_step));
      }
      domain.push_back({fire, f.utility, f.first_step});
    }
    m.agent.push_back(i);
    m.domain.push_back(std::move(domain));
  }
  for (int v : m.fire_vertex) {
    fire_of_vertex_[static_cast<std::size_t>(v)] = -1;
  }
  m.index();
  // The penalties' scale: the best utility any brigade can earn on the fire (same units as u).
  for (int f = 0; f < m.fire_count(); ++f) {
    double best = 0;
    for (const auto& [a, k] : m.members[static_cast<std::size_t>(f)]) {
      best = std::max(best, m.domain[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)].utility);
    }
    m.value[static_cast<std::size_t>(f)] = best;
  }
  return m;
}

DcopResult dcop_greedy_assignment(const DcopModel& model) {
  DcopResult r;
  r.slots.assign(static_cast<std::size_t>(model.agent_count()), 0);
  std::vector<int> n(static_cast<std::size_t>(model.fire_count()), 0);
  for (int a = 0; a < model.agent_count(); ++a) {
    const auto& d = model.domain[static_cast<std::size_t>(a)];
    int best = 0;
    double best_gain = kNegInf;
    for (int s = 0; s < static_cast<int>(d.size()); ++s) {
      const int f = d[static_cast<std::size_t>(s)].fire;
      const int c = n[static_cast<std::size_t>(f)];
      const double g =
          d[static_cast<std::size_t>(s)].utility + model.fire_term(f, c + 1) - model.fire_term(f, c);
      if (g > best_gain + kTie) {
        best = s;
        best_gain = g;
      }
    }
    r.slots[static_cast<std::size_t>(a)] = best;
    ++n[static_cast<std::size_t>(d[static_cast<std::size_t>(best)].fire)];
  }
  r.value = model.evaluate(r.slots);
  r.iterations = 1;
  return r;
}

std::vector<double> cardinality_messages(const std::vector<double>& in, const std::vector<double>& factor) {
  const std::size_t n = in.size();
  std::vector<double> out(n, 0.0);
  if (n == 0) {
    return out;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in[a] > in[b]; });
  std::vector<double> prefix(n + 1, 0.0);  // sum of the m largest
  for (std::size_t m = 0; m < n; ++m) {
    prefix[m + 1] = prefix[m] + in[order[m]];
  }
  // Others' best sum with m of them on = prefix[m] (m <= position) or prefix[m + 1] - in_i (m > position).
  // lo_*[p] = max_{m <= p} factor[m (+1)] + prefix[m]; hi_*[p] = max_{m >= p} factor[m (+1)] + prefix[m + 1].
  std::vector<double> lo_on(n), lo_off(n), hi_on(n + 1, kNegInf), hi_off(n + 1, kNegInf);
  for (std::size_t m = 0; m < n; ++m) {
    lo_on[m] = std::max(m ? lo_on[m - 1] : kNegInf, factor[m + 1] + prefix[m]);
    lo_off[m] = std::max(m ? lo_off[m - 1] : kNegInf, factor[m] + prefix[m]);
  }
  for (std::size_t m = n; m-- > 0;) {  // m = 0..n-1 (at most n-1 others)
    hi_on[m] = std::max(hi_on[m + 1], factor[m + 1] + prefix[m + 1]);
    hi_off[m] = std::max(hi_off[m + 1], factor[m] + prefix[m + 1]);
  }
  for (std::size_t p = 0; p < n; ++p) {
    const double x = in[order[p]];
    const double on = std::max(lo_on[p], hi_on[p + 1] - x);
    const double off = std::max(lo_off[p], hi_off[p + 1] - x);
    out[order[p]] = on - off;
  }
  return out;
}

std::vector<double> cardinality_messages_naive(const std::vector<double>& in,
                                               const std::vector<double>& factor) {
  const std::size_t n = in.size();
  std::vector<double> out(n, 0.0);
  std::vector<double> others;
  for (std::size_t i = 0; i < n; ++i) {
    others.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) {
        others.push_back(in[j]);
      }
    }
    std::sort(others.begin(), others.end(), std::greater<>());
    double sum = 0;
    double on = factor[1];
    double off = factor[0];
    for (std::size_t m = 1; m <= others.size(); ++m) {
      sum += others[m - 1];
      on = std::max(on, factor[m + 1] + sum);
      off = std::max(off, factor[m] + sum);
    }
    out[i] = on - off;
  }
  return out;
}

std::vector<double> fire_factor_table(const DcopModel& model, int f) {
  const int n = static_cast<int>(model.members[static_cast<std::size_t>(f)].size());
  std::vector<double> t(static_cast<std::size_t>(n) + 1);
  for (int m = 0; m <= n; ++m) {
    t[static_cast<std::size_t>(m)] = model.fire_term(f, m);
  }
  return t;
}

std::vector<std::vector<double>> perturbed_utilities(const DcopModel& model, std::uint64_t seed) {
  double top = 0;
  for (const auto& d : model.domain) {
    for (const DcopCandidate& c : d) {
      top = std::max(top, std::abs(c.utility));
    }
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<double>> u(model.domain.size());
  for (std::size_t a = 0; a < model.domain.size(); ++a) {
    for (const DcopCandidate& c : model.domain[a]) {
      u[a].push_back(c.utility + 1e-6 * top * unit(rng));
    }
  }
  return u;
}

namespace {

/// The parameters every DCOP planner shares.
constexpr BoundParameter<DcopOptions> kDcopParameters[] = {
    {"domain_size", &DcopOptions::domain_size, 8, "K: fires in each brigade's domain (ours: 8)", 1, 1000},
    {"travel_discount", &DcopOptions::travel_discount, 0.5, "utility factor per move to the fire (ours: 0.5)",
     0.0, 1.0},
    {"over_penalty", &DcopOptions::over_penalty, 1.0, "penalty per brigade beyond the need, x fire value",
     0.0, 1e6},
    {"under_penalty", &DcopOptions::under_penalty, 0.5, "penalty per missing brigade below the need, x value",
     0.0, 1e6},
};

}  // namespace

DcopPlanner::DcopPlanner(std::string name, std::shared_ptr<const World> world)
    : Planner(std::move(name), std::move(world), {.multi_agent_targets = true}), builder_(this->world()) {
  declare_bound<DcopOptions>(params(), kDcopParameters);
}

Plan DcopPlanner::solve(const State& state, const Deadline& deadline) {
  DcopOptions o;
  read_bound<DcopOptions>(params(), kDcopParameters, o);
  o.multi_agent_targets = common().multi_agent_targets;
  o.water_per_agent_step = common().water_per_agent_step;
  Plan plan;
  plan.status = PlannerStatus::kApproximate;
  plan.agents.resize(state.agent_vertex.size());
  std::vector<std::uint8_t> searched;
  const DcopModel model = builder_.build(state, o, deadline, searched);
  for (std::size_t i = 0; i < searched.size(); ++i) {
    if (searched[i]) {
      plan.agents[i].next_vertex = state.agent_vertex[i];  // no reachable fire: stay (overwritten below)
    }
  }
  if (model.agent_count() == 0) {
    return plan;
  }
  const DcopResult r = allocate(model, state, deadline);
  for (int a = 0; a < model.agent_count(); ++a) {
    const DcopCandidate& c = model.domain[static_cast<std::size_t>(a)]
                                         [static_cast<std::size_t>(r.slots[static_cast<std::size_t>(a)])];
    AgentPlan& out = plan.agents[static_cast<std::size_t>(model.agent[static_cast<std::size_t>(a)])];
    out.targets = {model.fire_vertex[static_cast<std::size_t>(c.fire)]};
    out.next_vertex = c.first_step;
  }
  for (const auto& d : model.domain) {
    plan.model_size.states += static_cast<std::int64_t>(d.size());
  }
  plan.model_size.sweeps = r.iterations;
  plan.model_size.models = 1;
  return plan;
}

DcopResult DcopGreedyPlanner::allocate(const DcopModel& model, const State& /*state*/,
                                       const Deadline& /*deadline*/) {
  return dcop_greedy_assignment(model);
}

}  // namespace rcrs::planner
