#pragma once
/// @file Writing a Game as one self-contained HTML page (inline CSS, JS and data; no network).
///
/// The data is one JSON object in a `<script type="application/json" id="replay-data">` element (format in
/// replay/README.md): the areas once, frame 0 whole, then per step only what changed (buildings, humans,
/// blockades, actions, score, decisions). The page's script (page.js) rebuilds any step from keyframes it
/// computes on load.

#include <filesystem>
#include <string>

#include "replay/game.h"

namespace rcrs::replay {

/// The data object of the page (JSON text, `</` escaped so it can sit inside a script element).
std::string page_data_json(const Game& game, const std::string& title);

/// The whole HTML page.
std::string render_page(const Game& game, const std::string& title);

/// Writes the page to `out` (atomically: a temporary file renamed into place); throws ReplayError naming
/// the file when it cannot.
void write_page(const Game& game, const std::string& title, const std::filesystem::path& out);

}  // namespace rcrs::replay
