#include "apps/horde/sweep_folder.h"

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "apps/horde/checked_files.h"
#include "apps/horde/json_file.h"
#include "apps/horde/run_record.h"

namespace horde {
namespace fs = std::filesystem;
using json = Json;

namespace {

// One manifest line.
json cell_json(const SweepCell& cell, const std::string& base, const fs::path& sweep) {
  return {{"index", cell.index},     {"variant", cell.variant}, {"seed", cell.seed},
          {"overrides", cell.overrides}, {"folder", cell.folder}, {"base", base},
          {"sweep", sweep.string()}};
}

}  // namespace

fs::path create_sweep_folder(const std::string& out, const std::string& name) {
  fs::path folder = out;
  std::error_code ec;
  if (!out.empty()) {
    if (fs::exists(folder) && !fs::is_directory(folder))
      throw std::runtime_error(out + ": --out names an existing file, not a folder; name a new or empty folder");
    if (fs::exists(folder) && !fs::is_empty(folder, ec))
      throw std::runtime_error(out + ": the sweep folder exists and is not empty; refusing to overwrite it");
  } else {
    const fs::path base = fs::path("sweeps") / name / utc_timestamp();
    folder = base;
    for (int k = 2; fs::exists(folder); ++k) folder = base.string() + "-" + std::to_string(k);
  }
  fs::create_directories(folder, ec);
  if (ec) throw std::runtime_error(folder.string() + ": cannot create the sweep folder: " + ec.message());
  return folder;
}

void write_sweep(const fs::path& folder, const SweepPlan& plan, const std::vector<SweepCell>& cells,
                 const std::string& command) {
  const auto absolute = [](const std::string& path) { return path.empty() ? path : fs::absolute(path).lexically_normal().string(); };
  const fs::path sweep = fs::absolute(folder).lexically_normal();
  json doc = {{"name", plan.name}, {"base", absolute(plan.base)}, {"baseline", plan.baseline}, {"seeds", plan.seeds}};
  doc["common"] = json::array();
  for (const auto& o : plan.common) doc["common"].push_back(o.text);
  doc["metrics"] = json::array();
  for (const auto& m : plan.metrics) doc["metrics"].push_back({{"path", m.path}, {"better", m.higher_is_better ? "higher" : "lower"}});
  doc["variants"] = json::array();
  for (const auto& v : plan.variants) {
    json overrides = json::array();
    for (const auto& o : v.overrides) overrides.push_back(o.text);
    json variant = {{"name", v.name}, {"overrides", overrides}};
    if (!v.config.empty()) variant["config"] = absolute(v.config);
    doc["variants"].push_back(std::move(variant));
  }
  std::string lines;
  for (const SweepCell& cell : cells) lines += cell_json(cell, absolute(cell.config), sweep).dump() + "\n";
  write_file_atomically(folder / "command.txt", command + "\n");
  write_file_atomically(folder / "sweep.json", doc.dump(2) + "\n");
  write_file_atomically(folder / "cells.jsonl", lines);
  write_cell_statuses(folder, cells, std::vector<std::string>(cells.size(), "pending"));
}

std::vector<ManifestCell> read_manifest(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": no such manifest");
  std::vector<ManifestCell> out;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    try {
      const json j = json::parse(line);
      ManifestCell m;
      m.cell.index = j.at("index").get<std::size_t>();
      m.cell.variant = j.at("variant").get<std::string>();
      m.cell.seed = j.at("seed").get<std::uint64_t>();
      m.cell.overrides = j.at("overrides").get<std::vector<std::string>>();
      m.cell.folder = j.at("folder").get<std::string>();
      m.base = j.at("base").get<std::string>();
      m.cell.config = m.base;
      m.sweep = j.at("sweep").get<std::string>();
      out.push_back(std::move(m));
    } catch (const json::exception& e) {
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": not a cell: " + e.what());
    }
  }
  return out;
}

SweepRecord read_sweep(const fs::path& folder) {
  const json doc = read_json_file(folder / "sweep.json");
  SweepRecord r;
  r.folder = folder;
  try {
    r.name = doc.at("name").get<std::string>();
    r.base = doc.at("base").get<std::string>();
    r.baseline = doc.at("baseline").get<std::string>();
    for (const auto& m : doc.at("metrics")) r.metrics.push_back({m.at("path"), m.at("better") == "higher"});
    for (const auto& v : doc.at("variants"))
      r.variants.push_back({v.at("name"), v.at("overrides").get<std::vector<std::string>>(), v.value("config", "")});
  } catch (const json::exception& e) {
    throw std::runtime_error((folder / "sweep.json").string() + ": " + e.what());
  }
  for (ManifestCell& m : read_manifest(folder / "cells.jsonl")) r.cells.push_back(std::move(m.cell));
  return r;
}

bool is_sweep_folder(const fs::path& folder) { return fs::exists(folder / "sweep.json"); }

std::string run_folder_status(const fs::path& run_folder) {
  if (!fs::exists(run_folder / "status.json")) return fs::exists(run_folder) ? "failed" : "pending";
  try {
    const RunStatus status = read_run_status(run_folder);
    return status.abandoned() ? "killed" : status.status;
  } catch (const std::exception&) {
    return "failed";
  }
}

std::vector<std::string> read_cell_statuses(const fs::path& folder) {
  std::vector<std::string> out;
  try {
    const json doc = read_json_file(folder / "status.json");
    for (const json& cell : doc.at("cells")) {
      const std::size_t k = cell.at("index").get<std::size_t>();
      if (out.size() <= k) out.resize(k + 1);
      out[k] = cell.at("status").get<std::string>();
    }
  } catch (const std::exception&) {
    out.clear();
  }
  return out;
}

void write_cell_statuses(const fs::path& folder, const std::vector<SweepCell>& cells,
                         const std::vector<std::string>& statuses) {
  json doc = {{"cells", json::array()}};
  for (std::size_t k = 0; k < cells.size(); ++k)
    doc["cells"].push_back({{"index", cells[k].index}, {"variant", cells[k].variant}, {"seed", cells[k].seed},
                            {"folder", cells[k].folder}, {"status", statuses[k]}});
  write_file_atomically(folder / "status.json", doc.dump(2) + "\n");
}

std::string quoted_command(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& a : args) {
    const bool plain = a.find_first_of(" \t'\"\\$`()*?[]{};&|<>!#~") == std::string::npos && !a.empty();
    std::string q = "'";
    for (char ch : a) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    out += (out.empty() ? "" : " ") + (plain ? a : q + "'");
  }
  return out;
}

}  // namespace horde
