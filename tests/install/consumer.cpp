// Learns the installed configs/examples/random_walk.yaml through the installed libraries and
// checks the on-policy TD(λ) demon against the closed form (state s of the 7-state walk is
// worth s/8 under the behaviour). Exit 0 when it agrees to 0.05, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <memory>

#include "apps/horde/load_horde.h"
#include "core/horde/horde.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer RANDOM_WALK_YAML\n");
    return 2;
  }
  horde::LoadedHorde loaded = horde::load_horde(argv[1], {}, true);
  if (!loaded.ok() || !loaded.compiled.ok()) {
    std::fprintf(stderr, "%s", loaded.config.diagnostics.report().c_str());
    return 2;
  }
  const horde::RunSettings& run = loaded.compiled.run;
  horde::Horde horde(*loaded.compiled.model, *loaded.compiled.environment, run.seed, run.threads);
  horde.start();
  while (horde.steps() < run.steps) horde.step();
  const horde::Index demon = horde.model().find_demon("v_behaviour");
  double worst = 0;
  for (std::size_t s = 1; s < 8; ++s) worst = std::max(worst, std::abs(horde.weight(demon, s) - double(s) / 8));
  std::printf("%zu demons, %llu steps, Real of %zu bytes, v_behaviour(4) = %.2f, largest error %.3f\n",
              horde.model().demons().size(), static_cast<unsigned long long>(horde.steps()), sizeof(horde::Real),
              double(horde.weight(demon, 4)), worst);
  return worst < 0.05 ? 0 : 1;
}
