# The type tables of questions/, answers/ and core/horde (float build, as users run them).
horde_add_tests(registries ${CMAKE_CURRENT_SOURCE_DIR} horde_questions horde_answers horde_core)
