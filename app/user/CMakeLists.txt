# user: a user's shader file (file:PATH), above the GL plumbing: reading it with its includes
# confined to its folder, its checks before a driver sees it, its @params and their uniforms, its
# #extension lines and user_brdf's declaration, handed to gl's programs as a UserBrdf.
add_library(onlab_user STATIC user_shader.cpp user_shader_checks.cpp)
onlab_layer(onlab_user user)
# user_shader.h's types are made of gl's UserBrdf and brdf's UserParams.
target_link_libraries(onlab_user PUBLIC onlab_gl onlab_brdf onlab_base)
