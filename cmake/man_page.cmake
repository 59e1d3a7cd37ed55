# cmake -DPROGRAM=.../fbverify -DVERSION=0.2.0 -DOUTPUT=fbverify.1 -P man_page.cmake: writes the man
# page of PROGRAM from its --help and each subcommand's --help (help2man is not a build
# dependency), so that the page cannot say anything the program's own help does not.
cmake_minimum_required(VERSION 3.25)
foreach(var PROGRAM VERSION OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "man_page.cmake: -D${var}=... is required")
  endif()
endforeach()

# help(OUT ARGS...): PROGRAM ARGS --help, or a failed build naming the command. The usage lines
# name the program as it was called, the build's path: the page names it as a user calls it.
function(help out)
  execute_process(COMMAND ${PROGRAM} ${ARGN} --help RESULT_VARIABLE status OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    list(JOIN ARGN " " args)
    message(FATAL_ERROR "man_page.cmake: ${PROGRAM} ${args} --help failed (${status}): ${err}")
  endif()
  string(REPLACE "Usage: ${PROGRAM}" "Usage: fbverify" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The help text as roff, verbatim (.nf): backslashes and a leading dot or quote would be read as
# roff requests, and a plain '-' prints as a hyphen that cannot be pasted back as an option.
function(roff_verbatim out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} ".nf\n${text}.fi\n" PARENT_SCOPE)
endfunction()

help(main)
string(REGEX MATCH "^[^\n]*" summary "${main}")
string(REGEX REPLACE "^fbverify: " "" summary "${summary}")
roff_verbatim(page_main "${main}")
set(page ".TH FBVERIFY 1 \"\" \"fbverify ${VERSION}\" \"User Commands\"\n.SH NAME\nfbverify \\- ${summary}\n")
string(APPEND page ".SH DESCRIPTION\n${page_main}")

# The subcommands are the lines "  NAME  description" after "Subcommands:" (CLI11's layout).
string(REGEX MATCH "\nSubcommands:\n.*" listing "${main}")
string(REGEX MATCHALL "\n  [a-z][a-z0-9-]*" names "${listing}")
if(NOT names)
  message(FATAL_ERROR "man_page.cmake: no \"Subcommands:\" section in ${PROGRAM} --help")
endif()
string(APPEND page ".SH COMMANDS\n")
foreach(name IN LISTS names)
  string(STRIP "${name}" name)
  help(text ${name})
  roff_verbatim(verbatim "${text}")
  string(APPEND page ".SS ${name}\n${verbatim}")
endforeach()
string(APPEND page ".SH SEE ALSO\nThe documentation in share/fbverify/docs/ of the installation, cli.md first.\n")
file(WRITE ${OUTPUT} "${page}")
