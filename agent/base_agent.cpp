#include "agent/base_agent.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <stdexcept>

#include "rcrs_protocol/logging.h"

namespace rcrs::agent {

const char* to_string(AgentEnd end) {
  static constexpr const char* kNames[] = {"running", "shutdown",    "no more agents",
                                           "refused", "kernel gone", "garbage"};
  const auto i = static_cast<std::size_t>(end);
  return i < std::size(kNames) ? kNames[i] : "?";
}

namespace {

/// The range the agent accepts for a config value it reads.
struct ConfigBound {
  const char* key;
  int lo;
  int hi;
};

// Counts and sizes read from KAConnectOK's config, with the protocol's limits (rcrs-protocol.md §9, §11):
// generous beyond every known kernel config, small enough that no loop or allocation sized by them is costly.
constexpr ConfigBound kConfigBounds[] = {
    {"kernel.agents.think-time", 0, 600000},        // ms
    {"kernel.agents.ignoreuntil", 0, 100000},       // steps
    {"comms.channels.count", 0, kMaxChannels},      // channels
    {"comms.channels.max.platoon", 0, kMaxChannels},
    {"comms.channels.max.centre", 0, kMaxChannels},
    {"fire.extinguish.max-sum", 0, 100000000},      // water per step
    {"fire.extinguish.max-distance", 0, 1000000000},  // mm
    {"fire.tank.maximum", 0, 100000000},            // water
};
constexpr int kMaxBandwidth = 1 << 20;  // bytes per step on one radio channel

/// Clamps one key; true when it changed.
bool clamp_key(Config& config, const std::string& key, int lo, int hi, spdlog::logger& log,
               const std::string& prefix) {
  if (!config.contains(key)) return false;
  const std::int64_t v = config.get_int64(key, 0);  // a malformed value throws ConfigError naming the key
  if (v >= lo && v <= hi) return false;
  const int c = v < lo ? lo : hi;
  log.warn("{}: kernel config key '{}': {} is outside [{}, {}]; using {}", prefix, key, v, lo, hi, c);
  config.set(key, std::to_string(c));
  return true;
}

}  // namespace

int clamp_kernel_config(Config& config, spdlog::logger& log, const std::string& prefix) {
  int changed = 0;
  for (const auto& b : kConfigBounds) changed += clamp_key(config, b.key, b.lo, b.hi, log, prefix) ? 1 : 0;
  const int count = config.get_int("comms.channels.count", 0);  // clamped above
  for (int ch = 0; ch < count; ++ch) {
    const std::string key = "comms.channels." + std::to_string(ch) + ".bandwidth";
    changed += clamp_key(config, key, 0, kMaxBandwidth, log, prefix) ? 1 : 0;
  }
  return changed;
}

RadioSetup read_radio_setup(const Config& config, int wanted) {
  RadioSetup r;
  auto bounded = [](int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); };
  r.max_platoon = bounded(config.get_int("comms.channels.max.platoon", 1), 0, kMaxChannels);
  r.max_centre = bounded(config.get_int("comms.channels.max.centre", 2), 0, kMaxChannels);
  const int count = bounded(config.get_int("comms.channels.count", 0), 0, kMaxChannels);
  r.channels = count;
  auto is_radio = [&](int ch) {
    return ch >= 1 && ch < count &&
           config.get_string("comms.channels." + std::to_string(ch) + ".type") == "radio";
  };
  int ch = 0;
  if (wanted > 0 && is_radio(wanted)) {
    ch = wanted;
  } else {
    for (int i = 1; i < count; ++i) {
      if (is_radio(i)) {
        ch = i;
        break;
      }
    }
  }
  if (ch > 0) {
    r.channel = ch;
    r.bandwidth = bounded(config.get_int("comms.channels." + std::to_string(ch) + ".bandwidth", 0), 0,
                          kMaxBandwidth);
    if (r.bandwidth <= 0) r.channel = 0;
  }
  return r;
}

BaseAgent::BaseAgent(const AgentRole& role, std::shared_ptr<KernelLink> link,
                     std::shared_ptr<TeamContext> context, std::shared_ptr<spdlog::logger> logger,
                     int request_id)
    : role_(role.name),
      entity_type_(role.entity_type),
      log_tag_(role.log_tag),
      link_(std::move(link)),
      context_(std::move(context)),
      log_(or_null_logger(std::move(logger))),
      request_id_(request_id) {}

std::string BaseAgent::prefix() const {
  return std::string(log_tag_) + " " + (id_ != 0 ? std::to_string(id_) : "#" + std::to_string(request_id_)) +
         " c" + std::to_string(cycle_);
}

