# The optional parts of the build (tests, benchmarks, the Python package, MPI) each take AUTO,
# ON or OFF. AUTO (the default) builds the part where what it needs is found and otherwise skips
# it with one line naming the Debian packages that bring it; ON fails the configure naming them;
# OFF skips it without a word.
#
#   blocksim_optional_part(VAR "what" "Debian packages")
#     declares the cache entry VAR (AUTO) and sets <VAR>_WANTED to ON unless VAR is OFF.
#   blocksim_resolve_optional_part(VAR FOUND "what" "Debian packages" [REASON "what is missing"])
#     after the caller looked for the part's dependencies (FOUND true or false): sets
#     <VAR>_ENABLED in the caller's scope, and fails or says why it is skipped.

function(blocksim_optional_part var what packages)
  set(${var} AUTO CACHE STRING "Build ${what}: AUTO (where found), ON (required) or OFF")
  set_property(CACHE ${var} PROPERTY STRINGS AUTO ON OFF)
  string(TOUPPER "${${var}}" value)
  if(NOT value MATCHES "^(AUTO|ON|OFF|TRUE|FALSE|YES|NO|Y|N|1|0)$")
    message(FATAL_ERROR "${var}=${${var}}: expected AUTO, ON or OFF")
  endif()
  if(value STREQUAL "AUTO" OR ${var})
    set(${var}_WANTED ON PARENT_SCOPE)
  else()
    set(${var}_WANTED OFF PARENT_SCOPE)
  endif()
endfunction()

function(blocksim_resolve_optional_part var found what packages)
  cmake_parse_arguments(ARG "" "REASON" "" ${ARGN})
  string(TOUPPER "${${var}}" value)
  set(reason "")
  if(ARG_REASON)
    set(reason " (${ARG_REASON})")
  endif()
  if(found)
    set(${var}_ENABLED ON PARENT_SCOPE)
  elseif(value STREQUAL "AUTO")
    set(${var}_ENABLED OFF PARENT_SCOPE)
    # NOTICE goes to stderr: the line is seen even where the configure's output is not.
    message(NOTICE "blocksim: ${what} not built: its dependencies were not found${reason}; "
                   "apt-get install ${packages} to build it (${var}=OFF silences this line)")
  else()
    message(FATAL_ERROR "${var}=${${var}}: ${what} needs what was not found${reason}; "
                        "install the Debian packages: apt-get install ${packages}")
  endif()
endfunction()
