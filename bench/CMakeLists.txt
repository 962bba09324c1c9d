# Google Benchmark programs: they print the figures (run them from the build folder).
add_executable(bench_brdf_terms bench_brdf_terms.cpp)
target_compile_options(bench_brdf_terms PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(bench_brdf_terms PRIVATE pbrcheck_check benchmark::benchmark)
