-- The Horde of examples/python/cartpole.py: a Greedy-GQ(λ) controller that balances the pole,
-- and 100 GTD(λ) predictions learned beside it, off-policy, from the controller's behaviour:
-- 5 cumulants (each signal's magnitude, and the pole falling) × 5 timescales × 4 targets.
-- One joint tile coder over the four signals (8 tilings of 6^4 tiles, hashed, plus bias).
local signals = {"x", "x_dot", "theta", "theta_dot"}
local ranges = {x = {-2.4, 2.4}, x_dot = {-3.0, 3.0}, theta = {-0.21, 0.21}, theta_dot = {-3.5, 3.5}}

local declared = {}
for _, name in ipairs(signals) do
  declared[#declared + 1] = {name = name, min = ranges[name][1], max = ranges[name][2]}
end

local cumulants = {
  x = function(s) return math.abs(s.x) end,
  x_dot = function(s) return math.abs(s.x_dot) end,
  theta = function(s) return math.abs(s.theta) end,
  theta_dot = function(s) return math.abs(s.theta_dot) end,
  falls = "falls",  -- a native signal below: 1 when the episode ended at a terminal
}
local gammas = {0.0, 0.5, 0.8, 0.9, 0.95}
local targets = {"balance", "left", "right", "coin"}

local demons = {
  horde.demon {
    name = "balance",
    learner = {type = "greedy_gq", alpha = 0.5 / 9, alpha_w = 0.0001 / 9},
    question = {target = "balance", gamma = 0.99, r = "reward"},
    answer = {behaviour = "explore", features = "tiles", lambda = 0.8},
  },
}
for _, c in ipairs({"x", "x_dot", "theta", "theta_dot", "falls"}) do
  for _, gamma in ipairs(gammas) do
    for _, target in ipairs(targets) do
      demons[#demons + 1] = horde.demon {
        name = c .. "/g" .. gamma .. "/" .. target,
        learner = {type = "gtd", alpha = 0.1 / 9, alpha_w = 0.001 / 9},
        question = {target = target, gamma = gamma, r = cumulants[c]},
        answer = {behaviour = "explore", features = "tiles", lambda = 0.6},
      }
    end
  end
end

return {
  environment = {type = "external", actions = 2, signals = declared},
  signals = {falls = {type = "indicator", signal = "discount", max = 0.5}},
  features = {tiles = {type = "tile_coder", signals = signals, joint = true, resolution = 6, tilings = 8, memory = 65536}},
  policies = {
    explore = {type = "epsilon_greedy", demon = "balance", epsilon = 0.02},
    balance = {type = "greedy", demon = "balance"},
    left = {type = "constant_action", action = 0},
    right = {type = "constant_action", action = 1},
    coin = {type = "uniform"},
  },
  demons = demons,
  run = {seed = 1},
}
