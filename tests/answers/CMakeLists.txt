# The answer functions of answers/ (feature maps φ and the behaviours), float build as users run them.
horde_add_tests(answers ${CMAKE_CURRENT_SOURCE_DIR} horde_answers horde_core)
