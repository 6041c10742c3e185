#include "planner/spatap_ext_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "planner/greedy_planner.h"
#include "planner/model_cache.h"
#include "planner/shortest_paths.h"
#include "planner/spatap_planner.h"
#include "planner/task_clustering.h"

namespace rcrs::planner {

struct SpatapExtPlanner::Config {
  LocalModelOptions local;
  double gamma = 0.95;
  double tau = 0.1;
  double d_c = 30;
  bool clustering = true;
  bool presence_mass = true;
  bool priority_order = true;
  bool multi = true;
  double water = kRcrsWaterPerAgentStep;
  bool optimal_assignment = true;
  bool cluster_share = true;
  bool target_share = false;
  int cluster_k = 0;
  double spray_range_mm = 0;
  double score_discount = 0.5;
  bool cluster_values = false;
};

struct SpatapExtPlanner::TargetSlots {
  std::vector<int> capacity;   // per building, agents its water need calls for
  std::vector<int> load;       // per building, agents matched to it so far
  std::vector<double> reward;  // per vertex, the current cluster's task rewards (0 elsewhere)
};

struct SpatapExtPlanner::AgentModel {
  std::shared_ptr<const CachedAgentModel> base;  // model, values without presence mass, occupancy
  StaticTaskValues with_presence;                // values with the presence factor (has_factor)
  Eigen::MatrixXd factor;
  bool has_factor = false;
  const LocalModel& model() const { return base->model; }
  const StaticTaskValues& values() const { return has_factor ? with_presence : base->values; }
  Eigen::VectorXd w;                           // value of each first move
  std::vector<std::pair<int, double>> ranked;  // (node, score) in priority order
};

std::vector<int> coordinate_targets(const std::vector<std::vector<std::pair<int, double>>>& lists,
                                    const std::vector<int>& capacity, std::vector<int>& load) {
  const std::size_t n = lists.size();
  std::vector<int> assigned(n, -1);
  std::size_t longest = 0;
  for (const auto& l : lists) {
    longest = std::max(longest, l.size());
  }
  for (std::size_t round = 0; round < longest; ++round) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < n; ++i) {
      if (assigned[i] == -1 && round < lists[i].size()) {
        order.push_back(i);
      }
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return lists[a][round].second > lists[b][round].second;
    });
    for (std::size_t i : order) {
      const int task = lists[i][round].first;
      if (load[static_cast<std::size_t>(task)] < capacity[static_cast<std::size_t>(task)]) {
        ++load[static_cast<std::size_t>(task)];
        assigned[i] = task;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (assigned[i] == -1 && !lists[i].empty()) {
      assigned[i] = lists[i].front().first;
      ++load[static_cast<std::size_t>(assigned[i])];
    }
  }
  return assigned;
}

