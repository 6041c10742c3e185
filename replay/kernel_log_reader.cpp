#include "replay/kernel_log_reader.h"

#include <archive.h>
#include <archive_entry.h>
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <unordered_map>

#include "kernel_log.pb.h"
#include "rcrs_protocol/logging.h"
#include "rcrs_protocol/messages.h"
#include "rcrs_protocol/urn.h"
#include "rcrs_protocol/wire_entities.h"
#include "replay/truth_tracker.h"

namespace rcrs::replay {
namespace {

namespace u = rcrs::urn;
namespace pb = rcrs::replay_log;

constexpr la_int64_t kMaxRecordBytes = la_int64_t{1} << 30;  // 1 GiB: no real record comes near it

Action to_action(const Message& m) {
  Action a;
  a.agent = agent_id_of(m).value_or(0);
  if (const auto* x = std::get_if<AKExtinguish>(&m)) {
    a.kind = "extinguish";
    a.target = x->target;
    a.water = x->water;
  } else if (const auto* mv = std::get_if<AKMove>(&m)) {
    a.kind = "move";
    a.target = mv->path.empty() ? 0 : mv->path.back();
  } else if (const auto* c = std::get_if<AKClear>(&m)) {
    a.kind = "clear";
    a.target = c->target;
  } else if (const auto* r = std::get_if<AKRescue>(&m)) {
    a.kind = "rescue";
    a.target = r->target;
  } else if (std::holds_alternative<AKRest>(m)) {
    a.kind = "rest";
  }
  return a;
}

// ---- record names ----------------------------------------------------------------------------------------

struct RecordName {
  enum Kind { kStart, kEnd, kConfig, kInitial, kCommands, kUpdates, kPerception, kUnknown } kind = kUnknown;
  int time = 0;
};

bool parse_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && p == s.data() + s.size();
}

RecordName parse_record_name(std::string_view name) {
  if (name == "START_OF_LOG") return {RecordName::kStart};
  if (name == "END_OF_LOG") return {RecordName::kEnd};
  if (name == "CONFIG") return {RecordName::kConfig};
  if (name == "INITIAL_CONDITIONS") return {RecordName::kInitial};
  const auto slash = name.find('/');
  RecordName r;
  if (slash == std::string_view::npos || !parse_int(name.substr(0, slash), r.time) || r.time < 0) return r;
  const std::string_view rest = name.substr(slash + 1);
  if (rest == "COMMANDS") r.kind = RecordName::kCommands;
  else if (rest == "UPDATES") r.kind = RecordName::kUpdates;
  else if (rest.starts_with("PERCEPTION/")) r.kind = RecordName::kPerception;
  return r;
}

// ---- the archive -----------------------------------------------------------------------------------------

class Archive {
 public:
  explicit Archive(const std::filesystem::path& file) : file_(file.string()), a_(archive_read_new()) {
    if (a_ == nullptr) throw ReplayError(file_ + ": cannot allocate an archive reader");
    archive_read_support_format_7zip(a_);
    if (archive_read_open_filename(a_, file_.c_str(), 1 << 16) != ARCHIVE_OK) {
      // A constructor that throws runs no destructor: free the reader here.
      const std::string why = fmt::format("{}: not a readable 7z game log (archive header): {}", file_, error());
      archive_read_free(a_);
      throw ReplayError(why);
    }
  }
  ~Archive() { archive_read_free(a_); }
  Archive(const Archive&) = delete;
  Archive& operator=(const Archive&) = delete;