BaseAgent::PlanningSetup BaseAgent::make_planning_setup() {
  const AgentSettings& s = context().settings;
  PlanningSetup setup;
  // 50 m: the fire-neighbour radius of the planning graph, which must cover the planner's d and d_c
  // (paper.md).
  setup.map = context().maps.get(world().table(), s.building_path_penalty, 50.0);
  setup.rules.max_sum = kernel_config().get_int("fire.extinguish.max-sum", planner::kRcrsWaterPerAgentStep);
  setup.rules.max_distance = kernel_config().get_int("fire.extinguish.max-distance", 50000);
  setup.rules.tank_max = kernel_config().get_int("fire.tank.maximum", 15000);
  TeamPlannerSettings ps;
  ps.planner = s.planner;
  ps.params = parse_param_list(s.planner_params, "team.planner-params");
  ps.horizon_cap = s.horizon_cap;
  ps.water_per_m2_degree = s.water_per_m2_degree;
  ps.water_heat_rate = s.water_heat_rate;
  ps.water_model = s.water_model;
  ps.out_temperature = s.out_temperature;
  ps.water_reserve = s.water_reserve;
  ps.water_max_rounds = s.water_max_rounds;
  ps.doomed_within_m = s.doomed_within_m;
  ps.doomed_share = s.doomed_share;
  ps.concentrate = s.concentrate;
  ps.fire_reward = s.fire_reward;
  ps.presume_out = s.presume_out;
  ps.drop_empty = s.drop_empty;
  ps.size_shots = s.size_shots;
  ps.shot_target = s.shot_target;
  ps.shot_margin = s.shot_margin;
  ps.shot_min = s.shot_min;
  ps.shot_isolation_m = s.shot_isolation_m;
  ps.book_shots = s.book_shots;
  ps.hold_thin = s.hold_thin;
  ps.scouts = s.scouts;
  ps.scout_until = s.scout_until;
  ps.scout_unseen_share = s.scout_unseen_share;
  ps.confidence_min = s.confidence_min;
  ps.timesteps = s.timesteps;
  ps.common_knowledge = s.common_knowledge;
  ps.heard_commitment = s.heard_commitment;
  setup.planner = std::make_unique<TeamPlanner>(setup.map->graph, ps, setup.rules);
  setup.planner->share_models(setup.map->models);
  if (s.plan_memo) setup.planner->share_plans(setup.map->plans);
  return setup;
}

void BaseAgent::start() {
  LinkHandlers h;
  h.on_open = [this] { on_open(); };
  h.on_message = [this](Message m) { on_message(std::move(m)); };
  h.on_error = [this](boost::system::error_code ec, std::string what) { on_error(ec, what); };
  h.on_close = [this] { on_close(); };
  link_->set_handlers(std::move(h));
  link_->start();
}

void BaseAgent::stop(const std::string& reason) {
  if (finished()) return;
  finish(AgentEnd::kKernelGone, reason);
  link_->close();
}

void BaseAgent::on_open() {
  AKConnect c;
  c.request_id = request_id_;
  c.version = 2;
  c.name = "rcrs-spatap " + role_;
  c.requested_entity_types = {entity_type_};
  link_->send(c);
}

void BaseAgent::finish(AgentEnd end, std::string reason) {
  if (finished()) return;
  exit_.end = end;
  exit_.cycle = cycle_;
  exit_.reason = std::move(reason);
  finished_.store(true, std::memory_order_release);
  const auto level =
      end == AgentEnd::kShutdown || end == AgentEnd::kNoMoreAgents ? spdlog::level::info : spdlog::level::err;
  log_->log(level, "{}: agent ends at cycle {}: {} ({})", prefix(), cycle_, to_string(end), exit_.reason);
  handle_exit();
  if (on_finished) on_finished(*this);
}

void BaseAgent::on_error(boost::system::error_code ec, const std::string& what) {
  if (finished()) return;
  if (ec == boost::system::errc::bad_message || ec == boost::system::errc::protocol_error ||
      ec == boost::system::errc::message_size) {
    // Undecodable input: stop this agent, the others go on.
    finish(AgentEnd::kGarbage, "kernel sent garbage: " + what);
    link_->close();
    return;
  }
  last_error_ = what.empty() ? ec.message() : what;
}

void BaseAgent::on_close() {
  if (finished()) return;
  // The game is over once the last step's sense came: a kernel that then closes the connection before its
  // Shutdown reached us (the real one does with many agents) ended the game normally.
  int last_step = context().settings.timesteps;
  try {
    last_step = kernel_config().get_int("kernel.timesteps", last_step);
  } catch (const std::exception&) {  // a malformed value: the team's own setting stands
  }
  if (connected_ && last_step > 0 && cycle_ >= last_step) {
    finish(AgentEnd::kShutdown, "the kernel closed the connection after the last step (" +
                                    std::to_string(last_step) + ") without a Shutdown");
    return;
  }
  if (!connected_ && !last_error_.empty()) {
    finish(AgentEnd::kKernelGone, "cannot reach the kernel: " + last_error_);
  } else {
    finish(AgentEnd::kKernelGone, "connection to the kernel closed before Shutdown" +
                                      (last_error_.empty() ? "" : ": " + last_error_));
  }
}

