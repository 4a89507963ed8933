// The windowed platform: a GLFW window with an OpenGL 3.3 core context, GLEW loaded, and Dear
// ImGui's GLFW platform backend. Only platform/glfw_window.cpp includes GLFW.
#pragma once

#include <memory>
#include <string>

namespace onlab::platform {

// Key codes as ImGui 1.86 sees them through its GLFW backend (GLFW's own values).
enum Key : int {
    kKeyEscape = 256,
    kKeyF1 = 290,
    kKeyF12 = 301,
    kKey1 = 49,
    kKey2 = 50,
    kKey3 = 51,
    kKeyD = 68,
    kKeyH = 72,
    kKeyL = 76,
    kKeyR = 82,
    kKeyS = 83,
    kKeyU = 85,
    kKeyV = 86,
    kKeyLeft = 263,
    kKeyRight = 262,
    kKeyUp = 265,
    kKeyDown = 264,
};

class Window {
  public:
    // Throws EnvironmentError (one line) if there is no display or no OpenGL 3.3 core context.
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    bool should_close() const;
    void request_close();
    void poll_events();
    void swap_buffers();
    void set_vsync(bool on);
    void set_size(int width, int height);
    void framebuffer_size(int& width, int& height) const;
    std::string description() const; // "GLFW 3.3.8 X11: llvmpipe ..., OpenGL 4.5 ..."

    // Dear ImGui's platform side (input, display size); the GL side is ImGui_ImplOpenGL3.
    void imgui_init();
    void imgui_new_frame();
    void imgui_shutdown();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace onlab::platform
