table.move({1}, 1, 1e12, 1)
return {environment = {type = "random_walk"}}
