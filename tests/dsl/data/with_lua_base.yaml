# A YAML config whose base is a Lua config.
include: generated.lua
run:
  seed: 11
