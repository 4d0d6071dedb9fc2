-- A missing 'then'.
local x = 1
if x == 1
  return {}
end
