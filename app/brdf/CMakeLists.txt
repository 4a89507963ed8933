# brdf: the shading models' double reference and float path, the model registry, directional
# albedo, the comparison grid, the extreme-region probes and the error unit.
add_library(onlab_brdf STATIC albedo.cpp angle_grid.cpp models.cpp extreme_regions.cpp
            plot_data.cpp roughness_units.cpp)
onlab_layer(onlab_brdf brdf)
target_link_libraries(onlab_brdf PUBLIC onlab_base glm::glm)
