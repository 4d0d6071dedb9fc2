local leaf = {} for i = 1, 10000 do leaf[i] = i end
local mid = {} for i = 1, 10000 do mid[i] = leaf end
return {environment = {type = "random_walk"}, junk = mid}
