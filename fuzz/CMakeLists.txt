# libFuzzer targets (PBRCHECK_FUZZ=ON, clang): one per input parser, each built from the sources
# of its entry point and the libraries those need, with -fsanitize=fuzzer,address,undefined (the
# root CMakeLists.txt instruments the libraries with fuzzer-no-link). `cmake --build --preset fuzz`
# builds them (target `fuzzers`); `ctest -L fuzz` runs each for PBRCHECK_FUZZ_SECONDS over a copy
# of its seed corpus (fuzz/corpus/NAME) and prints the executions. See docs/TESTING.md, "Sanitizers and
# fuzzing".
set(PBRCHECK_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzzer runs under ctest -L fuzz")

add_custom_target(fuzzers)

# pbrcheck_fuzzer(NAME [SECONDS S] SOURCES ... LIBRARIES ...): fuzz_NAME from NAME_fuzzer.cpp, and
# its test, which runs it for S seconds (PBRCHECK_FUZZ_SECONDS by default), and fuzz_NAME_million
# (label long), which runs it to 10^6 executions.
function(pbrcheck_fuzzer name)
  cmake_parse_arguments(F "" "SECONDS" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT F_SECONDS)
    set(F_SECONDS ${PBRCHECK_FUZZ_SECONDS})
  endif()
  set(target fuzz_${name})
  add_executable(${target} ${name}_fuzzer.cpp ${F_SOURCES})
  target_compile_options(${target} PRIVATE ${PBRCHECK_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_compile_definitions(${target} PRIVATE PBRCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${F_LIBRARIES})
  add_dependencies(fuzzers ${target})
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dicts/${name}.dict)
  if(NOT EXISTS ${dict})
    set(dict "")
  endif()
  foreach(kind short million)
    if(kind STREQUAL short)
      set(test ${target})
      set(seconds ${F_SECONDS})
      set(runs "")
      set(labels fuzz)
    else()
      # The deep run: 10^6 executions, within 4 hours (ctest -L long; docs/TESTING.md).
      set(test ${target}_million)
      set(seconds 14400)
      set(runs 1000000)
      set(labels "fuzz;long")
    endif()
    add_test(NAME ${test}
             COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DNAME=${test}
                     -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     -DDICT=${dict}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${test}
                     -DSECONDS=${seconds} -DRUNS=${runs}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    math(EXPR timeout "${seconds} + 120")
    set_tests_properties(${test} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout})
  endforeach()
endfunction()

# Scene files: the JSON, --set, the strict parse, toJson.
pbrcheck_fuzzer(scene SOURCES ${CMAKE_SOURCE_DIR}/scene/scene.cpp
                LIBRARIES pbrcheck_io glm::glm)

# Sweep files and the samples they generate.
pbrcheck_fuzzer(sweep SOURCES ${CMAKE_SOURCE_DIR}/check/sweep.cpp
                LIBRARIES pbrcheck_io glm::glm TBB::tbb)
target_include_directories(fuzz_sweep PRIVATE ${PCG_INCLUDE_DIR})

# Environments: image files through OpenImageIO, the texel checks, the six-face strip. Twice the
# time: under ASan each file costs about 60 ms, most of it OpenImageIO 2.4's 64 MB read buffer
# (ImageInput::read_scanlines allocates it whatever the image's size).
math(EXPR environment_seconds "2 * ${PBRCHECK_FUZZ_SECONDS}")
pbrcheck_fuzzer(environment SECONDS ${environment_seconds}
                SOURCES ${CMAKE_SOURCE_DIR}/ibl/environments.cpp
                LIBRARIES pbrcheck_reference pbrcheck_io)

# glTF through tinygltf, compiled in here (instrumented) rather than Debian's shared library.
# Images are decoded by pbrcheck, not by tinygltf (scene/mesh.cpp sets its own image loader): no
# stb_image, in every file that includes tiny_gltf.h.
add_library(pbrcheck_fuzz_tinygltf STATIC tinygltf_impl.cpp)
target_compile_definitions(pbrcheck_fuzz_tinygltf PUBLIC TINYGLTF_NO_STB_IMAGE
                           TINYGLTF_NO_STB_IMAGE_WRITE)
target_link_libraries(pbrcheck_fuzz_tinygltf PUBLIC nlohmann_json::nlohmann_json)
pbrcheck_fuzzer(gltf SOURCES ${CMAKE_SOURCE_DIR}/scene/mesh.cpp
                LIBRARIES pbrcheck_fuzz_tinygltf pbrcheck_io glm::glm)

# The GLSL #include resolver and the compiler-log mapping.
pbrcheck_fuzzer(shader_source SOURCES ${CMAKE_SOURCE_DIR}/gpu/shader_source.cpp
                LIBRARIES pbrcheck_io)
