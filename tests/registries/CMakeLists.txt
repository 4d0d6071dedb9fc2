# The type tables of core/horde and those dsl/standard_registries.cpp joins from questions/ and answers/.
horde_add_tests(registries ${CMAKE_CURRENT_SOURCE_DIR} horde_dsl)
