# truth: the V-cavity Monte Carlo, a leaf over brdf's direction helpers.
add_library(onlab_truth STATIC cavity_tracer.cpp sampling.cpp vcavity.cpp)
onlab_layer(onlab_truth truth)
find_package(Threads REQUIRED)
target_link_libraries(onlab_truth PUBLIC onlab_brdf PRIVATE Threads::Threads)
