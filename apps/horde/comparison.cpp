#include "apps/horde/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "apps/horde/summary_metrics.h"
#include "apps/horde/sweep_folder.h"
#include "dsl/spec_diff.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One finished run.
struct Run {
  std::string variant;
  std::uint64_t seed = 0;
  json summary;
  fs::path folder;
};

// A variant as read: its changes when a sweep recorded them, else its first run folder.
struct Variant {
  std::string name;
  std::vector<std::string> changes;
  bool recorded = false;  // changes came from sweep.json
  fs::path folder;        // a finished run of it ("" when none)
};

// A whole file ("" when missing).
std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Gathers the runs of every input.
class Collector {
 public:
  // A sweep folder or a run folder.
  void add(const fs::path& input) {
    if (is_sweep_folder(input)) return add_sweep(input);
    if (fs::exists(input / "summary.json") || fs::exists(input / "status.json")) return add_run(input, input.string());
    throw std::runtime_error(input.string() + ": neither a sweep folder (sweep.json) nor a run folder (summary.json)");
  }

  // The table, once every input is in.
  Comparison finish() {
    if (runs_.empty()) {
      std::string why;
      for (const std::string& note : notes_) why += "\n  " + note;
      throw std::runtime_error("no finished run to report on" + why);
    }
    if (metrics_.empty()) metrics_ = default_metrics(runs_.front().summary);
    if (baseline_.empty()) baseline_ = variants_.front().name;
    fill_changes();
    Comparison out;
    out.notes = notes_;
    for (const SweepMetric& metric : metrics_) add_metric_rows(metric, out);
    for (const Variant& v : variants_) {
      VariantRuns r{v.name, {}};
      for (const Run& run : runs_)
        if (run.variant == v.name) r.folders.push_back(run.folder);
      if (!r.folders.empty()) out.runs.insert(v.name == baseline_ ? out.runs.begin() : out.runs.end(), std::move(r));
    }
    return out;
  }

 private:
  // The variant of that name, added when new.
  Variant& variant(const std::string& name) {
    for (Variant& v : variants_)
      if (v.name == name) return v;
    variants_.push_back({name, {}, false, {}});
    return variants_.back();
  }

  // Every cell of a sweep; the cells not done become notes.
  void add_sweep(const fs::path& folder) {
    const SweepRecord record = read_sweep(folder);
    if (baseline_.empty()) baseline_ = record.baseline;
    for (const SweepMetric& m : record.metrics) {
      const bool known = std::any_of(metrics_.begin(), metrics_.end(), [&](const SweepMetric& k) { return k.path == m.path; });
      if (!known) metrics_.push_back(m);
    }
    // A name another sweep already brought is told apart by this sweep's folder name.
    std::map<std::string, std::string> names;
    for (const RecordedVariant& v : record.variants) {
      const bool taken = std::any_of(variants_.begin(), variants_.end(), [&](const Variant& k) { return k.name == v.name; });
      names[v.name] = taken ? folder.filename().string() + "/" + v.name : v.name;
      if (taken) notes_.push_back("variant " + v.name + " of " + folder.string() + " shown as " + names[v.name] +
                                  " (another folder has a variant of that name)");
      Variant& into = variant(names[v.name]);
      into.changes = v.overrides;
      if (!v.config.empty()) into.changes.insert(into.changes.begin(), "config " + fs::path(v.config).filename().string());
      into.recorded = true;
    }
    auto shown = [&](const std::string& name) { return names.count(name) ? names[name] : name; };
    // The run folder says whether a cell is done; why not is best told by the sweep's own
    // record (a cell killed before its run folder existed), when the sweep ran it.
    const std::vector<std::string> recorded = read_cell_statuses(folder);
    for (const SweepCell& cell : record.cells) {
      const fs::path run = folder / cell.folder;
      std::string status = run_folder_status(run);
      const std::string why = cell.index < recorded.size() ? recorded[cell.index] : "";
      if (status != "done" && (why == "failed" || why == "killed" || why == "interrupted")) status = why;
      if (status != "done") {
        notes_.push_back(shown(cell.variant) + ", seed " + std::to_string(cell.seed) + ": " + status + " (left out)");
        continue;
      }
      add_done(shown(cell.variant), cell.seed, run);
    }
  }

  // One run folder as its own variant.
  void add_run(const fs::path& folder, const std::string& name) {
    const std::string status = run_folder_status(folder);
    variant(name);
    if (status != "done") {
      notes_.push_back(name + ": " + status + " (left out)");
      return;
    }
    std::uint64_t seed = 0;
    try {
      seed = json::parse(read_text(folder / "meta.json")).at("seed").get<std::uint64_t>();
    } catch (const json::exception&) {
      notes_.push_back(name + ": no seed in meta.json (taken as 0)");
    }
    add_done(name, seed, folder);
  }

  // A finished run of a variant.
  void add_done(const std::string& name, std::uint64_t seed, const fs::path& folder) {
    Variant& v = variant(name);
    if (v.folder.empty()) v.folder = folder;
    runs_.push_back({name, seed, read_summary(folder), folder});
  }

  // Changes of the variants no sweep recorded: the diff of their config from the baseline's.
  void fill_changes() {
    const Variant* base = nullptr;
    for (const Variant& v : variants_)
      if (v.name == baseline_) base = &v;
    for (Variant& v : variants_) {
      if (v.recorded || !base || base->folder.empty() || v.folder.empty() || &v == base) continue;
      Diagnostics ignored;
      const auto a = load_yaml_text(read_text(base->folder / "config.yaml"), "base", ignored);
      const auto b = load_yaml_text(read_text(v.folder / "config.yaml"), v.name, ignored);
      if (!a || !b) continue;
      for (const std::string& line : diff_specs(*a, *b))
        if (line.rfind("~ run.seed:", 0) != 0) v.changes.push_back(line.rfind("~ ", 0) == 0 ? line.substr(2) : line);
    }
  }

