// horde._load and horde.Model: a config (a path, or YAML text) loaded, validated and compiled.
#include <filesystem>
#include <sstream>

#include <pybind11/stl.h>

#include "apps/horde/check_report.h"
#include "core/rng.h"
#include "dsl/canonical_yaml.h"
#include "python/src/bindings.h"

namespace horde::python {

Index LoadedModel::demon(const py::handle& name_or_index) const {
  const auto& demons = model().demons();
  if (py::isinstance<py::int_>(name_or_index)) {
    const long k = name_or_index.cast<long>();
    if (k < 0 || static_cast<std::size_t>(k) >= demons.size())
      throw py::index_error("demon " + std::to_string(k) + " out of range (the model has " +
                            std::to_string(demons.size()) + " demons)");
    return static_cast<Index>(k);
  }
  const std::string name = name_or_index.cast<std::string>();
  const Index d = model().find_demon(name);
  if (d == kNone) throw py::key_error("no demon named '" + name + "'");
  return d;
}

namespace {

// One diagnostic as a dict: location text, file, line, column, key path, message, notes.
py::dict diagnostic_dict(const Diagnostic& d) {
  py::dict out;
  out["location"] = d.location.str();
  out["file"] = d.location.file;
  out["line"] = d.location.line;
  out["column"] = d.location.column;
  out["path"] = d.path;
  out["message"] = d.message;
  out["severity"] = d.severity == Severity::error ? "error" : "warning";
  out["notes"] = d.notes;
  out["text"] = d.str();
  return out;
}

// (model or None, the report of every diagnostic, the diagnostics as dicts). A config whose
// environment plays without demons (a fixed soccer strategy) compiles to no model: an error here.
py::tuple load(const std::string& source, const std::vector<std::string>& overrides, bool is_text,
               const std::string& name) {
  auto model = std::make_shared<LoadedModel>();
  model->name = is_text ? name : source;
  model->loaded = is_text ? load_horde_text(source, name, overrides, true) : load_horde(source, overrides, true);
  Diagnostics& diagnostics = model->loaded.config.diagnostics;
  if (!diagnostics.has_errors() && !model->loaded.compiled.model)
    diagnostics.error(SourceLocation::in_file(model->name, 0, 0), KeyPath().key("demons"),
                      "no demons: this environment plays on its own (use `horde run`); a Python Horde needs demons");
  py::list items;
  for (const Diagnostic& d : diagnostics.all()) items.append(diagnostic_dict(d));
  if (diagnostics.has_errors()) return py::make_tuple(py::none(), diagnostics.report(), items);
  model->config_hash = hash_name(print_yaml(model->loaded.config.spec));
  return py::make_tuple(model, diagnostics.report(), items);
}

}  // namespace

void bind_model(py::module_& m) {
  m.def("_load", &load, py::arg("source"), py::arg("overrides"), py::arg("is_text"), py::arg("name"),
        "Loads and compiles a config; use horde.load(), which raises horde.ConfigError.");
  py::class_<LoadedModel, std::shared_ptr<LoadedModel>>(m, "Model",
                                                        "A compiled Horde config (immutable): made by horde.load().")
      .def_readonly("name", &LoadedModel::name, "the config's path, or the name given to a config passed as text")
      .def("check", [](const LoadedModel& self) {
             std::ostringstream out;
             write_check_report(self.name, self.loaded, out);
             return out.str();
           }, "the report of `horde check`")
      .def("print_config", [](const LoadedModel& self, bool provenance) {
             PrintOptions options;
             options.provenance = provenance;
             return print_yaml(self.loaded.config.spec, options);
           }, py::arg("provenance") = false, "the resolved config as canonical YAML (`horde print-config`)")
      .def_property_readonly("environment", [](const LoadedModel& self) { return self.environment().name(); },
                             "the environment type ('external' when Python feeds the time steps)")
      .def_property_readonly("external", &LoadedModel::external, "time steps come from Python (start/step)")
      .def_property_readonly("observation", [](const LoadedModel& self) { return self.environment().signals().names(); },
                             "the environment's signal names, in the order an observation lists them")
      .def_property_readonly("ranges", [](const LoadedModel& self) {
             py::list out;
             const SignalTable& t = self.environment().signals();
             for (std::size_t k = 0; k < t.size(); ++k) {
               if (auto r = t.range(k)) out.append(py::make_tuple(r->min, r->max));
               else out.append(py::none());
             }
             return out;
           }, "each observation signal's declared (min, max), or None")
      .def_property_readonly("actions", [](const LoadedModel& self) { return self.model().actions(); },
                             "the number of discrete actions")
      .def_property_readonly("signals", [](const LoadedModel& self) { return self.model().signal_names(); },
                             "every signal slot: the observation, reward, discount, then the derived signals")
      .def_property_readonly("demons", [](const LoadedModel& self) {
             std::vector<std::string> names;
             for (const auto& d : self.model().demons()) names.push_back(d.decl.name);
             return names;
           }, "demon names, in the order of every per-demon array")
      .def_property_readonly("learners", [](const LoadedModel& self) {
             std::vector<std::string> kinds;
             for (const auto& d : self.model().demons()) kinds.push_back(learner_kind_name(d.decl.learner));
             return kinds;
           }, "each demon's learner type (td, gtd, gq, greedy_gq, ...)")
      .def_property_readonly("policies", [](const LoadedModel& self) {
             std::vector<std::string> names;
             for (const auto& p : self.model().policies()) names.push_back(p.decl.name);
             return names;
           }, "policy names")
      .def_property_readonly("run", [](const LoadedModel& self) {
             const RunSettings& r = self.loaded.compiled.run;
             py::dict out;
             out["steps"] = r.steps;
             out["episodes"] = r.episodes;
             out["seed"] = r.seed;
             out["threads"] = r.threads;
             out["log_interval"] = r.log_interval;
             out["metrics"] = r.metrics;
             return out;
           }, "the config's run settings (steps, episodes, seed, threads, log_interval, metrics)")
      .def("__repr__", [](const LoadedModel& self) {
        return "<horde.Model " + self.name + ": " + self.environment().name() + ", " +
               std::to_string(self.model().demons().size()) + " demons>";
      });
}

}  // namespace horde::python