void BaseAgent::on_message(Message message) {
  if (finished()) return;
  if (auto* ok = std::get_if<KAConnectOK>(&message)) {
    if (ok->request_id == request_id_) connected(*ok);  // else someone else's reply (shared socket)
  } else if (const auto* err = std::get_if<KAConnectError>(&message)) {
    if (err->request_id == request_id_ || err->request_id == 0) refused(*err);
  } else if (const auto* s = std::get_if<KASense>(&message)) {
    sensed(*s);
  } else if (std::holds_alternative<Shutdown>(message)) {
    finish(AgentEnd::kShutdown, "Shutdown received");
    link_->close();
  } else {
    log_->debug("{}: ignoring {}", prefix(), message_name(message));
  }
}

void BaseAgent::connected(KAConnectOK& ok) {
  if (connected_) {
    finish(AgentEnd::kGarbage, "a second KAConnectOK");
    link_->close();
    return;
  }
  id_ = ok.agent_id;
  last_sense_ = std::chrono::steady_clock::now();
  try {
    // A malformed value (not a number) is a broken kernel config: refused, naming the key and the value.
    // Out-of-range numbers are clamped with a warning.
    kernel_config_ = ok.config;
    clamp_kernel_config(kernel_config_, *log_, prefix());
    ok.config = kernel_config_;  // handle_start() reads the clamped values too
    ignore_until_ = kernel_config_.get_int("kernel.agents.ignoreuntil", 3);
    think_time_ms_ = kernel_config_.get_int("kernel.agents.think-time", context_->settings.think_time_ms);
  } catch (const ConfigError& e) {
    finish(AgentEnd::kGarbage, std::string("refusing the kernel's config: ") + e.what());
    link_->close();
    return;
  }
  context_->budget.configure(context_->settings.think_share * think_time_ms_, context_->planning_agents);
  try {
    set_up(ok);
  } catch (const std::exception& e) {
    finish(AgentEnd::kGarbage, std::string("cannot use KAConnectOK: ") + e.what());
    link_->close();
    return;
  }
  AKAcknowledge ack;
  ack.request_id = request_id_;
  ack.agent_id = id_;
  link_->send(ack);
  connected_ = true;
  log_->info("{}: connected (think-time {} ms, ignore-until {})", prefix(), think_time_ms_, ignore_until_);
  if (on_connected) on_connected(*this);
}

void BaseAgent::set_up(KAConnectOK& ok) {
  const AgentSettings& st = context_->settings;
  const std::size_t shared = context_->initial_world.share(ok.entities);
  world_ = WorldModel(id_, ok.entities,
                      WorldModelSettings{st.report_max_age, st.confidence_half_life, st.los_range_mm});
  // The world model holds its own copy now: free the message's entities before the planning data is built,
  // so the two are never alive at once (memory stays proportional to the world). Their count stays, as empty
  // placeholders, for whoever logs it.
  const std::size_t entity_count = ok.entities.size();
  std::vector<Entity>().swap(ok.entities);
  ok.entities.resize(entity_count);
  const Entity* me = world_.entity(id_);
  if (me == nullptr || me->urn() != entity_type_) {
    throw std::runtime_error("agent " + std::to_string(id_) + " is not a fire " + role_ + " of the world");
  }
  setup_ = make_planning_setup();
  world_.share_area_views(setup_.map->views);  // the map's, built from the same entities
  const RadioSetup radio = read_radio_setup(kernel_config_, st.radio_channel);
  hearing_ = RadioHearing(&setup_.map->codec, radio.channel);
  reporter_ = RadioReporter(&setup_.map->codec, radio);
  if (radio.channel == 0) {
    log_->warn("{}: no radio channel in the kernel config: no reports, no assignments", prefix());
  } else if (!context_->radio_logged.exchange(true)) {
    log_->info("{}: the team speaks on radio channel {} of the kernel's {} ({} bytes a cycle)", prefix(),
               radio.channel, radio.channels, radio.bandwidth);
  }
  log_->debug("{}: {} entities ({} shared with the process's other agents), {} brigades, radio channel {} ({} "
              "bytes)",
              prefix(), entity_count, shared, world_.brigades().size(), radio.channel, radio.bandwidth);
  handle_start(ok);
}

void BaseAgent::refused(const KAConnectError& err) {
  const bool no_more = err.reason.find("No more agents") != std::string::npos;
  finish(no_more ? AgentEnd::kNoMoreAgents : AgentEnd::kRefused,
         "kernel refused the connection: " + err.reason);
  link_->close();
}

