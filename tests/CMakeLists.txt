# The tests by layer: tests/<layer>/test_*.cpp, one executable a layer linking that layer (and a
# platform where it needs a context), each test case a CTest test found by doctest's CMake module.
# tests/e2e holds the end-to-end tests of the command line, tests/ui those of the window.
include(doctest)

# What every test executable shares: the helpers (running onlab, temporary directories, image
# comparison) and doctest's main.
add_library(onlab_test_support STATIC support.cpp test_main.cpp)
# The tests' own code is neither shipped nor measured: unoptimised in every build, where most of
# the compile time was the test executables' (docs/testing.md, "Where the time goes"). The
# libraries they test keep the build's flags.
target_compile_options(onlab_test_support PUBLIC -O0)
target_include_directories(onlab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(onlab_test_support PUBLIC doctest::doctest PkgConfig::OIIO)
target_compile_definitions(onlab_test_support PUBLIC
  ONLAB_EXE="$<TARGET_FILE:onlab>"
  ONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ONLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  ONLAB_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  ONLAB_BUILD_DIR="${PROJECT_BINARY_DIR}")

# onlab_layer_tests(LAYER LIBRARIES... [EGL]): tests/LAYER/test_*.cpp as onlab_tests_LAYER.
# EGL: every case again on the EGL surfaceless platform (the same shaders, the same goldens).
function(onlab_layer_tests layer)
  cmake_parse_arguments(arg "EGL;NO_DISCOVERY" "" "" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  # CTest splits a discovered name at ';' into two tests that match no case and pass unrun.
  foreach(source ${sources})
    file(STRINGS ${source} bad REGEX "TEST_CASE\\(\"[^\"]*;")
    if(bad)
      message(FATAL_ERROR "${source}: a TEST_CASE name with ';' (CTest would split it): ${bad}")
    endif()
    # An unmatched '[' or ']' in a name ("(0, 3600]") breaks CMake's list of the executable's
    # cases, and with it the discovery of every case in it. Counted over the file's TEST_CASE
    # lines as one string: a list of them would itself be split wrongly.
    file(STRINGS ${source} names REGEX "TEST_CASE\\(\"")
    string(REGEX REPLACE "[^[]" "" opened "${names}")
    string(REGEX REPLACE "[^]]" "" closed "${names}")
    string(LENGTH "${opened}" n_opened)
    string(LENGTH "${closed}" n_closed)
    if(NOT n_opened EQUAL n_closed)
      message(FATAL_ERROR "${source}: a TEST_CASE name with an unmatched '[' or ']' (it would "
                          "break CTest's discovery of the whole executable)")
    endif()
  endforeach()
  set(target onlab_tests_${layer})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE onlab_test_support ${arg_UNPARSED_ARGUMENTS})
  add_dependencies(${target} onlab) # the end-to-end cases run it
  if(arg_NO_DISCOVERY)
    return()
  endif()
  doctest_discover_tests(${target} TEST_PREFIX "${layer}: ")
  if(arg_EGL)
    # TEST_SPEC "*" (every case) only to make this call's file differ from the first: doctest's
    # module names it from the spec and extra arguments, not the prefix.
    doctest_discover_tests(${target} TEST_SPEC "*" TEST_PREFIX "${layer} egl: "
                           PROPERTIES ENVIRONMENT ONLAB_PLATFORM=egl)
  endif()
endfunction()

onlab_layer_tests(base onlab_base)
onlab_layer_tests(brdf onlab_brdf)
onlab_layer_tests(lut onlab_lut)
onlab_layer_tests(gl onlab_gl onlab_platform)
onlab_layer_tests(user onlab_user onlab_platform)
onlab_layer_tests(platform onlab_platform EGL)
onlab_layer_tests(scene onlab_scene EGL)
onlab_layer_tests(render onlab_render onlab_platform EGL)
onlab_layer_tests(truth onlab_truth)
onlab_layer_tests(studies onlab_studies EGL)
onlab_layer_tests(cli onlab_cli)
onlab_layer_tests(e2e onlab_base nlohmann_json::nlohmann_json EGL)
onlab_layer_tests(ui onlab_ui onlab_gl PkgConfig::IMGUI NO_DISCOVERY)
# A real window on a virtual X server (Debian's xvfb; scripts/setup installs it): the whole
# executable under one server. -noreset: Xvfb otherwise resets when its last client leaves, and
# a test that connects during the reset (the next test case's XTest connection) is refused.
add_test(NAME "ui: window" COMMAND xvfb-run -a -s "-screen 0 1600x1200x24 -noreset"
         $<TARGET_FILE:onlab_tests_ui>)

# The docs test: every command example marked runnable in README.md, scenes/README.md and docs/
# runs, and every figure that names its command matches that command's output to the digits given
# (tests/docs/check_docs.py says how they are marked).
add_test(NAME "docs: commands and figures" COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
         --root ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR})
