#include "planner/optimal_planner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "planner/shortest_paths.h"

namespace rcrs::planner {

struct OptimalPlanner::Model {
  int agents = 0;
  std::uint64_t params_version = 0;
  int vertices = 0;
  int bits = 0;
  double gamma = 1.0;
  std::vector<int> fire_vertex;      // bit -> vertex
  std::vector<int> bit_of_vertex;    // vertex -> bit or -1
  std::int64_t positions = 0;        // |V|^n
  std::vector<int> col_of;           // joint position -> column
  std::vector<int> position_of_col;  // column -> joint position
  std::vector<int> group_of_col;     // column -> mask group
  struct Group {
    std::uint32_t mask = 0;
    int start = 0;
    int count = 0;
    Eigen::SparseMatrix<double, Eigen::RowMajor> t;
  };
  std::vector<Group> groups;
  // Per agent i: for every column, the columns reached when only agent i stays or moves (CSR). The max over
  // joint actions is separable: max over a_1..a_n = max over a_n of ... max over a_1, one agent at a time.
  std::vector<std::vector<int>> move_offset;
  std::vector<std::vector<int>> move_col;
  /// All joint successors of a column (stay first for every agent).
  std::vector<int> joint_actions(int col) const {
    std::vector<int> cols{col};
    for (std::size_t i = 0; i < move_offset.size(); ++i) {
      std::vector<int> grown;
      for (int c : cols) {
        // Replace agent i's digit of column c: walk c's own move list for agent i.
        for (int a = move_offset[i][static_cast<std::size_t>(c)];
             a < move_offset[i][static_cast<std::size_t>(c) + 1]; ++a) {
          grown.push_back(move_col[i][static_cast<std::size_t>(a)]);
        }
      }
      cols = std::move(grown);
    }
    return cols;
  }
  Eigen::VectorXd reward;          // per fire state
  std::vector<Eigen::MatrixXd> v;  // v[k], k = 0..sweeps done
  std::int64_t states() const { return positions << bits; }

  /// The column of a joint position (one vertex per agent).
  int column_of(const std::vector<int>& position) const {
    std::int64_t jp = 0;
    std::int64_t scale = 1;
    for (int vertex : position) {
      jp += scale * vertex;
      scale *= vertices;
    }
    return col_of[static_cast<std::size_t>(jp)];
  }
  /// The joint position (one vertex per agent) of a column.
  std::vector<int> position_of(int col) const {
    std::vector<int> pos(static_cast<std::size_t>(agents));
    std::int64_t x = position_of_col[static_cast<std::size_t>(col)];
    for (int i = 0; i < agents; ++i) {
      pos[static_cast<std::size_t>(i)] = static_cast<int>(x % vertices);
      x /= vertices;
    }
    return pos;
  }
  /// The fire state (bit mask of burning flammable buildings) of a State.
  std::uint32_t fire_state(const State& s) const {
    std::uint32_t f = 0;
    for (int bit = 0; bit < bits; ++bit) {
      if (s.is_burning(fire_vertex[static_cast<std::size_t>(bit)])) {
        f |= 1U << bit;
      }
    }
    return f;
  }
  /// Q(f, c') of the joint action leading to column `next_col` with `steps` to go, from the sparse row.
  double q_value(std::uint32_t f, int next_col, int steps) const {
    const Group& g = groups[static_cast<std::size_t>(group_of_col[static_cast<std::size_t>(next_col)])];
    double q = 0;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(g.t, static_cast<Eigen::Index>(f)); it;
         ++it) {
      q += it.value() * (reward[it.col()] + gamma * v[static_cast<std::size_t>(steps - 1)](it.col(), next_col));
    }
    return q;
  }
  /// The best joint action's column from `col` in fire state `f` with `steps` to go (first of equals); its
  /// value into `value` when given.
  int best_action(int col, std::uint32_t f, int steps, double* value) const {
    int best = -1;
    double best_q = -std::numeric_limits<double>::infinity();
    for (const int next : joint_actions(col)) {
      const double q = q_value(f, next, steps);
      if (q > best_q + 1e-12) {
        best_q = q;
        best = next;
      }
    }
    if (value) {
      *value = best_q;
    }
    return best;
  }
};

