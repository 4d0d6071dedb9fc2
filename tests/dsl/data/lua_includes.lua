-- A Lua config on top of a YAML base.
return {
  include = {"base.yaml"},
  run = {seed = 5},
}