# The longest test by far (every documented command, one after another; about ten minutes in the
# coverage build): started first, so that the other core runs the rest beside it, not after it.
# COST orders a fresh checkout's run, which has no timings of an earlier one.
set_tests_properties("docs: commands and figures" PROPERTIES COST 10000)

# scripts/floor_time.py at a small frame, one round: each step's shader tree (scripts/floor/'s
# shaders in a copy of glsl/) builds and draws, and every step is timed (tests/studies/floor_time.py).
add_test(NAME "studies: scripts/floor_time.py takes the floor apart"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/studies/floor_time.py
                 ${PROJECT_SOURCE_DIR}/scripts/floor_time.py $<TARGET_FILE:onlab>)

# scripts/lab, the Python package that writes the docs' pages from docs/data/: pytest (Debian's
# python3-pytest, under Debian's python3, which has it and matplotlib) on fixture JSON against
# golden Markdown, and on the committed data against the committed pages (tests/scripts/).
# Every Python file of the project through pyflakes (python3-pyflakes): names undefined or unused,
# imports shadowed; no style rules, so that it fails only on what is wrong. Neither runs C++, so
# only the normal build registers them, not the sanitizer or coverage builds.
if(NOT ONLAB_SANITIZE AND NOT ONLAB_COVERAGE)
  add_test(NAME "scripts: pytest" COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                                          ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
  file(GLOB_RECURSE onlab_python CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/*.py
       ${CMAKE_CURRENT_SOURCE_DIR}/*.py)
  add_test(NAME "scripts: pyflakes" COMMAND /usr/bin/python3 -m pyflakes ${onlab_python})
endif()

# valgrind memcheck of one render and one GL eval (about 20 s each): any error, or a definite leak
# that is not Mesa's own (valgrind/mesa.supp), fails. Not in the sanitizer build, whose ASan
# runtime valgrind cannot run under.
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT ONLAB_SANITIZE)
  # See valgrind/hwy_timer_shim.cpp: loaded only where the CPU lacks RDTSCP.
  add_library(onlab_hwy_timer_shim SHARED valgrind/hwy_timer_shim.cpp)
  set(valgrind_run ${CMAKE_CURRENT_SOURCE_DIR}/valgrind/run $<TARGET_FILE:onlab_hwy_timer_shim>)
  add_test(NAME valgrind_render COMMAND ${valgrind_run} /dev/null $<TARGET_FILE:onlab>
           render --size 64x64 --out valgrind_render.png)
  add_test(NAME valgrind_eval COMMAND ${valgrind_run} ${CMAKE_CURRENT_SOURCE_DIR}/valgrind/eval.csv
           $<TARGET_FILE:onlab> eval --backend gl)
  # scripts/instructions.py at a small frame: callgrind's counts of each model's frame, the same
  # in two runs, with lambert's shading above the unlit floor (tests/valgrind/instructions.py).
  add_test(NAME valgrind_instructions
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/valgrind/instructions.py
                   ${PROJECT_SOURCE_DIR}/scripts/instructions.py $<TARGET_FILE:onlab>)
  set_tests_properties(valgrind_instructions PROPERTIES ENVIRONMENT
                       "ONLAB_VALGRIND_SHIM=$<TARGET_FILE:onlab_hwy_timer_shim>")
  set_tests_properties(valgrind_render valgrind_eval valgrind_instructions PROPERTIES
                       LABELS valgrind)
  add_dependencies(onlab_tests_ui onlab_hwy_timer_shim)
elseif(NOT ONLAB_SANITIZE)
  message(STATUS "valgrind not found: the valgrind_* tests are left out")
endif()

# The sanitizer build (ONLAB_SANITIZE): scripts/test's sanitize stage runs ctest with the
# runtimes' options in its environment (every test, and every onlab it runs, inherits them).
