// Keyboard shortcuts from the window's onlab keys, and mouse drags from ImGui's mouse state.
#include "ui/input.h"

#include <imgui.h>

#include <algorithm>

#include "platform/window.h"
#include "ui/demo.h"

namespace onlab {

const char* window_shortcuts()
{
    return "  H, F1      show or hide the help\n"
           "  U          show or hide the controls (the grid alone, as `render` draws it)\n"
           "  1, 2, 3    presets: default comparison, the rough full moon, grazing light\n"
           "  L          the LUT switch: simplified and full rows take their factors from tables\n"
           "  D          difference view of every row against the reference, on or off\n"
           "  V          vsync on or off\n"
           "  S, F12     screenshot: a PNG like `onlab render` writes (onlab-window-N.png)\n"
           "  arrows     move the light (left/right: phi, up/down: theta)\n"
           "  R          reset the camera\n"
           "  Esc        quit\n"
           "  mouse      left-drag: orbit the camera; right-drag: move the light\n";
}

namespace ui {

namespace {

// D: every row against the reference, or none.
void toggle_difference_rows(GridScene& scene)
{
    if (scene.difference_rows.empty())
        for (int r = 0; r < int(scene.rows.size()); ++r)
            scene.difference_rows.push_back(r);
    else
        scene.difference_rows.clear();
}

// The arrows, held: a degree of phi or half a degree of theta a frame.
void move_light(const platform::Window& window, GridScene& scene)
{
    using platform::Key;
    if (window.key_down(Key::left))
        scene.light_phi_deg += 1;
    if (window.key_down(Key::right))
        scene.light_phi_deg -= 1;
    if (window.key_down(Key::up))
        scene.light_theta_deg = std::max(0.0, scene.light_theta_deg - 0.5);
    if (window.key_down(Key::down))
        scene.light_theta_deg = std::min(180.0, scene.light_theta_deg + 0.5);
}

} // namespace

Requests handle_keys(const platform::Window& window, GridScene& scene, Controls& controls)
{
    Requests r;
    if (ImGui::GetIO().WantCaptureKeyboard)
        return r;
    using platform::Key;
    const auto pressed = [&](Key k) { return window.key_pressed(k); };
    if (pressed(Key::h) || pressed(Key::f1))
        controls.help = !controls.help;
    if (pressed(Key::u))
        controls.hidden = !controls.hidden;
    if (pressed(Key::digit_1))
        r |= load_preset(scene, "default");
    if (pressed(Key::digit_2))
        r |= load_preset(scene, "moon");
    if (pressed(Key::digit_3))
        r |= load_preset(scene, "grazing");
    if (pressed(Key::l)) {
        controls.lut = !controls.lut;
        apply_lut_switch(scene, controls.lut);
    }
    if (pressed(Key::v)) {
        controls.vsync = !controls.vsync;
        r.vsync_changed = true;
    }
    r.screenshot = pressed(Key::s) || pressed(Key::f12);
    if (pressed(Key::r))
        scene.camera_yaw_deg = scene.camera_pitch_deg = 0;
    if (pressed(Key::d))
        toggle_difference_rows(scene);
    move_light(window, scene);
    r.quit = pressed(Key::escape);
    return r;
}

void handle_mouse(GridScene& scene)
{
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureMouse)
        return;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        scene.camera_yaw_deg += io.MouseDelta.x * 0.4;
        scene.camera_pitch_deg =
            std::clamp(scene.camera_pitch_deg + io.MouseDelta.y * 0.4, -89.0, 89.0);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
        scene.light_phi_deg -= io.MouseDelta.x * 0.4;
        scene.light_theta_deg =
            std::clamp(scene.light_theta_deg + io.MouseDelta.y * 0.3, 0.0, 180.0);
    }
}

} // namespace ui

} // namespace onlab