OptimalPlanner::OptimalPlanner(std::shared_ptr<const World> world) : Planner("optimal", std::move(world)) {
  auto& p = params();
  p.declare_double("d", 50.0, 0.0, 10000.0, "fire spread distance of the model, m (paper: 50)");
  p.declare_double("p", 0.05, 0.0, 1.0, "ignition probability per burning neighbour (paper: 0.05)");
  p.declare_double("gamma", 1.0, 0.0, 1.0, "discount (1: total reward over the horizon, the paper's metric)");
  p.declare_int("horizon", 20, 1, 1000, "planning horizon, steps (paper: 20)");
  p.declare_int("max_joint_states", 1000000, 1, 1000000000, "largest |V|^n x 2^B solved");
  p.declare_int("max_fire_buildings", 16, 0, 24, "largest number of flammable buildings B");
  p.declare_int("max_memory_mb", 1024, 1, 65536, "largest memory for the kept value functions, MB");
}

OptimalPlanner::~OptimalPlanner() = default;

namespace {

// Digit i of a joint position is agent i's vertex (base |V|).
int agent_vertex_of(std::int64_t jp, int agent, int vertices) {
  for (int i = 0; i < agent; ++i) {
    jp /= vertices;
  }
  return static_cast<int>(jp % vertices);
}

}  // namespace

std::string OptimalPlanner::prepare(int agents) {
  if (model_ && model_->agents == agents && model_->params_version == params().version()) {
    return {};
  }
  model_.reset();
  auto m = std::make_unique<Model>();
  m->agents = agents;
  m->params_version = params().version();
  m->vertices = world().size();
  m->gamma = params().get_double("gamma");
  index_fire_buildings(*m);
  const std::string too_large = check_size(*m);
  if (!too_large.empty()) {
    return too_large;
  }
  m->positions = static_cast<std::int64_t>(std::pow(static_cast<double>(m->vertices), agents));
  group_columns(*m);
  build_transitions(*m, ignition_probabilities(*m));
  build_moves(*m);
  build_rewards(*m);
  const auto fire_states = static_cast<Eigen::Index>(1U << m->bits);
  m->v.push_back(Eigen::MatrixXd::Zero(fire_states, static_cast<Eigen::Index>(m->positions)));
  model_ = std::move(m);
  return {};
}

void OptimalPlanner::index_fire_buildings(Model& m) const {
  const World& w = world();
  m.bit_of_vertex.assign(static_cast<std::size_t>(w.size()), -1);
  for (int b : w.buildings()) {
    if (w.vertex(b).flammable) {
      m.bit_of_vertex[static_cast<std::size_t>(b)] = static_cast<int>(m.fire_vertex.size());
      m.fire_vertex.push_back(b);
    }
  }
  m.bits = static_cast<int>(m.fire_vertex.size());
}

std::string OptimalPlanner::check_size(const Model& m) const {
  const World& w = world();
  const double d = params().get_double("d");
  const double p = params().get_double("p");
  const int horizon = static_cast<int>(params().get_int("horizon"));
  const double positions = std::pow(static_cast<double>(w.size()), m.agents);
  const double states = positions * std::ldexp(1.0, m.bits);
  std::ostringstream size;
  size << "optimal: joint state space " << w.size() << "^" << m.agents << " positions x 2^" << m.bits
       << " fire states = " << states << " states";
  if (m.bits > params().get_int("max_fire_buildings")) {
    return size.str() + ": " + std::to_string(m.bits) +
           " flammable buildings exceed max_fire_buildings = " + params().get_string("max_fire_buildings");
  }
  if (states > static_cast<double>(params().get_int("max_joint_states"))) {
    return size.str() + " exceeds max_joint_states = " + params().get_string("max_joint_states");
  }
  if (d > w.near_radius_m() && p > 0 && m.bits > 1) {
    return "optimal: d = " + params().get_string("d") + " m exceeds the world's near radius";
  }
  const double memory_mb = states * 8.0 * (horizon + 3) / (1024.0 * 1024.0);
  if (memory_mb > static_cast<double>(params().get_int("max_memory_mb"))) {
    std::ostringstream os;
    os << "optimal: " << states << " states x " << horizon + 1 << " value functions need " << memory_mb
       << " MB, more than max_memory_mb = " << params().get_int("max_memory_mb");
    return os.str();
  }
  return {};
}

