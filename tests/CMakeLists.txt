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
pbrcheck_test(reciprocity_test reciprocity_test.cpp)
pbrcheck_test(white_furnace_test white_furnace_test.cpp)
pbrcheck_test(glsl_float_test glsl_float_test.cpp)
