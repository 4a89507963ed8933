# cli: the command line on top: CLI11's tree (command_line.cpp), one file per subcommand family,
# option names added to the errors the layers below raise about values. The layers whose types
# the subcommands' checked options are made of are public: the unit tests (tests/cli) see them.
add_library(onlab_cli STATIC bench_stability_lut.cpp check.cpp command_line.cpp command_line_messages.cpp command_line_offline.cpp csv.cpp energy.cpp
            eval_compare.cpp limit_options.cpp plot.cpp render_frames.cpp render_window.cpp run_cli.cpp
            shared_options.cpp sweep.cpp user_child.cpp user_options.cpp
            version.cpp)
onlab_layer(onlab_cli cli)
target_compile_definitions(onlab_cli PRIVATE ONLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(onlab_cli
  PUBLIC onlab_ui onlab_studies onlab_truth onlab_scene onlab_user onlab_platform onlab_brdf
         onlab_base
  PRIVATE onlab_render onlab_gl onlab_lut CLI11::CLI11 nlohmann_json::nlohmann_json)