namespace {

// Residual graph of a min-cost flow (successive shortest paths, SPFA), for assign_targets. Costs are integers:
// with floating-point costs, a zero-cost cycle of the residual graph (two agents with equal scores swapping
// tasks) can add up to a tiny negative number, SPFA then relaxes around it forever and its queue grew to
// gigabytes on Sakae (48 brigades, 1,810 nodes).
struct FlowGraph {
  struct Arc {
    int to;
    int cap;
    std::int64_t cost;
  };
  std::vector<Arc> arcs;
  std::vector<int> from;  // per arc, its tail (the arcs out of a node, in the order added, come from it)
  // The arcs out of each node as compressed rows (out_arcs[out_start[u] .. out_start[u + 1]]), in the order
  // they were added: built once, by the first augment, instead of one vector per node.
  std::vector<int> out_start;
  std::vector<int> out_arcs;
  int nodes = 0;
  // augment's work space, kept between its calls.
  std::vector<std::int64_t> dist;
  std::vector<int> via;
  std::vector<std::uint8_t> queued;
  std::vector<int> ring;
  explicit FlowGraph(int n) : nodes(n) {}
  void add(int a, int b, int cap, std::int64_t cost) {
    from.push_back(a);
    arcs.push_back({b, cap, cost});
    from.push_back(b);
    arcs.push_back({a, 0, -cost});
  }
  // The arcs out of node u (after rows()).
  std::span<const int> out(std::size_t u) const {
    return {out_arcs.data() + out_start[u], out_arcs.data() + out_start[u + 1]};
  }
  // Builds the rows (a counting sort of the arcs by tail, stable): once, after the last add().
  void rows() {
    if (!out_start.empty()) return;
    out_start.assign(static_cast<std::size_t>(nodes) + 1, 0);
    for (const int a : from) ++out_start[static_cast<std::size_t>(a) + 1];
    for (std::size_t u = 0; u < static_cast<std::size_t>(nodes); ++u) out_start[u + 1] += out_start[u];
    out_arcs.resize(arcs.size());
    std::vector<int> fill(out_start.begin(), out_start.end() - 1);
    for (std::size_t e = 0; e < from.size(); ++e) {
      out_arcs[static_cast<std::size_t>(fill[static_cast<std::size_t>(from[e])]++)] = static_cast<int>(e);
    }
  }
  // One least-cost augmenting path from s to t (ties: the first found in arc order); false when none. The
  // queue holds each node at most once (memory O(nodes)); the relaxation count is capped at nodes x arcs
  // (Bellman-Ford's bound), so even a broken invariant cannot make it run forever.
  bool augment(int s, int t) {
    rows();
    const auto n = static_cast<std::size_t>(nodes);
    constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max();
    dist.assign(n, kInf);
    via.assign(n, -1);
    queued.assign(n, 0);
    // FIFO ring: a node is queued at most once at a time, so n slots suffice.
    ring.resize(n);
    std::size_t head = 0;
    std::size_t size = 0;
    const auto push = [&](int v) {
      ring[(head + size) % n] = v;
      ++size;
    };
    push(s);
    dist[static_cast<std::size_t>(s)] = 0;
    queued[static_cast<std::size_t>(s)] = 1;
    std::size_t budget = n * (arcs.size() + 1);
    while (size > 0) {
      const auto u = static_cast<std::size_t>(ring[head]);
      head = (head + 1) % n;
      --size;
      queued[u] = 0;
      for (int e : out(u)) {
        const Arc& a = arcs[static_cast<std::size_t>(e)];
        const auto v = static_cast<std::size_t>(a.to);
        if (a.cap > 0 && dist[u] + a.cost < dist[v]) {
          if (budget-- == 0) return false;
          dist[v] = dist[u] + a.cost;
          via[v] = e;
          if (!queued[v]) {
            queued[v] = 1;
            push(a.to);
          }
        }
      }
    }
    if (via[static_cast<std::size_t>(t)] == -1) {
      return false;
    }
    for (int v = t; v != s;) {
      const int e = via[static_cast<std::size_t>(v)];
      --arcs[static_cast<std::size_t>(e)].cap;
      ++arcs[static_cast<std::size_t>(e ^ 1)].cap;
      v = arcs[static_cast<std::size_t>(e ^ 1)].to;
    }
    return true;
  }
};

// A score as an integer cost unit: 2^32 units for the largest score (scores closer than 2.3e-10 of the largest
// count as equal; ties go to arc order, i.e. list order).
constexpr double kScoreUnits = 4294967296.0;

}  // namespace

