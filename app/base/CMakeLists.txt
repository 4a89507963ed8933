# base: errors, atomic files, text and number parsing, number formatting, pi, control-character
# escaping, statistics, the watchdog, the isolated child process, the process's own memory and
# CPU time. The bottom layer: the standard library and POSIX.
find_package(Threads REQUIRED)
add_library(onlab_base STATIC coverage.cpp fd.cpp files.cpp format.cpp isolate.cpp parse.cpp
                              process_usage.cpp watchdog.cpp)
# PUBLIC: watchdog.h's std::thread needs the thread library wherever it is constructed.
target_link_libraries(onlab_base PUBLIC Threads::Threads)
onlab_layer(onlab_base base)