  /// The next entry's name, or false at the end; throws when the archive is damaged.
  bool next(std::string& name, la_int64_t& size) {
    archive_entry* e = nullptr;
    const int r = archive_read_next_header(a_, &e);
    if (r == ARCHIVE_EOF) return false;
    if (r != ARCHIVE_OK && r != ARCHIVE_WARN) {
      if (last_.empty())
        throw ReplayError(fmt::format("{}: not a readable 7z game log (truncated or damaged): no record could be "
                                      "read ({})",
                                      file_, error()));
      throw ReplayError(fmt::format("{}: damaged 7z archive after record '{}' ({})", file_, last_, error()));
    }
    const char* n = archive_entry_pathname(e);
    name = n != nullptr ? n : "";
    last_ = name;
    size = archive_entry_size_is_set(e) ? archive_entry_size(e) : -1;
    return true;
  }
  /// The current entry's bytes.
  std::string read(la_int64_t size) {
    if (size < 0 || size > kMaxRecordBytes)
      throw ReplayError(fmt::format("{}: record '{}': implausible size {}", file_, last_, size));
    std::string data(static_cast<std::size_t>(size), '\0');
    std::size_t got = 0;
    while (got < data.size()) {
      const la_ssize_t n = archive_read_data(a_, data.data() + got, data.size() - got);
      if (n < 0) throw ReplayError(fmt::format("{}: record '{}': cannot decompress: {}", file_, last_, error()));
      if (n == 0) break;
      got += static_cast<std::size_t>(n);
    }
    if (got != data.size())
      throw ReplayError(fmt::format("{}: record '{}': truncated ({} of {} bytes)", file_, last_, got, size));
    return data;
  }
  void skip() {
    if (archive_read_data_skip(a_) != ARCHIVE_OK)
      throw ReplayError(fmt::format("{}: record '{}': cannot decompress: {}", file_, last_, error()));
  }

 private:
  std::string error() const {
    const char* s = archive_error_string(a_);
    return s != nullptr ? s : "libarchive gives no reason";
  }
  std::string file_;
  archive* a_;
  std::string last_;  // the last record's name, "" before the first
};

}  // namespace

Game read_kernel_log(const std::filesystem::path& file, std::shared_ptr<spdlog::logger> log) {
  if (!log) log = null_logger();
  const std::string fname = file.string();
  if (!std::filesystem::is_regular_file(file)) throw ReplayError(fname + ": no such game log");
  Archive ar(file);

  std::optional<pb::InitialConditions> initial;
  std::map<int, rcrs::wire::ChangeSetProto> updates;
  std::map<int, std::vector<Action>> actions;
  bool started = false, ended = false;
  std::string name, data;
  la_int64_t size = 0;
  std::size_t records = 0;
  while (ar.next(name, size)) {
    ++records;
    const RecordName rn = parse_record_name(name);
    auto fail = [&](std::string_view why) {
      return ReplayError(fmt::format("{}: record '{}': {}", fname, name, why));
    };
    if (rn.kind == RecordName::kPerception) {
      ar.skip();
      continue;
    }
    if (rn.kind == RecordName::kUnknown) {
      log->warn("{}: record '{}' is not a kind this reader knows; skipped", fname, name);
      ar.skip();
      continue;
    }
    data = ar.read(size);
    pb::LogProto rec;
    if (!rec.ParseFromString(data)) throw fail("not a valid LogProto (corrupt or truncated protobuf)");
    switch (rn.kind) {
      case RecordName::kStart:
        if (rec.log_case() != pb::LogProto::kStart) throw fail("content is not a start record");
        started = true;
        break;
      case RecordName::kEnd:
        if (rec.log_case() != pb::LogProto::kEnd) throw fail("content is not an end record");
        ended = true;
        break;
      case RecordName::kConfig:
        if (rec.log_case() != pb::LogProto::kConfig) throw fail("content is not a config record");
        break;
      case RecordName::kInitial:
        if (rec.log_case() != pb::LogProto::kInitialCondition) throw fail("content is not initial conditions");
        if (initial) throw fail("a second INITIAL_CONDITIONS record");
        initial = std::move(*rec.mutable_initialcondition());
        break;
      case RecordName::kUpdates:
        if (rec.log_case() != pb::LogProto::kUpdate) throw fail("content is not an updates record");
        if (rec.update().time() != rn.time)
          throw fail(fmt::format("content is the updates of step {}, not {}", rec.update().time(), rn.time));
        if (!updates.emplace(rn.time, std::move(*rec.mutable_update()->mutable_changes())).second)
          throw fail("a second record of this name");
        break;
      case RecordName::kCommands: {
        if (rec.log_case() != pb::LogProto::kCommand) throw fail("content is not a commands record");
        if (rec.command().time() != rn.time)
          throw fail(fmt::format("content is the commands of step {}, not {}", rec.command().time(), rn.time));
        auto& list = actions[rn.time];
        int index = 0;
        for (const std::string& body : rec.command().commands()) {
          auto m = decode_body(std::span(reinterpret_cast<const std::uint8_t*>(body.data()), body.size()),
                               DecodeOptions{.accept_unset_slot = true});
          if (!m.ok()) {
            // A command the kernel logged but cannot be decoded is the sender's fault, not the log's: the
            // kernel ignored it too. Note it and go on.
            log->debug("{}: record '{}': command {} not decoded: {}", fname, name, index, m.error().what);
          } else {
            Action a = to_action(m.value());
            if (!a.kind.empty()) list.push_back(std::move(a));
          }
          ++index;
        }
        break;
      }
      case RecordName::kPerception:
      case RecordName::kUnknown: break;
    }
  }
  if (!started) log->warn("{}: no START_OF_LOG record", fname);
  if (!initial) throw ReplayError(fname + ": no INITIAL_CONDITIONS record: not a complete game log");
  if (!ended)
    throw ReplayError(fmt::format("{}: no END_OF_LOG record after {} records (last '{}'): the game did not end "
                                  "or the log is truncated",
                                  fname, records, name));
  const int steps = updates.empty() ? 0 : updates.rbegin()->first;
  for (int t = 1; t <= steps; ++t)
    if (!updates.count(t)) throw ReplayError(fmt::format("{}: record '{}/UPDATES' missing (steps go to {})", fname, t, steps));
  if (updates.count(0)) throw ReplayError(fname + ": record '0/UPDATES': steps start at 1");

  EntityTable world;
  for (const auto& e : initial->entities()) world.insert(decode_entity(e));
  Game game;
  game.source = fname;
  game.kind = "rcrs-server kernel log";
  TruthTracker tracker;
  tracker.start(world, game);
  for (int t = 1; t <= steps; ++t) {
    const ChangeSet cs = decode_change_set(updates[t]);
    world.apply(cs);
    Frame f = tracker.step(t, world, cs);
    if (auto it = actions.find(t); it != actions.end()) f.actions = std::move(it->second);
    game.frames.push_back(std::move(f));
  }
  log->info("{}: {} records, {} steps, {} entities", fname, records, steps, world.size());
  return game;
}

