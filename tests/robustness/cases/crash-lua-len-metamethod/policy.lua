local M = {}
function M.policy(s)
  return setmetatable({0.5, 0.5}, {__len = function() error("no length") end})
end
return M
