local every = setmetatable({}, {__index = function() return "x" end})
local s = table.concat(every, "", 1, 1e12)
return {environment = {type = "random_walk"}}
