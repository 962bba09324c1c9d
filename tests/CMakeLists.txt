# Unit tests (no GPU needed), GPU tests (Mesa's llvmpipe on a machine without one), CLI tests.
function(pbrcheck_test name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${PBRCHECK_WARNINGS})
  target_link_libraries(${name} PRIVATE pbrcheck_reports GTest::gtest_main GTest::gmock Boost::headers)
  target_compile_definitions(${name} PRIVATE PBRCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              PBRCHECK_BINARY="$<TARGET_FILE:pbrcheck>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

pbrcheck_test(reference_test reference_test.cpp)
