// The window's controls: the state the panels edit beside the scene, what the user asked for in
// a frame, and the panels (controls, help) that ask.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace onlab {
struct UserShader; // user/user_shader.h
}

namespace onlab::ui {

// What the controls hold that the scene does not (the roughness range before it is spread over
// the columns, in the scene's roughness_unit, the LUT switch before it is applied to the rows, the
// panels shown).
struct Controls {
    float sigma_lo = 0, sigma_hi = 1;
    int columns = 6;
    bool lut = true;
    bool vsync = true;
    bool help = false;
    bool hidden = false; // U: the grid alone
    float plot_sigma = 0.5f;
    // A small window starts with its panels collapsed to narrow title bars (window_starts_collapsed
    // in scene/label_layout.h), so that they leave the grid its room; what ImGui last drew.
    bool start_collapsed = false;
    bool panel_collapsed = false, plot_collapsed = false;
    // The user models (file:PATH) given on the command line: the rows' model combo offers them
    // after onlab's own.
    std::vector<Model> user_models;
};

// The controls that start from the scene given on the command line.
Controls controls_for(const GridScene& scene);

// What the user asked for this frame beyond edits to the scene and the controls, from the panel or
// a shortcut; the run loop carries it out.
struct Requests {
    bool vsync_changed = false; // Controls::vsync is the new setting
    bool screenshot = false;    // onlab-window-N.png
    bool quit = false;
    std::string preset_error; // a preset that did not load this frame, and why; empty if none

    Requests& operator|=(const Requests& other);
};

// What the panel reports that it does not control (references: it is built every frame).
struct PanelStatus {
    double frame_ms;
    const std::string& description;  // the window's GL and GLFW
    const std::string& shader_error; // the last reload's, or a program that did not compile
    const std::string& preset_error; // the last preset that did not load
    // The user models' loaded shaders (the renderer's): a slider for each @param, its range the
    // annotation's, into GridScene::user_params.
    const std::vector<UserShader>* user_shaders = nullptr;
};

// The presets are the scene files scenes/default.json, moon.json (the chapter's opening example:
// light behind the viewer, Lambert beside a rough sphere) and grazing.json (light at 80 deg).
// A preset that does not load leaves the scene as it was; the error says why.
Requests load_preset(GridScene& scene, const char* name);

// The LUT switch applied to every row that has a LUT mode.
void apply_lut_switch(GridScene& scene, bool lut);

// The next panel's width: the column's (scene/label_layout.h), or a narrow title bar while
// `collapsed`; collapsed from the start if `start_collapsed`. Call before ImGui::Begin.
void begin_panel_width(bool start_collapsed, bool collapsed);

// The control panel: models, rows, roughness and albedo, light and camera, LUT, difference view,
// and the user models' parameters (one slider per @param, where a user model is drawn).
Requests control_panel(GridScene& scene, Controls& controls, const PanelStatus& status);

// The parameters section of the control panel: a slider per @param of the user models' shaders
// (each name once), its range the annotation's, its value GridScene::user_params' (the default
// until moved).
void user_params_section(GridScene& scene, const std::vector<UserShader>& shaders);

// The shortcuts, in a window of their own; `open` goes false when its close button is pressed.
void help_window(bool& open);

} // namespace onlab::ui
