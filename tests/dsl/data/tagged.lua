-- Locations: horde.demon{} records its line; values inside inherit it.
local function demon(name, gamma)
  return horde.demon {
    name = name,
    learner = {type = "td", alpha = 0.1},
    question = {target = "random", gamma = gamma, r = "x"},
    answer = {behaviour = "random", features = "tiles"},
  }
end

return {
  environment = {type = "random_walk"},
  features = {tiles = {type = "tile_coder"}},
  policies = {random = {type = "uniform"}},
  demons = {
    demon("near", 0.5),
    demon("far", 1.5),
    horde.demon {name = "inline", learner = {type = "td", alpha = -1},
                 question = {target = "random", gamma = 0.9, r = function(s) return s.x end},
                 answer = {behaviour = "random", features = "tiles"}},
  },
}
