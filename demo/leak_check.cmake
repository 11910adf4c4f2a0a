# cmake -P leak_check.cmake COMMAND [ARGS...]
# Runs the window demo's test command and lets through exactly one known leak of the
# sanitizer build: Mesa's DRI driver (loaded by libGL, unloaded again at exit, so LSan can only
# call it "<unknown module>") keeps two 56-byte framebuffer blocks, indirect leaks, whatever
# the frame count. Any other leak, any direct one, or more than 1 KB fails the test. Without
# a sanitizer there is no report and this only passes the exit status on.
set(cmd)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE 3 ${last})
  list(APPEND cmd "${CMAKE_ARGV${i}}")
endforeach()
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit status ${rc}")
endif()
string(REGEX MATCHALL "(Direct|Indirect) leak of [0-9]+ byte\\(s\\)[^\n]*\n[^\n]*\n[^\n]*" leaks "${err}")
set(total 0)
foreach(leak IN LISTS leaks)
  if(NOT leak MATCHES "^Indirect leak of ([0-9]+) byte" OR NOT leak MATCHES "#1 [^\n]*\\(<unknown module>\\)")
    message(FATAL_ERROR "a leak that is not Mesa's known one:\n${leak}")
  endif()
  string(REGEX REPLACE "^Indirect leak of ([0-9]+) byte.*" "\\1" bytes "${leak}")
  math(EXPR total "${total} + ${bytes}")
endforeach()
if(total GREATER 1024)
  message(FATAL_ERROR "${total} bytes leaked in the driver, more than Mesa's known ~112")
endif()
if(err MATCHES "LeakSanitizer" AND NOT leaks)
  message(FATAL_ERROR "LeakSanitizer reported something this script does not understand")
endif()
