cmake_minimum_required(VERSION 3.25)
project(pbrcheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PBRCHECK_LONG_TESTS "Register the long sweeps (ctest -L long)" ON)
option(PBRCHECK_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PBRCHECK_FUZZ "Build the libFuzzer targets of fuzz/ (clang; ctest -L fuzz)" OFF)

# --- Sanitizers (CMakePresets.json: presets asan and fuzz; docs/TESTING.md, "Sanitizers and fuzzing") ---
# Flags for every target defined below. Debian's libraries (OpenImageIO, oneTBB, Mesa, ...) are not
# instrumented; ASan still checks their heap through its malloc.
if(PBRCHECK_SANITIZE OR PBRCHECK_FUZZ)
  set(PBRCHECK_SANITIZERS address,undefined)
  if(PBRCHECK_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "PBRCHECK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
    endif()
    # Coverage instrumentation for every library a fuzzer links; fuzz/ adds libFuzzer's main.
    set(PBRCHECK_SANITIZERS fuzzer-no-link,${PBRCHECK_SANITIZERS})
  endif()
  add_compile_options(-fsanitize=${PBRCHECK_SANITIZERS} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies: Debian packages, found the standard way (setup.sh installs them) ---------
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glm CONFIG REQUIRED)
find_package(Boost REQUIRED)  # Boost.Math quadrature, header-only
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)  # libpcg-cpp-dev, header-only

# Debian's OpenImageIO 2.4 config lists /usr/include/opencv4, which only libopencv-dev provides.
get_target_property(OIIO_INCLUDES OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER OIIO_INCLUDES EXCLUDE REGEX "/opencv4$")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${OIIO_INCLUDES}")

# The project's own code builds without warnings (GCC and clang); third-party code is not held to it.
set(PBRCHECK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers -Werror)

# --- Version and commit, refreshed on every build -----------------------------------------
set(PBRCHECK_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/util/version.h)
add_custom_target(pbrcheck_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${PBRCHECK_VERSION_HEADER}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${PBRCHECK_VERSION_HEADER}
  COMMENT "pbrcheck version header")

