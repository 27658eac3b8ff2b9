# Benchmarks print their figures; they are not timed tests. `make bench` builds them.
add_executable(bench_systems bench_systems.cpp)
target_compile_options(bench_systems PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(bench_systems PRIVATE allgrasp_core)
add_executable(bench_components bench_components.cpp)
target_compile_options(bench_components PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(bench_components PRIVATE allgrasp_core)
add_executable(local_ik_baseline local_ik_baseline.cpp)
target_compile_options(local_ik_baseline PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(local_ik_baseline PRIVATE allgrasp_core)
target_compile_definitions(local_ik_baseline PRIVATE
  ALLGRASP_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
add_executable(solution_set_sample solution_set_sample.cpp)
target_compile_options(solution_set_sample PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(solution_set_sample PRIVATE allgrasp_core)
add_custom_target(benchmarks DEPENDS bench_systems bench_components local_ik_baseline
                                     solution_set_sample)
