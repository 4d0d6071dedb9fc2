-- Reads the clock: not allowed.
local seed = os.time()
return {run = {seed = seed}}
