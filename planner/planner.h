#pragma once
/// @file The planner interface: `plan(state, deadline)` -> status + per-agent targets and next move.
///
/// Contract (OMPL-style): a planner is built for one World (`std::shared_ptr<const World>`, built once per
/// map) and is then called every cycle with a State and a Deadline. `plan` never throws for a bad state or a
/// blown budget:
///  - kExact: the plan is optimal for the full Rescue-SPATAP MMDP (Optimal only);
///  - kApproximate: a complete plan of an approximate method (every other planner, finished in time);
///  - kTimeout: the deadline passed; agents not yet planned got the greedy fallback (so a zero budget still
///    gives a valid plan);
///  - kInvalidInput: the state does not fit the world, or the model is too large (Optimal: message names the
///    joint state-space size and the limit); agents on valid vertices still get a valid (greedy or stay)
///    move, agents on invalid vertices get next_vertex = -1.
/// For every agent, `next_vertex` is its current vertex or a neighbour of it; `targets` is an ordered list of
/// burning buildings it intends to put out (first = current target; may be empty, e.g. no fire or Random).
/// Misconfiguration (unknown parameter, out of range) throws std::invalid_argument at set-up. A planner is
/// deterministic for its `seed` parameter and the sequence of calls. Planners are not thread-safe (each
/// thread uses its own instance). Logging goes to an optional injected sink (silent by default).
///
/// Every planner has the shared parameters of CommonParams (declared by the base, read once per plan() into
/// common()); a planner adds its own in its constructor and reads them in solve().

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "planner/parameters.h"
#include "planner/state.h"
#include "planner/world.h"

namespace rcrs::planner {

/// Outcome of one plan() call (OMPL's PlannerStatus).
enum class PlannerStatus : std::uint8_t { kExact, kApproximate, kTimeout, kInvalidInput };

/// "exact", "approximate", "timeout", "invalid_input".
std::string_view to_string(PlannerStatus status);

/// A point in steady_clock time by which plan() must return; composable (earliest of two).
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;  ///< The only clock the planner reads.
  /// A deadline that never expires.
  Deadline() = default;
  /// A deadline at a time point.
  static Deadline at(Clock::time_point when) { return Deadline(when); }
  /// A deadline `budget` from now (zero or negative: already expired).
  static Deadline in(Clock::duration budget) { return Deadline(Clock::now() + budget); }
  /// A deadline that never expires.
  static Deadline never() { return Deadline(); }
  /// An already expired deadline (zero budget).
  static Deadline expired() { return Deadline(Clock::time_point::min()); }
  /// True once now >= the deadline.
  bool is_expired() const { return when_ != Clock::time_point::max() && Clock::now() >= when_; }
  /// The time point (max() for never).
  Clock::time_point when() const { return when_; }
  /// The earlier of two deadlines.
  friend Deadline earliest(const Deadline& a, const Deadline& b) {
    return Deadline(std::min(a.when_, b.when_));
  }

 private:
  explicit Deadline(Clock::time_point when) : when_(when) {}
  Clock::time_point when_ = Clock::time_point::max();
};

/// One agent's part of a plan.
struct AgentPlan {
  std::vector<int> targets;  ///< Ordered burning buildings to put out (first = current target).
  int next_vertex = -1;      ///< Vertex to move to this step (current vertex = stay).
  int cluster = -1;          ///< SPATAP-Ext: index of the assigned task cluster (-1 otherwise).
  bool fallback = false;     ///< True when this agent's move came from the greedy fallback.
};

/// Size of the model a planner solved in one plan() call (the state-space experiment).
struct ModelSize {
  std::int64_t states = 0;  ///< States of all models solved (summed over agents / levels).
  std::int64_t sweeps = 0;  ///< Value-iteration sweeps (summed).
  std::int64_t models = 0;  ///< Number of models solved.
};

/// The result of plan().
struct Plan {
  PlannerStatus status = PlannerStatus::kApproximate;  ///< See the file comment.
  std::string message;                                 ///< Why (for timeout / invalid input), else empty.
  std::vector<AgentPlan> agents;                       ///< One per agent of the state, same order.
  ModelSize model_size;                                ///< Model solved.
  /// Optimal only: expected discounted reward of the solved horizon from this state; NaN otherwise.
  double expected_value = std::numeric_limits<double>::quiet_NaN();
  /// Next vertex of every agent.
  std::vector<int> next_vertices() const;
};

