#include "planner/max_sum_planner.h"

#include <algorithm>
#include <limits>

namespace rcrs::planner {

namespace {

using Vec = std::vector<double>;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// r[a][k] = message from the fire of agent a's slot k to agent a: a vector over a's slots.
using Messages = std::vector<std::vector<Vec>>;

// One fire factor's messages to its (free) members, from the variables' messages q[a][k].
void update_fire_factor(const DcopModel& model, int f, const Messages& q, double damping, Messages& r) {
  const auto& members = model.members[static_cast<std::size_t>(f)];
  std::vector<std::pair<int, int>> free;
  Vec in;
  int fixed = 0;
  for (const auto& [a, k] : members) {
    const Vec& m = q[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
    if (m.size() == 1) {
      ++fixed;  // the fire is this brigade's only value
      continue;
    }
    double out = kNegInf;
    for (std::size_t s = 0; s < m.size(); ++s) {
      if (static_cast<int>(s) != k) {
        out = std::max(out, m[s]);
      }
    }
    free.emplace_back(a, k);
    in.push_back(m[static_cast<std::size_t>(k)] - out);
  }
  Vec factor(free.size() + 1);
  for (std::size_t n = 0; n < factor.size(); ++n) {
    factor[n] = model.fire_term(f, static_cast<int>(n) + fixed);
  }
  const Vec diff = cardinality_messages_naive(in, factor);
  for (std::size_t j = 0; j < free.size(); ++j) {
    const auto [a, k] = free[j];
    Vec& msg = r[static_cast<std::size_t>(a)][static_cast<std::size_t>(k)];
    for (std::size_t s = 0; s < msg.size(); ++s) {
      const double fresh = static_cast<int>(s) == k ? diff[j] : 0.0;
      msg[s] = damping * msg[s] + (1.0 - damping) * fresh;
    }
  }
}

// q[a][k](s) = u[a](s) + sum_{k' != k} r[a][k'](s); returns the value selection argmax_s u + sum_k r.
std::vector<int> variable_messages(const std::vector<Vec>& u, const Messages& r, Messages& q) {
  std::vector<int> x(u.size(), 0);
  for (std::size_t a = 0; a < u.size(); ++a) {
    Vec total = u[a];
    for (const Vec& msg : r[a]) {
      for (std::size_t s = 0; s < total.size(); ++s) {
        total[s] += msg[s];
      }
    }
    for (std::size_t k = 0; k < r[a].size(); ++k) {
      for (std::size_t s = 0; s < total.size(); ++s) {
        q[a][k][s] = total[s] - r[a][k][s];
      }
    }
    x[a] = static_cast<int>(std::max_element(total.begin(), total.end()) - total.begin());
  }
  return x;
}

}  // namespace

DcopResult max_sum_solve(const DcopModel& model, const MaxSumOptions& o, const Deadline& deadline) {
  DcopResult best = dcop_greedy_assignment(model);
  best.iterations = 0;
  const std::vector<Vec> u = perturbed_utilities(model, o.seed);
  Messages r(u.size());
  for (std::size_t a = 0; a < u.size(); ++a) {
    r[a].assign(u[a].size(), Vec(u[a].size(), 0.0));
  }
  Messages q = r;
  const int rounds = o.run_to_deadline ? 100 * o.iterations : o.iterations;
  for (int it = 0; it < rounds; ++it) {
    if (deadline.is_expired()) {
      best.finished = false;
      return best;
    }
    variable_messages(u, r, q);
    for (int f = 0; f < model.fire_count(); ++f) {
      update_fire_factor(model, f, q, o.damping, r);
    }
    const std::vector<int> x = variable_messages(u, r, q);
    best.iterations = it + 1;
    best.offer(x, model.evaluate(x));
  }
  return best;
}

namespace {

/// The parameters of both Max-Sum planners.
constexpr BoundParameter<MaxSumOptions> kMaxSumParameters[] = {
    {"iterations", &MaxSumOptions::iterations, 50, "message rounds per plan (ours: 50)", 0, 1000000},
    {"damping", &MaxSumOptions::damping, 0.5, "weight of the previous message (ours: 0.5)", 0.0, 0.99},
    {"run_to_deadline", &MaxSumOptions::run_to_deadline, false,
     "iterate until the deadline (at most 100 x iterations)"},
};

}  // namespace

MaxSumFamilyPlanner::MaxSumFamilyPlanner(std::string name, std::shared_ptr<const World> world, Solver solver)
    : DcopPlanner(std::move(name), std::move(world)), solver_(solver) {
  declare_bound<MaxSumOptions>(params(), kMaxSumParameters);
}

DcopResult MaxSumFamilyPlanner::allocate(const DcopModel& model, const State& /*state*/,
                                         const Deadline& deadline) {
  MaxSumOptions o;
  read_bound<MaxSumOptions>(params(), kMaxSumParameters, o);
  o.seed = common().seed;
  return solver_(model, o, deadline);
}

MaxSumPlanner::MaxSumPlanner(std::shared_ptr<const World> world)
    : MaxSumFamilyPlanner("max_sum", std::move(world), max_sum_solve) {}

}  // namespace rcrs::planner
