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
# OMPL first among the shared libraries: its calls to the standard library's templates
# (its random numbers, std::function) then bind to its own copies, not to the first
# library loaded that happens to export them (FCL), a page of code apart.
target_link_libraries(cgrasp PRIVATE ${OMPL_LIBRARIES} cgrasp::cgrasp nlohmann_json::nlohmann_json
  CLI11::CLI11)
target_compile_options(cgrasp PRIVATE ${CGRASP_WARNING_FLAGS} ${CGRASP_CODEGEN_FLAGS})
if(CGRASP_HAVE_PHYSICS)
  target_compile_definitions(cgrasp PRIVATE CGRASP_HAVE_PHYSICS)
endif()

# The functions `cgrasp plan` runs, laid out together (gold's section ordering; one
# section per function, CGRASP_CODEGEN_FLAGS): a fresh process then maps a few pages of
# code where it mapped a score, and each page fault costs tens of microseconds on a
# virtual machine (docs/BENCHMARKS.md, "Session 15"). hot_code/update.sh regenerates the
# list; a function missing from it is only placed elsewhere.
option(CGRASP_ORDER_HOT_CODE "Lay out the command's hot code together (GNU gold)" ON)
set(CGRASP_HOT_CODE_ORDER ${CMAKE_CURRENT_SOURCE_DIR}/hot_code/order.txt)
if(CGRASP_ORDER_HOT_CODE AND NOT CGRASP_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fuse-ld=gold "-Wl,--section-ordering-file,${CGRASP_HOT_CODE_ORDER}")
  check_cxx_source_compiles("int main() { return 0; }" CGRASP_HAVE_GOLD_ORDERING)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(CGRASP_HAVE_GOLD_ORDERING)
    target_link_options(cgrasp PRIVATE -fuse-ld=gold
      "-Wl,--section-ordering-file,${CGRASP_HOT_CODE_ORDER}")
    set_property(TARGET cgrasp APPEND PROPERTY LINK_DEPENDS ${CGRASP_HOT_CODE_ORDER})
  endif()
endif()
install(TARGETS cgrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
