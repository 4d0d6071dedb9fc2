// horde.Horde: a running Horde over a Model, self-driven (run) or fed by Python (start/step).
#include <algorithm>
#include <cstddef>
#include <stdexcept>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/horde/learner_kinds.h"
#include "core/horde/state_archive.h"
#include "core/rng.h"
#include "dsl/canonical_yaml.h"
#include "dsl/compile_horde.h"
#include "python/src/bindings.h"

namespace horde::python {
namespace {

bool wants_rupee(const RunSettings& run) {
  return std::find(run.metrics.begin(), run.metrics.end(), "rupee") != run.metrics.end();
}

// Marks a numpy array read-only: views of the Horde's state are for reading.
py::array read_only(py::array a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

constexpr std::size_t kSignalCheckEvery = 4096;  // steps of run() between checks for Ctrl-C

}  // namespace

PyHorde::PyHorde(std::shared_ptr<LoadedModel> model, std::optional<std::uint64_t> seed,
                 std::optional<std::size_t> threads, std::optional<bool> rupee, std::optional<std::filesystem::path> record)
    : model_(std::move(model)) {
  const RunSettings& run = model_->loaded.compiled.run;
  seed_ = seed.value_or(run.seed);
  const std::size_t t = threads.value_or(run.threads);
  if (t < 1) throw std::invalid_argument("threads: expected at least 1, got " + std::to_string(t));
  if (model_->external()) {
    horde_ = std::make_unique<Horde>(model_->model(), seed_, t);
  } else {
    // Each Horde steps its own environment, built from the config like the compiled one.
    Diagnostics diagnostics;
    environment_ = build_environment(*model_->loaded.config.spec.find("environment"), KeyPath().key("environment"),
                                     diagnostics);
    if (!environment_) throw std::runtime_error(diagnostics.report());
    horde_ = std::make_unique<Horde>(model_->model(), *environment_, seed_, t);
    if (auto* source = dynamic_cast<ActionSource*>(environment_.get())) horde_->set_action_source(source);
  }
  if (rupee.value_or(wants_rupee(run))) horde_->monitor_rupee();
  if (record) {
    const SignalTable& signals = environment_ ? environment_->signals() : model_->environment().signals();
    experience_ = std::make_unique<ExperienceWriter>(record->string(), signals, model_->model().actions());
  }
}

std::unique_lock<std::mutex> PyHorde::lua_lock() {
  return model_->has_lua() ? std::unique_lock<std::mutex>(model_->lua_mutex) : std::unique_lock<std::mutex>();
}

std::unique_lock<std::mutex> PyHorde::claim(const char* what) const {
  std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
  if (!lock.owns_lock())
    throw std::logic_error(std::string("Horde.") + what + ": the Horde is in use by another thread (run() there has "
                           "not returned; h.stop() makes it return)");
  return lock;
}

void PyHorde::check_external(const char* what) const {
  if (environment_)
    throw std::logic_error(std::string("Horde.") + what + ": this Horde steps its own '" + environment_->name() +
                           "' environment; call run(steps=...) (start/step feed an `environment: {type: external}`)");
}

void PyHorde::record() {
  if (experience_) experience_->record(*horde_);
}

std::uint64_t PyHorde::run(std::optional<std::uint64_t> steps, std::optional<std::uint64_t> episodes) {
  if (!environment_)
    throw std::logic_error("Horde.run: the environment is external: feed it with start(obs) and step(obs, reward=...)");
  const RunSettings& settings = model_->loaded.compiled.run;
  const std::uint64_t s0 = horde_->steps(), e0 = horde_->episodes();
  std::uint64_t step_limit = 0, episode_limit = 0;  // totals; 0: none
  if (steps || episodes) {
    if (steps) step_limit = s0 + *steps;
    if (episodes) episode_limit = e0 + *episodes;
    if ((steps && *steps == 0) || (episodes && *episodes == 0)) return 0;
  } else {
    step_limit = settings.steps;
    episode_limit = settings.episodes;
    if (step_limit == 0 && episode_limit == 0)
      throw std::invalid_argument("Horde.run: no limit: pass steps= or episodes=, or set run.steps in the config");
  }
  if (replay_ended_) return 0;
  auto busy = claim("run");
  {
    py::gil_scoped_release release;
    auto lock = lua_lock();
    running_ = true;
    try {
      if (!begun_) {  // (in_episode() would not do: after an episode's end it is false until the next step)
        horde_->start();
        record();
        begun_ = true;
      }
      for (std::size_t k = 1; (step_limit == 0 || horde_->steps() < step_limit) &&
                              (episode_limit == 0 || horde_->episodes() < episode_limit);
           ++k) {
        if (stop_) break;
        if (k % kSignalCheckEvery == 0) {
          py::gil_scoped_acquire acquire;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C: KeyboardInterrupt
        }
        horde_->step();
        record();
      }
    } catch (const EndOfExperience&) {
      replay_ended_ = true;  // a replay ran out of recorded steps: complete
    } catch (...) {
      running_ = false;
      stop_ = false;
      throw;
    }
    running_ = false;
    stop_ = false;
  }
  return horde_->steps() - s0;
}

TimeStep PyHorde::time_step(const Observation& obs, StepType type, double reward, double discount) const {
  if (obs.ndim() != 1)
    throw std::invalid_argument("observation: expected a flat vector of " +
                                std::to_string(model_->model().environment_signals()) + " values, got " +
                                std::to_string(obs.ndim()) + " dimensions");
  TimeStep ts;
  ts.type = type;
  ts.reward = reward;
  ts.discount = discount;
  ts.observation = std::span<const double>(obs.data(), static_cast<std::size_t>(obs.size()));
  return ts;
}

Index PyHorde::start(Observation obs) {
  check_external("start");
  const TimeStep ts = time_step(obs, StepType::first, 0, 1);
  auto busy = claim("start");
  py::gil_scoped_release release;
  auto lock = lua_lock();
  horde_->begin(ts);
  record();
  return horde_->action();
}

long PyHorde::step(Observation obs, double reward, bool terminal, bool truncated, std::optional<double> discount) {
  check_external("step");
  auto busy = claim("step");
  if (!horde_->in_episode())
    throw std::logic_error("Horde.step: no episode is open: call start(obs) first (and again after a terminal or "
                           "truncated step)");
  if (terminal && discount && *discount != 0)
    throw std::invalid_argument("Horde.step: terminal=True with discount=" + std::to_string(*discount) +
                                " (a terminal has discount 0; a cut episode is truncated=True)");
  const StepType type = terminal || truncated ? StepType::last : StepType::mid;
  const TimeStep ts = time_step(obs, type, reward, discount.value_or(terminal ? 0.0 : 1.0));
  py::gil_scoped_release release;
  auto lock = lua_lock();
  horde_->step(ts);
  record();
  return horde_->in_episode() ? static_cast<long>(horde_->action()) : -1;
}

std::uint64_t PyHorde::drive(Observation obs, Observation rewards) {
  check_external("drive");
  const std::size_t n = model_->model().environment_signals();
  if (obs.ndim() != 2 || static_cast<std::size_t>(obs.shape(1)) != n || rewards.ndim() != 1 ||
      rewards.shape(0) != obs.shape(0) || obs.shape(0) < 1)
    throw std::invalid_argument("Horde._drive: expected observations (N, " + std::to_string(n) + ") and rewards (N,)");
  const std::size_t steps = static_cast<std::size_t>(obs.shape(0));
  const double* o = obs.data();
  const double* r = rewards.data();
  auto busy = claim("_drive");
  py::gil_scoped_release release;
  auto lock = lua_lock();
  TimeStep ts;
  ts.type = StepType::first;
  ts.observation = std::span<const double>(o, n);
  horde_->begin(ts);
  ts.type = StepType::mid;
  for (std::size_t k = 1; k < steps; ++k) {
    ts.reward = r[k];
    ts.observation = std::span<const double>(o + k * n, n);
    horde_->step(ts);
  }
  return steps - 1;
}

py::array PyHorde::report_view(py::handle owner, std::size_t offset) const {
  const std::span<const DemonReport> reports = horde_->reports();
  const char* base = reinterpret_cast<const char*>(reports.data()) + offset;
  return read_only(py::array(py::dtype::of<Real>(), {reports.size()}, {sizeof(DemonReport)}, base, owner));
}

py::array PyHorde::weights(py::handle owner, const py::handle& name) const {
  const Index d = model_->demon(name);
  auto busy = claim("weights");
  const CompiledDemon& demon = model_->model().demons()[d];
  const std::span<const Real> solo = horde_->solo_weights(d);
  if (!solo.empty()) {
    const bool action_values = learner_kind(demon.decl.learner).action_values;
    const std::size_t A = model_->model().actions();
    if (action_values)
      return read_only(py::array(py::dtype::of<Real>(), {solo.size() / A, A}, {A * sizeof(Real), sizeof(Real)},
                                 solo.data(), owner));
    return read_only(py::array(py::dtype::of<Real>(), {solo.size()}, {sizeof(Real)}, solo.data(), owner));
  }
  py::array_t<Real> out(horde_->weight_size(d));
  horde_->copy_weights(d, std::span<Real>(out.mutable_data(), out.size()));
  return out;
}

py::array PyHorde::signals() const {
  auto busy = claim("signals");
  const std::span<const double> s = horde_->signals();
  py::array_t<double> out(s.size());
  std::copy(s.begin(), s.end(), out.mutable_data());
  return out;
}

py::array PyHorde::policy(const py::handle& name) const {
  const auto& policies = model_->model().policies();
  const std::string wanted = name.cast<std::string>();
  auto busy = claim("policy");
  for (std::size_t p = 0; p < policies.size(); ++p) {
    if (policies[p].decl.name != wanted) continue;
    const std::span<const Real> probs = horde_->policy(static_cast<Index>(p));
    py::array_t<Real> out(probs.size());
    std::copy(probs.begin(), probs.end(), out.mutable_data());
    return out;
  }
  throw py::key_error("no policy named '" + wanted + "'");
}

void PyHorde::save(const std::filesystem::path& path) const {
  auto busy = claim("save");
  StateWriter out(path, model_->config_hash);
  out.section("python");
  out.io(seed_);
  out.io(horde_->monitors_rupee());
  out.io(model_->name);
  out.io(print_yaml(model_->loaded.config.spec));
  out.io(replay_ended_);
  horde_->save(out);
  out.commit();
}

std::unique_ptr<PyHorde> PyHorde::load(const std::filesystem::path& path, std::shared_ptr<LoadedModel> model,
                                       std::optional<std::size_t> threads) {
  if (!model) {  // the model from the config recorded in the checkpoint
    StateReader peek(path, StateReader::config_hash_of(path));
    peek.section("python");
    std::uint64_t seed = 0;
    bool rupee = false;
    std::string name, yaml;
    peek.io(seed);
    peek.io(rupee);
    peek.io(name);
    peek.io(yaml);
    model = std::make_shared<LoadedModel>();
    model->name = name;
    model->loaded = load_horde_text(yaml, name, {}, true);
    if (!model->loaded.ok() || !model->loaded.compiled.model)
      throw CheckpointError(path.string() + ": the config it recorded does not load again (pass the model: "
                            "horde.Horde.load(path, horde.load(CONFIG))):\n" + model->loaded.config.diagnostics.report());
    model->config_hash = hash_name(print_yaml(model->loaded.config.spec));
  }
  StateReader in(path, model->config_hash);
  in.section("python");
  std::uint64_t seed = 0;
  bool rupee = false, ended = false;
  std::string name, yaml;
  in.io(seed);
  in.io(rupee);
  in.io(name);
  in.io(yaml);
  in.io(ended);
  auto out = std::make_unique<PyHorde>(std::move(model), seed, threads, rupee, std::nullopt);
  out->horde_->load(in);
  out->replay_ended_ = ended;
  out->begun_ = true;
  return out;
}

void PyHorde::flush() {
  if (experience_) experience_->flush();
}

void bind_horde(py::module_& m) {
  py::register_exception<DivergenceError>(m, "DivergenceError", PyExc_RuntimeError);
  py::register_exception<CheckpointError>(m, "CheckpointError", PyExc_RuntimeError);
  py::register_exception<ExperienceFileError>(m, "ExperienceError", PyExc_ValueError);
  auto view = [](std::size_t offset) {
    return [offset](py::object self) { return self.cast<const PyHorde&>().report_view(self, offset); };
  };
  py::class_<PyHorde>(m, "Horde", "A running Horde: every demon of a Model learning from one stream.")
      .def(py::init<std::shared_ptr<LoadedModel>, std::optional<std::uint64_t>, std::optional<std::size_t>,
                    std::optional<bool>, std::optional<std::filesystem::path>>(),
           py::arg("model"), py::arg("seed") = py::none(), py::arg("threads") = py::none(),
           py::arg("rupee") = py::none(), py::arg("record") = py::none())
      .def("run", &PyHorde::run, py::arg("steps") = py::none(), py::arg("episodes") = py::none(),
           "learns from the config's own environment, GIL released; returns the transitions made")
      .def("stop", &PyHorde::request_stop, "asks a run() in another thread to return after its current step")
      .def_property_readonly("running", &PyHorde::running, "inside run()")
      .def("start", &PyHorde::start, py::arg("obs"), "opens an episode at observation obs; returns A_0")
      .def("step", &PyHorde::step, py::arg("obs"), py::kw_only(), py::arg("reward") = 0.0, py::arg("terminal") = false,
           py::arg("truncated") = false, py::arg("discount") = py::none(),
           "learns from the transition into obs; returns the next action, or -1 when the episode ended")
      .def("_drive", &PyHorde::drive, py::arg("observations"), py::arg("rewards"),
           "benchmarks: the same start/step loop in C++ over a recorded stream")
      .def("action", [](const PyHorde& self) { return self.horde().action(); }, "A_t, the action to take now")
      .def("behaviour_probability", [](const PyHorde& self) { return self.horde().behaviour_probability(); },
           "π_b(A_t|S_t)")
      .def_property_readonly("predictions", view(offsetof(DemonReport, prediction)),
                             "every demon's prediction before its last update (read-only view)")
      .def_property_readonly("td_errors", view(offsetof(DemonReport, delta)), "every demon's last δ (read-only view)")
      .def_property_readonly("ude", view(offsetof(DemonReport, ude)), "every demon's UDE (read-only view)")
      .def_property_readonly("rupee", view(offsetof(DemonReport, rupee)),
                             "every demon's RUPEE (read-only view; zeros unless monitored)")
      .def("weights", [](py::object self, py::handle demon) { return self.cast<const PyHorde&>().weights(self, demon); },
           py::arg("demon"), "a demon's weights: a read-only view for solo learners, a copy for bank demons")
      .def("predict", [](const PyHorde& self, py::handle demon) { return self.horde().predict(self.model().demon(demon)); },
           py::arg("demon"), "the demon's prediction at S_t now")
      .def_property_readonly("signals", &PyHorde::signals, "every signal slot at S_t (model.signals names them)")
      .def("policy", &PyHorde::policy, py::arg("name"), "π(·|S_t) of the named policy")
      .def("save", &PyHorde::save, py::arg("path"), "writes a checkpoint")
      .def_static("load", &PyHorde::load, py::arg("path"), py::arg("model") = py::none(), py::arg("threads") = py::none(),
                  "a Horde restored from a checkpoint (model: rebuilt from the config it recorded when absent)")
      .def("flush", &PyHorde::flush, "pushes the experience file's buffered bytes to disk")
      .def_property_readonly("model", &PyHorde::shared_model, "the Model it runs")
      .def_property_readonly("steps", [](const PyHorde& self) { return self.horde().steps(); }, "transitions so far")
      .def_property_readonly("episodes", [](const PyHorde& self) { return self.horde().episodes(); }, "episodes finished")
      .def_property_readonly("episode_steps", [](const PyHorde& self) { return self.horde().episode_steps(); })
      .def_property_readonly("in_episode", [](const PyHorde& self) { return self.horde().in_episode(); })
      .def_property_readonly("seed", &PyHorde::seed)
      .def_property_readonly("threads", [](const PyHorde& self) { return self.horde().threads(); })
      .def_property_readonly("monitors_rupee", [](const PyHorde& self) { return self.horde().monitors_rupee(); })
      .def_property_readonly("replay_ended", &PyHorde::replay_ended, "run() stopped at the end of a recording")
      .def("__repr__", [](const PyHorde& self) {
        return "<horde.Horde of " + self.model().name + ": " + std::to_string(self.horde().steps()) + " steps, " +
               std::to_string(self.horde().episodes()) + " episodes>";
      });
}

}  // namespace horde::python