void OptimalPlanner::group_columns(Model& m) {
  // Occupancy mask per joint position; columns sorted by mask so each group is a contiguous block.
  std::vector<std::uint32_t> mask_of(static_cast<std::size_t>(m.positions), 0);
  for (std::int64_t jp = 0; jp < m.positions; ++jp) {
    std::uint32_t mask = 0;
    for (int i = 0; i < m.agents; ++i) {
      const int bit = m.bit_of_vertex[static_cast<std::size_t>(agent_vertex_of(jp, i, m.vertices))];
      if (bit >= 0) {
        mask |= 1U << bit;
      }
    }
    mask_of[static_cast<std::size_t>(jp)] = mask;
  }
  m.position_of_col.resize(static_cast<std::size_t>(m.positions));
  for (std::int64_t jp = 0; jp < m.positions; ++jp) {
    m.position_of_col[static_cast<std::size_t>(jp)] = static_cast<int>(jp);
  }
  std::stable_sort(m.position_of_col.begin(), m.position_of_col.end(), [&](int a, int b) {
    return mask_of[static_cast<std::size_t>(a)] < mask_of[static_cast<std::size_t>(b)];
  });
  m.col_of.resize(static_cast<std::size_t>(m.positions));
  m.group_of_col.resize(static_cast<std::size_t>(m.positions));
  for (int c = 0; c < static_cast<int>(m.positions); ++c) {
    const int jp = m.position_of_col[static_cast<std::size_t>(c)];
    m.col_of[static_cast<std::size_t>(jp)] = c;
    const std::uint32_t mask = mask_of[static_cast<std::size_t>(jp)];
    if (m.groups.empty() || m.groups.back().mask != mask) {
      m.groups.push_back({mask, c, 0, {}});
    }
    ++m.groups.back().count;
    m.group_of_col[static_cast<std::size_t>(c)] = static_cast<int>(m.groups.size()) - 1;
  }
}

std::vector<double> OptimalPlanner::ignition_probabilities(const Model& m) const {
  // Fire neighbours as bit masks, then q[f * bits + b] = Pr(b ignites | fire state f) for unburnt b.
  const double d = params().get_double("d");
  const double p = params().get_double("p");
  std::vector<std::uint32_t> near_mask(static_cast<std::size_t>(m.bits), 0);
  for (int bit = 0; bit < m.bits; ++bit) {
    for (const NearBuilding& nb : world().near_buildings(m.fire_vertex[static_cast<std::size_t>(bit)])) {
      if (nb.distance_m > d) {
        break;
      }
      const int other = m.bit_of_vertex[static_cast<std::size_t>(nb.vertex)];
      if (other >= 0) {
        near_mask[static_cast<std::size_t>(bit)] |= 1U << other;
      }
    }
  }
  const auto fire_states = static_cast<std::uint32_t>(1U << m.bits);
  std::vector<double> q(static_cast<std::size_t>(fire_states) * static_cast<std::size_t>(std::max(1, m.bits)),
                        0.0);
  for (std::uint32_t f = 0; f < fire_states; ++f) {
    for (int bit = 0; bit < m.bits; ++bit) {
      if (f >> bit & 1U) {
        continue;
      }
      const int burning_near = std::popcount(f & near_mask[static_cast<std::size_t>(bit)]);
      q[f * static_cast<std::size_t>(m.bits) + static_cast<std::size_t>(bit)] = std::min(1.0, p * burning_near);
    }
  }
  return q;
}

