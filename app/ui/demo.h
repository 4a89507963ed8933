// `onlab window`: the live teaching demo. The same renderer and shaders as `onlab render`, in a
// GLFW window with Dear ImGui controls.
#pragma once

#include <string>

#include "scene/scene.h"
#include "user/user_shader.h"

namespace onlab {

struct WindowArgs {
    GridScene scene;
    int width = 1280, height = 720;
    std::string glsl_dir;
    std::string report;     // at exit: what the last frame created, as JSON
    int frames = 0;         // 0: run until closed
    std::string screenshot; // with frames: the window's framebuffer after the last frame
    bool no_ui = false;     // draw the grid only (what `render` draws)
    int resize_width = 0, resize_height = 0; // with frames: resize half way (for the tests)
    int exit_after_reload = -1; // >= 0: exit this many frames after the first shader reload
    bool move_light = false;    // turn the light a little every frame; print the frame times
    double idle_seconds = 0;    // > 0: once settled, measure this long at rest, print the CPU, exit
    bool resources = false;     // print the live GL objects and the RSS at the first and last frame
    UserLimits user_limits;     // the user models' bounds (their compile, each frame's draw)
};

// The keyboard shortcuts, for --help and the on-screen help.
const char* window_shortcuts();

int run_window(const WindowArgs& args);

} // namespace onlab
