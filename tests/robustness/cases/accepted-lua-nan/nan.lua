local M = {}
function M.r(s)
  return 0/0
end
return M
