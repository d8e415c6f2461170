# The benchmark logs must load into OMPL's own tools: generate a suite, run two shards,
# merge them with ompl_benchmark_statistics, check the database and plot it.
find_program(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics REQUIRED)
add_test(NAME bench_logs_load_into_ompl_benchmark_statistics
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_logs.sh $<TARGET_FILE:cgrasp>
          ${OMPL_BENCHMARK_STATISTICS} ${PROJECT_SOURCE_DIR}/benchmarks/plot_benchmarks.py
          ${CMAKE_CURRENT_BINARY_DIR}/bench_check ${OMPL_VERSION})
set_tests_properties(bench_logs_load_into_ompl_benchmark_statistics PROPERTIES TIMEOUT 600)
