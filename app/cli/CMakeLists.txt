# cli: the command line on top: CLI11's tree, one file per subcommand family, option names added
# to the errors the layers below raise about values.
add_library(onlab_cli STATIC commands.cpp csv.cpp energy.cpp)
onlab_layer(onlab_cli cli)
target_compile_definitions(onlab_cli PRIVATE ONLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(onlab_cli PUBLIC onlab_base
  PRIVATE onlab_ui onlab_studies onlab_truth onlab_render onlab_platform onlab_scene onlab_gl
          onlab_lut onlab_brdf CLI11::CLI11 nlohmann_json::nlohmann_json)
