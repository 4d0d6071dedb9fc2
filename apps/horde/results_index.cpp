#include "apps/horde/results_index.h"

#include <sqlite3.h>

#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>
#include <fstream>
#include <stdexcept>

#include "apps/horde/summary_metrics.h"
#include "apps/horde/utc_time.h"

namespace horde {
namespace {

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS runs (sweep TEXT NOT NULL, variant TEXT NOT NULL, seed INTEGER NOT NULL,"
    " config_hash TEXT, status TEXT NOT NULL, folder TEXT, metrics TEXT, finished TEXT,"
    " PRIMARY KEY (sweep, variant, seed));"
    "CREATE TABLE IF NOT EXISTS metrics (sweep TEXT NOT NULL, variant TEXT NOT NULL, seed INTEGER NOT NULL,"
    " metric TEXT NOT NULL, value REAL, PRIMARY KEY (sweep, variant, seed, metric));";


// A prepared statement, finalized when it goes.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  // Binds text to parameter k.
  Statement& text(int k, const std::string& s) {
    sqlite3_bind_text(stmt_, k, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
    return *this;
  }
  // Binds an integer to parameter k.
  Statement& integer(int k, std::uint64_t x) {
    sqlite3_bind_int64(stmt_, k, static_cast<sqlite3_int64>(x));
    return *this;
  }
  // Binds a real to parameter k.
  Statement& real(int k, double x) {
    sqlite3_bind_double(stmt_, k, x);
    return *this;
  }
  // Runs the statement to its end; std::runtime_error on failure.
  void run() {
    if (sqlite3_step(stmt_) != SQLITE_DONE) throw std::runtime_error(std::string("sqlite: ") + sqlite3_errmsg(db_));
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

ResultsIndex::ResultsIndex(const std::filesystem::path& file) : file_(file) {
  if (sqlite3_open(file.string().c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error(file.string() + ": cannot open the results index: " + why);
  }
  sqlite3_busy_timeout(db_, 30000);
  exec(kSchema);
}

ResultsIndex::~ResultsIndex() { sqlite3_close(db_); }

void ResultsIndex::exec(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(file_.string() + ": " + why);
  }
}

void ResultsIndex::record(const IndexRow& row) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : row.metrics) metrics[name] = value;
  exec("BEGIN IMMEDIATE");
  try {
    Statement(db_, "INSERT OR REPLACE INTO runs VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)")
        .text(1, row.sweep).text(2, row.variant).integer(3, row.seed).text(4, row.config_hash)
        .text(5, row.status).text(6, row.folder).text(7, metrics.dump()).text(8, utc_now()).run();
    Statement(db_, "DELETE FROM metrics WHERE sweep = ?1 AND variant = ?2 AND seed = ?3")
        .text(1, row.sweep).text(2, row.variant).integer(3, row.seed).run();
    for (const auto& [name, value] : row.metrics)
      Statement(db_, "INSERT INTO metrics VALUES (?1, ?2, ?3, ?4, ?5)")
          .text(1, row.sweep).text(2, row.variant).integer(3, row.seed).text(4, name).real(5, value).run();
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

IndexRow cell_row(const SweepRecord& sweep, const SweepCell& cell, const std::string& status) {
  IndexRow row{sweep.name, cell.variant, cell.seed, "", status, cell.folder, {}};
  const std::filesystem::path run = sweep.folder / cell.folder;
  try {
    std::ifstream meta(run / "meta.json");
    if (meta) row.config_hash = nlohmann::json::parse(meta).value("config_hash", "");
  } catch (const nlohmann::json::exception&) {
  }
  const nlohmann::json summary = read_summary(run);
  for (const SweepMetric& m : sweep.metrics.empty() ? default_metrics(summary) : sweep.metrics)
    if (auto x = summary_value(summary, m.path)) row.metrics.emplace_back(m.path, *x);
  return row;
}

}  // namespace horde
