# Runs one libFuzzer target for a bounded time (the fuzz_* tests of ctest -L fuzz):
#   cmake -DFUZZER=exe -DNAME=fuzz_x -DSEEDS=fuzz/corpus/x -DDICT=file-or-empty -DWORK=dir
#         -DSECONDS=20 [-DRUNS=1000000] -P run_fuzzer.cmake
# With RUNS, it runs until that many executions (SECONDS is then only a bound) and fails if it
# stopped short: the recorded deep runs of ctest -L long (docs/TESTING.md).
# over a fresh copy of the seed corpus in WORK/corpus (the committed corpus is never modified);
# crash, leak, timeout and out-of-memory inputs land in WORK/artifacts/ (kept from run to run).
# Prints "NAME: N executions in S s (R/s), corpus ...", or the fuzzer's whole output and an error.
foreach(v FUZZER NAME SEEDS WORK SECONDS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${v}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK}/corpus)
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)  # artifacts of earlier runs are kept
file(GLOB seeds ${SEEDS}/*)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
list(LENGTH seeds seed_count)

set(args -max_total_time=${SECONDS} -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
         -print_funcs=0 -artifact_prefix=${WORK}/artifacts/)
if(DICT)
  list(APPEND args -dict=${DICT})
endif()
if(RUNS)
  list(APPEND args -runs=${RUNS})
endif()
# Leaks inside third-party libraries (cmake/lsan.supp); print_suppressions=0 keeps the log short.
get_filename_component(here ${CMAKE_CURRENT_LIST_FILE} DIRECTORY)
execute_process(COMMAND ${CMAKE_COMMAND} -E env
                        "LSAN_OPTIONS=suppressions=${here}/../cmake/lsan.supp:print_suppressions=0"
                        "UBSAN_OPTIONS=print_stacktrace=1"
                        ${FUZZER} ${args} ${WORK}/corpus
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)

file(GLOB corpus ${WORK}/corpus/*)
list(LENGTH corpus corpus_count)
if(NOT rc EQUAL 0 OR NOT out MATCHES "Done ([0-9]+) runs in ([0-9]+) second")
  message("${out}")
  message(FATAL_ERROR "${NAME}: the fuzzer stopped with ${rc}; its input is in ${WORK}/artifacts/ "
                      "(crash-, leak-, timeout- or oom-HASH). Reproduce with: ${FUZZER} INPUT")
endif()
set(runs ${CMAKE_MATCH_1})
set(seconds ${CMAKE_MATCH_2})
if(seconds EQUAL 0)
  set(rate ${runs})
else()
  math(EXPR rate "${runs} / ${seconds}")
endif()
set(summary "${NAME}: ${runs} executions in ${seconds} s (${rate}/s), "
            "corpus ${seed_count} seeds -> ${corpus_count} inputs")
string(JOIN "" summary ${summary})
message("${summary}")
file(WRITE ${WORK}/summary.txt "${summary}\n")  # kept: ctest shows a passing test's output only with -V
if(RUNS AND runs LESS RUNS)
  message(FATAL_ERROR "${NAME}: ${runs} executions, short of ${RUNS} within ${SECONDS} s")
endif()
