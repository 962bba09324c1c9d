# Unit tests (no GPU needed), GPU tests (Mesa's llvmpipe on a machine without one), CLI tests.
function(pbrcheck_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${PBRCHECK_WARNINGS})
  target_link_libraries(${name} PRIVATE pbrcheck_reports GTest::gtest_main GTest::gmock Boost::headers)
  target_compile_definitions(${name} PRIVATE PBRCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              PBRCHECK_BINARY="$<TARGET_FILE:pbrcheck>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

pbrcheck_test(ggx_test ggx_test.cpp)
pbrcheck_test(smith_test smith_test.cpp)
pbrcheck_test(fresnel_test fresnel_test.cpp)
pbrcheck_test(diffuse_test diffuse_test.cpp)
pbrcheck_test(deviations_test deviations_test.cpp)
pbrcheck_test(reciprocity_test reciprocity_test.cpp)
pbrcheck_test(white_furnace_test white_furnace_test.cpp)
pbrcheck_test(glsl_float_test glsl_float_test.cpp)
pbrcheck_test(shader_source_test shader_source_test.cpp)
pbrcheck_test(gpu_context_test gpu_context_test.cpp)
pbrcheck_test(sweep_test sweep_test.cpp)
pbrcheck_test(term_stats_test term_stats_test.cpp)
pbrcheck_test(error_bins_test error_bins_test.cpp)
pbrcheck_test(value_measures_test value_measures_test.cpp)
pbrcheck_test(exact_sum_test exact_sum_test.cpp)
pbrcheck_test(shard_test shard_test.cpp)
pbrcheck_test(stage_test stage_test.cpp)
pbrcheck_test(result_json_test result_json_test.cpp)
pbrcheck_test(brdf_terms_test brdf_terms_test.cpp)
pbrcheck_test(brdf_reference_cache_test brdf_reference_cache_test.cpp)
pbrcheck_test(reference_digest_test reference_digest_test.cpp)
pbrcheck_test(brdf_mapping_test brdf_mapping_test.cpp)
pbrcheck_test(brdf_mapping_cli_test brdf_mapping_cli_test.cpp)
add_dependencies(brdf_mapping_cli_test pbrcheck)
pbrcheck_test(gallery_test gallery_test.cpp)
add_dependencies(gallery_test pbrcheck)
# The mutants of the non-default model options, seeded into the gallery's files.
pbrcheck_test(model_mutants_test model_mutants_test.cpp)
add_dependencies(model_mutants_test pbrcheck)
set_tests_properties(gallery_test model_mutants_test PROPERTIES LABELS gallery)
pbrcheck_test(brdf_equivalence_test brdf_equivalence_test.cpp)
pbrcheck_test(mutation_test mutation_test.cpp)
pbrcheck_test(bias_test bias_test.cpp)
pbrcheck_test(light_falloff_test light_falloff_test.cpp)
pbrcheck_test(image_io_test image_io_test.cpp)
pbrcheck_test(image_channels_test image_channels_test.cpp)
pbrcheck_test(chi2_test chi2_test.cpp)
pbrcheck_test(cli_test cli_test.cpp)
add_dependencies(cli_test pbrcheck)

# Long sweeps: 10^7 configurations through every term, and every mutant at 10^6.
if(PBRCHECK_LONG_TESTS)
  add_test(NAME validate_long_sweep COMMAND pbrcheck validate --count 10000000 --quiet)
  add_test(NAME mutants_long_sweep COMMAND pbrcheck validate --mutants --count 1000000 --quiet)
  set_tests_properties(validate_long_sweep mutants_long_sweep PROPERTIES LABELS long)
endif()
pbrcheck_test(ggx_sampling_test ggx_sampling_test.cpp)
pbrcheck_test(cubemap_test cubemap_test.cpp)
pbrcheck_test(dfg_test dfg_test.cpp)
pbrcheck_test(irradiance_test irradiance_test.cpp)
pbrcheck_test(environment_test environment_test.cpp)
pbrcheck_test(ibl_equivalence_test ibl_equivalence_test.cpp)
pbrcheck_test(ibl_mutation_test ibl_mutation_test.cpp)
pbrcheck_test(ibl_accuracy_test ibl_accuracy_test.cpp)
pbrcheck_test(bake_cli_test bake_cli_test.cpp)
add_dependencies(bake_cli_test pbrcheck)
pbrcheck_test(scene_test scene_test.cpp)
target_link_libraries(scene_test PRIVATE pbrcheck_scene)
# A tiny Google Benchmark program whose JSON output bench_compare_test reads.
add_executable(tiny_benchmark support/tiny_benchmark.cpp)
target_compile_options(tiny_benchmark PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(tiny_benchmark PRIVATE benchmark::benchmark)
pbrcheck_test(bench_compare_test bench_compare_test.cpp)
target_link_libraries(bench_compare_test PRIVATE pbrcheck_benchcompare)
target_compile_definitions(bench_compare_test PRIVATE
                           PBRCHECK_TINY_BENCHMARK="$<TARGET_FILE:tiny_benchmark>")
add_dependencies(bench_compare_test tiny_benchmark)
pbrcheck_test(paired_ratio_test paired_ratio_test.cpp)
target_link_libraries(paired_ratio_test PRIVATE pbrcheck_benchcompare)
pbrcheck_test(stray_renderers_test stray_renderers_test.cpp)
target_link_libraries(stray_renderers_test PRIVATE pbrcheck_ab)
pbrcheck_test(median_interval_test median_interval_test.cpp)
target_link_libraries(median_interval_test PRIVATE pbrcheck_benchcompare)
pbrcheck_test(change_points_test change_points_test.cpp)
target_link_libraries(change_points_test PRIVATE pbrcheck_history)
# The results store on SQLite and on a real PostgreSQL server it starts (support/postgres_server).
pbrcheck_test(results_store_test results_store_test.cpp support/postgres_server.cpp)
target_link_libraries(results_store_test PRIVATE pbrcheck_store)
target_include_directories(results_store_test PRIVATE ${CMAKE_SOURCE_DIR})
pbrcheck_test(run_select_test run_select_test.cpp)
target_link_libraries(run_select_test PRIVATE pbrcheck_store)
target_include_directories(run_select_test PRIVATE ${CMAKE_SOURCE_DIR})
pbrcheck_test(store_cli_test store_cli_test.cpp support/postgres_server.cpp)
target_link_libraries(store_cli_test PRIVATE pbrcheck_store)
target_include_directories(store_cli_test PRIVATE ${CMAKE_SOURCE_DIR})
add_dependencies(store_cli_test pbrcheck)
pbrcheck_test(shard_cli_test shard_cli_test.cpp)
target_link_libraries(shard_cli_test PRIVATE pbrcheck_htmlreport)
add_dependencies(shard_cli_test pbrcheck)
# The same over every stage (IBL included) and the default sweep: minutes.
add_test(NAME shard_cli_full COMMAND shard_cli_test --gtest_filter=*EightShards*:*EachShard*)
set_tests_properties(shard_cli_full PROPERTIES LABELS long ENVIRONMENT PBRCHECK_SHARD_TEST_FULL=1)
pbrcheck_test(fleet_report_cli_test fleet_report_cli_test.cpp)
add_dependencies(fleet_report_cli_test pbrcheck)
# The fleet on a real Slurm cluster and PostgreSQL server that it starts (root; skipped otherwise).
pbrcheck_test(slurm_fleet_test slurm_fleet_test.cpp support/postgres_server.cpp
              support/slurm_cluster.cpp)
target_link_libraries(slurm_fleet_test PRIVATE pbrcheck_store pbrcheck_htmlreport)
target_include_directories(slurm_fleet_test PRIVATE ${CMAKE_SOURCE_DIR})
add_dependencies(slurm_fleet_test pbrcheck)
set_tests_properties(slurm_fleet_test PROPERTIES TIMEOUT 1200)
# pbrcheck history through runHistory, its source compiled in (the CLI test needs main.cpp's wiring).
pbrcheck_test(history_command_test history_command_test.cpp ${CMAKE_SOURCE_DIR}/cli/history_command.cpp)
target_link_libraries(history_command_test PRIVATE pbrcheck_history pbrcheck_store CLI11::CLI11)
pbrcheck_test(mesh_test mesh_test.cpp)
target_link_libraries(mesh_test PRIVATE pbrcheck_scene)
pbrcheck_test(textures_test textures_test.cpp)
target_link_libraries(textures_test PRIVATE pbrcheck_scene)
pbrcheck_test(frame_check_test frame_check_test.cpp)
pbrcheck_test(frame_mutation_test frame_mutation_test.cpp)
pbrcheck_test(render_cli_test render_cli_test.cpp)
add_dependencies(render_cli_test pbrcheck)
pbrcheck_test(golden_test golden_test.cpp)
add_dependencies(golden_test pbrcheck)
# Regenerates the golden frames (review them before committing).
add_custom_target(update_goldens
  COMMAND ${CMAKE_SOURCE_DIR}/tests/goldens/update.sh $<TARGET_FILE:pbrcheck>
  DEPENDS pbrcheck USES_TERMINAL
  COMMENT "Regenerating tests/goldens/*.png")
pbrcheck_test(bench_cli_test bench_cli_test.cpp)
add_dependencies(bench_cli_test pbrcheck)
# Timings: measured with no other test sharing the cores.
set_tests_properties(bench_cli_test PROPERTIES RUN_SERIAL TRUE)
pbrcheck_test(progress_test progress_test.cpp)
target_link_libraries(progress_test PRIVATE pbrcheck_progress)
pbrcheck_test(report_test report_test.cpp)
add_dependencies(report_test pbrcheck)
# report --store: the History section, from a store the test writes.
pbrcheck_test(report_history_test report_history_test.cpp)
target_link_libraries(report_history_test PRIVATE pbrcheck_history pbrcheck_store)
add_dependencies(report_history_test pbrcheck)
pbrcheck_test(report_browser_test report_browser_test.cpp)
add_dependencies(report_browser_test pbrcheck)
pbrcheck_test(watchdog_test watchdog_test.cpp)
add_dependencies(watchdog_test pbrcheck)
pbrcheck_test(history_cli_test history_cli_test.cpp)
add_dependencies(history_cli_test pbrcheck)

# Output sets that commit as a whole (io/output_set.h), and the macro bound of the compiler
# (gpu/macro_expansion.h).
pbrcheck_test(output_set_test output_set_test.cpp)
pbrcheck_test(child_process_test child_process_test.cpp)
pbrcheck_test(output_sets_cli_test output_sets_cli_test.cpp)
add_dependencies(output_sets_cli_test pbrcheck)
pbrcheck_test(outputs_cli_test outputs_cli_test.cpp)
add_dependencies(outputs_cli_test pbrcheck)
pbrcheck_test(macro_expansion_test macro_expansion_test.cpp)
pbrcheck_test(option_parsing_test option_parsing_test.cpp)

# --driver llvmpipe|zink (gpu/driver.h).
pbrcheck_test(driver_cli_test driver_cli_test.cpp)
add_dependencies(driver_cli_test pbrcheck)

# The unit tests: no GPU, no EGL context, no pbrcheck binary (ctest -L unit; what CI runs under
# AddressSanitizer + UndefinedBehaviorSanitizer, docs/TESTING.md, "Sanitizers and fuzzing").
set(PBRCHECK_UNIT_TESTS ggx_test smith_test fresnel_test diffuse_test deviations_test reciprocity_test
    white_furnace_test glsl_float_test shader_source_test sweep_test term_stats_test exact_sum_test
    shard_test chi2_test value_measures_test
    scene_test mesh_test textures_test bench_compare_test paired_ratio_test stray_renderers_test median_interval_test change_points_test
    results_store_test run_select_test history_command_test dfg_test cubemap_test irradiance_test
    environment_test image_io_test image_channels_test progress_test stage_test result_json_test brdf_terms_test
    brdf_mapping_test output_set_test child_process_test macro_expansion_test option_parsing_test)
set_tests_properties(${PBRCHECK_UNIT_TESTS} PROPERTIES LABELS unit)
if(PBRCHECK_SANITIZE)
  # Leaks inside third-party libraries only are suppressed (cmake/lsan.supp).
  set_tests_properties(${PBRCHECK_UNIT_TESTS} PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1;\
LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/cmake/lsan.supp:print_suppressions=0;\
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
pbrcheck_test(determinism_test determinism_test.cpp)
add_dependencies(determinism_test pbrcheck)
pbrcheck_test(crash_safety_test crash_safety_test.cpp)
add_dependencies(crash_safety_test pbrcheck)
pbrcheck_test(gl_fault_test gl_fault_test.cpp)
add_dependencies(gl_fault_test pbrcheck)

# The interactive viewer under Xvfb, which the test starts itself (only where the viewer is built).
if(PBRCHECK_HAVE_VIEWER)
  pbrcheck_test(viewer_test viewer_test.cpp)
  add_dependencies(viewer_test pbrcheck)
  set_tests_properties(viewer_test PROPERTIES TIMEOUT 600)
endif()
# The bad-input corpus (tests/corpus/corpus.json): every subcommand on every bad file, exit 2.
pbrcheck_test(bad_input_corpus_test bad_input_corpus_test.cpp)
add_dependencies(bad_input_corpus_test pbrcheck)
# The documentation's commands (README.md, docs/*.md), run as shown.
pbrcheck_test(docs_test docs_test.cpp)
add_dependencies(docs_test pbrcheck)
set_tests_properties(docs_test PROPERTIES TIMEOUT 1800)

# No function the SIMD lanes' objects compile out of line is one another file may share (an inline
# function or a template instantiation over scalar types): each names the object's own instruction
# set, so no call from elsewhere can land in code built for AVX2 or AVX-512 (CMakeLists).
if(TARGET pbrcheck_reference_lanes)
  add_test(NAME lanes_symbols_are_local
           COMMAND ${CMAKE_COMMAND} -DOBJECTS=$<TARGET_OBJECTS:pbrcheck_reference_lanes>
                   -P ${CMAKE_SOURCE_DIR}/tests/support/lanes_symbols.cmake)
endif()
