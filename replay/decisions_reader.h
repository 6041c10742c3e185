#pragma once
/// @file Reading the team's decision logs (`rcrs-fire-agent --decision-log`, one JSON object per line).

#include <filesystem>

#include "replay/game.h"

namespace rcrs::replay {

/// Appends every line of `file` to `game.decisions`; `cycle` and `agent` are required, the rest optional.
/// Throws ReplayError naming the file and the line of the first bad line (not JSON, not an object, a field
/// of the wrong type). An empty last line (a log cut mid-write leaves none) is fine; a cut line is not.
void read_decisions(const std::filesystem::path& file, Game& game);

/// Checks that the decisions belong to the game: every agent is one of its humans or buildings (a station),
/// every cycle within its steps; throws ReplayError naming the decision log and the first that is not.
void check_decisions_match(const Game& game);

}  // namespace rcrs::replay
