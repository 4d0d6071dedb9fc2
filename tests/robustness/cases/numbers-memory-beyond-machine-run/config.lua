local demons = {}
for i = 1, 500 do
  demons[i] = {name = "gq" .. i, learner = {type = "gq", alpha = 0.01, alpha_w = 0.001},
               question = {target = "explore", gamma = 0.9, r = "reward"},
               answer = {behaviour = "explore", features = "tiles", lambda = 0.5}}
end
return {
  environment = {type = "mountain_car"},
  features = {tiles = {type = "tile_coder", tilings = 8, memory = 268435456,
                       variables = {{signal = "position", min = -1.2, max = 0.5}}}},
  policies = {explore = {type = "uniform"}},
  demons = demons,
}