std::vector<int> assign_targets(const std::vector<std::vector<std::pair<int, double>>>& lists,
                                const std::vector<int>& capacity, std::vector<int>& load, bool spares_open) {
  const int n = static_cast<int>(lists.size());
  std::vector<int> task_ids;  // local task index -> task id
  // Task id -> local task index: per-thread scratch, all -1 between calls (the guard clears what was set).
  thread_local std::vector<int> local;
  if (local.size() < capacity.size()) local.resize(capacity.size(), -1);
  struct Clear {
    const std::vector<int>& ids;
    ~Clear() {
      for (const int t : ids) local[static_cast<std::size_t>(t)] = -1;
    }
  } clear{task_ids};
  double top = 0.0;
  for (const auto& l : lists) {
    for (const auto& [task, score] : l) {
      top = std::max(top, std::abs(score));
      if (local[static_cast<std::size_t>(task)] == -1) {
        local[static_cast<std::size_t>(task)] = static_cast<int>(task_ids.size());
        task_ids.push_back(task);
      }
    }
  }
  const double unit = top > 0 && std::isfinite(top) ? kScoreUnits / top : 0.0;
  const auto cost_of = [&](double score) {
    return std::isfinite(score) ? static_cast<std::int64_t>(std::llround(score * unit)) : std::int64_t{0};
  };
  // Cardinality first: one more placed agent outweighs any sum of score differences.
  const std::int64_t big = (static_cast<std::int64_t>(n) + 1) * 2 * static_cast<std::int64_t>(kScoreUnits) + 1;
  const int tasks = static_cast<int>(task_ids.size());
  const int source = n + tasks;
  const int sink = source + 1;
  FlowGraph g(sink + 1);
  for (int i = 0; i < n; ++i) {
    g.add(source, i, 1, 0);
    for (const auto& [task, score] : lists[static_cast<std::size_t>(i)]) {
      g.add(i, n + local[static_cast<std::size_t>(task)], 1, -(big + cost_of(score)));
    }
  }
  for (int j = 0; j < tasks; ++j) {
    const auto t = static_cast<std::size_t>(task_ids[static_cast<std::size_t>(j)]);
    const int free = capacity[t] - load[t];
    if (free > 0) {
      g.add(n + j, sink, free, 0);
    }
  }
  while (g.augment(source, sink)) {
  }
  g.rows();
  std::vector<int> assigned(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    for (int e : g.out(static_cast<std::size_t>(i))) {
      const auto& a = g.arcs[static_cast<std::size_t>(e)];
      if ((e & 1) == 0 && a.to >= n && a.to < source && a.cap == 0) {
        assigned[static_cast<std::size_t>(i)] = task_ids[static_cast<std::size_t>(a.to - n)];
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    auto& x = assigned[static_cast<std::size_t>(i)];
    if (x == -1 && !spares_open && !lists[static_cast<std::size_t>(i)].empty()) {
      x = lists[static_cast<std::size_t>(i)].front().first;  // spare: join the first choice
    }
    if (x != -1) {
      ++load[static_cast<std::size_t>(x)];
    }
  }
  return assigned;
}

SpatapExtPlanner::SpatapExtPlanner(std::shared_ptr<const World> world)
    : Planner("spatap_ext", std::move(world), {.multi_agent_targets = true}), graph_(this->world()) {
  auto& p = params();
  p.declare_int("k", 3, 1, 1000, "dynamic horizon: burning vertices the BFS looks for (paper: 3)");
  p.declare_double("d_c", 30.0, 0.0, 10000.0, "clustering distance, m (ours: 30)");
  p.declare_double("gamma", 0.95, 0.0, 1.0, "discount of the static-task value iteration (ours: 0.95)");
  p.declare_double("tau", 0.1, 1e-6, 100.0,
                   "Boltzmann temperature as a fraction of (max Q - min Q) (ours: 0.1)");
  p.declare_int("horizon", 20, 1, 1000, "fixed horizon when dynamic_horizon is off (paper: 20)");
  p.declare_int("horizon_cap", 100, 1, 10000, "upper bound on every horizon (ours: 100)");
  p.declare_bool("clustering", true, "step 1-2: task clustering and cluster assignment");
  p.declare_bool("pruning", true, "step 3: shortest-path pruning");
  p.declare_bool("dynamic_horizon", true, "step 3: horizon from a BFS until k burning vertices");
  p.declare_bool("presence_mass", true, "step 4: presence mass of the other agents");
  p.declare_bool("priority_order", true,
                 "step 5: act on a DFS priority order of targets (off: on the values)");
  p.declare_bool("optimal_assignment", true,
                 "steps 2-3: match agents to clusters/targets by the largest total score (min-cost flow; "
                 "off: rounds of first choices, higher scores first)");
  p.declare_bool("cluster_share", true,
                 "step 2: an agent's score for a cluster is its reward per agent slot (reward / capacity)");
  p.declare_bool("target_share", false,
                 "step 3: an agent's score for a fire is its reward per agent slot (reward / capacity): area saved "
                 "per spray, so a near brigade is not drawn from a small young fire to a big hot one (ours)");
  p.declare_int("cluster_k", 0, 0, 1000,
                "step 3: inside a cluster the BFS looks for min(cluster size, cluster_k) burning vertices, at "
                "least k, so every fire of a small cluster is a candidate (0: k; ours: 16)");
  p.declare_double("spray_range", 0.0, 0.0, 100000.0,
                   "step 3: a fire whose centroid is within this many metres of the agent's area counts 0 moves "
                   "in its coordination score: it can be sprayed from where the agent stands (0: off; the kernel's "
                   "fire.extinguish.max-distance is 50 m)");
  p.declare_double("score_discount", 0.5, 0.0, 1.0,
                   "coordination score of a task = reward x score_discount^moves to it");
  p.declare_bool("cluster_values", false,
                 "step 2: every agent's clusters are ranked on its values with presence mass, in priority order "
                 "(the paper's order; on); off (with optimal_assignment): the matching takes them by "
                 "coordination score, which is all it uses of them but for the order of equal scores, and only "
                 "the agents it leaves spare rank on their values with presence mass to choose the cluster they "
                 "join: the same plans for less work (ours: off)");
}

SpatapExtPlanner::Config SpatapExtPlanner::read_config() const {
  const auto& p = params();
  Config c;
  c.local.k = static_cast<int>(p.get_int("k"));
  c.local.dynamic_horizon = p.get_bool("dynamic_horizon");
  c.local.horizon = static_cast<int>(p.get_int("horizon"));
  c.local.horizon_cap = static_cast<int>(p.get_int("horizon_cap"));
  c.local.pruning = p.get_bool("pruning");
  c.gamma = p.get_double("gamma");
  c.tau = p.get_double("tau");
  c.d_c = p.get_double("d_c");
  c.clustering = p.get_bool("clustering");
  c.presence_mass = p.get_bool("presence_mass");
  c.priority_order = p.get_bool("priority_order");
  c.multi = common().multi_agent_targets;
  c.water = common().water_per_agent_step;
  c.optimal_assignment = p.get_bool("optimal_assignment");
  c.score_discount = p.get_double("score_discount");
  c.cluster_share = p.get_bool("cluster_share");
  c.target_share = p.get_bool("target_share");
  c.cluster_k = static_cast<int>(p.get_int("cluster_k"));
  c.cluster_values = p.get_bool("cluster_values");
  c.spray_range_mm = p.get_double("spray_range") * 1000.0;
  return c;
}

namespace {

using RankedLists = std::vector<std::vector<std::pair<int, double>>>;

// The tasks: burning buildings of positive weight.
std::vector<int> burning_tasks(const World& world, const State& state) {
  std::vector<int> tasks;
  for (int b : world.buildings()) {
    if (state.is_burning(b) && state.weight(b) > 0) {
      tasks.push_back(b);
    }
  }
  return tasks;
}

// Matches agents to tasks by the configured rule (steps 2 and 3).
std::vector<int> match(const RankedLists& lists, const std::vector<int>& capacity, std::vector<int>& load,
                       bool optimal) {
  return optimal ? assign_targets(lists, capacity, load) : coordinate_targets(lists, capacity, load);
}

// Undoes a NodeGraph's cluster contraction when it goes out of scope (also when a step throws), so no call
// leaves the graph contracted for the next.
class ContractedGraph {
 public:
  ContractedGraph(NodeGraph& graph, const std::vector<std::vector<int>>& clusters) : graph_(graph) {
    graph_.set_clusters(clusters);
  }
  ~ContractedGraph() { graph_.set_clusters({}); }
  ContractedGraph(const ContractedGraph&) = delete;
  ContractedGraph& operator=(const ContractedGraph&) = delete;

 private:
  NodeGraph& graph_;
};

}  // namespace

bool SpatapExtPlanner::build_models(const State& state, const std::vector<int>& agents,
                                    const std::vector<double>& reward, const Config& c,
                                    const Deadline& deadline, std::vector<AgentModel>& out, ModelSize& size,
                                    bool solved) {
  out.clear();
  out.resize(agents.size());
  // Every input but the agent's node is the same for the whole level: one key for all of them.
  const auto context = std::make_shared<const ModelContext>(graph_, reward, c.local, c.gamma, c.tau,
                                                            c.presence_mass && agents.size() > 1, solved);
  ModelCache& cache = model_cache();
  for (std::size_t j = 0; j < agents.size(); ++j) {
    if (deadline.is_expired()) {
      return false;
    }
    AgentModel& a = out[j];
    const int start = graph_.node_of(state.agent_vertex[static_cast<std::size_t>(agents[j])]);
    a.base = cache.get(context, graph_, start, reward, c.local, c.gamma, c.tau, scratch_);
    size.states += a.model().size();
    if (solved) size.sweeps += a.model().horizon;
    ++size.models;
  }
  return true;
}

bool SpatapExtPlanner::apply_presence_mass(const Config& c, const Deadline& deadline,
                                           std::vector<AgentModel>& models, ModelSize& size,
                                           const std::vector<char>* only) {
  int max_h = 0;
  for (const AgentModel& a : models) {
    max_h = std::max(max_h, a.model().horizon);
  }
  field_.reset(graph_.node_count(), max_h);
  for (const AgentModel& a : models) {
    if (deadline.is_expired()) {
      return false;
    }
    field_.add(a.model(), a.base->occupancy);  // the cache built the occupancy with the model
  }
  for (std::size_t j = 0; j < models.size(); ++j) {
    if (only != nullptr && (*only)[j] == 0) continue;
    AgentModel& a = models[j];
    if (deadline.is_expired()) {
      return false;
    }
    const double f = presence_scale(a.model(), a.values());
    a.factor = presence_factor(a.model(), a.base->occupancy, field_, f);
    a.with_presence = solve_static_tasks(a.model(), c.gamma, &a.factor);
    a.has_factor = true;
    size.sweeps += a.model().horizon;
  }
  return true;
}

std::vector<std::pair<int, double>> SpatapExtPlanner::scored(const Config& c, const LocalModel& m,
                                                             const std::vector<int>& hops,
                                                             const std::vector<int>& order) const {
  const int at = m.node[static_cast<std::size_t>(m.start)];
  const auto in_range = [&](int node) {
    return c.spray_range_mm > 0 && at < world().size() && node < world().size() && world().is_building(node) &&
           world().centroid_distance_mm(at, node) <= c.spray_range_mm;
  };
  std::vector<std::pair<int, double>> out;
  for (int t : order) {
    int h = hops[static_cast<std::size_t>(t)];
    if (h < 0) {
      continue;
    }
    if (in_range(m.node[static_cast<std::size_t>(t)])) {
      h = 0;  // sprayed from where it stands
    }
    // The coordination score: reward discounted per move by score_discount.
    out.emplace_back(m.node[static_cast<std::size_t>(t)], m.reward[t] * std::pow(c.score_discount, h));
  }
  return out;
}

void SpatapExtPlanner::rank_tasks(const Config& c, AgentModel& a) const {
  const LocalModel& m = a.model();
  a.w = m.horizon > 0 ? move_values(m, a.values(), m.horizon, c.gamma, a.has_factor ? &a.factor : nullptr)
                      : m.reward;
  std::vector<int> computed;
  const std::vector<int>& hops = hops_of(m, computed);
  std::vector<int> order;
  if (c.priority_order) {
    order = priority_order(m, a.w);
  } else {
    // Acting on the values: tasks ranked by the value of reaching them (reward discounted by gamma).
    order = m.tasks;
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
      const int hx = hops[static_cast<std::size_t>(x)];
      const int hy = hops[static_cast<std::size_t>(y)];
      return m.reward[x] * std::pow(c.gamma, hx) > m.reward[y] * std::pow(c.gamma, hy);
    });
  }
  a.ranked = scored(c, m, hops, order);
}

