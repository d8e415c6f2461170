cgrasp_add_test(test_state_spaces
  SOURCES test_continuum_state_space.cpp test_free_space_planners.cpp
  LIBS cgrasp::state_spaces)
