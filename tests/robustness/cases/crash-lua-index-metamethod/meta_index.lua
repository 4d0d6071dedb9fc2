-- The module table itself answers every lookup with an error.
return setmetatable({}, {__index = function(t, k)
  error("no field " .. k)
end})