void read_scores_tsv(const std::filesystem::path& file, Game& game) {
  std::ifstream in(file);
  if (!in) throw ReplayError(file.string() + ": cannot read the score file");
  std::string line;
  int n = 0;
  std::map<int, double> scores;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const auto tab = line.find_first_of("\t ");
    int step = 0;
    double v = 0;
    if (tab == std::string::npos || !parse_int(std::string_view(line).substr(0, tab), step)) {
      throw ReplayError(fmt::format("{}: line {}: expected 'step<TAB>score', got '{}'", file.string(), n, line));
    }
    const std::string rest = line.substr(tab + 1);
    auto [p, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
    if (ec != std::errc{}) throw ReplayError(fmt::format("{}: line {}: bad score '{}'", file.string(), n, rest));
    scores[step] = v;
  }
  for (Frame& f : game.frames)
    if (auto it = scores.find(f.time); it != scores.end()) f.score = it->second;
  game.score_source = "kernel (" + file.filename().string() + ")";
}

void compute_building_damage_scores(Game& game) {
  static const double kFactor[9] = {1.0, 0.66, 0.33, 0.0, 0.90, 0.75, 0.5, 0.25, 0.0};
  std::unordered_map<EntityId, double> weight;
  std::unordered_map<EntityId, int> fiery;
  double den = 0;
  for (const Area& a : game.areas) {
    if (!u::is_building_type(a.urn) || a.total_area <= 0) continue;
    const double w = double(a.total_area) * a.importance;
    weight[a.id] = w;
    den += w;
  }
  for (const BuildingState& b : game.initial_buildings) fiery[b.id] = b.fieryness;
  for (Frame& f : game.frames) {
    for (const BuildingState& b : f.buildings) fiery[b.id] = b.fieryness;
    double num = 0;
    for (const auto& [id, w] : weight) {
      const int fy = fiery.count(id) ? fiery[id] : 0;
      num += w * ((fy >= 0 && fy <= 8) ? kFactor[fy] : 1.0);
    }
    f.score = den > 0 ? num / den : 1.0;
  }
  game.score_source = "building damage, computed from the truth";
}

}  // namespace rcrs::replay
