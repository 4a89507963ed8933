// The windowed platform: a GLFW window with an OpenGL 3.3 core context, GLEW loaded, Dear ImGui's
// GLFW platform backend, and the keyboard as onlab's own keys. Only platform/glfw_window.cpp
// includes GLFW.
#pragma once

#include <memory>
#include <string>

namespace onlab::platform {

// The keys the window's shortcuts use, numbered by onlab (not by any window system): each backend
// translates its own codes, so that the ui never sees one (bgfx's entry::Key does the same).
enum class Key : unsigned char {
    escape,
    f1,
    f12,
    digit_1,
    digit_2,
    digit_3,
    d,
    h,
    l,
    r,
    s,
    u,
    v,
    left,
    right,
    up,
    down,
    count // not a key: how many there are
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
    // Handles the system's events; key presses are counted from here to the next call. Returns
    // whether any event (a key, the mouse, a resize, an expose) arrived.
    bool poll_events();
    // The same, but sleeps until an event arrives or `timeout_s` passes (a window at rest costs
    // no CPU; the timeout lets the caller look at its shader files).
    bool wait_events(double timeout_s);
    void swap_buffers();
    void set_vsync(bool on);
    void set_size(int width, int height);
    void framebuffer_size(int& width, int& height) const;
    std::string description() const; // "GLFW 3.3.8 X11: llvmpipe ..., OpenGL 4.5 ..."

    // Whether the key went down, or the system repeated it while held, during the last
    // poll_events: a shortcut fires once per press however short the press was.
    bool key_pressed(Key key) const;
    // Whether the key is held now (the arrows move the light while held).
    bool key_down(Key key) const;

    // Dear ImGui's platform side (input, display size); the GL side is ImGui_ImplOpenGL3.
    void imgui_init();
    void imgui_new_frame();
    void imgui_shutdown();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace onlab::platform
