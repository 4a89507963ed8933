// GLFW backend: the only file that includes GLFW.
#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <string>

#include "base/errors.h"
#include "gl/glew_routing.h"
#include "platform/keep_loaded.h"
#include "platform/window.h"
#include "gl/gl.h"

static_assert(onlab::platform::kKeyEscape == GLFW_KEY_ESCAPE &&
                  onlab::platform::kKeyF1 == GLFW_KEY_F1 &&
                  onlab::platform::kKeyF12 == GLFW_KEY_F12 &&
                  onlab::platform::kKeyH == GLFW_KEY_H &&
                  onlab::platform::kKeyLeft == GLFW_KEY_LEFT &&
                  onlab::platform::kKeyDown == GLFW_KEY_DOWN,
              "platform::Key must hold GLFW's key codes");

namespace onlab::platform {

namespace {

// GLFW reports errors through a callback with no user pointer; the last one is kept for the
// exception that follows the failing call.
thread_local std::string g_last_glfw_error;

void on_glfw_error(int, const char* description) { g_last_glfw_error = description; }

} // namespace

struct Window::Impl {
    GLFWwindow* window = nullptr;
    bool imgui = false;
};

Window::Window(int width, int height, const std::string& title) : impl_(std::make_unique<Impl>())
{
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
        throw EnvironmentError("cannot open a window: " +
                               (g_last_glfw_error.empty() ? "glfwInit failed" : g_last_glfw_error));
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (impl_->window == nullptr) {
        const std::string why = g_last_glfw_error;
        glfwTerminate();
        throw EnvironmentError("cannot create an OpenGL 3.3 core window: " + why);
    }
    glfwMakeContextCurrent(impl_->window);
    keep_loaded_libraries(); // the driver glfwTerminate unloads, in sanitizer builds only
    try {
        // No loader: GLX's own glXGetProcAddressARB answers GLEW here (see glew_routing.cpp).
        gl::init_glew(nullptr);
        if (!GLEW_VERSION_3_3)
            throw EnvironmentError("the window's context is OpenGL " + gl::version_string() +
                                   "; onlab needs 3.3 core");
    } catch (...) {
        glfwDestroyWindow(impl_->window);
        glfwTerminate();
        throw;
    }
}

Window::~Window()
{
    if (impl_->imgui)
        imgui_shutdown();
    glfwDestroyWindow(impl_->window);
    glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(impl_->window); }
void Window::request_close() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }
void Window::poll_events() { glfwPollEvents(); }
void Window::swap_buffers() { glfwSwapBuffers(impl_->window); }
void Window::set_vsync(bool on) { glfwSwapInterval(on ? 1 : 0); }
void Window::set_size(int width, int height) { glfwSetWindowSize(impl_->window, width, height); }
void Window::framebuffer_size(int& width, int& height) const
{
    glfwGetFramebufferSize(impl_->window, &width, &height);
}

std::string Window::description() const
{
    return std::string("GLFW ") + glfwGetVersionString() + ": " + gl::renderer_string() +
           ", OpenGL " + gl::version_string();
}

void Window::imgui_init()
{
    ImGui_ImplGlfw_InitForOpenGL(impl_->window, true);
    impl_->imgui = true;
}

void Window::imgui_new_frame() { ImGui_ImplGlfw_NewFrame(); }

void Window::imgui_shutdown()
{
    if (impl_->imgui)
        ImGui_ImplGlfw_Shutdown();
    impl_->imgui = false;
}

} // namespace onlab::platform
