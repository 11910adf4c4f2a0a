# cmake -P leak_check.cmake COMMAND [ARGS...]
# Runs the window demo's test command and lets through exactly one kind of leak report of the
# sanitizer build: blocks allocated by Mesa's DRI driver, which libGL loads and unloads again
# before exit, so that LSan can only call it "<unknown module>" and sees the blocks its data
# still pointed to as lost. (Run with dlclose made a no-op, LSan reports nothing at all.) Which
# ones depends on the installed Mesa: two indirect 56-byte framebuffer blocks, and with Debian
# 12's 22.3.6-1+deb12u2 driver set also one direct 128-byte block. The demo's and the
# library's code is never in an unloaded module, so any leak with a frame of our own, or more
# than 1 KB in all, fails the test. Without a sanitizer there is no report and this only
# passes the exit status on.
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
  if(NOT leak MATCHES "#1 [^\n]*\\(<unknown module>\\)")
    message(FATAL_ERROR "a leak that is not in the unloaded driver:\n${leak}")
  endif()
  string(REGEX REPLACE "^(Direct|Indirect) leak of ([0-9]+) byte.*" "\\2" bytes "${leak}")
  math(EXPR total "${total} + ${bytes}")
endforeach()
if(total GREATER 1024)
  message(FATAL_ERROR "${total} bytes leaked in the driver, more than Mesa's known 112 to 240")
endif()
if(err MATCHES "LeakSanitizer" AND NOT leaks)
  message(FATAL_ERROR "LeakSanitizer reported something this script does not understand")
endif()
