# What every executable carries besides itself, made from the executables at build time so that it
# never drifts from them: man pages (help2man, from --help and --version) in build/man/ and bash
# completions (`PROGRAM --completion bash`, from the CLI11 definitions) in build/completions/,
# both built by the target `man` (in ALL: a few seconds) and installed with GNUInstallDirs. Also
# the test that every executable answers --version with the project's version.
# Included after every room, so that it sees every executable this tree builds.
include(GNUInstallDirs)

# Every executable target defined under `dir`, without the Catch2 test binaries (build/tests/).
function(dynlab_executables dir out)
  set(found "")
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    get_target_property(output_dir ${target} RUNTIME_OUTPUT_DIRECTORY)
    if(type STREQUAL "EXECUTABLE" AND NOT output_dir STREQUAL "${CMAKE_BINARY_DIR}/tests")
      list(APPEND found ${target})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir ${subdirs})
    dynlab_executables(${subdir} below)
    list(APPEND found ${below})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

dynlab_executables(${PROJECT_SOURCE_DIR} dynlab_all_executables)

# Man pages and completions are for the programs people run. Not for the grader's harnesses
# (harness-*: one case on stdin, run only by `grade`) nor the benchmarks (dynlab-bench*: Google
# Benchmark's own options); those answer --version all the same.
set(documented "")
foreach(exe ${dynlab_all_executables})
  if(NOT exe MATCHES "^(harness-|dynlab-bench)")
    list(APPEND documented ${exe})
  endif()
endforeach()

find_program(HELP2MAN_PROGRAM help2man)
if(NOT HELP2MAN_PROGRAM)
  message(STATUS "man pages: help2man not found (scripts/install-deps installs it); no man pages")
endif()
set(man_outputs "")
set(completion_outputs "")
foreach(exe ${documented})
  if(HELP2MAN_PROGRAM)
    set(page ${CMAKE_BINARY_DIR}/man/${exe}.1)
    add_custom_command(OUTPUT ${page}
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
                       COMMAND ${PROJECT_SOURCE_DIR}/cmake/make-man-page $<TARGET_FILE:${exe}> ${page}
                       DEPENDS ${exe} ${PROJECT_SOURCE_DIR}/cmake/make-man-page
                       COMMENT "Writing the man page of ${exe}" VERBATIM)
    list(APPEND man_outputs ${page})
  endif()
  set(script ${CMAKE_BINARY_DIR}/completions/${exe})
  add_custom_command(OUTPUT ${script}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/completions
                     COMMAND sh -c "\"$0\" --completion bash > \"$1.tmp\" && mv \"$1.tmp\" \"$1\""
                             $<TARGET_FILE:${exe}> ${script}
                     DEPENDS ${exe} COMMENT "Writing the bash completion of ${exe}" VERBATIM)
  list(APPEND completion_outputs ${script})
endforeach()
add_custom_target(man ALL DEPENDS ${man_outputs} ${completion_outputs})
install(FILES ${man_outputs} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 OPTIONAL)
install(FILES ${completion_outputs} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions OPTIONAL)

if(DYNLAB_TESTS AND dynlab_all_executables)
  set(exe_files "")
  foreach(exe ${dynlab_all_executables})
    list(APPEND exe_files $<TARGET_FILE:${exe}>)
  endforeach()
  add_test(NAME "every executable: --version"
           COMMAND ${PROJECT_SOURCE_DIR}/tools/tests/check-versions ${PROJECT_VERSION} ${exe_files})
endif()
