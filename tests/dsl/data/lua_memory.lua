-- Grows without bound.
local chunks = {}
for i = 1, 1e9 do
  chunks[i] = string.rep("x", 1024) .. i
end
return {}
