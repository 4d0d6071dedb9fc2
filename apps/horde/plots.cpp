#include "apps/horde/plots.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

#include "apps/horde/statistics.h"
#include "apps/horde/summary_metrics.h"

namespace horde {
namespace fs = std::filesystem;
namespace {

// A gnuplot string literal (single quotes; a quote is doubled).
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char ch : text) out += ch == '\'' ? std::string("''") : std::string(1, ch);
  return out + "'";
}

// dir/<stem><k>_<n>.dat: a data file of run k.
fs::path numbered_file(const fs::path& dir, const char* stem, std::size_t k, std::size_t n) {
  std::string name(stem);
  name.append(std::to_string(k)).append("_").append(std::to_string(n)).append(".dat");
  return dir / name;
}

// The comma-separated fields of one CSV row (no quoting: Horde's CSV files need none).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream row(line);
  for (std::string field; std::getline(row, field, ',');) f.push_back(field);
  return f;
}

// Column `column` (0-based, named `name` in messages) of every row of a CSV file after its
// header; `what` says what kind of folder holds the file.
std::vector<double> csv_column(const fs::path& file, std::size_t column, const char* name, const char* what) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read (is this " + what + "?)");
  std::vector<double> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::vector<std::string> f = csv_fields(line);
    if (f.size() <= column) throw std::runtime_error(file.string() + ": a row without a " + name + " column: " + line);
    out.push_back(std::stod(f[column]));
  }
  return out;
}

// The goal differences of a games.csv, in game order.
std::vector<double> goal_differences(const fs::path& file) {
  return csv_column(file, 4, "goal_difference", "a soccer series folder");
}

// Per bin: first game, mean goal difference, win rate.
void write_bins(const std::vector<double>& d, std::size_t bin, const fs::path& data) {
  std::ofstream out(data);
  for (std::size_t b = 0; b < d.size(); b += bin) {
    const std::size_t e = std::min(d.size(), b + bin);
    double sum = 0, wins = 0;
    for (std::size_t k = b; k < e; ++k) {
      sum += d[k];
      wins += d[k] > 0;
    }
    const double n = static_cast<double>(e - b);
    out << b + (e - b) / 2.0 << ' ' << sum / n << ' ' << wins / n << '\n';
  }
}

std::string label(const fs::path& run, std::size_t runs) {
  return runs == 1 ? run.filename().string() : run.parent_path().filename().string() + "/" + run.filename().string();
}

// The baseline a series folder played beside it (summary.json's baseline_team).
std::string baseline_team(const fs::path& run) {
  const nlohmann::json summary = read_summary(run);
  const auto team = summary.find("baseline_team");  // end() when the summary is missing or no object
  return team != summary.end() && team->is_string() ? team->get<std::string>() : "baseline";
}

// Two panels: goal difference and win rate per bin; baselines dashed.
std::string series_script(const PlotRequest& r, const fs::path& dir) {
  std::ostringstream gd, wr;
  std::size_t k = 0;
  for (const fs::path& run : r.runs) {
    const fs::path data = numbered_file(dir, "series", k, 0);
    write_bins(goal_differences(run / "games.csv"), r.bin_games, data);
    const std::string name = label(run, r.runs.size());
    gd << (k ? ", " : "") << quoted(data.string()) << " using 1:2 with linespoints lw 2 title " << quoted(name + ": learner");
    wr << (k ? ", " : "") << quoted(data.string()) << " using 1:3 with linespoints lw 2 title " << quoted(name + ": learner");
    if (fs::exists(run / "baseline.csv")) {
      const std::string team = baseline_team(run);
      const fs::path base = numbered_file(dir, "baseline", k, 0);
      write_bins(goal_differences(run / "baseline.csv"), r.bin_games, base);
      gd << ", " << quoted(base.string()) << " using 1:2 with lines dt 2 lw 2 title " << quoted(name + ": " + team + ", same seeds");
      wr << ", " << quoted(base.string()) << " using 1:3 with lines dt 2 lw 2 title " << quoted(name + ": " + team + ", same seeds");
    }
    ++k;
  }
  std::ostringstream s;
  s << "set terminal pngcairo size 1000,800 font ',10' noenhanced\nset output " << quoted(r.out.string()) << "\n"
    << "set multiplot layout 2,1\nset grid\nset key outside right top\nset xlabel 'game'\n"
    << "set ylabel 'goal difference per game (mean of " << r.bin_games << ")'\nset xzeroaxis lt -1\n"
    << "plot " << gd.str() << "\nset ylabel 'win rate'\nset yrange [0:1]\nplot " << wr.str() << "\nunset multiplot\n";
  return s.str();
}

// One line per (run, demon) of `metric` over the steps.
std::string metrics_script(const PlotRequest& r, const fs::path& dir) {
  std::ostringstream lines;
  std::size_t k = 0;
  for (const fs::path& run : r.runs) {
    std::ifstream in(run / "metrics.csv");
    if (!in) throw std::runtime_error((run / "metrics.csv").string() + ": cannot read (is this a run folder?)");
    std::map<std::string, std::ofstream> files;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const std::vector<std::string> f = csv_fields(line);
      if (f.size() != 4 || f[2] != r.metric) continue;
      auto [it, fresh] = files.try_emplace(f[1]);
      if (fresh) {
        const fs::path data = numbered_file(dir, "m", k, files.size());
        it->second.open(data);
        lines << (lines.tellp() > 0 ? ", " : "") << quoted(data.string()) << " using 1:2 with lines title "
              << quoted(label(run, r.runs.size()) + ": " + f[1]);
      }
      it->second << f[0] << ' ' << f[3] << '\n';
    }
    if (files.empty()) throw std::runtime_error((run / "metrics.csv").string() + ": no '" + r.metric + "' rows");
    ++k;
  }
  std::ostringstream s;
  s << "set terminal pngcairo size 1000,600 font ',10' noenhanced\nset output " << quoted(r.out.string()) << "\n"
    << "set grid\nset key outside right top\nset xlabel 'step'\nset ylabel " << quoted(r.metric) << "\nplot "
    << lines.str() << "\n";
  return s.str();
}

