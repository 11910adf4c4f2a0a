# The GLFW window demo (slopewalk-demo) and the OSMesa headless renderer (slopewalk-render).
# They share the scene and drawing code (demo_scene); each links its own GL: libGL for the
# window, libOSMesa (which exports the gl* functions itself) for the renderer, never both.
find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  message(WARNING "demo: not built; finding its libraries needs pkg-config")
  return()
endif()
pkg_check_modules(DEMO_GLFW IMPORTED_TARGET glfw3>=3.3)
pkg_check_modules(DEMO_GL IMPORTED_TARGET gl)
pkg_check_modules(DEMO_OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(DEMO_PNG IMPORTED_TARGET libpng)
find_path(DEMO_STB_DIR stb/stb_easy_font.h)
if(NOT DEMO_OSMESA_FOUND OR NOT DEMO_PNG_FOUND OR NOT DEMO_STB_DIR)
  message(WARNING "demo: not built; it needs libosmesa6-dev, libpng-dev and libstb-dev "
                  "(and libglfw3-dev for the window)")
  return()
endif()

add_library(demo_scene STATIC shader.c mesh.c terrain.c walker.c figure.c scene.c text.c png.c)
sw_target_defaults(demo_scene)
target_include_directories(demo_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(demo_scene SYSTEM PRIVATE ${DEMO_STB_DIR})
target_link_libraries(demo_scene PUBLIC slopewalk_offline PkgConfig::DEMO_PNG)

add_executable(slopewalk-render render.c)
sw_target_defaults(slopewalk-render)
target_link_libraries(slopewalk-render PRIVATE demo_scene PkgConfig::DEMO_OSMESA)

if(DEMO_GLFW_FOUND AND DEMO_GL_FOUND)
  add_executable(slopewalk-demo demo.c)
  sw_target_defaults(slopewalk-demo)
  target_link_libraries(slopewalk-demo PRIVATE demo_scene PkgConfig::DEMO_GLFW PkgConfig::DEMO_GL)
else()
  message(WARNING "demo: the window (slopewalk-demo) is not built; it needs libglfw3-dev and libGL")
endif()

if(NOT SW_BUILD_TESTS)
  return()
endif()

# Tests: a small model made on the spot, the renderer's PNGs checked by pixel statistics,
# and the window run for 120 frames under Xvfb.
add_executable(check_render check_render.c)
sw_target_defaults(check_render)
target_link_libraries(check_render PRIVATE demo_scene)

set(DEMO_TEST_DIR ${CMAKE_CURRENT_BINARY_DIR}/test-data)
# Mesa's OSMesa leaks about 1 KB inside context creation; that and nothing else is suppressed
# (lsan.supp says why the pattern names the library).
set(DEMO_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")

add_test(NAME demo_model
  COMMAND ${CMAKE_COMMAND} -E env
    $<TARGET_FILE:slopewalk_cli> gen --quiet --duration 4 --fps 60 --extra-people 1 -o ${DEMO_TEST_DIR}/set)
add_test(NAME demo_fit
  COMMAND $<TARGET_FILE:slopewalk_cli> fit ${DEMO_TEST_DIR}/set/manifest.tsv -o ${DEMO_TEST_DIR}/model.swm)
set_tests_properties(demo_model PROPERTIES FIXTURES_SETUP demo_set)
set_tests_properties(demo_fit PROPERTIES FIXTURES_REQUIRED demo_set FIXTURES_SETUP demo_model)

add_test(NAME demo_render
  COMMAND slopewalk-render --model ${DEMO_TEST_DIR}/model.swm --walk ${DEMO_TEST_DIR}/set/p1_0.bvh
          --other ${DEMO_TEST_DIR}/set/x1_0.bvh -o ${DEMO_TEST_DIR}/images --video 2)
set_tests_properties(demo_render PROPERTIES FIXTURES_REQUIRED demo_model FIXTURES_SETUP demo_images
  ENVIRONMENT "${DEMO_TEST_ENV}" TIMEOUT 120)
add_test(NAME demo_images COMMAND check_render ${DEMO_TEST_DIR}/images)
set_tests_properties(demo_images PROPERTIES FIXTURES_REQUIRED demo_images)

find_program(DEMO_XVFB_RUN xvfb-run)
if(TARGET slopewalk-demo AND DEMO_XVFB_RUN)
  # Under the sanitizers, LSan's exit code is left to leak_check.cmake, which allows only
  # the blocks of the DRI driver Mesa unloads at exit (see there).
  add_test(NAME demo_window
    COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/leak_check.cmake
            ${DEMO_XVFB_RUN} -a -s "-screen 0 1280x720x24"
            $<TARGET_FILE:slopewalk-demo> --frames 120 --model ${DEMO_TEST_DIR}/model.swm
            --walk ${DEMO_TEST_DIR}/set/p1_0.bvh --other ${DEMO_TEST_DIR}/set/x1_0.bvh)
  set_tests_properties(demo_window PROPERTIES FIXTURES_REQUIRED demo_model
    ENVIRONMENT "LSAN_OPTIONS=exitcode=0" TIMEOUT 120)
else()
  message(STATUS "demo: xvfb-run not found; the window test (demo_window) is skipped")
endif()
