// The window's keyboard shortcuts (window_shortcuts() lists them) and mouse drags, as edits to the
// scene and the controls.
#pragma once

#include "scene/scene.h"
#include "ui/controls.h"

namespace onlab::platform {
class Window;
}

namespace onlab::ui {

// The keys pressed in this frame, from the window's own key state. None while ImGui takes the
// keyboard (a key typed into a text field is not a shortcut). Call inside an ImGui frame.
Requests handle_keys(const platform::Window& window, GridScene& scene, Controls& controls);

// Left-drag orbits the camera, right-drag moves the light; not while the mouse is over a panel.
// Call inside an ImGui frame.
void handle_mouse(GridScene& scene);

} // namespace onlab::ui
