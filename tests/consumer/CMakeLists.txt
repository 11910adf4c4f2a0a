# A tiny engine project that uses slopewalk one of two ways (SW_CONSUMER_MODE):
#   package       find_package(slopewalk CONFIG): an installed prefix on CMAKE_PREFIX_PATH,
#                 or a build tree given as slopewalk_DIR
#   subdirectory  add_subdirectory(SLOPEWALK_SOURCE_DIR), as FetchContent does
# and links all three targets: consumer (shared runtime), consumer_static, consumer_offline.
cmake_minimum_required(VERSION 3.16)
project(slopewalk_consumer C)
set(SW_CONSUMER_MODE package CACHE STRING "package or subdirectory")

if(SW_CONSUMER_MODE STREQUAL "package")
  find_package(slopewalk 0.2 CONFIG REQUIRED)
elseif(SW_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory(${SLOPEWALK_SOURCE_DIR} slopewalk EXCLUDE_FROM_ALL)
  # Not the top-level project: its tests and demo stay off unless asked for.
  foreach(t sw_tests slopewalk-render slopewalk-demo)
    if(TARGET ${t})
      message(FATAL_ERROR "consumer: slopewalk as a subdirectory defined its own target ${t}")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "consumer: SW_CONSUMER_MODE is package or subdirectory, not '${SW_CONSUMER_MODE}'")
endif()

add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE slopewalk::slopewalk)
add_executable(consumer_static main.c)
target_link_libraries(consumer_static PRIVATE slopewalk::slopewalk_static)
add_executable(consumer_offline offline.c)
target_link_libraries(consumer_offline PRIVATE slopewalk::slopewalk_offline)
