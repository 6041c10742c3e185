#include "planner/binary_max_sum_planner.h"

#include <algorithm>
#include <limits>

namespace rcrs::planner {

namespace {

using Vec = std::vector<double>;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// Messages on the edges (agent a, slot k): from the fire factor (rho) and from the agent factor (alpha).
struct Edges {
  std::vector<Vec> rho;
  std::vector<Vec> alpha;
};

// Agent factors: alpha[a][k] = -max_{k' != k} (u + rho)[a][k'] (top two).
void update_agent_factors(const std::vector<Vec>& u, const Edges& old, double damping, Edges& next) {
  for (std::size_t a = 0; a < u.size(); ++a) {
    double first = kNegInf;
    double second = kNegInf;
    std::size_t arg = 0;
    for (std::size_t k = 0; k < u[a].size(); ++k) {
      const double m = u[a][k] + old.rho[a][k];
      if (m > first) {
        second = first;
        first = m;
        arg = k;
      } else if (m > second) {
        second = m;
      }
    }
    if (u[a].size() == 1) {
      continue;  // the only value: fixed on, the message is never read
    }
    for (std::size_t k = 0; k < u[a].size(); ++k) {
      const double fresh = -(k == arg ? second : first);
      next.alpha[a][k] = damping * old.alpha[a][k] + (1.0 - damping) * fresh;
    }
  }
}

// Fire factor f: cardinality messages from the incoming differences u + alpha of its free members.
void update_fire_factor(const DcopModel& model, int f, const std::vector<Vec>& u, const Edges& old,
                        double damping, Edges& next) {
  std::vector<std::pair<int, int>> free;
  Vec in;
  int fixed = 0;
  for (const auto& [a, k] : model.members[static_cast<std::size_t>(f)]) {
    const auto ai = static_cast<std::size_t>(a);
    const auto ki = static_cast<std::size_t>(k);
    if (u[ai].size() == 1) {
      ++fixed;
      continue;
    }
    free.emplace_back(a, k);
    in.push_back(u[ai][ki] + old.alpha[ai][ki]);
  }
  Vec factor(free.size() + 1);
  for (std::size_t n = 0; n < factor.size(); ++n) {
    factor[n] = model.fire_term(f, static_cast<int>(n) + fixed);
  }
  const Vec diff = cardinality_messages(in, factor);
  for (std::size_t j = 0; j < free.size(); ++j) {
    const auto a = static_cast<std::size_t>(free[j].first);
    const auto k = static_cast<std::size_t>(free[j].second);
    next.rho[a][k] = damping * old.rho[a][k] + (1.0 - damping) * diff[j];
  }
}

}  // namespace

DcopResult binary_max_sum_solve(const DcopModel& model, const MaxSumOptions& o, const Deadline& deadline) {
  DcopResult best = dcop_greedy_assignment(model);
  best.iterations = 0;
  const std::vector<Vec> u = perturbed_utilities(model, o.seed);
  Edges edges;
  for (const Vec& ua : u) {
    edges.rho.emplace_back(ua.size(), 0.0);
  }
  edges.alpha = edges.rho;
  Edges next = edges;
  std::vector<int> x(u.size(), 0);
  const int rounds = o.run_to_deadline ? 100 * o.iterations : o.iterations;
  for (int it = 0; it < rounds; ++it) {
    if (deadline.is_expired()) {
      best.finished = false;
      return best;
    }
    update_agent_factors(u, edges, o.damping, next);
    for (int f = 0; f < model.fire_count(); ++f) {
      update_fire_factor(model, f, u, edges, o.damping, next);
    }
    std::swap(edges, next);
    for (std::size_t a = 0; a < u.size(); ++a) {
      double top = kNegInf;
      for (std::size_t k = 0; k < u[a].size(); ++k) {
        if (u[a][k] + edges.rho[a][k] > top) {
          top = u[a][k] + edges.rho[a][k];
          x[a] = static_cast<int>(k);
        }
      }
    }
    best.iterations = it + 1;
    best.offer(x, model.evaluate(x));
  }
  return best;
}

BinaryMaxSumPlanner::BinaryMaxSumPlanner(std::shared_ptr<const World> world)
    : MaxSumFamilyPlanner("binary_max_sum", std::move(world), binary_max_sum_solve) {}

}  // namespace rcrs::planner
