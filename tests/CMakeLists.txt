find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2's main is compiled once and shared by every test program.
add_library(cgrasp_catch_main STATIC catch_main.cpp)
target_link_libraries(cgrasp_catch_main PUBLIC Catch2::Catch2)
target_include_directories(cgrasp_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# cgrasp_add_test(NAME SOURCES... LIBS...): one Catch2 executable, tests discovered one by one.
function(cgrasp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE cgrasp_catch_main ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${CGRASP_WARNING_FLAGS})
  target_compile_definitions(${name} PRIVATE CGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CGRASP_CLI="$<TARGET_FILE:cgrasp>")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600)
endfunction()

foreach(module kinematics state_spaces goals validity planners benchmarks hw perception apps pipeline fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
if(CGRASP_HAVE_PHYSICS)
  add_subdirectory(physics)
endif()
