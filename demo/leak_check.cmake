# cmake -P leak_check.cmake COMMAND [ARGS...]
# Runs the window demo's test command and lets through only the leaks of the sanitizer build
# that belong to Mesa's DRI driver: libGL loads it and unloads it again at exit, so LSan can
# only call its frames "<unknown module>". It keeps a few framebuffer blocks (two 56-byte
# indirect ones, and with some Mesa/X server builds a 128-byte direct one from realloc), the
# same whatever the frame count. slopewalk's own code is linked into the executable and never
# unloaded, so a leak allocated from it always has a named module and fails the test; so does
# any leak whose allocating frame is named, and more than 1 KB in all. Without a sanitizer
# there is no report and this only passes the exit status on.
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
    message(FATAL_ERROR "a leak that is not the unloaded driver's:\n${leak}")
  endif()
  string(REGEX REPLACE "^(Direct|Indirect) leak of ([0-9]+) byte.*" "\\2" bytes "${leak}")
  math(EXPR total "${total} + ${bytes}")
endforeach()
if(total GREATER 1024)
  message(FATAL_ERROR "${total} bytes leaked in the driver, more than its known ~240")
endif()
if(err MATCHES "LeakSanitizer" AND NOT leaks)
  message(FATAL_ERROR "LeakSanitizer reported something this script does not understand")
endif()
