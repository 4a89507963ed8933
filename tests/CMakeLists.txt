add_executable(onlab_tests
  test_main.cpp
  support.cpp
  test_reference.cpp
  test_shader_source.cpp
  test_headless.cpp
  test_glsl_vs_reference.cpp
  test_render.cpp
  test_cli.cpp
  test_stability.cpp
  test_bench.cpp
  test_window.cpp
  test_scene.cpp
  test_bad_input.cpp
  test_energy.cpp
  test_truth.cpp
)
target_link_libraries(onlab_tests PRIVATE onlab_core doctest::doctest)
target_compile_definitions(onlab_tests PRIVATE
  ONLAB_EXE="$<TARGET_FILE:onlab>"
  ONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ONLAB_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  ONLAB_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  ONLAB_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(onlab_tests onlab)

# One CTest test per doctest test suite, so that ctest -j runs them side by side and reports each.
foreach(suite reference shader_source headless glsl_vs_reference render cli stability bench scene bad_input energy truth)
  add_test(NAME ${suite} COMMAND onlab_tests --test-suite=${suite})
endforeach()
# The GL suites again on the EGL surfaceless platform: the same shaders, the same goldens.
foreach(suite headless glsl_vs_reference render cli stability scene)
  add_test(NAME ${suite}_egl COMMAND onlab_tests --test-suite=${suite})
  set_tests_properties(${suite}_egl PROPERTIES ENVIRONMENT ONLAB_PLATFORM=egl)
endforeach()
# A real window on a virtual X server (Debian's xvfb; scripts/setup installs it).
add_test(NAME window COMMAND xvfb-run -a -s "-screen 0 1600x1200x24"
         $<TARGET_FILE:onlab_tests> --test-suite=window)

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
  set_tests_properties(valgrind_render valgrind_eval PROPERTIES LABELS valgrind)
  add_dependencies(onlab_tests onlab_hwy_timer_shim)
elseif(NOT ONLAB_SANITIZE)
  message(STATUS "valgrind not found: the valgrind_* tests are left out")
endif()

# The sanitizer build (ONLAB_SANITIZE): every test, and every onlab it runs (tests/support.cpp's
# subprocesses inherit the environment), stops at the first error; leaks are checked at exit,
# with only Mesa's own suppressed (sanitizers/lsan.supp says which, and why).
if(ONLAB_SANITIZE)
  get_property(onlab_tests_all DIRECTORY PROPERTY TESTS)
  set_property(TEST ${onlab_tests_all} APPEND PROPERTY ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
