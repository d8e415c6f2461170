cmake_minimum_required(VERSION 3.16)
project(cgrasp VERSION 0.1.0 DESCRIPTION "Autonomous grasping with continuum robots" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGRASP_WERROR "Treat warnings as errors" OFF)
option(CGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CGRASP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Static by default: `cgrasp` is then one executable with no library of ours to load,
# which a fresh process pays for in page faults (docs/BENCHMARKS.md, "Session 15").
option(BUILD_SHARED_LIBS "Build shared libraries" OFF)
option(CGRASP_WITH_PHYSICS "Build the MuJoCo physics module where MuJoCo is found" ON)
include(CTest)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

set(CGRASP_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion)
if(CGRASP_WERROR)
  list(APPEND CGRASP_WARNING_FLAGS -Werror)
endif()
# Calls between a library's own functions bind inside it, not through its PLT: nothing
# interposes cgrasp's symbols, and a fresh `cgrasp plan` then resolves (lazily, at first
# call) and jumps through far fewer stubs (docs/BENCHMARKS.md, "Session 14"). One section
# per function lets the linker lay out the command's hot code together (apps/hot_code).
set(CGRASP_CODEGEN_FLAGS "")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(CGRASP_CODEGEN_FLAGS -fno-semantic-interposition -ffunction-sections)
endif()
if(CGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# RPATH so the installed cgrasp finds its libraries wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PNG 1.6 REQUIRED)  # perception: 16-bit depth and colour PNG (docs/PERCEPTION.md)
find_package(Boost REQUIRED)
find_package(ccd REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(ompl 1.5 REQUIRED)
if(NOT TARGET ompl::ompl)
  # OMPL 1.5.2 exports only variables (see shared notes); the target exists from 1.7.0.
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
# Reentrant Qhull (libqhull_r) for the grasp wrench hulls (goals/ForceClosure).
find_package(Qhull CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

include(CgraspModule)

include(CgraspMujocoTarget)
set(CGRASP_HAVE_PHYSICS OFF)
if(CGRASP_WITH_PHYSICS)
  find_package(mujoco 2.2 CONFIG QUIET)
  if(mujoco_FOUND)
    cgrasp_drop_missing_mujoco_includes()
    set(CGRASP_HAVE_PHYSICS ON)
    message(STATUS "cgrasp: physics module on (MuJoCo ${mujoco_VERSION})")
  else()
    message(STATUS "cgrasp: physics module off (libmujoco-dev not found)")
  endif()
endif()

add_subdirectory(common)
add_subdirectory(kinematics)
add_subdirectory(state_spaces)
foreach(module validity goals planners hw perception)
  add_subdirectory(${module})
endforeach()
if(CGRASP_HAVE_PHYSICS)
  add_subdirectory(physics)
endif()
add_subdirectory(benchmarks)
add_subdirectory(apps/pipeline)

# Umbrella target: every module.
get_property(CGRASP_MODULE_TARGETS GLOBAL PROPERTY CGRASP_MODULES)
add_library(cgrasp_cgrasp INTERFACE)
add_library(cgrasp::cgrasp ALIAS cgrasp_cgrasp)
set_target_properties(cgrasp_cgrasp PROPERTIES EXPORT_NAME cgrasp)
target_link_libraries(cgrasp_cgrasp INTERFACE ${CGRASP_MODULE_TARGETS})
install(TARGETS cgrasp_cgrasp EXPORT cgraspTargets)

add_subdirectory(apps)
if(BUILD_TESTING)
  add_subdirectory(tests)
  add_subdirectory(docs/examples)
endif()

install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cgrasp)
install(EXPORT cgraspTargets NAMESPACE cgrasp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cgrasp)
configure_package_config_file(cmake/cgraspConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cgraspConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cgrasp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cgraspConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cgraspConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/cgraspConfigVersion.cmake
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CgraspMujocoTarget.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/cgrasp)
