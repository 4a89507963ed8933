# base: errors, atomic files, text and number parsing, control-character escaping, statistics.
# The bottom layer: the standard library only.
add_library(onlab_base STATIC files.cpp parse.cpp)
onlab_layer(onlab_base base)
