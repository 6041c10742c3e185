#pragma once
/// @file Reading rcrs-server's game log (`rescue.log.7z`) into a Game.
///
/// The kernel's ZipLogWriter writes a 7z archive with one entry per record, each entry one serialized
/// LogProto (kernel_log.proto): `START_OF_LOG`, `CONFIG`, `INITIAL_CONDITIONS` (every entity of the world),
/// then per step t `t/PERCEPTION/<agent>` (what each agent saw), `t/COMMANDS` (what agents sent) and
/// `t/UPDATES` (the simulators' change set merged into the truth), and `END_OF_LOG`. The reader rebuilds the
/// truth as the kernel's own log viewer does (initial conditions, then each step's updates merged in order)
/// and keeps, per step, only what changed. Perceptions are not decoded.
///
/// Every defect is a ReplayError naming the file and the record: an archive libarchive cannot read (a
/// truncated 7z has lost its header), a record that is not a LogProto, a record whose content disagrees with
/// its name, a missing INITIAL_CONDITIONS, a gap in the steps, no END_OF_LOG.

#include <spdlog/logger.h>

#include <filesystem>
#include <memory>

#include "replay/game.h"

namespace rcrs::replay {

/// Reads `file` (a rescue.log.7z); throws ReplayError. Areas come from the log's initial conditions.
Game read_kernel_log(const std::filesystem::path& file, std::shared_ptr<spdlog::logger> log = {});

/// Reads a run-game `scores.tsv` (`step<TAB>score` per line) into the game's frames; throws ReplayError
/// naming the file and line.
void read_scores_tsv(const std::filesystem::path& file, Game& game);

/// Fills every frame's score with the building-damage score (BuildingDamageScoreFunction's formula) of
/// the replayed truth, for games whose kernel wrote no score.
void compute_building_damage_scores(Game& game);

}  // namespace rcrs::replay