  // The values of `metric` per seed for one variant.
  std::map<std::uint64_t, double> values(const std::string& variant, const SweepMetric& metric) {
    std::map<std::uint64_t, double> out;
    for (const Run& r : runs_) {
      if (r.variant != variant) continue;
      if (auto x = summary_value(r.summary, metric.path)) out[r.seed] = *x;
      else missing_.insert(variant + ": no " + metric.path + " in summary.json");
    }
    return out;
  }

  // One metric's rows: the baseline first, then the others with their paired tests.
  void add_metric_rows(const SweepMetric& metric, Comparison& out) {
    const std::size_t first = out.rows.size();
    std::vector<const Variant*> order;
    for (const Variant& v : variants_) if (v.name == baseline_) order.push_back(&v);
    for (const Variant& v : variants_) if (v.name != baseline_) order.push_back(&v);
    const std::map<std::uint64_t, double> base = values(baseline_, metric);
    for (const Variant* v : order) {
      const std::map<std::uint64_t, double> mine = values(v->name, metric);
      ComparisonRow row{metric, v->name, v->changes, v->name == baseline_, false, {}, std::nullopt};
      std::vector<double> all, a, b;
      for (const auto& [seed, x] : mine) {
        all.push_back(x);
        if (auto it = base.find(seed); it != base.end()) {
          a.push_back(it->second);
          b.push_back(x);
        }
      }
      row.stats = summarize(all);
      if (!row.baseline) row.test = paired_t_test(a, b);
      out.rows.push_back(std::move(row));
    }
    mark_best(out.rows, first, metric.higher_is_better);
    for (const std::string& m : missing_) out.notes.push_back(m);
    missing_.clear();
  }

  // Marks the best mean among rows[first..].
  static void mark_best(std::vector<ComparisonRow>& rows, std::size_t first, bool higher) {
    ComparisonRow* best = nullptr;
    for (std::size_t k = first; k < rows.size(); ++k) {
      if (rows[k].stats.n == 0) continue;
      if (!best || (higher ? rows[k].stats.mean > best->stats.mean : rows[k].stats.mean < best->stats.mean)) best = &rows[k];
    }
    if (best) best->best = true;
  }

  std::vector<Variant> variants_;
  std::vector<Run> runs_;
  std::vector<SweepMetric> metrics_;
  std::string baseline_;
  std::vector<std::string> notes_;
  std::set<std::string> missing_;
};

// x with `digits` significant digits ("" for NaN).
std::string number(double x, int digits = 4) {
  if (std::isnan(x)) return "";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

// A p-value: three decimals, or scientific below 0.001.
std::string p_value(const std::optional<PairedTest>& test) {
  if (!test) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, test->p < 0.001 ? "%.1e" : "%.3f", test->p);
  return buf;
}

// The parts with `separator` between them.
std::string joined(const std::vector<std::string>& parts, const std::string& separator) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

// A CSV field, quoted when needed.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

// A Markdown table cell with its pipes escaped.
std::string md_cell(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

}  // namespace

Comparison compare_folders(const std::vector<fs::path>& inputs) {
  Collector collector;
  for (const fs::path& input : inputs) collector.add(input);
  return collector.finish();
}

std::string comparison_markdown(const Comparison& c) {
  std::string out =
      "| metric | variant | changes from the base | n | mean | sd | 95 % CI | p (paired t vs base) | |\n"
      "|---|---|---|---:|---:|---:|---|---:|---|\n";
  for (const ComparisonRow& r : c.rows) {
    std::string ci, test;
    if (r.stats.n >= 2) ci.append("[").append(number(r.stats.ci_low)).append(", ").append(number(r.stats.ci_high)).append("]");
    if (r.test) test.append(p_value(r.test)).append(" (").append(std::to_string(r.test->n)).append(" pairs)");
    const std::vector<std::string> cells = {
        md_cell(r.metric.path + (r.metric.higher_is_better ? " (higher is better)" : " (lower is better)")),
        md_cell(r.variant) + (r.baseline ? " (base)" : ""),
        md_cell(r.changes.empty() ? "(none)" : joined(r.changes, "; ")),
        std::to_string(r.stats.n), number(r.stats.mean), number(r.stats.sd), ci, test, r.best ? "best" : ""};
    out.append("| ").append(joined(cells, " | ")).append(" |\n");
  }
  for (const std::string& note : c.notes) out += "\nnote: " + note;
  if (!c.notes.empty()) out += "\n";
  return out;
}

std::string comparison_csv(const Comparison& c) {
  std::string out = "metric,better,variant,baseline,changes,n,mean,sd,ci_low,ci_high,p_paired,pairs,best\n";
  for (const ComparisonRow& r : c.rows) {
    out += csv_field(r.metric.path) + "," + (r.metric.higher_is_better ? "higher" : "lower") + "," + csv_field(r.variant) +
           "," + (r.baseline ? "1" : "0") + "," + csv_field(joined(r.changes, "; ")) + "," + std::to_string(r.stats.n) +
           "," + number(r.stats.mean, 10) + "," + number(r.stats.sd, 10) + "," + number(r.stats.ci_low, 10) + "," +
           number(r.stats.ci_high, 10) + "," + (r.test ? number(r.test->p, 6) : "") + "," +
           (r.test ? std::to_string(r.test->n) : "") + "," + (r.best ? "1" : "0") + "\n";
  }
  return out;
}

}  // namespace horde