bool SpatapExtPlanner::solve_level(const State& state, const std::vector<int>& agents,
                                   const std::vector<double>& reward, const Config& c,
                                   const Deadline& deadline, std::vector<AgentModel>& out, ModelSize& size) {
  if (!build_models(state, agents, reward, c, deadline, out, size)) {
    return false;
  }
  if (c.presence_mass && agents.size() > 1 && !apply_presence_mass(c, deadline, out, size)) {
    return false;
  }
  for (AgentModel& a : out) {
    rank_tasks(c, a);
  }
  return true;
}

bool SpatapExtPlanner::assign_clusters(const State& state, const std::vector<std::vector<int>>& clusters,
                                       const Config& c, const Deadline& deadline, Plan& plan,
                                       std::vector<int>& cluster_of_agent) {
  const int n = state.agent_count();
  const int base = world().size();
  std::vector<AgentModel> level1;
  const ContractedGraph contracted(graph_, clusters);
  std::vector<double> reward(static_cast<std::size_t>(graph_.node_count()), 0.0);
  std::vector<int> capacity(static_cast<std::size_t>(graph_.node_count()), 0);
  for (std::size_t ci = 0; ci < clusters.size(); ++ci) {
    const auto node = static_cast<std::size_t>(base) + ci;
    for (int b : clusters[ci]) {
      reward[node] += task_reward(world(), state, b);
      capacity[node] += target_capacity(state, b, c.multi, c.water);
    }
  }
  std::vector<int> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), 0);
  Config c1 = c;
  c1.local.total_tasks = static_cast<int>(clusters.size());
  // One agent earns one slot's share of a cluster's reward, not all of it.
  const auto shared = [&](std::vector<std::pair<int, double>> list) {
    if (c.cluster_share) {
      for (auto& [node, score] : list) {
        score /= std::max(1, capacity[static_cast<std::size_t>(node)]);
      }
    }
    return list;
  };
  std::vector<int> load(capacity.size(), 0);
  std::vector<int> assigned;
  if (c.cluster_values || !c.optimal_assignment) {
    if (!solve_level(state, all, reward, c1, deadline, level1, plan.model_size)) {
      return false;
    }
    RankedLists lists;
    for (const AgentModel& a : level1) {
      lists.push_back(shared(a.ranked));
    }
    assigned = match(lists, capacity, load, c.optimal_assignment);
  } else {
    // By coordination score: the models' shapes and rewards are all the matching needs, so they are kept
    // unsolved (no values, no occupancy).
    if (!build_models(state, all, reward, c1, deadline, level1, plan.model_size, /*solved=*/false)) {
      return false;
    }
    RankedLists lists;
    for (const AgentModel& a : level1) {
      std::vector<int> computed;
      lists.push_back(shared(scored(c1, a.model(), hops_of(a.model(), computed), a.model().tasks)));
      std::sort(lists.back().begin(), lists.back().end(), [](const auto& x, const auto& y) {
        return x.second > y.second || (x.second == y.second && x.first < y.first);
      });
    }
    assigned = assign_targets(lists, capacity, load, /*spares_open=*/true);
    // The agents the matching left spare join a cluster by their values with the others' presence mass,
    // ranked in priority order, as every agent does with cluster_values: every agent's model is solved for
    // the presence field.
    std::vector<char> spare(assigned.size(), 0);
    bool any = false;
    for (std::size_t i = 0; i < assigned.size(); ++i) {
      spare[i] = assigned[i] == -1 && !lists[i].empty() ? 1 : 0;
      any = any || spare[i] != 0;
    }
    if (any) {
      ModelSize again;
      if (!build_models(state, all, reward, c1, deadline, level1, again)) {
        return false;
      }
      plan.model_size.sweeps += again.sweeps;
      if (c.presence_mass && n > 1 && !apply_presence_mass(c1, deadline, level1, plan.model_size, &spare)) {
        return false;
      }
      for (std::size_t i = 0; i < assigned.size(); ++i) {
        if (spare[i] == 0) continue;
        rank_tasks(c1, level1[i]);
        if (!level1[i].ranked.empty()) assigned[i] = level1[i].ranked.front().first;
      }
    }
  }
  for (std::size_t i = 0; i < assigned.size(); ++i) {
    cluster_of_agent[i] = assigned[i] >= base ? assigned[i] - base : -1;
    plan.agents[i].cluster = cluster_of_agent[i];
  }
  return true;
}