// The episode lengths of an episodes.csv, in episode order.
std::vector<double> episode_lengths(const fs::path& file) {
  return csv_column(file, 2, "length", "a run folder of an episodic run");
}

// One run's curve: goal difference per bin (series) or episode length per episode.
std::vector<double> curve_of(const fs::path& run, std::size_t bin) {
  if (!fs::exists(run / "games.csv")) return episode_lengths(run / "episodes.csv");
  const std::vector<double> d = goal_differences(run / "games.csv");
  std::vector<double> bins;
  for (std::size_t b = 0; b < d.size(); b += bin) {
    double sum = 0;
    const std::size_t e = std::min(d.size(), b + bin);
    for (std::size_t k = b; k < e; ++k) sum += d[k];
    bins.push_back(sum / static_cast<double>(e - b));
  }
  return bins;
}

// Per point: x, the mean over the runs that reach it, and its 95 % CI (t quantile).
void write_band(const std::vector<std::vector<double>>& curves, double x_step, double x0, const fs::path& data) {
  std::ofstream out(data);
  std::size_t longest = 0;
  for (const auto& c : curves) longest = std::max(longest, c.size());
  for (std::size_t k = 0; k < longest; ++k) {
    std::vector<double> at;
    for (const auto& c : curves)
      if (k < c.size()) at.push_back(c[k]);
    const SampleSummary s = summarize(at);
    const double low = at.size() > 1 ? s.ci_low : s.mean, high = at.size() > 1 ? s.ci_high : s.mean;
    out << x0 + x_step * static_cast<double>(k) << ' ' << s.mean << ' ' << low << ' ' << high << '\n';
  }
}

// Runs gnuplot on `script` (in dir); std::runtime_error with its message on failure.
void run_gnuplot(const std::string& script, const fs::path& dir, const fs::path& out) {
  const fs::path file = dir / "plot.gp";
  std::ofstream(file) << script;
  const std::string command = "gnuplot " + file.string() + " 2>" + (dir / "gnuplot.err").string();
  const int status = std::system(command.c_str());
  if (status == 0) return;
  std::ifstream err(dir / "gnuplot.err");
  const std::string why((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw std::runtime_error("plot: gnuplot is not installed (apt-get install gnuplot-nox, or run scripts/setup.sh)");
  throw std::runtime_error("plot: gnuplot failed writing " + out.string() + ": " + why);
}

// A scratch folder for data files and the script, removed when it goes.
struct ScratchFolder {
  fs::path dir = fs::temp_directory_path() / ("horde_plot_" + std::to_string(getpid()));
  ScratchFolder() { fs::create_directories(dir); }
  ~ScratchFolder() { fs::remove_all(dir); }
};

}  // namespace

void plot_groups(const std::vector<CurveGroup>& groups, const fs::path& out, std::size_t bin_games) {
  if (groups.empty() || groups.front().runs.empty()) throw std::runtime_error("plot: no finished run to draw");
  const ScratchFolder scratch;
  const bool series = fs::exists(groups.front().runs.front() / "games.csv");
  std::ostringstream lines;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<std::vector<double>> curves;
    for (const fs::path& run : groups[g].runs) curves.push_back(curve_of(run, bin_games));
    const fs::path data = numbered_file(scratch.dir, "band", g, 0);
    const double step = series ? static_cast<double>(bin_games) : 1.0;
    write_band(curves, step, series ? step / 2 : 1.0, data);
    const std::string name = groups[g].name + " (" + std::to_string(curves.size()) + " runs)";
    lines << (g ? ", " : "") << quoted(data.string()) << " using 1:3:4 with filledcurves fs transparent solid 0.2 lc "
          << g + 1 << " notitle, " << quoted(data.string()) << " using 1:2 with lines lw 2 lc " << g + 1 << " title "
          << quoted(name);
  }
  std::ostringstream script;
  script << "set terminal pngcairo size 1000,600 font ',10' noenhanced\nset output " << quoted(out.string()) << "\n"
         << "set grid\nset key outside right top\n"
         << (series ? "set xlabel 'game'\nset ylabel 'goal difference per game (mean of " + std::to_string(bin_games) +
                          "), mean and 95 % band over runs'\n"
                    : std::string("set xlabel 'episode'\nset ylabel 'episode length, mean and 95 % band over runs'\n"))
         << "plot " << lines.str() << "\n";
  run_gnuplot(script.str(), scratch.dir, out);
}

std::size_t bin_games_of(const fs::path& run) {
  const nlohmann::json summary = read_summary(run);
  const auto bin = summary.find("bin_games");
  return bin != summary.end() && bin->is_number_unsigned() ? bin->get<std::size_t>() : 20;
}

void plot_runs(const PlotRequest& r) {
  if (r.runs.empty()) throw std::runtime_error("plot: no run folder given");
  for (const fs::path& run : r.runs)
    if (!fs::is_directory(run)) throw std::runtime_error(run.string() + ": no such run folder");
  const bool series = fs::exists(r.runs.front() / "games.csv");
  const ScratchFolder scratch;
  run_gnuplot(series ? series_script(r, scratch.dir) : metrics_script(r, scratch.dir), scratch.dir, r.out);
}

}  // namespace horde