# --- Libraries --------------------------------------------------------------------------------
function(pbrcheck_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_compile_options(${name} PRIVATE ${PBRCHECK_WARNINGS})
endfunction()

# util/: provenance (version, commit, command line), the progress interface, a stopwatch.
pbrcheck_library(pbrcheck_util util/provenance.cpp util/progress.cpp)
add_dependencies(pbrcheck_util pbrcheck_version)

# reference/: the double-precision twin of the GLSL, header templates over the scalar type.
pbrcheck_library(pbrcheck_reference reference/brdf_model.cpp reference/cubemap.cpp
                 reference/cube_sampling.cpp reference/irradiance.cpp
                 reference/environment_integrals.cpp)
target_link_libraries(pbrcheck_reference PUBLIC glm::glm Boost::headers TBB::tbb)

# io/: errors, files written atomically and output sets committed whole, strict JSON, images,
# cleanup on exit and helper processes.
pbrcheck_library(pbrcheck_io io/files.cpp io/json_reader.cpp io/image_io.cpp io/image_channels.cpp
                 io/exr_header.cpp io/output_set.cpp io/exit_cleanup.cpp io/child_process.cpp)
target_link_libraries(pbrcheck_io PUBLIC nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)

# scene/: scene files, --set overrides, the built-in default scene, meshes (UV sphere, glTF through
# tinygltf) and textures (procedural maps, image files).
pbrcheck_library(pbrcheck_scene scene/scene.cpp scene/mesh.cpp scene/textures.cpp)
target_link_libraries(pbrcheck_scene PUBLIC pbrcheck_io glm::glm PRIVATE TinyGLTF::TinyGLTF TBB::tbb)
target_compile_definitions(pbrcheck_scene PRIVATE PBRCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# gpu/: headless OpenGL 4.5 through EGL, shaders with #include.
pbrcheck_library(pbrcheck_gpu gpu/context.cpp gpu/shader_source.cpp gpu/program.cpp
                 gpu/shader_library.cpp gpu/watchdog.cpp gpu/gl_faults.cpp
                 gpu/macro_expansion.cpp gpu/driver.cpp)
target_link_libraries(pbrcheck_gpu PUBLIC PkgConfig::EPOXY pbrcheck_io)
target_compile_definitions(pbrcheck_gpu PRIVATE PBRCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# ibl/: the GPU bake of image-based lighting (its GLSL beside it), environments.
pbrcheck_library(pbrcheck_ibl ibl/bake.cpp ibl/bake_output.cpp ibl/sample_sequence.cpp
                 ibl/environments.cpp)
target_link_libraries(pbrcheck_ibl PUBLIC pbrcheck_reference pbrcheck_gpu pbrcheck_io pbrcheck_util)

# render/: whole frames of a scene through the lab's shaders (render/shaders/ over brdf/, ibl/).
pbrcheck_library(pbrcheck_render render/renderer.cpp)
target_link_libraries(pbrcheck_render PUBLIC pbrcheck_scene pbrcheck_ibl)

# check/: the stage model and validate's stages: sweeps, the GPU kernels' drivers, error
# statistics, accuracy measurements, mutants.
pbrcheck_library(pbrcheck_check check/stage.cpp check/result.cpp check/mutant.cpp check/sweep.cpp
                 check/term_stats.cpp check/brdf_terms.cpp check/brdf_check.cpp check/brdf_comparer.cpp check/brdf_reference_cache.cpp check/robustness.cpp
                 check/approximations.cpp
                 check/brdf_stage.cpp check/ibl_check.cpp check/ibl_lookups.cpp check/ibl_accuracy.cpp
                 check/dfg_oracles.cpp check/ibl_stage.cpp check/chi2.cpp check/frame_check.cpp
                 check/frame_stage.cpp check/bake_stage.cpp check/validate.cpp
                 check/brdf_mapping.cpp check/brdf_glue.cpp check/exact_sum.cpp check/shard.cpp
                 check/merge.cpp check/reference_block.cpp check/error_bins.cpp
                 check/value_measures.cpp)
target_include_directories(pbrcheck_check PRIVATE ${PCG_INCLUDE_DIR})
# The bounded reference in SIMD lanes (xsimd), one file per instruction set, each compiled for its
# set alone and called only where the CPU has it (check/reference_block.cpp). -ffp-contract=off and
# -mno-fma: no product and sum is fused, so every lane is bit for bit the scalar reference (AVX-512F
# has its own fma, which -mno-fma leaves on). Every function these files compile out of line
# (an inline function, a template instantiation) names their instruction set's types, so that no
# call from another file can land in a copy built for a set the CPU may lack: the test
# lanes_symbols_are_local checks it. GCC 12 warns in its own avx512fintrin.h (_mm512_sqrt_pd's
# undefined source): not this code's.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_package(xsimd REQUIRED)
  add_library(pbrcheck_reference_lanes OBJECT check/reference_lanes_avx2.cpp
                                              check/reference_lanes_avx512.cpp)
  target_include_directories(pbrcheck_reference_lanes PRIVATE ${CMAKE_SOURCE_DIR}
                             ${CMAKE_BINARY_DIR}/generated)
  # Its headers only: Debian's xsimd target names an xtl it does not depend on (xsimd 8 needs none).
  get_target_property(PBRCHECK_XSIMD_INCLUDE xsimd INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(pbrcheck_reference_lanes SYSTEM PRIVATE ${PBRCHECK_XSIMD_INCLUDE})
  target_link_libraries(pbrcheck_reference_lanes PRIVATE glm::glm Boost::headers TBB::tbb)
  target_compile_options(pbrcheck_reference_lanes PRIVATE ${PBRCHECK_WARNINGS} -ffp-contract=off
                         -mno-fma)
  # GCC's inliner stops at its default size limits inside a term's forms (glm's vec3 operators,
  # normalize, anyForm's lambdas stay calls that pass three batches per component through memory):
  # limits raised for these two files only (bench_brdf_terms: avx512 1.39 -> 1.57 M configurations/s
  # on 2 threads); inlining changes no operation, so every lane keeps its bits (reference_digest_test).
  target_compile_options(
    pbrcheck_reference_lanes PRIVATE
    "$<$<CXX_COMPILER_ID:GNU>:SHELL:--param max-inline-insns-single=10000;SHELL:--param max-inline-insns-auto=1000;SHELL:--param early-inlining-insns=1000;SHELL:--param inline-unit-growth=1000;SHELL:--param large-function-growth=10000;SHELL:--param large-stack-frame-growth=10000>")
  set_source_files_properties(check/reference_lanes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(
    check/reference_lanes_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx512f;$<$<CXX_COMPILER_ID:GNU>:-Wno-uninitialized;-Wno-maybe-uninitialized>")
  target_sources(pbrcheck_check PRIVATE $<TARGET_OBJECTS:pbrcheck_reference_lanes>)
  target_compile_definitions(pbrcheck_check PRIVATE PBRCHECK_REFERENCE_LANES=1)
endif()
target_link_libraries(pbrcheck_check PUBLIC pbrcheck_reference pbrcheck_gpu pbrcheck_io pbrcheck_ibl
                      pbrcheck_render TBB::tbb)


# bench/compare: benchmark runs against a baseline (Mann-Whitney U and a minimum change).
pbrcheck_library(pbrcheck_benchcompare bench/compare.cpp bench/paired_ratio.cpp bench/median_interval.cpp
                 bench/frame_figures.cpp)
target_link_libraries(pbrcheck_benchcompare PUBLIC pbrcheck_io)
# bench/history: the change points of a benchmark's history (E-divisive means).
pbrcheck_library(pbrcheck_history bench/change_points.cpp)
target_link_libraries(pbrcheck_history PUBLIC pbrcheck_io Boost::headers)

# reports/: the result schema (JSON written and read in one place), results on disk and on the
# terminal.
pbrcheck_library(pbrcheck_reports reports/term_stats_json.cpp reports/row_json.cpp reports/result_json.cpp
                 reports/result_files.cpp reports/terminal.cpp reports/pixel_probe.cpp)
target_link_libraries(pbrcheck_reports PUBLIC pbrcheck_check)
# store/: the results store, SQLite (libsqlite3-dev) or PostgreSQL through libpqxx (libpqxx-dev).
find_package(SQLite3 REQUIRED)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)
pbrcheck_library(pbrcheck_store store/store_url.cpp store/sqlite_connection.cpp
                 store/postgres_connection.cpp store/schema.cpp store/run_id.cpp
                 store/results_store.cpp store/run_select.cpp)
target_link_libraries(pbrcheck_store PUBLIC pbrcheck_reports SQLite::SQLite3 PkgConfig::PQXX)
# pbrcheck report: the HTML report of result sets, a page builder and one file per section (plots
# by reports/plots.py, matplotlib).
pbrcheck_library(pbrcheck_htmlreport reports/html.cpp reports/report_inputs.cpp reports/page.cpp reports/sections.cpp
                 reports/section_summary.cpp reports/section_equivalence.cpp
                 reports/section_ibl.cpp reports/section_mutants.cpp reports/section_frames.cpp
                 reports/section_bench.cpp reports/section_reproduce.cpp reports/html_report.cpp
                 reports/history_input.cpp reports/section_history.cpp
                 reports/store_sets.cpp reports/section_fleet.cpp)
target_link_libraries(pbrcheck_htmlreport PUBLIC pbrcheck_reports pbrcheck_benchcompare
                      pbrcheck_history pbrcheck_store)

# cli/: the pbrcheck command, and its progress bar (a library of its own for the tests).
pbrcheck_library(pbrcheck_progress cli/progress.cpp)
target_link_libraries(pbrcheck_progress PUBLIC pbrcheck_util)
add_executable(pbrcheck cli/main.cpp cli/gpu_options.cpp cli/validate_command.cpp
               cli/bake_command.cpp cli/devices_command.cpp cli/render_command.cpp
               cli/bench_command.cpp cli/bench_ab_command.cpp cli/bench_store.cpp cli/report_command.cpp
               cli/store_options.cpp cli/merge_command.cpp)
target_compile_options(pbrcheck PRIVATE ${PBRCHECK_WARNINGS})
target_link_libraries(pbrcheck PRIVATE pbrcheck_reports pbrcheck_htmlreport pbrcheck_framebench pbrcheck_ab pbrcheck_history pbrcheck_store
                      pbrcheck_progress CLI11::CLI11)

# viewer/: the interactive viewer, `pbrcheck view` (GLFW and Dear ImGui from Debian: libglfw3-dev,
# libimgui-dev, whose static library holds its GLFW and OpenGL 3 backends). Without them the
# subcommand is still there and says why it was not built.
pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
target_sources(pbrcheck PRIVATE cli/view_command.cpp)
# pbrcheck history (cli/history_command.h): the stored results and their change points.
target_sources(pbrcheck PRIVATE cli/history_command.cpp)
target_link_libraries(pbrcheck PRIVATE pbrcheck_history)
if(GLFW3_FOUND AND IMGUI_FOUND)
  set(PBRCHECK_HAVE_VIEWER ON)
  pbrcheck_library(pbrcheck_viewer viewer/viewer.cpp)
  target_link_libraries(pbrcheck_viewer PUBLIC pbrcheck_check PRIVATE PkgConfig::GLFW3 PkgConfig::IMGUI)
  target_compile_definitions(pbrcheck PRIVATE PBRCHECK_HAVE_VIEWER=1)
  target_link_libraries(pbrcheck PRIVATE pbrcheck_viewer)
else()
  set(PBRCHECK_HAVE_VIEWER OFF)
  target_compile_definitions(pbrcheck PRIVATE
    PBRCHECK_VIEWER_MISSING="GLFW 3 or Dear ImGui was not found when pbrcheck was configured: apt-get install libglfw3-dev libimgui-dev, then run setup.sh again")
  message(STATUS "pbrcheck view: not built (GLFW 3 or Dear ImGui missing)")
endif()

# --- Tests and benchmarks ------------------------------------------------------------------
enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
if(PBRCHECK_FUZZ)
  add_subdirectory(fuzz)
endif()
