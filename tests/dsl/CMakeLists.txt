# tests/dsl/: the config language (spec, diagnostics, YAML and Lua loading, composition,
# overrides, schema validation, printing, diffing). Fixture configs live in data/; tests run
# from the project root, so messages name files as tests/dsl/data/....
horde_add_tests(dsl ${CMAKE_CURRENT_SOURCE_DIR} horde_dsl)