void OptimalPlanner::build_transitions(Model& m, const std::vector<double>& q) {
  // Per group, T_M(f, f'): the fire course when the buildings of mask M are being put out.
  const auto fire_states = static_cast<std::uint32_t>(1U << m.bits);
  const auto q_of = [&](std::uint32_t f, int bit) {
    return q[f * static_cast<std::size_t>(m.bits) + static_cast<std::size_t>(bit)];
  };
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<int> random_bits;
  for (Model::Group& g : m.groups) {
    triplets.clear();
    for (std::uint32_t f = 0; f < fire_states; ++f) {
      std::uint32_t base = f & ~g.mask;
      random_bits.clear();
      for (int bit = 0; bit < m.bits; ++bit) {
        if ((f >> bit & 1U) || (g.mask >> bit & 1U)) {
          continue;
        }
        if (q_of(f, bit) >= 1.0) {
          base |= 1U << bit;
        } else if (q_of(f, bit) > 0) {
          random_bits.push_back(bit);
        }
      }
      for (std::uint32_t s = 0; s < (1U << random_bits.size()); ++s) {
        std::uint32_t next = base;
        double prob = 1.0;
        for (std::size_t k = 0; k < random_bits.size(); ++k) {
          const double qb = q_of(f, random_bits[k]);
          if (s >> k & 1U) {
            next |= 1U << random_bits[k];
            prob *= qb;
          } else {
            prob *= 1.0 - qb;
          }
        }
        triplets.emplace_back(static_cast<int>(f), static_cast<int>(next), prob);
      }
    }
    g.t.resize(static_cast<Eigen::Index>(fire_states), static_cast<Eigen::Index>(fire_states));
    g.t.setFromTriplets(triplets.begin(), triplets.end());
    g.t.makeCompressed();
  }
}

void OptimalPlanner::build_moves(Model& m) const {
  // Single-agent moves per column and agent: stay first, then the neighbours.
  const World& w = world();
  m.move_offset.assign(static_cast<std::size_t>(m.agents),
                       std::vector<int>(static_cast<std::size_t>(m.positions) + 1, 0));
  m.move_col.assign(static_cast<std::size_t>(m.agents), {});
  for (int c = 0; c < static_cast<int>(m.positions); ++c) {
    const std::int64_t jp = m.position_of_col[static_cast<std::size_t>(c)];
    std::int64_t x = jp;
    std::int64_t stride = 1;
    for (int i = 0; i < m.agents; ++i) {
      const int v = static_cast<int>(x % w.size());
      x /= w.size();
      auto& cols = m.move_col[static_cast<std::size_t>(i)];
      cols.push_back(c);
      for (const Neighbour& nb : w.neighbours(v)) {
        cols.push_back(m.col_of[static_cast<std::size_t>(jp + stride * (nb.vertex - v))]);
      }
      m.move_offset[static_cast<std::size_t>(i)][static_cast<std::size_t>(c) + 1] = static_cast<int>(cols.size());
      stride *= w.size();
    }
  }
}

void OptimalPlanner::build_rewards(Model& m) const {
  // Reward of each fire state: 1 - burning area / total area.
  const auto fire_states = static_cast<std::uint32_t>(1U << m.bits);
  m.reward.resize(static_cast<Eigen::Index>(fire_states));
  const double total = world().total_building_area_m2();
  for (std::uint32_t f = 0; f < fire_states; ++f) {
    double area = 0;
    for (int bit = 0; bit < m.bits; ++bit) {
      if (f >> bit & 1U) {
        area += world().vertex(m.fire_vertex[static_cast<std::size_t>(bit)]).area_m2;
      }
    }
    m.reward[static_cast<Eigen::Index>(f)] = total > 0 ? 1.0 - area / total : 1.0;
  }
}

