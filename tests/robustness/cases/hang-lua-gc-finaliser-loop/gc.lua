setmetatable({}, {__gc = function() while true do end end})
return {environment = {type = "random_walk"}}