void BaseAgent::sensed(const KASense& s) {
  if (!connected_) {
    finish(AgentEnd::kGarbage, "KASense before KAConnectOK");
    link_->close();
    return;
  }
  if (s.agent_id != id_) return;  // addressed to another agent
  if (s.time <= cycle_) {
    log_->warn("{}: ignoring KASense for old cycle {}", prefix(), s.time);
    return;
  }
  sense(s);
}

bool BaseAgent::check_sense_wait(std::chrono::steady_clock::time_point now) {
  if (!connected_ || finished()) return false;
  const auto quiet = std::chrono::milliseconds(std::max(1, think_time_ms_)) * 10;
  if (now - last_sense_ < quiet) return false;
  if (last_wait_warning_ > last_sense_ && now - last_wait_warning_ < std::chrono::seconds(10)) return false;
  last_wait_warning_ = now;
  const double s = std::chrono::duration<double>(now - last_sense_).count();
  log_->warn("{}: no KASense for {:.1f} s since {} (think-time {} ms); still waiting for the kernel", prefix(),
             s, cycle_ > 0 ? "cycle " + std::to_string(cycle_) : std::string("KAConnectOK"), think_time_ms_);
  return true;
}

void BaseAgent::sense(const KASense& s) {
  const auto start = std::chrono::steady_clock::now();
  last_sense_ = start;
  context_->budget.begin(s.time);
  cycle_ = s.time;
  world_.apply_sense(s.time, s.updates);
  hearing_.hear(s, world_);
  // Nothing sent before ignore-until counts (§0.5).
  if (s.time >= ignore_until_) send_cycle(run_cycle(s.time, start), s.time);
  context_->budget.end();  // the budget times this handling (CycleBudget::times)
}

CycleOutput BaseAgent::run_cycle(int t, std::chrono::steady_clock::time_point start) {
  record_ = DecisionRecord{};
  record_.cycle = t;
  record_.agent = id_;
  record_.role = role_;
  record_.status = "-";
  CycleOutput out;
  try {
    out.action = decide();
    if (listens() && radio().channel > 0 && !subscribed_) {
      out.extras.push_back(AKSubscribe{.agent_id = 0, .time = 0, .channels = {radio().channel}});
      subscribed_ = true;
    }
    for (auto& m : communicate()) out.extras.push_back(std::move(m));
  } catch (const std::exception& e) {
    // A bug in one cycle must still leave a safe command (style.md §8).
    log_->error("{}: cycle failed: {}", prefix(), e.what());
    out = CycleOutput{};
    out.action = AKRest{};
    return out;
  }
  note_beliefs(record_, world_);
  record_.think_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  log_->debug("{}: {} target {} ({}), mode {}, plan {} {:.1f} ms, {} fires, {} radio bytes", prefix(),
              record_.action, record_.target, record_.why, record_.mode, record_.status, record_.plan_ms,
              record_.fires, record_.radio_bytes);
  if (context_->decisions) context_->decisions->write(std::move(record_));  // the log's thread writes it
  return out;
}

std::vector<Message> BaseAgent::say(std::optional<AKSpeak> speak) {
  if (!speak) return {};
  record_.radio_bytes = static_cast<int>(speak->message.size());
  return {std::move(*speak)};
}

void BaseAgent::send_cycle(CycleOutput out, int t) {
  // Exactly one action per cycle (§0.6). Subscribe/Speak are not actions; by default they are written before
  // the action, because a fast command collector may close the step as soon as the last action arrives.
  std::vector<Message> extras;
  for (auto& m : out.extras) {
    if (is_action_command(m)) {
      log_->error("{}: second action {} dropped", prefix(), message_name(m));
      continue;
    }
    extras.push_back(std::move(m));
  }
  const bool speak_first = context_->settings.speak_first;
  if (speak_first) {
    for (auto& m : extras) stamp_and_send(std::move(m), t);
  }
  if (out.action) {
    if (is_action_command(*out.action)) {
      stamp_and_send(std::move(*out.action), t);
      ++actions_sent_;
    } else {
      log_->error("{}: action slot holds {}: not sent", prefix(), message_name(*out.action));
    }
  }
  if (!speak_first) {
    for (auto& m : extras) stamp_and_send(std::move(m), t);
  }
  link_->flush();  // the cycle's messages in one write, inside the timed handling
}

void BaseAgent::stamp_and_send(Message m, int t) {
  std::visit(
      [&](auto& c) {
        if constexpr (requires {
                        c.agent_id;
                        c.time;
                      }) {
          c.agent_id = id_;
          c.time = t;
        }
      },
      m);
  link_->send(m);
}

}  // namespace rcrs::agent
