#include "core/environments/make_environment.h"

#include <stdexcept>

#include "core/environments/baird_counterexample.h"
#include "core/environments/continuous_grid_world.h"
#include "core/environments/mountain_car.h"
#include "core/environments/random_walk.h"

namespace horde {

std::vector<std::string> environment_names() {
  return {"baird", "continuous_grid_world", "mountain_car", "random_walk"};
}

std::unique_ptr<Environment> make_environment(std::string_view name) {
  if (name == "baird") return std::make_unique<BairdCounterexample>();
  if (name == "continuous_grid_world") return std::make_unique<ContinuousGridWorld>();
  if (name == "mountain_car") return std::make_unique<MountainCar>();
  if (name == "random_walk") return std::make_unique<RandomWalk>();
  std::string known;
  for (const auto& n : environment_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("make_environment: unknown environment \"" + std::string(name) +
                              "\"; known environments: " + known);
}

}  // namespace horde
