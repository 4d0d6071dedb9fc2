-- The Horde of python/bench/step_bench.py, laid out like the soccer experiment's agents
-- (configs/soccer/horde_3v3.yaml): 8 signals with declared ranges, each tiled on its own
-- (16 tilings, 8 tiles, plus bias), one Greedy-GQ(λ) controller over 12 actions and 300
-- GTD(λ) predictions: 12 constant-action targets × 5 cumulants × 5 timescales.
local names = {"s1", "s2", "s3", "s4", "s5", "s6", "s7", "s8"}
local declared = {}
for _, n in ipairs(names) do declared[#declared + 1] = {name = n, min = -1, max = 1} end
local policies = {explore = {type = "epsilon_greedy", demon = "control", epsilon = 0.05},
                  greedy = {type = "greedy", demon = "control"}}
for a = 0, 11 do policies["role" .. a] = {type = "constant_action", action = a} end
local demons = {
  horde.demon {
    name = "control",
    learner = {type = "greedy_gq", alpha = 0.01 / 129, alpha_w = 0.00001 / 129},
    question = {target = "greedy", gamma = 0.8, r = "reward"},
    answer = {behaviour = "explore", features = "tiles", lambda = 0.8},
  },
}
for a = 0, 11 do
  for _, c in ipairs({"s1", "s2", "s3", "s4", "reward"}) do
    for _, gamma in ipairs({0.0, 0.5, 0.8, 0.9, 0.95}) do
      demons[#demons + 1] = horde.demon {
        name = "role" .. a .. "/" .. c .. "/g" .. gamma,
        learner = {type = "gtd", alpha = 0.01 / 129, alpha_w = 0.00001 / 129},
        question = {target = "role" .. a, gamma = gamma, r = c},
        answer = {behaviour = "explore", features = "tiles", lambda = 0.8},
      }
    end
  end
end
return {
  environment = {type = "external", actions = 12, signals = declared},
  features = {tiles = {type = "tile_coder", signals = names, resolution = 8, tilings = 16, memory = 1000001}},
  policies = policies,
  demons = demons,
  run = {seed = 1},
}
