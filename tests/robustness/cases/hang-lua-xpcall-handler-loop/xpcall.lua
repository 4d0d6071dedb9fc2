xpcall(function() error("boom") end, function(m) while true do end end)
return {environment = {type = "random_walk"}}