/// Severity of a log line.
enum class LogLevel : std::uint8_t { kDebug, kInfo, kWarn, kError };
/// An injected log sink (the agent forwards to spdlog); the planner is silent without one.
using LogSink = std::function<void(LogLevel, const std::string&)>;

class GreedyAssigner;
class ModelCache;
class PlanMemo;

/// The parameters every planner has ("seed", "multi_agent_targets", "water_per_agent_step"), read once per
/// plan() call. Planners that plan no targets themselves (random, sa, spatap, optimal) use the last two for
/// the greedy fallback only.
struct CommonParams {
  std::uint64_t seed = 1;  ///< Random seed (deterministic planners ignore it).
  /// Several agents per target up to the building's need / water_per_agent_step (false: one each).
  bool multi_agent_targets = false;
  double water_per_agent_step = kRcrsWaterPerAgentStep;  ///< Water one agent delivers per step.
};

/// Base of all planners: validates the state, calls solve(), guarantees a valid plan.
class Planner {
 public:
  /// A planner called `name` (its registry name) over `world`; declares the CommonParams parameters with
  /// `defaults`; throws std::invalid_argument on a null world.
  Planner(std::string name, std::shared_ptr<const World> world, const CommonParams& defaults = {});
  virtual ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// The registry name ("greedy", ...).
  std::string_view name() const { return name_; }
  /// Plans one step for all agents; never throws for a bad state (see the file comment).
  Plan plan(const State& state, const Deadline& deadline = Deadline::never());
  /// The planner's parameters (set before plan()).
  ParameterSet& params() { return params_; }
  /// The planner's parameters.
  const ParameterSet& params() const { return params_; }
  /// The world planned over.
  const World& world() const { return *world_; }
  /// The shared world.
  const std::shared_ptr<const World>& world_ptr() const { return world_; }
  /// Injects a log sink (nullptr: silent).
  void set_log_sink(LogSink sink) { log_ = std::move(sink); }
  /// Shares a memo of single-agent models with other planners on the same world (the agents of one
  /// process); without one, a planner that builds such models keeps its own.
  void set_model_cache(std::shared_ptr<ModelCache> cache) { cache_ = std::move(cache); }
  /// Shares a memo of whole plans with other planners (the agents of one process): a pure planner
  /// (pure()) asked for a state already planned returns the stored plan (plan_memo.h). nullptr: none.
  void set_plan_memo(std::shared_ptr<PlanMemo> memo) { memo_ = std::move(memo); }
  /// True when the plan is a function of the world, the parameters and the state alone (no randomness
  /// carried between calls, no history), so that a plan memo may serve it. Off unless a planner says so.
  virtual bool pure() const { return false; }
  /// True when the plan reads State::agent_commitment (the fire each agent last said it works on), so that
  /// the caller should fill it in and plan again when it changes. Off unless a planner says so.
  virtual bool reads_commitments() const { return false; }

 protected:
  /// Planner-specific work; `state` is valid. Must fill one AgentPlan per agent (next_vertex -1 = "fallback").
  virtual Plan solve(const State& state, const Deadline& deadline) = 0;
  /// The shared parameters as read at the start of the current plan() call.
  const CommonParams& common() const { return common_; }
  /// Logs through the sink, if any.
  void log(LogLevel level, const std::string& line) const;
  /// The shared memo of single-agent models, or this planner's own (made on first use).
  ModelCache& model_cache();

 private:
  /// Gives every agent without a valid move the greedy fallback; returns how many got it.
  std::size_t complete_with_fallback(const State& state, Plan& plan);

  std::string name_;
  std::shared_ptr<const World> world_;
  ParameterSet params_;
  CommonParams common_;
  LogSink log_;
  std::unique_ptr<GreedyAssigner> fallback_;
  std::shared_ptr<ModelCache> cache_;  // scratch of the greedy fallback, built on first use
  std::shared_ptr<PlanMemo> memo_;
};

}  // namespace rcrs::planner
