-- 500 demons from loops: 25 sensors x 5 timescales x 4 target policies.
local sensors = {}
for i = 1, 25 do sensors[#sensors + 1] = "sensor" .. i end
local gammas = {0.0, 0.5, 0.8, 0.9, 0.95}
local targets = {"random", "left", "right", "stay"}

local policies = {}
for _, target in ipairs(targets) do policies[target] = {type = "uniform"} end

local demons = {}
for _, sensor in ipairs(sensors) do
  local reward = function(s) return s[sensor] end  -- one function per sensor, shared by its demons
  for g, gamma in ipairs(gammas) do
    for _, target in ipairs(targets) do
      demons[#demons + 1] = horde.demon {
        name = sensor .. "/g" .. g .. "/" .. target,
        learner = {type = "td", alpha = 0.1},
        question = {target = target, gamma = gamma, r = reward},
        answer = {behaviour = "random", features = "tiles", lambda = 0.8},
      }
    end
  end
end

return {
  environment = {type = "random_walk"},
  features = {tiles = {type = "tile_coder", tilings = 8}},
  policies = policies,
  demons = demons,
  run = {steps = 1e4, seed = 3},
}
