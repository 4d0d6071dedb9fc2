// The records of a soccer series that runs, resumes and evaluations share: games.csv rows
// (one per game, our side's view), W/D/L tallies with the goal difference's mean and sd, and
// the series as JSON (the whole, then per bin of games) for summary.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/horde/csv_log.h"
#include "apps/horde/json_file.h"
#include "soccer/match.h"
#include "soccer/role_series.h"

namespace horde {

// The header of games.csv and baseline.csv.
extern const char* const kGamesHeader;

// One row of games.csv (kGamesHeader's columns), without its newline.
std::string games_row(const soccer::GameRecord& g);

// W/D/L and the goal difference's mean and sample sd over a range of games.
using Tally = soccer::SeriesResult;  // W/D/L, the goal difference's mean and sd, goals for and against

// The tally of games [begin, end).
Tally tally(const std::vector<soccer::GameRecord>& games, std::size_t begin, std::size_t end);
// The series as a JSON object: the tally of all games, then "bins" of `bin` games each.
Json series_json(const std::vector<soccer::GameRecord>& games, std::size_t bin);
// The first `count` rows of a games.csv (std::runtime_error naming the file if it has fewer).
std::vector<soccer::GameRecord> read_games(const std::filesystem::path& file, std::size_t count);

}  // namespace horde
