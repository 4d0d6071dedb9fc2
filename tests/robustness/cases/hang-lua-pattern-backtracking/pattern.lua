local s = string.rep("a", 100000)
local found = string.find(s, "a-a-a-a-a-a-b")
return {environment = {type = "random_walk"}}
