execute_process(COMMAND git -C ${GIT_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE UMVR_GIT_SHA
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR UMVR_GIT_SHA STREQUAL "")
  set(UMVR_GIT_SHA "unknown")
else()
  # "-dirty": a tracked source differs from HEAD. results/ holds no source, only what the
  # binaries measured: a matrix writing there beside a build must not mark that build dirty.
  execute_process(COMMAND git -C ${GIT_DIR} status --porcelain --untracked-files=no -- ":(exclude)results"
                  OUTPUT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty STREQUAL "")
    set(UMVR_GIT_SHA "${UMVR_GIT_SHA}-dirty")
  endif()
endif()
configure_file(${SRC} ${DST} @ONLY)
