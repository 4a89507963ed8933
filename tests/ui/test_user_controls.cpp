// The window's controls for user models (file:PATH), driven by the scripted mouse
// (scripted_panels.h): a slider per @param over the annotation's range, the user's models in the
// rows' combo, and no difference switch on a user row.
#include <doctest/doctest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <string>

#include "brdf/models.h"
#include "scripted_panels.h"
#include "support.h"
#include "user/user_shader.h"

using namespace onlab;
using test::kPanel;
using test::Panels;

namespace {

std::string gain_path()
{
    return (test::source_dir() / "tests/data/user/render/gain.glsl").string();
}

} // namespace

TEST_SUITE("window controls, scripted")
{
    TEST_CASE("a slider per @param spans its annotation's range and sets the scene's value")
    {
        // gain.glsl declares `uniform float gain; // @param(0, 2, 1)`.
        const std::vector<UserShader> shaders = {load_user_shader(gain_path())};
        Panels p;
        p.user_shaders = &shaders;
        p.frame();
        p.frame();
        CHECK(p.scene.user_params.empty()); // the default until the slider moves
        const auto [left, right] = p.ends(kPanel, Panels::id_of(kPanel, "gain"));
        p.click(right);
        CHECK(p.scene.user_params.at("gain") == doctest::Approx(2.0));
        p.click(left);
        CHECK(p.scene.user_params.at("gain") == doctest::Approx(0.0));
        p.drag(left, ImVec2((left.x + right.x) / 2, left.y));
        CHECK(p.scene.user_params.at("gain") == doctest::Approx(1.0).epsilon(0.02));
    }

    TEST_CASE("a user row is in the rows' model combo, and has no difference switch")
    {
        const Model user = parse_model("file:" + gain_path());
        Panels p;
        p.scene.rows[2] = user;
        p.controls = ui::controls_for(p.scene); // as the window starts: the user model offered
        REQUIRE(p.controls.user_models.size() == 1);
        p.frame();
        // Row 2's difference switch is disabled: a click changes nothing.
        p.click("difference", 2);
        CHECK(p.scene.difference_rows.empty());
        // Row 0's combo offers the user model after onlab's own: its last item (the list
        // scrolled to its end, as a user scrolls it).
        p.click(p.find(kPanel, Panels::id_of(kPanel, "##model", std::optional<int>(0))));
        p.frame();
        p.frame();
        ImGuiWindow* list = ImGui::FindWindowByName("##Combo_00");
        REQUIRE(list != nullptr);
        ImGui::SetScrollY(list, list->ScrollMax.y);
        p.frame();
        const int index = int(all_models().size());
        const ImGuiID item =
            ImHashStr(user.name().c_str(), 0, ImHashData(&index, sizeof index, list->ID));
        p.click(p.find("##Combo_00", item));
        CHECK(p.scene.rows[0] == user);
    }
}
