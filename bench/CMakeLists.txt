# Google Benchmark programs: they print the figures (run them from the build folder).
add_executable(bench_brdf_terms bench_brdf_terms.cpp)
target_compile_options(bench_brdf_terms PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(bench_brdf_terms PRIVATE pbrcheck_check benchmark::benchmark)

add_executable(bench_ibl bench_ibl.cpp)
target_compile_options(bench_ibl PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(bench_ibl PRIVATE pbrcheck_ibl benchmark::benchmark TBB::tbb)

# The frame-cost matrix (bench/frame_benchmarks.cpp, shared with `pbrcheck bench`).
add_library(pbrcheck_framebench STATIC frame_benchmarks.cpp calibration.cpp merge_runs.cpp)
target_compile_options(pbrcheck_framebench PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(pbrcheck_framebench PUBLIC pbrcheck_render pbrcheck_benchcompare pbrcheck_util
                      benchmark::benchmark)

add_executable(bench_frame bench_frame.cpp)
target_compile_options(bench_frame PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(bench_frame PRIVATE pbrcheck_framebench)

# `pbrcheck bench --ab`: two shaders timed in one process, paired (bench/ab_compare.h).
add_library(pbrcheck_ab STATIC frame_clock.cpp ab_side.cpp stray_renderers.cpp ab_compare.cpp ab_report.cpp)
target_compile_options(pbrcheck_ab PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(pbrcheck_ab PUBLIC pbrcheck_framebench pbrcheck_check)

# The power of --ab under a stress-ng load, against the stored-baseline mode (issue 12, item 6).
add_executable(bench_ab_power bench_ab_power.cpp)
target_compile_options(bench_ab_power PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(bench_ab_power PRIVATE pbrcheck_ab)

# The results store at scale: writers at once into SQLite and a PostgreSQL server it starts.
add_executable(bench_store bench_store.cpp ${CMAKE_SOURCE_DIR}/tests/support/postgres_server.cpp)
target_compile_options(bench_store PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(bench_store PRIVATE pbrcheck_store pbrcheck_htmlreport benchmark::benchmark)

# Cost against size: the BRDF check against configurations, the frame check against pixels, with
# the fitted growth exponents (issue 15, item 4).
add_executable(bench_growth bench_growth.cpp)
target_compile_options(bench_growth PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(bench_growth PRIVATE pbrcheck_check benchmark::benchmark)