int OptimalPlanner::sweep_to(int k, const Deadline& deadline) {
  Model& m = *model_;
  const auto cols = static_cast<Eigen::Index>(m.positions);
  Eigen::MatrixXd u(m.reward.size(), cols);
  while (static_cast<int>(m.v.size()) - 1 < k) {
    if (deadline.is_expired()) {
      break;
    }
    Eigen::MatrixXd w = m.gamma * m.v.back();
    w.colwise() += m.reward;
    for (const Model::Group& g : m.groups) {
      u.middleCols(g.start, g.count).noalias() = g.t * w.middleCols(g.start, g.count);
    }
    Eigen::MatrixXd next(m.reward.size(), cols);
    for (std::size_t i = 0; i < m.move_offset.size(); ++i) {
      const std::vector<int>& offset = m.move_offset[i];
      const std::vector<int>& to = m.move_col[i];
      for (Eigen::Index c = 0; c < cols; ++c) {
        const int begin = offset[static_cast<std::size_t>(c)];
        const int end = offset[static_cast<std::size_t>(c) + 1];
        auto out = next.col(c);
        out = u.col(to[static_cast<std::size_t>(begin)]);
        for (int a = begin + 1; a < end; ++a) {
          out = out.cwiseMax(u.col(to[static_cast<std::size_t>(a)]));
        }
      }
      u.swap(next);
    }
    next.swap(u);  // the result of the last agent
    m.v.push_back(std::move(next));
  }
  return static_cast<int>(m.v.size()) - 1;
}

double OptimalPlanner::optimal_value(const State& state, int horizon, std::string* error) {
  const std::string why = prepare(state.agent_count());
  if (!why.empty()) {
    if (error) {
      *error = why;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
  sweep_to(horizon, Deadline::never());
  const Model& m = *model_;
  return m.v[static_cast<std::size_t>(horizon)](static_cast<Eigen::Index>(m.fire_state(state)),
                                                m.column_of(state.agent_vertex));
}

Plan OptimalPlanner::solve(const State& state, const Deadline& deadline) {
  Plan plan;
  plan.agents.resize(state.agent_vertex.size());
  const std::string why = prepare(state.agent_count());
  if (!why.empty()) {
    plan.status = PlannerStatus::kInvalidInput;
    plan.message = why;
    return plan;  // greedy fallback
  }
  const int horizon = static_cast<int>(params().get_int("horizon"));
  const int wanted = state.steps_left > 0 ? std::min(state.steps_left, horizon) : horizon;
  const int available = sweep_to(wanted, deadline);
  const Model& m = *model_;
  plan.model_size.states = m.states();
  plan.model_size.sweeps = available;  // sweeps of the model used (this call may have run fewer)
  plan.model_size.models = 1;
  if (available < 1) {
    plan.status = PlannerStatus::kTimeout;
    plan.message = "optimal: no sweep finished before the deadline";
    return plan;
  }
  const int k = std::min(wanted, available);
  plan.status = k == wanted ? PlannerStatus::kExact : PlannerStatus::kTimeout;
  if (k < wanted) {
    plan.message = "optimal: acted on a " + std::to_string(k) + "-step horizon, deadline passed";
  }
  const int col = m.column_of(state.agent_vertex);
  const std::uint32_t f = m.fire_state(state);
  const std::vector<int> next = m.position_of(m.best_action(col, f, k, &plan.expected_value));
  for (std::size_t i = 0; i < next.size(); ++i) {
    plan.agents[i].next_vertex = next[i];
  }
  roll_out_targets(col, f, k, plan);
  return plan;
}

void OptimalPlanner::roll_out_targets(int col, std::uint32_t f, int steps, Plan& plan) const {
  // Targets: roll the policy out on the most likely fire course (no new ignitions).
  const Model& m = *model_;
  for (int step = steps; step >= 1; --step) {
    const int chosen = m.best_action(col, f, step, nullptr);
    const std::vector<int> pos = m.position_of(chosen);
    for (std::size_t i = 0; i < pos.size(); ++i) {
      const int bit = m.bit_of_vertex[static_cast<std::size_t>(pos[i])];
      if (bit >= 0 && (f >> bit & 1U)) {
        auto& t = plan.agents[i].targets;
        if (std::find(t.begin(), t.end(), pos[i]) == t.end()) {
          t.push_back(pos[i]);
        }
      }
    }
    f &= ~m.groups[static_cast<std::size_t>(m.group_of_col[static_cast<std::size_t>(chosen)])].mask;
    col = chosen;
    if (f == 0) {
      break;
    }
  }
}

}  // namespace rcrs::planner
