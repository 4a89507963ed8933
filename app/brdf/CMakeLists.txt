# brdf: the shading models' double reference and float path, the model registry, directional
# albedo, the comparison grid, the extreme-region probes and the error unit.
add_library(onlab_brdf STATIC albedo.cpp angle_grid.cpp models.cpp extreme_regions.cpp
            plot_data.cpp roughness_units.cpp)
onlab_layer(onlab_brdf brdf)
target_link_libraries(onlab_brdf PUBLIC onlab_base glm::glm)
# The models' double reference runs tens of millions of times in `onlab check`'s fit and in the
# C++ studies: at the coverage build's -O0 (GLM and <algorithm> uninlined) each of the docs' six
# `onlab check` runs took 45 s. Optimised in that build too (as studies' supersample.cpp and
# check_fit.cpp); its lines and branches are still counted.
if(ONLAB_COVERAGE)
  set_source_files_properties(models.cpp PROPERTIES COMPILE_OPTIONS -O2)
endif()
