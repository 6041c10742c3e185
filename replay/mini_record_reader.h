#pragma once
/// @file Reading the mini kernel's record of a game (`rcrs-mini-kernel --record FILE`), JSON lines:
///
/// - line 1, the header: `{"format":"rcrs-mini-kernel-record","version":1,"map":DIR,"steps":T,
///   "types":[[area,urn],...],"buildings":[[id,fieryness,temperature],...],"humans":[[id,urn,position,x,y,
///   water,hp],...]}`: `types` lists the areas whose type is not the GML's plain building/road (refuges,
///   stations, hydrants), `buildings` and `humans` are frame 0;
/// - one line per step t = 1..T: `{"t":t,"score":s,"buildings":[...changed...],"humans":[...changed...],
///   "actions":[[agent,"extinguish",target,water],...]}` (the extinguish commands received);
/// - the last line `{"end":true,"steps":T}`.

#include <filesystem>
#include <optional>

#include "replay/game.h"

namespace rcrs::replay {

/// Reads a record; the areas come from `map` (a map folder or GML file), or from the header's `map` when
/// empty. Throws ReplayError naming the file and the line (bad JSON, a missing field, steps out of order, no
/// end line) or the map when it disagrees with the record.
Game read_mini_record(const std::filesystem::path& file, const std::filesystem::path& map = {});

}  // namespace rcrs::replay
