# Writes version.h with the project version and the git hash of the source tree at configure time
# (and "unknown" outside a git checkout); outputs record both as provenance.
execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE BAGNOLD_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT BAGNOLD_GIT_HASH)
  set(BAGNOLD_GIT_HASH "unknown")
endif()
configure_file(${CMAKE_SOURCE_DIR}/cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/bagnold/version.h @ONLY)
