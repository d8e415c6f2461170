configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cgrasp/version.h @ONLY)

# The command-line front end, split so each subcommand lives in its own file.
add_executable(cgrasp main.cpp CliSupport.cpp SvgCanvas.cpp ArmDrawing.cpp
  FkCommand.cpp DemoCommand.cpp)
target_include_directories(cgrasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cgrasp PRIVATE cgrasp::cgrasp nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(cgrasp PRIVATE ${CGRASP_WARNING_FLAGS})
install(TARGETS cgrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
