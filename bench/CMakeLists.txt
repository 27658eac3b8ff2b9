# Benchmarks print their figures; they are not timed tests. `make bench` builds them.
add_executable(bench_systems bench_systems.cpp)
target_compile_options(bench_systems PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(bench_systems PRIVATE allgrasp_core)
add_executable(bench_components bench_components.cpp)
target_compile_options(bench_components PRIVATE ${ALLGRASP_WARNINGS})
target_link_libraries(bench_components PRIVATE allgrasp_core)
add_custom_target(benchmarks DEPENDS bench_systems bench_components)
