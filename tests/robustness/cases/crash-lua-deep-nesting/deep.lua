local t = {}
local c = t
for i = 1, 100000 do c[1] = {} c = c[1] end
return {environment = {type = "random_walk"}, x = t}
