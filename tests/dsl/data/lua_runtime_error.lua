-- A runtime error two calls deep.
local function reward_of(sensor)
  return sensor.value * 2
end

local function build()
  local reward = reward_of(nil)
  return {reward = reward}
end

local config = build()
return config
