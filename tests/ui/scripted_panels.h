// A scripted mouse for the window's panels: Dear ImGui's own input (mouse position and button,
// frame after frame) into the real control_panel and brdf_plot, in a context of the test's own
// with no window and no GL (ImGui lays out and records draw lists without either). Each control
// is found the way a user finds it, by pointing: the pointer sweeps the window and ImGui names
// the item under it (its hovered id); the click goes there.
#pragma once

#include <doctest/doctest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <map>
#include <optional>
#include <string>
#include <utility>

#include "scene/scene.h"
#include "ui/brdf_plot.h"
#include "ui/controls.h"
#include "ui/input.h"

namespace onlab::test {

const char* const kPanel = "onlab (U hides, H helps)###controls";
const char* const kPlot = "BRDF plot###plot";

// An ImGui context of its own, a 1280x900 display, and the two panels drawn every frame over a
// scene and its controls, as the run loop draws them.
class Panels {
  public:
    Panels()
    {
        context_ = ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(1280, 900);
        io.DeltaTime = 1.0f / 60;
        io.IniFilename = nullptr; // no imgui.ini: every run starts from the same layout
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // the atlas must exist; nothing draws it
        controls = ui::controls_for(scene);
        frame();
        // Tall enough for every control to show without scrolling (the window's 420 px would
        // hide the last sections below its edge, out of the pointer's reach).
        ImGui::SetWindowSize(kPanel, ImVec2(0, 880));
        frame();
        frame(); // the windows' sizes settle on the second frame
    }
    ~Panels() { ImGui::DestroyContext(context_); }
    Panels(const Panels&) = delete;
    Panels& operator=(const Panels&) = delete;

    // One frame; what the panel asked for in it.
    ui::Requests frame()
    {
        ImGui::NewFrame();
        if (mouse) // as the run loop does: drags outside the panels turn the camera or the light
            ui::handle_mouse(scene);
        ui::Requests r = ui::control_panel(
            scene, controls, {16.7, description, shader_error, preset_error, user_shaders});
        if (plot) // drawn only where a test needs it: its curves cost each frame ~180 evaluations
            ui::brdf_plot(scene, controls);
        if (controls.help)
            ui::help_window(controls.help);
        ImGui::Render();
        return r;
    }

    // The id of `label` in window `window`, inside PushID(push) if given (a row's controls).
    static ImGuiID id_of(const char* window, const char* label, std::optional<int> push = {})
    {
        ImGuiWindow* w = ImGui::FindWindowByName(window);
        REQUIRE(w != nullptr);
        const ImGuiID seed = push ? ImHashData(&*push, sizeof(int), w->ID) : w->ID;
        return ImHashStr(label, 0, seed);
    }
    // ... inside PushID(group), as a range's two halves are (DragFloatRange2's "##min").
    static ImGuiID id_of(const char* window, const char* label, const char* group)
    {
        ImGuiWindow* w = ImGui::FindWindowByName(window);
        REQUIRE(w != nullptr);
        return ImHashStr(label, 0, ImHashStr(group, 0, w->ID));
    }

    // Whether ImGui sees item `id` under the pointer at `at` (one frame there).
    bool under(ImVec2 at, ImGuiID id)
    {
        ImGui::GetIO().MousePos = at;
        frame();
        return GImGui->HoveredId == id;
    }

    // Where the pointer must be for ImGui to see item `id` under it: the first such point of a
    // sweep over the window, 6 px by 4 apart (the smallest button is 15 by 13). The search fails
    // the test if nothing answers.
    ImVec2 find(const char* window, ImGuiID id)
    {
        // Where it was last found, if it is still there: every test starts from the same layout.
        static std::map<ImGuiID, ImVec2> found;
        if (found.count(id) && under(found[id], id))
            return found[id];
        ImGuiWindow* w = ImGui::FindWindowByName(window);
        REQUIRE(w != nullptr);
        const ImRect r = w->Rect();
        for (float y = r.Min.y + 2; y < r.Max.y; y += 4)
            for (float x = r.Min.x + 2; x < r.Max.x; x += 6)
                if (under(ImVec2(x, y), id))
                    return found[id] = ImVec2(x, y);
        FAIL("no point of '" << std::string(window) << "' has the item under it");
        return {};
    }

    // The points of item `id` that ImGui answers to, as a rectangle (to a pixel).
    ImRect rect_of(const char* window, ImGuiID id)
    {
        const ImVec2 p = find(window, id);
        ImRect r(p, p);
        while (under(ImVec2(r.Min.x - 1, p.y), id))
            r.Min.x -= 1;
        while (under(ImVec2(r.Max.x + 1, p.y), id))
            r.Max.x += 1;
        const float mid = (r.Min.x + r.Max.x) / 2;
        while (under(ImVec2(mid, r.Min.y - 1), id))
            r.Min.y -= 1;
        while (under(ImVec2(mid, r.Max.y + 1), id))
            r.Max.y += 1;
        return r;
    }
    // A slider's track ends, on its middle line, a pixel inside.
    std::pair<ImVec2, ImVec2> ends(const char* window, ImGuiID id)
    {
        const ImRect r = rect_of(window, id);
        const float y = (r.Min.y + r.Max.y) / 2;
        return {ImVec2(r.Min.x + 1, y), ImVec2(r.Max.x - 1, y)};
    }

    // Press and release the left button at `at`, a frame each; what the frames asked for.
    ui::Requests click(ImVec2 at)
    {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = at;
        ui::Requests r = frame();
        io.MouseDown[0] = true;
        r |= frame();
        io.MouseDown[0] = false;
        r |= frame();
        return r;
    }
    ui::Requests click(const char* label, std::optional<int> push = {})
    {
        return click(find(kPanel, id_of(kPanel, label, push)));
    }

    // Press at `from`, move to `to` in steps with the button held, release.
    void drag(ImVec2 from, ImVec2 to)
    {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = from;
        frame();
        io.MouseDown[0] = true;
        frame();
        for (int k = 1; k <= 8; ++k) {
            io.MousePos =
                ImVec2(from.x + (to.x - from.x) * k / 8, from.y + (to.y - from.y) * k / 8);
            frame();
        }
        io.MouseDown[0] = false;
        frame();
    }

    // Opens combo `combo` with a click and clicks its item `item` in the list that opens (an
    // item's id is its text's, inside PushID of its index where `indexed`, as Combo's list does).
    void choose(ImGuiID combo, const std::string& item, std::optional<size_t> indexed = {})
    {
        click(find(kPanel, combo));
        frame(); // the list sizes itself to its items over its first frames
        frame();
        const char* const list = "##Combo_00"; // ImGui's name for the first open combo's list
        ImGuiWindow* w = ImGui::FindWindowByName(list);
        REQUIRE(w != nullptr);
        ImGuiID seed = w->ID;
        if (indexed) {
            const int index = int(*indexed); // PushID(int)
            seed = ImHashData(&index, sizeof index, seed);
        }
        click(find(list, ImHashStr(item.c_str(), 0, seed)));
    }

    GridScene scene;
    ui::Controls controls;
    bool plot = false, mouse = false;
    std::string description = "a scripted test", shader_error, preset_error;
    // The user models' shaders whose @params get sliders (the renderer's, in the window).
    const std::vector<UserShader>* user_shaders = nullptr;

  private:
    ImGuiContext* context_ = nullptr;
};

} // namespace onlab::test
