configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cgrasp/version.h @ONLY)
file(READ ${PROJECT_SOURCE_DIR}/data/scenes/demo.yaml CGRASP_DEMO_SCENE)
file(READ ${PROJECT_SOURCE_DIR}/data/cameras/kinect_overhead.yaml CGRASP_DEMO_CAMERA)
configure_file(demo_data.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cgrasp/demo_data.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/data/scenes/demo.yaml ${PROJECT_SOURCE_DIR}/data/cameras/kinect_overhead.yaml)
# The viewer's script and style, compiled in so that every HTML report is one file.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js CGRASP_VIEWER_JS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css CGRASP_VIEWER_CSS)
configure_file(viewer_assets.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cgrasp/viewer_assets.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css)

# The command-line front end, split so each subcommand lives in its own file.
# Every *Command.cpp registers one subcommand itself; the glob keeps a new one to one file.
file(GLOB CGRASP_APP_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT CGRASP_HAVE_PHYSICS)
  list(FILTER CGRASP_APP_SUPPORT EXCLUDE REGEX "/(SimulateCommand|SimulationDrawing)\\.cpp$")
endif()
add_executable(cgrasp ${CGRASP_APP_SUPPORT})
target_include_directories(cgrasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(cgrasp PRIVATE cgrasp::cgrasp nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(cgrasp PRIVATE ${CGRASP_WARNING_FLAGS} ${CGRASP_CODEGEN_FLAGS})
if(CGRASP_HAVE_PHYSICS)
  target_compile_definitions(cgrasp PRIVATE CGRASP_HAVE_PHYSICS)
endif()
install(TARGETS cgrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
