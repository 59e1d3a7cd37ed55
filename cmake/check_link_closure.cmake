# The link check: cmake -DCLOSURE=<file fbv_write_link_closure wrote> -DFORBIDDEN="a;b" -P
# check_link_closure.cmake. Fails naming every library of the closure that matches one of the
# FORBIDDEN regular expressions (case-insensitive): the checker must stay auditable without the
# simulator behind it.
cmake_minimum_required(VERSION 3.25)
file(STRINGS ${CLOSURE} libraries)
set(violations)
foreach(library IN LISTS libraries)
  string(TOLOWER "${library}" lower)
  foreach(pattern IN LISTS FORBIDDEN)
    string(TOLOWER "${pattern}" pattern)
    if(lower MATCHES "${pattern}")
      list(APPEND violations "${library} (matches ${pattern})")
    endif()
  endforeach()
endforeach()
if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "${CLOSURE} links what it must not:\n  ${text}")
endif()
list(LENGTH libraries count)
message(STATUS "${CLOSURE}: ${count} libraries, none forbidden")
