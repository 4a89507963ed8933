# brdf: the shading models' double reference and float path, the model registry, directional
# albedo, the comparison grid, the extreme-region probes and the error unit.
add_library(onlab_brdf STATIC albedo.cpp angle_grid.cpp models.cpp extreme_regions.cpp
            plot_data.cpp roughness_units.cpp)
onlab_layer(onlab_brdf brdf)
target_link_libraries(onlab_brdf PUBLIC onlab_base glm::glm)
# The models' double reference and the albedo quadrature run millions of times in `onlab check`
# and the C++ studies; GCC's -O0 (GLM and <algorithm> uninlined) made them the bulk of the
# coverage stage (docs/testing.md, "Where the time goes"). Optimised in that build too, and with
# plain counter updates rather than the build's atomic ones: no two threads run them at once
# (truth/'s threads run none of their functions). Their lines and branches are still counted.
if(ONLAB_COVERAGE)
  set_source_files_properties(models.cpp albedo.cpp PROPERTIES COMPILE_OPTIONS
                              "-O2;-fprofile-update=single")
endif()
# Under ASan, use-after-return checking gives every call with an addressable local (each GLM
# vector passed by reference) a frame on the runtime's fake stack. These two files' functions take
# values and return values, so no address of a local outlives its call; the check is off in them
# alone, where it cost `onlab check` the most (docs/testing.md, "Where the time goes").
if(ONLAB_SANITIZE)
  set_source_files_properties(models.cpp albedo.cpp PROPERTIES COMPILE_OPTIONS
                              --param=asan-use-after-return=0)
endif()