bool SpatapExtPlanner::plan_cluster(const State& state, const std::vector<int>& cluster,
                                    const std::vector<int>& members, const Config& c, const Deadline& deadline,
                                    TargetSlots& slots, Plan& plan) {
  for (int b : cluster) {
    slots.reward[static_cast<std::size_t>(b)] = task_reward(world(), state, b);
  }
  Config c2 = c;
  c2.local.total_tasks = static_cast<int>(cluster.size());
  // Which fires of the cluster an agent may get must not hang on the adjacency order of one hop tier: with
  // cluster_k the BFS looks for every fire of a small cluster (the buildings of a block are often one hop
  // apart).
  c2.local.k = std::max(c.local.k, std::min(static_cast<int>(cluster.size()), c.cluster_k));
  std::vector<AgentModel> level2;
  const bool done = solve_level(state, members, slots.reward, c2, deadline, level2, plan.model_size);
  for (int b : cluster) {
    slots.reward[static_cast<std::size_t>(b)] = 0.0;
  }
  if (!done) {
    return false;
  }
  RankedLists lists;
  for (const AgentModel& a : level2) {
    lists.push_back(a.ranked);
    if (c.target_share) {
      // Area saved per spray: a fire's reward shared over the agent slots its water need calls for.
      for (auto& [node, score] : lists.back()) {
        score /= std::max(1, slots.capacity[static_cast<std::size_t>(node)]);
      }
    }
  }
  const std::vector<int> assigned = match(lists, slots.capacity, slots.load, c.optimal_assignment);
  for (std::size_t j = 0; j < members.size(); ++j) {
    AgentPlan& out = plan.agents[static_cast<std::size_t>(members[j])];
    if (assigned[j] < 0) {
      head_for_cluster(state.agent_vertex[static_cast<std::size_t>(members[j])], cluster, out);
    } else {
      act_on_target(level2[j], assigned[j], c, out);
    }
  }
  return true;
}

