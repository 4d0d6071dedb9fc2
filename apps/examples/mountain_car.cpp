// Greedy-GQ(λ) learns Mountain Car (Sutton & Barto 2nd ed., example 10.1) and prints the steps
// of every episode, then a summary: the quickest way to watch a Horde learner learn.
//
//   horde-example-mountain-car [--episodes N] [--seed S]
//
// Setup (checked by tests/core_f32/greedy_gq_mountain_car_test.cpp): 8 tilings of 9×9 over
// (position, velocity) plus a bias, hashed into 4097 state features; α_θ = 0.1/9 (active
// features), α_w = 0.001·α_θ, λ = 0.9, replacing traces, γ = 1 until the goal; the behaviour
// is ε-greedy (ε = 0.05) on the learned values, so learning is off-policy for the greedy target.
// Episodes are cut at 5000 steps. Zero initial values are optimistic (every reward is −1).
#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/environments/mountain_car.h"
#include "core/features/tile_coder.h"
#include "core/learners/greedy_gq.h"
#include "core/policies/epsilon_greedy_policy.h"
#include "core/policies/uniform_policy.h"
#include "core/rng.h"

namespace {

using namespace horde;

constexpr const char* kProgram = "horde-example-mountain-car";
constexpr std::size_t kStepLimit = 5000;
constexpr std::size_t kSummaryWindow = 20;  // episodes averaged at each end in the summary
constexpr int kRandomEpisodes = 20;         // episodes of the uniformly random policy, for comparison

struct Options {
  std::uint64_t episodes = 200;  // --episodes N (>= 1)
  std::uint64_t seed = 1;        // --seed S
};

// Prints the problem and the usage line to stderr; returns the exit code for a usage error.
int usage_error(const char* problem, std::string_view detail) {
  std::fprintf(stderr, "%s: %s%.*s\nusage: %s [--episodes N] [--seed S]\n", kProgram, problem,
               static_cast<int>(detail.size()), detail.data(), kProgram);
  return 2;
}

// Parses a whole decimal unsigned integer; false on anything else.
bool parse_unsigned(std::string_view text, std::uint64_t& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

// Fills options from argv; returns 0, or the exit code of a usage error (already reported).
int parse_flags(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::printf("usage: %s [--episodes N] [--seed S]\n  --episodes N  learning episodes (default 200)\n"
                  "  --seed S      run seed (default 1)\n", kProgram);
      return -1;
    }
    if (flag != "--episodes" && flag != "--seed") return usage_error("unknown flag: ", flag);
    if (i + 1 == argc) return usage_error("missing value after ", flag);
    const std::string_view value = argv[++i];
    std::uint64_t number = 0;
    if (!parse_unsigned(value, number) || (flag == "--episodes" && number == 0))
      return usage_error(flag == "--episodes" ? "--episodes: expected an integer >= 1, got: "
                                              : "--seed: expected an unsigned integer, got: ",
                         value);
    (flag == "--episodes" ? options.episodes : options.seed) = number;
  }
  return 0;
}

TileCoder mountain_car_tiles() {
  TileCoderConfig config;
  config.input_count = 2;
  config.memory = 4097;
  config.groups = {{.variables = {{.input = 0, .min = MountainCar::kMinPosition, .max = MountainCar::kMaxPosition, .resolution = 9},
                                  {.input = 1, .min = -MountainCar::kMaxSpeed, .max = MountainCar::kMaxSpeed, .resolution = 9}},
                    .tilings = 8}};
  return TileCoder(config);
}

double mean(const std::vector<std::size_t>& steps, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t i = from; i < to; ++i) sum += static_cast<double>(steps[i]);
  return sum / static_cast<double>(to - from);
}

// Mean steps per episode of the uniformly random policy, with the same step limit.
double random_policy_mean_steps(std::uint64_t seed) {
  MountainCar car({.step_limit = kStepLimit});
  const UniformPolicy random(3);
  Rng rng = Rng::stream(seed, "random policy");
  std::array<Real, 3> preferences{}, probs{};
  double sum = 0;
  car.reset(seed);
  for (int episode = 0; episode < kRandomEpisodes; ++episode) {
    const TimeStep* t = episode == 0 ? &car.current() : &car.reset();
    while (!t->last()) t = &car.step(random.sample(preferences, probs, rng));
    sum += static_cast<double>(car.episode_steps());
  }
  return sum / kRandomEpisodes;
}

void run(const Options& options) {
  const TileCoder tiles = mountain_car_tiles();
  const Real alpha = Real(0.1) / static_cast<Real>(tiles.active_count());
  const Real lambda = Real(0.9);
  GreedyGQ learner({.state_memory = tiles.memory(), .actions = 3, .alpha_theta = alpha, .alpha_w = Real(0.001) * alpha,
                    .trace = {.cap = 2000, .threshold = Real(1e-6), .kind = TraceKind::replacing}});
  const EpsilonGreedyPolicy behaviour(3, Real(0.05));
  Rng rng = Rng::stream(options.seed, "behaviour");
  MountainCar car({.step_limit = kStepLimit});
  SparseVector phi = tiles.make_output(), phi_next = tiles.make_output();
  std::array<Real, 3> values{}, probs{};
  std::vector<std::size_t> steps;
  std::size_t reached = 0;
  car.reset(options.seed);
  for (std::uint64_t episode = 1; episode <= options.episodes; ++episode) {
    const TimeStep* t = episode == 1 ? &car.current() : &car.reset();
    learner.start_episode();
    tiles.encode(t->observation, phi);
    while (!t->last()) {
      learner.action_values(phi, values);
      const Index action = behaviour.sample(values, probs, rng);
      t = &car.step(action);
      tiles.encode(t->observation, phi_next);
      learner.update(phi, action, probs[action], phi_next,
                     {.gamma = 1, .lambda = lambda, .reward = static_cast<Real>(t->reward),
                      .gamma_next = static_cast<Real>(t->discount), .lambda_next = lambda});
      std::swap(phi, phi_next);
    }
    steps.push_back(car.episode_steps());
    reached += t->terminal() ? 1 : 0;
    std::printf("episode %llu: %zu steps%s\n", static_cast<unsigned long long>(episode), car.episode_steps(),
                t->terminal() ? "" : " (cut at the step limit)");
  }
  const std::size_t n = steps.size(), window = std::min(kSummaryWindow, n);
  std::size_t total = 0;
  for (std::size_t s : steps) total += s;
  std::printf("summary: %zu episodes, %zu steps, goal reached in %zu; mean steps first %zu: %.1f, last %zu: %.1f; "
              "random policy: %.1f (%d episodes, limit %zu)\n",
              n, total, reached, window, mean(steps, 0, window), window, mean(steps, n - window, n),
              random_policy_mean_steps(options.seed), kRandomEpisodes, kStepLimit);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const int code = parse_flags(argc, argv, options); code != 0) return code < 0 ? 0 : code;
  run(options);
  return 0;
}
