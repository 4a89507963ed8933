// GLFW backend: the only file that includes GLFW, and the only one that knows GLFW's key codes.
#include <GL/glew.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <bitset>
#include <iterator>
#include <optional>
#include <string>
#include <utility>

#include "base/errors.h"
#include "gl/gl.h"
#include "gl/glew_routing.h"
#include "platform/keep_loaded.h"
#include "platform/window.h"

namespace onlab::platform {

namespace {

// GLFW reports errors through a callback with no user pointer; the last one is kept for the
// exception that follows the failing call.
thread_local std::string g_last_glfw_error;

void on_glfw_error(int, const char* description) { g_last_glfw_error = description; }

constexpr size_t kKeys = size_t(Key::count);

// GLFW's codes for onlab's keys: the one place they meet.
constexpr std::pair<int, Key> kGlfwKeys[] = {
    {GLFW_KEY_ESCAPE, Key::escape}, {GLFW_KEY_F1, Key::f1},     {GLFW_KEY_F12, Key::f12},
    {GLFW_KEY_1, Key::digit_1},     {GLFW_KEY_2, Key::digit_2}, {GLFW_KEY_3, Key::digit_3},
    {GLFW_KEY_D, Key::d},           {GLFW_KEY_H, Key::h},       {GLFW_KEY_L, Key::l},
    {GLFW_KEY_R, Key::r},           {GLFW_KEY_S, Key::s},       {GLFW_KEY_U, Key::u},
    {GLFW_KEY_V, Key::v},           {GLFW_KEY_LEFT, Key::left}, {GLFW_KEY_RIGHT, Key::right},
    {GLFW_KEY_UP, Key::up},         {GLFW_KEY_DOWN, Key::down},
};

// Every onlab key once, and no GLFW code twice: a key added to the enum without a row here, or a
// row pasted twice, does not compile.
constexpr bool one_row_per_key()
{
    if (std::size(kGlfwKeys) != kKeys)
        return false;
    for (size_t i = 0; i < kKeys; ++i)
        for (size_t j = i + 1; j < kKeys; ++j)
            if (kGlfwKeys[i].first == kGlfwKeys[j].first ||
                kGlfwKeys[i].second == kGlfwKeys[j].second)
                return false;
    return true;
}
static_assert(one_row_per_key(), "kGlfwKeys must map each platform::Key from one GLFW key");

// None for a key onlab has no use for.
std::optional<Key> key_from_glfw(int glfw_key)
{
    for (const auto& [code, key] : kGlfwKeys)
        if (code == glfw_key)
            return key;
    return std::nullopt;
}

} // namespace

struct Window::Impl {
    GLFWwindow* window = nullptr;
    bool imgui = false;
    std::bitset<kKeys> pressed; // since the last poll_events began
    std::bitset<kKeys> down;
    unsigned long events = 0; // every callback counts one: whether anything happened

    // Installed before ImGui's backend, which chains to them: each only counts the event.
    static void count(GLFWwindow* window)
    {
        ++static_cast<Impl*>(glfwGetWindowUserPointer(window))->events;
    }
    static void install_counters(GLFWwindow* w)
    {
        glfwSetCursorPosCallback(w, [](GLFWwindow* w, double, double) { count(w); });
        glfwSetMouseButtonCallback(w, [](GLFWwindow* w, int, int, int) { count(w); });
        glfwSetScrollCallback(w, [](GLFWwindow* w, double, double) { count(w); });
        glfwSetCharCallback(w, [](GLFWwindow* w, unsigned) { count(w); });
        glfwSetCursorEnterCallback(w, [](GLFWwindow* w, int) { count(w); });
        glfwSetWindowFocusCallback(w, [](GLFWwindow* w, int) { count(w); });
        glfwSetFramebufferSizeCallback(w, [](GLFWwindow* w, int, int) { count(w); });
        glfwSetWindowRefreshCallback(w, [](GLFWwindow* w) { count(w); });
        glfwSetWindowCloseCallback(w, [](GLFWwindow* w) { count(w); });
    }

    // Installed before ImGui's backend, which saves it and calls it from its own key callback
    // (and puts it back at shutdown): the window sees every key whether or not ImGui runs, and
    // ImGui still sees them all for its text fields.
    static void on_key(GLFWwindow* window, int glfw_key, int, int action, int)
    {
        Impl& impl = *static_cast<Impl*>(glfwGetWindowUserPointer(window));
        ++impl.events; // any key: ImGui's text fields take them all
        const std::optional<Key> key = key_from_glfw(glfw_key);
        if (!key)
            return;
        const size_t k = size_t(*key);
        if (action == GLFW_RELEASE) {
            impl.down.reset(k);
        } else { // GLFW_PRESS, or GLFW_REPEAT while held (the system's key repeat)
            impl.pressed.set(k);
            impl.down.set(k);
        }
    }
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
    // The driver glfwTerminate unloads, in sanitizer builds only. Also where the context failed
    // after GLX loaded the driver for it (a GL below 3.3): unloaded, what the driver keeps for
    // the process reads as leaked.
    keep_loaded_libraries();
    if (impl_->window == nullptr) {
        const std::string why = g_last_glfw_error;
        glfwTerminate();
        throw EnvironmentError("cannot create an OpenGL 3.3 core window: " + why);
    }
    glfwSetWindowUserPointer(impl_->window, impl_.get());
    glfwSetKeyCallback(impl_->window, Impl::on_key);
    Impl::install_counters(impl_->window);
    glfwMakeContextCurrent(impl_->window);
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
bool Window::poll_events()
{
    impl_->pressed.reset();
    const unsigned long before = impl_->events;
    glfwPollEvents();
    return impl_->events != before;
}
bool Window::wait_events(double timeout_s)
{
    impl_->pressed.reset();
    const unsigned long before = impl_->events;
    glfwWaitEventsTimeout(timeout_s);
    return impl_->events != before;
}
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

bool Window::key_pressed(Key key) const { return impl_->pressed.test(size_t(key)); }
bool Window::key_down(Key key) const { return impl_->down.test(size_t(key)); }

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
