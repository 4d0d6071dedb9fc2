# The question functions of questions/ (γ, r, z and the target policies), float build as users run them.
horde_add_tests(questions ${CMAKE_CURRENT_SOURCE_DIR} horde_questions horde_core)
