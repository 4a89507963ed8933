add_executable(onlab_tests
  test_main.cpp
)
target_link_libraries(onlab_tests PRIVATE onlab_core doctest::doctest)
add_test(NAME onlab_tests COMMAND onlab_tests)
