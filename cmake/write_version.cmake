# Writes OUTPUT from TEMPLATE with the current git commit (`git describe --always --dirty`). Run at
# every build (not only at configure time), and rewrites OUTPUT only when the text changes, so an
# incremental build after a commit reports the new commit and an unchanged tree relinks nothing.
execute_process(COMMAND git describe --always --dirty --abbrev=10
                WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE AUVPLAN_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AUVPLAN_GIT_COMMIT)
  set(AUVPLAN_GIT_COMMIT unknown)
endif()
configure_file("${TEMPLATE}" "${OUTPUT}.new" @ONLY)
file(COPY_FILE "${OUTPUT}.new" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.new")
