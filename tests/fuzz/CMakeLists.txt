# Every file reader under thousands of mutated inputs (CGRASP_FUZZ_INPUTS, default 10,000
# per reader), in one process.
cgrasp_add_test(test_fuzz SOURCES test_fuzz_readers.cpp
  LIBS cgrasp::kinematics cgrasp::validity cgrasp::perception)
target_compile_definitions(test_fuzz PRIVATE CGRASP_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
