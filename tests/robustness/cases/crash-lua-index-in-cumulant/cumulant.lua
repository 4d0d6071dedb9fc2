local settings = setmetatable({}, {__index = function(t, k) error("no field " .. k) end})
local M = {}
function M.r(s)
  return settings.x
end
return M
