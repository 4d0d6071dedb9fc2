local s = string.rep("ab", 1e12)
return {environment = {type = "random_walk"}}
