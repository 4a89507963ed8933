# lut: the sin*tan lookup tables, their C++ sampler, and the +lut models' float path through them.
add_library(onlab_lut STATIC full_lut.cpp lut_models.cpp sin_tan_lut.cpp)
onlab_layer(onlab_lut lut)
target_link_libraries(onlab_lut PUBLIC onlab_brdf)
