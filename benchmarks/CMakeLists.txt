# The benchmark harness (a library the CLI's `bench` uses) and the Google Benchmark
# programs: every bench_*.cpp is one program; results go to docs/BENCHMARKS.md.
cgrasp_add_module(benchmarks
  SOURCES src/GraspBenchmark.cpp src/ReferenceCertification.cpp src/RealDepthScore.cpp
  PUBLIC_DEPS cgrasp::planners cgrasp::perception ompl::ompl
  PRIVATE_DEPS $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

if(CGRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB CGRASP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
  if(NOT CGRASP_HAVE_PHYSICS)
    list(FILTER CGRASP_BENCH_SOURCES EXCLUDE REGEX "/bench_(physics|grasp_agreement)\\.cpp$")
  endif()
  foreach(source ${CGRASP_BENCH_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE cgrasp::cgrasp benchmark::benchmark)
    target_compile_options(${name} PRIVATE ${CGRASP_WARNING_FLAGS})
    target_compile_definitions(${name} PRIVATE CGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
