# Example programs of the documentation, built and run by CTest so they never rot.
add_executable(embed_in_simple_setup embed_in_simple_setup.cpp)
target_link_libraries(embed_in_simple_setup PRIVATE cgrasp::cgrasp)
target_compile_options(embed_in_simple_setup PRIVATE ${CGRASP_WARNING_FLAGS})
target_compile_definitions(embed_in_simple_setup PRIVATE
  CGRASP_EXAMPLE_SCENE="${PROJECT_SOURCE_DIR}/data/scenes/op3_grasp_avoid.yaml")
add_test(NAME example_embed_in_simple_setup COMMAND embed_in_simple_setup)
