// The C++ side of `import horde` (pybind11): a loaded model (LoadedModel: the resolved config,
// its diagnostics, the compiled HordeModel and the config's Lua state) and a running Horde
// over it (PyHorde: on the config's own environment, or fed time steps from Python). The
// per-step work stays in C++; Python passes observations and reads numpy views of the results.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <filesystem>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "apps/horde/load_horde.h"
#include "core/horde/experience_log.h"
#include "core/horde/horde.h"

namespace horde::python {

namespace py = pybind11;

// An observation (or a stream of them) as C++ reads it: float64, contiguous; a float64 numpy
// array passes without a copy, anything else (a list, float32) is converted.
using Observation = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A config that loaded and compiled: immutable once made; Hordes share it.
struct LoadedModel {
  LoadedHorde loaded;  // resolved spec, diagnostics, compiled environment (its declaration) and model
  std::string name;    // the path, or the name given to a config passed as text
  std::uint64_t config_hash = 0;  // of the canonical YAML: a checkpoint only loads into its own model
  std::mutex lua_mutex;           // the config's Lua functions run for one Horde at a time

  const HordeModel& model() const { return *loaded.compiled.model; }
  const Environment& environment() const { return *loaded.compiled.environment; }  // the declaration
  bool external() const { return environment().driven_from_outside(); }  // time steps come from Python
  bool has_lua() const { return loaded.config.lua != nullptr; }
  Index demon(const py::handle& name_or_index) const;  // IndexError / KeyError naming the demon
};

// A Horde and, for a built-in environment, the environment it steps.
class PyHorde {
 public:
  // seed, threads: the config's run.seed and run.threads when absent; rupee: the config's
  // run.log.metrics lists rupee when absent; record: an experience file to write every step to.
  PyHorde(std::shared_ptr<LoadedModel> model, std::optional<std::uint64_t> seed, std::optional<std::size_t> threads,
          std::optional<bool> rupee, std::optional<std::filesystem::path> record);

  // Self-driven: `steps` more transitions (or `episodes` more episodes; neither: until the
  // config's run.steps / run.episodes totals), GIL released; returns the transitions made.
  std::uint64_t run(std::optional<std::uint64_t> steps, std::optional<std::uint64_t> episodes);
  void request_stop() noexcept { stop_ = true; }  // from another Python thread: run() returns soon
  bool running() const noexcept { return running_; }  // inside run() (the GIL released)

  // Driven from Python (external environments): opens an episode at `obs`; returns A_0.
  Index start(Observation obs);
  // The transition into `obs`; returns A_{t+1}, or -1 when the step ended the episode.
  long step(Observation obs, double reward, bool terminal, bool truncated, std::optional<double> discount);
  // The C++ loop over a whole stream (benchmarks): start(obs[0]), then mid steps step(obs[k], rewards[k]).
  std::uint64_t drive(Observation obs, Observation rewards);

  // Results: views of every demon's last report (prediction, td_error, ude, rupee).
  py::array report_view(py::handle owner, std::size_t offset) const;
  // A demon's weights: a read-only view (owned by `owner`) for solo learners, a copy for bank demons.
  py::array weights(py::handle owner, const py::handle& demon) const;
  py::array signals() const;                      // every signal slot at S_t (a copy)
  py::array policy(const py::handle& name) const;  // π(·|S_t) of a named policy (a copy)

  void save(const std::filesystem::path& path) const;  // a checkpoint (core/horde/state_archive.h)
  // A Horde restored from `path` (written by save() from a Horde of the same model).
  static std::unique_ptr<PyHorde> load(const std::filesystem::path& path, std::shared_ptr<LoadedModel> model,
                                       std::optional<std::size_t> threads);
  void flush();  // the experience file's buffered bytes to disk

  const Horde& horde() const { return *horde_; }                         // the C++ Horde
  const LoadedModel& model() const { return *model_; }                   // the model it runs
  std::shared_ptr<LoadedModel> shared_model() const { return model_; }   // the same, for Python
  std::uint64_t seed() const noexcept { return seed_; }                  // the run seed
  bool replay_ended() const noexcept { return replay_ended_; }  // run() stopped at the recording's end

 private:
  std::unique_lock<std::mutex> lua_lock();  // held while C++ may call the config's Lua functions
  // Claims the Horde for one call (run, start, step, save, weights, signals, policy): std::logic_error naming
  // `what` when another Python thread is inside one (its GIL released), instead of a data race.
  std::unique_lock<std::mutex> claim(const char* what) const;
  void check_external(const char* what) const;  // std::logic_error unless the environment is external
  TimeStep time_step(const Observation& obs, StepType type, double reward, double discount) const;
  void record();  // the experience file, if any, after begin() / step()

  std::shared_ptr<LoadedModel> model_;        // shared by every Horde of the model
  std::unique_ptr<Environment> environment_;  // null when driven from Python
  std::uint64_t seed_;                        // names every random stream
  std::unique_ptr<Horde> horde_;              // the per-run state
  std::unique_ptr<ExperienceWriter> experience_;  // null unless recording
  mutable std::mutex busy_;            // held by the call that is using the Horde (claim())
  std::atomic<bool> stop_ = false;     // set by request_stop()
  std::atomic<bool> running_ = false;  // inside run() with the GIL released
  bool replay_ended_ = false;          // a replay environment ran out of recorded steps
  bool begun_ = false;                 // run() has started the environment (or a checkpoint was loaded)
};

void bind_model(py::module_& m);  // load, Model
void bind_horde(py::module_& m);  // Horde

}  // namespace horde::python