void SpatapExtPlanner::head_for_cluster(int from, const std::vector<int>& cluster, AgentPlan& out) const {
  // The cluster lies beyond the horizon cap: head for its nearest member (shortest path). An unreachable
  // cluster leaves next_vertex -1: the greedy fallback.
  IncrementalDijkstra search(world());
  search.reset(from);
  for (int v = search.next(); v != -1; v = search.next()) {
    if (std::find(cluster.begin(), cluster.end(), v) != cluster.end()) {
      out.targets = {v};
      out.next_vertex = search.first_step_to(v);
      return;
    }
  }
}

void SpatapExtPlanner::act_on_target(const AgentModel& a, int target, const Config& c, AgentPlan& out) {
  const LocalModel& m = a.model();
  out.targets.push_back(target);
  for (const auto& [node, score] : a.ranked) {
    if (node != target) {
      out.targets.push_back(node);
    }
  }
  const auto local_target = static_cast<int>(std::find(m.node.begin(), m.node.end(), target) - m.node.begin());
  int step = first_step_towards(m, local_target, a.w);
  if (!c.priority_order) {
    // Act on the value function; ties towards the target.
    const int toward = step;
    std::vector<int> options{m.start};
    for (const auto& [s, len] : m.adj[static_cast<std::size_t>(m.start)]) {
      options.push_back(s);
    }
    step = options.front();
    for (int o : options) {
      if (a.w[o] > a.w[step] || (a.w[o] == a.w[step] && o == toward)) {
        step = o;
      }
    }
    if (a.w[step] <= 0) {
      step = toward;
    }
  }
  if (step >= 0) {
    out.next_vertex = m.node[static_cast<std::size_t>(step)];
  }
}

