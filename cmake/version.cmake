# Writes OUTPUT from util/version.h.in with the current git commit; leaves it untouched when
# nothing changed, so that a build without a new commit recompiles nothing.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                OUTPUT_VARIABLE PBRCHECK_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR PBRCHECK_GIT_COMMIT STREQUAL "")
  set(PBRCHECK_GIT_COMMIT "unknown commit")
else()
  execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT dirty STREQUAL "")
    set(PBRCHECK_GIT_COMMIT "${PBRCHECK_GIT_COMMIT}+changes")
  endif()
endif()
configure_file(${SOURCE_DIR}/util/version.h.in ${OUTPUT} @ONLY)
