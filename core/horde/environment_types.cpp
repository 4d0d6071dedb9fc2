// The environments a config's `environment: {type: ...}` may name.
#include "core/environments/baird_counterexample.h"
#include "core/environments/continuous_grid_world.h"
#include "core/environments/external_environment.h"
#include "core/environments/mountain_car.h"
#include "core/environments/random_walk.h"
#include "core/horde/builders.h"
#include "core/horde/experience_log.h"

namespace horde {
namespace {

ParamSpec step_limit() {
  return bounded(integer_param("step_limit", "steps after which an episode is cut (0: none)", 0), 0, std::nullopt);
}

EnvironmentTable& table() {
  static EnvironmentTable t = [] {
    EnvironmentTable e("environment");
    e.add({"random_walk", "a chain of states between two terminals (Sutton & Barto example 6.2); signal: state",
           {bounded(integer_param("states", "non-terminal states", 5), 1, std::nullopt),
            bounded(integer_param("start", "start state (0: the middle)", 0), 0, std::nullopt),
            number_param("right_reward", "reward for reaching the right end", 1.0),
            number_param("left_reward", "reward for reaching the left end", 0.0)},
           [](const Params& p) -> std::unique_ptr<Environment> {
             RandomWalkOptions o;
             o.states = static_cast<std::size_t>(p.integer("states"));
             o.start = static_cast<std::size_t>(p.integer("start"));
             o.right_reward = p.number("right_reward");
             o.left_reward = p.number("left_reward");
             return std::make_unique<RandomWalk>(o);
           }});
    e.add({"baird", "Baird's counterexample (Sutton & Barto §11.2): 7 states, dashed/solid; signal: state",
           {bounded(number_param("discount", "the task's γ", 0.99), 0, 1)},
           [](const Params& p) -> std::unique_ptr<Environment> {
             return std::make_unique<BairdCounterexample>(BairdOptions{p.number("discount")});
           }});
    e.add({"mountain_car", "Mountain Car (Sutton & Barto §10.1); signals: position, velocity; 3 actions",
           {step_limit()},
           [](const Params& p) -> std::unique_ptr<Environment> {
             return std::make_unique<MountainCar>(MountainCarOptions{static_cast<std::size_t>(p.integer("step_limit"))});
           }});
    e.add({"continuous_grid_world", "the unit square with a goal corner (Degris et al. 2012); signals: x, y; 4 actions",
           {bounded(number_param("move", "length of one move", 0.05), 0, 1, true),
            bounded(number_param("noise_sd", "Gaussian noise per coordinate per step", 0.01), 0, std::nullopt),
            bounded(number_param("goal_size", "side of the goal square", 0.1), 0, 1, true),
            number_param("start_x", "start x", 0.1), number_param("start_y", "start y", 0.1), step_limit()},
           [](const Params& p) -> std::unique_ptr<Environment> {
             ContinuousGridWorldOptions o;
             o.move = p.number("move");
             o.noise_sd = p.number("noise_sd");
             o.goal_size = p.number("goal_size");
             o.start_x = p.number("start_x");
             o.start_y = p.number("start_y");
             o.step_limit = static_cast<std::size_t>(p.integer("step_limit"));
             return std::make_unique<ContinuousGridWorld>(o);
           }});
    ParamSpec file = typed_param("file", ParamSpec::Type::text, "the experience file a run recorded (`run.record.trajectory: true`)", true);
    e.add({"replay", "replays recorded experience (signals, actions, π_b) so demons learn offline", {file},
           [](const Params& p) -> std::unique_ptr<Environment> {
             return std::make_unique<ReplayEnvironment>(p.text("file"));
           }});
    ParamSpec signals = typed_param("signals", ParamSpec::Type::records,
                                    "the observation's signals in slot order, each {name, min, max} (range optional)", true);
    signals.fields = {typed_param("name", ParamSpec::Type::text, "the signal's name", true),
                      number_param("min", "lowest value (with max: the declared range a tile coder may use)"),
                      number_param("max", "highest value")};
    e.add({"external", "time steps fed from outside (a Python simulator through horde.Horde.start/step); declares "
                       "its signals and actions",
           {signals, bounded(integer_param("actions", "discrete actions", 1), 1, std::nullopt)},
           [](const Params& p) -> std::unique_ptr<Environment> {
             ExternalOptions o;
             for (const Params& s : p.records("signals")) {
               ExternalSignal signal{s.text("name"), std::nullopt};
               if (s.has("min") != s.has("max"))
                 throw std::invalid_argument("signals: '" + signal.name + "': give both min and max, or neither");
               if (s.has("min")) signal.range = SignalRange{s.number("min"), s.number("max")};
               o.signals.push_back(std::move(signal));
             }
             o.actions = static_cast<std::size_t>(p.integer("actions"));
             return std::make_unique<ExternalEnvironment>(o);
           }});
    return e;
  }();
  return t;
}

}  // namespace

const EnvironmentTable& environment_types() { return table(); }

void register_environment(TypeEntry<EnvironmentBuilder> entry) { table().add(std::move(entry)); }

}  // namespace horde