Plan SpatapExtPlanner::solve(const State& state, const Deadline& deadline) {
  const Config c = read_config();
  const int n = state.agent_count();
  Plan plan;
  plan.status = PlannerStatus::kApproximate;
  plan.agents.resize(static_cast<std::size_t>(n));
  const std::vector<int> tasks = burning_tasks(world(), state);
  if (tasks.empty()) {
    for (int i = 0; i < n; ++i) {
      plan.agents[static_cast<std::size_t>(i)].next_vertex = state.agent_vertex[static_cast<std::size_t>(i)];
    }
    return plan;
  }
  if (deadline.is_expired()) {
    return plan;  // every agent gets the greedy fallback
  }
  // Steps 1-2: clusters and the cluster of every agent (without clustering: one cluster of all tasks).
  const std::vector<std::vector<int>> clusters =
      c.clustering ? cluster_tasks(world(), tasks, c.d_c) : std::vector<std::vector<int>>{tasks};
  std::vector<int> cluster_of_agent(static_cast<std::size_t>(n), 0);
  if (c.clustering && !assign_clusters(state, clusters, c, deadline, plan, cluster_of_agent)) {
    return plan;
  }
  // Steps 3-5 inside each cluster; target capacities are shared by all clusters' matchings.
  TargetSlots slots;
  slots.capacity.assign(static_cast<std::size_t>(world().size()), 0);
  for (int b : tasks) {
    slots.capacity[static_cast<std::size_t>(b)] = target_capacity(state, b, c.multi, c.water);
  }
  slots.load.assign(slots.capacity.size(), 0);
  slots.reward.assign(slots.capacity.size(), 0.0);
  for (std::size_t g = 0; g < clusters.size(); ++g) {
    std::vector<int> members;
    for (int i = 0; i < n; ++i) {
      if (cluster_of_agent[static_cast<std::size_t>(i)] == static_cast<int>(g)) {
        members.push_back(i);
      }
    }
    if (!members.empty() && !plan_cluster(state, clusters[g], members, c, deadline, slots, plan)) {
      return plan;
    }
  }
  return plan;
}

}  // namespace rcrs::planner
