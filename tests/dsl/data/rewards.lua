-- Reward functions referenced from YAML with {file: rewards.lua, function: NAME}.
local M = {}

function M.progress(s)
  return s.ball_dx - 0.01
end

function M.goal_bonus(s)
  return s.goal * 100
end

return M
