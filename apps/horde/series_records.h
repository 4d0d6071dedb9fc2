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
#include "apps/horde/json_writer.h"
#include "soccer/match.h"
#include "soccer/role_series.h"

namespace horde {

// The header of games.csv and baseline.csv.
extern const char* const kGamesHeader;

// An append-only CSV file that a resumed run cuts back to a checkpoint's offset.
class CsvFile {
 public:
  CsvFile(const std::filesystem::path& file, const char* header, std::int64_t keep_bytes = -1) : file_(file) {
    if (keep_bytes >= 0) cut_back(file, static_cast<std::uint64_t>(keep_bytes));
    out_.open(file, keep_bytes >= 0 ? std::ios::app : std::ios::trunc);
    if (!out_) throw std::runtime_error(file.string() + ": cannot write");
    if (keep_bytes < 0) out_ << header;
  }
  void row(const soccer::GameRecord& g) {
    out_ << g.game << ',' << g.opponent << ',' << g.goals_for << ',' << g.goals_against << ',' << g.difference() << ','
         << g.result() << ',' << g.cycles << ',' << g.striker_changes << ',' << g.decisions << '\n';
    if (!out_) throw std::runtime_error(file_.string() + ": write failed");
  }
  std::uint64_t bytes() {
    out_.flush();
    return std::filesystem::file_size(file_);
  }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

// W/D/L and the goal difference's mean and sample sd over a range of games.
using Tally = soccer::SeriesResult;  // W/D/L, the goal difference's mean and sd, goals for and against

// The tally of games [begin, end).
Tally tally(const std::vector<soccer::GameRecord>& games, std::size_t begin, std::size_t end);
// The series as a JSON object: the tally of all games, then "bins" of `bin` games each.
void write_series(JsonWriter& json, const std::vector<soccer::GameRecord>& games, std::size_t bin);
// The first `count` rows of a games.csv (std::runtime_error naming the file if it has fewer).
std::vector<soccer::GameRecord> read_games(const std::filesystem::path& file, std::size_t count);

}  // namespace horde
