// The window's panels driven by a scripted mouse (scripted_panels.h): what each click must do
// comes from the scene files and the controls' documented ranges, not from the panel's code.
#include <doctest/doctest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <string>

#include "brdf/models.h"
#include "scene/difference_stats.h"
#include "scene/label_layout.h"
#include "scene/scene_file.h"
#include "scripted_panels.h"
#include "ui/difference_overlay.h"

using namespace onlab;
using test::kPanel;
using test::kPlot;
using test::Panels;

namespace {

bool same_rows(const std::vector<Model>& a, const std::vector<Model>& b)
{
    if (a.size() != b.size())
        return false;
    for (size_t k = 0; k < a.size(); ++k)
        if (!(a[k] == b[k]))
            return false;
    return true;
}

} // namespace

TEST_SUITE("window controls, scripted")
{
    TEST_CASE("the row buttons: add row appends on-full up to ten rows, x removes its own row")
    {
        Panels p;
        const std::vector<Model> start = p.scene.rows; // lambert, on-full, on-simple, +lut
        REQUIRE(start.size() == 4);
        p.click("add row");
        REQUIRE(p.scene.rows.size() == 5);
        CHECK(p.scene.rows.back() == parse_model("on-full"));
        for (int k = 0; k < 8; ++k)
            p.click("add row");
        CHECK(p.scene.rows.size() == 10); // the panel's cap: the ninth and later clicks add none

        Panels q;
        q.scene.difference_rows = {2};
        q.click("x", 0); // row 0, lambert
        const std::vector<Model> rest(start.begin() + 1, start.end());
        CHECK(same_rows(q.scene.rows, rest));
        CHECK(q.scene.difference_rows.empty()); // its indices would point at other rows now
        while (q.scene.rows.size() > 1)
            q.click("x", 0);
        q.click("x", 0); // the last row stays: a grid needs one
        CHECK(q.scene.rows.size() == 1);
        CHECK(q.scene.rows[0] == start.back());
    }

    TEST_CASE("the preset buttons load scenes/*.json, keep the labels switch, and help toggles")
    {
        for (const char* preset : {"moon", "grazing", "default"}) {
            CAPTURE(preset);
            Panels p;
            p.scene.rows = {parse_model("eon")};
            p.scene.labels = true;
            const ui::Requests r = p.click(preset);
            CHECK(r.preset_error.empty());
            const GridScene file =
                load_scene(default_scenes_dir() / (std::string(preset) + ".json"));
            CHECK(same_rows(p.scene.rows, file.rows));
            CHECK(p.scene.light_theta_deg == file.light_theta_deg);
            CHECK(p.scene.light_phi_deg == file.light_phi_deg);
            CHECK(p.scene.labels); // the window's own setting, not the file's
        }
        Panels p;
        CHECK_FALSE(p.controls.help);
        CHECK(ImGui::FindWindowByName("help (H)") == nullptr);
        p.click("help");
        CHECK(p.controls.help);
        p.frame();
        CHECK(ImGui::FindWindowByName("help (H)") != nullptr); // the help window drew
        p.click("help");
        CHECK_FALSE(p.controls.help);
    }

    TEST_CASE("a preset that does not load leaves the scene as it was and says why")
    {
        GridScene scene;
        scene.light_theta_deg = 12;
        const ui::Requests r = ui::load_preset(scene, "no-such-preset");
        CHECK(r.preset_error.find("no-such-preset.json") != std::string::npos);
        CHECK(scene.light_theta_deg == 12);
        ui::Requests sum;
        sum |= r;
        sum |= ui::Requests{};
        CHECK(sum.preset_error == r.preset_error); // a later frame without an error keeps it
    }

    TEST_CASE("the difference switch adds its row to the difference rows, and removes it")
    {
        Panels p;
        p.click("difference", 2);
        CHECK(p.scene.difference_rows == std::vector<int>{2});
        p.click("difference", 0);
        CHECK(p.scene.shows_difference(0));
        p.click("difference", 2);
        CHECK(p.scene.difference_rows == std::vector<int>{0});
    }

    TEST_CASE("the columns slider: its left end gives one column at sigma_lo, its right end 12")
    {
        Panels p;
        p.scene.cell_models[{0, 0}] = {parse_model("lambert"), "a budget's choice"};
        const auto [left, right] = p.ends(kPanel, Panels::id_of(kPanel, "columns"));
        p.click(right);
        REQUIRE(p.scene.sigmas.size() == 12);
        // Evenly spaced from the range's ends (0 and 1 for the default scene's 0 to 1).
        for (size_t k = 0; k < 12; ++k)
            CHECK(p.scene.sigmas[k] == doctest::Approx(k / 11.0));
        CHECK(p.scene.cell_models.empty()); // an edit ends the budget's per-cell choice
        p.click(left);
        CHECK(p.scene.sigmas == std::vector<double>{0.0});
    }

    TEST_CASE("the light disc: its centre puts the light on the view axis, its right edge at 90")
    {
        Panels p;
        const ImRect disc = p.rect_of(kPanel, Panels::id_of(kPanel, "light disc"));
        const ImVec2 centre = disc.GetCenter();
        const float r = disc.GetWidth() / 2;
        CHECK(disc.GetHeight() == doctest::Approx(disc.GetWidth()).epsilon(0.03)); // a square
        p.click(centre);
        CHECK(p.scene.light_theta_deg < 2); // within a pixel of the centre: 1/48 rad
        // Dragged past the disc's right edge: 90 deg from the axis, towards screen right (phi 0).
        p.drag(centre, ImVec2(disc.Max.x + 20, centre.y));
        CHECK(p.scene.light_theta_deg == doctest::Approx(90));
        CHECK(std::abs(p.scene.light_phi_deg) < 2);
        // Half the radius up from the centre: sin(theta) = 1/2, phi = 90 (screen up); within
        // 4 deg, since the centre found to a pixel moves phi 2.4 deg at 24 px from it.
        p.drag(centre, ImVec2(centre.x, centre.y - r / 2));
        CHECK(std::abs(p.scene.light_theta_deg - 30) < 4);
        CHECK(std::abs(p.scene.light_phi_deg - 90) < 4);
    }

    TEST_CASE("theta's slider ends are 0 and 180 deg, and reset camera zeroes the orbit")
    {
        Panels p;
        const auto [left, right] = p.ends(kPanel, Panels::id_of(kPanel, "theta"));
        p.click(right);
        CHECK(p.scene.light_theta_deg == doctest::Approx(180));
        p.click(left);
        CHECK(p.scene.light_theta_deg == doctest::Approx(0));
        const auto [phi_left, phi_right] = p.ends(kPanel, Panels::id_of(kPanel, "phi"));
        p.click(phi_left);
        CHECK(p.scene.light_phi_deg == doctest::Approx(-180));
        p.scene.camera_yaw_deg = 30;
        p.scene.camera_pitch_deg = -10;
        p.click("reset camera");
        CHECK(p.scene.camera_yaw_deg == 0);
        CHECK(p.scene.camera_pitch_deg == 0);
    }

    TEST_CASE("the LUT switch turns the table off in the rows that have one, and on again")
    {
        Panels p;
        REQUIRE(p.controls.lut); // the default rows end with on-simple+lut
        p.click("LUT switch: the simplified and full rows read their factors from textures");
        CHECK_FALSE(p.controls.lut);
        for (const Model& m : p.scene.rows)
            CHECK_FALSE(m.lut);
        p.click("LUT switch: the simplified and full rows read their factors from textures");
        // On again: every row that has a LUT mode reads it, the others cannot.
        for (const Model& m : p.scene.rows)
            CHECK(m.lut == m.has_lut_mode());
    }

    TEST_CASE("vsync and screenshot come back as requests, and errors show in the panel")
    {
        Panels p;
        const bool vsync = p.controls.vsync;
        const ui::Requests v = p.click("vsync");
        CHECK(v.vsync_changed);
        CHECK(p.controls.vsync == !vsync);
        const ui::Requests s = p.click("screenshot");
        CHECK(s.screenshot);
        CHECK_FALSE(s.vsync_changed);
        // A shader error and a preset error each add their text: the panel grows taller.
        ImGuiWindow* w = ImGui::FindWindowByName(kPanel);
        const float before = w->ContentSize.y;
        p.shader_error = "glsl/brdf/oren_nayar.glsl:3: error: a made-up error";
        p.preset_error = "cannot read scene 'x.json'";
        p.frame();
        p.frame();
        CHECK(w->ContentSize.y > before + 20);
    }

    TEST_CASE("the sigma range dragged at its low end spreads the columns from there")
    {
        Panels p;
        // The sigma range's low end dragged right: the columns start above 0.
        const ImVec2 lo = p.ends(kPanel, Panels::id_of(kPanel, "##min", "sigma (rad)")).first;
        p.drag(lo, ImVec2(lo.x + 60, lo.y));
        CHECK(p.controls.sigma_lo > 0.1f);
        CHECK(p.scene.sigmas.front() == doctest::Approx(p.controls.sigma_lo));
        CHECK(p.scene.sigmas.back() == doctest::Approx(p.controls.sigma_hi));
        CHECK(p.scene.sigmas.size() == size_t(p.controls.columns));
    }

    TEST_CASE("roughness as r: the range is shown in r, and a drag spreads the columns evenly in r")
    {
        // r = B/A of the qualitative model (eq. 47, docs/roughness.md), written out here.
        const auto r_of = [](double s) {
            const double s2 = s * s;
            return (0.45 * s2 / (s2 + 0.09)) / (1 - 0.5 * s2 / (s2 + 0.33));
        };
        Panels p;
        const std::vector<double> sigmas = p.scene.sigmas;
        p.click("roughness as r (OpenPBR, Blender)");
        CHECK(p.scene.roughness_unit == RoughnessUnit::r);
        CHECK(p.controls.sigma_lo == doctest::Approx(r_of(sigmas.front())).epsilon(1e-6));
        CHECK(p.controls.sigma_hi == doctest::Approx(r_of(sigmas.back())).epsilon(1e-6));
        CHECK(p.scene.sigmas == sigmas); // the unit changes what is shown, not what is drawn

        const ImVec2 lo = p.ends(kPanel, Panels::id_of(kPanel, "##min", "r (0..1)")).first;
        p.drag(lo, ImVec2(lo.x + 40, lo.y));
        REQUIRE(p.scene.sigmas.size() >= 3);
        CHECK(p.controls.sigma_lo > 0.05f);
        const size_t n = p.scene.sigmas.size();
        const double step = (r_of(p.scene.sigmas.back()) - r_of(p.scene.sigmas.front())) / (n - 1);
        for (size_t k = 0; k < n; ++k)
            CHECK(r_of(p.scene.sigmas[k]) ==
                  doctest::Approx(p.controls.sigma_lo + k * step).epsilon(1e-5));

        p.click("roughness as r (OpenPBR, Blender)"); // and back to sigma, in radians
        CHECK(p.scene.roughness_unit == RoughnessUnit::sigma_rad);
        CHECK(p.controls.sigma_lo == doctest::Approx(p.scene.sigmas.front()));
    }

    TEST_CASE("the combos: a row's model, the LUT size, and the difference view's reference")
    {
        Panels p;
        const std::vector<Model>& all = all_models();
        REQUIRE(all.size() > 2);
        p.scene.cell_models[{1, 1}] = {parse_model("lambert"), "a budget's choice"};
        p.choose(Panels::id_of(kPanel, "##model", 1), all[1].name(), 1);
        CHECK(p.scene.rows[1] == all[1]);
        CHECK(p.scene.cell_models.empty()); // an edit ends the budget's per-cell choice
        p.choose(Panels::id_of(kPanel, "sin*tan LUT size"), "128", 1);
        CHECK(p.scene.lut_size == 128);
        p.choose(Panels::id_of(kPanel, "sin*tan LUT size"), "1024", 4);
        CHECK(p.scene.lut_size == 1024);
        // The difference view starts closed: its header opens it.
        p.click("difference view");
        REQUIRE_FALSE(p.scene.difference_reference == all[0]);
        p.choose(Panels::id_of(kPanel, "reference"), all[0].name());
        CHECK(p.scene.difference_reference == all[0]);
        // The heat map's top: 1e-4 to 1 on a logarithmic slider.
        const auto [left, right] = p.ends(kPanel, Panels::id_of(kPanel, "heat map top"));
        p.click(right);
        CHECK(p.scene.difference_scale == doctest::Approx(1.0));
        p.click(left);
        CHECK(p.scene.difference_scale == doctest::Approx(1e-4));
    }

    TEST_CASE("the BRDF plot's sigma slider spans 0 to pi/2, and its panel collapses")
    {
        Panels p;
        p.plot = true;
        p.frame();
        const auto [left, right] = p.ends(kPlot, Panels::id_of(kPlot, "sigma (rad)"));
        p.click(right);
        // pi/2, as the slider shows it ("%.2f"): ImGui rounds a slider's value to its format.
        CHECK(p.controls.plot_sigma == doctest::Approx(1.57f));
        p.click(left);
        CHECK(p.controls.plot_sigma == doctest::Approx(0));
        // The title bar's collapse arrow, double-clicked title or not: collapse by ImGui's API.
        ImGui::SetWindowCollapsed(kPlot, true);
        p.frame();
        CHECK(p.controls.plot_collapsed);
        ImGui::SetWindowCollapsed(kPanel, true);
        p.frame();
        CHECK(p.controls.panel_collapsed);
    }

    TEST_CASE("drags outside the panels: the left button orbits the camera, the right the light")
    {
        Panels p;
        p.mouse = true;
        ImGuiIO& io = ImGui::GetIO();
        const auto drag = [&](int button, ImVec2 by) {
            io.MousePos = ImVec2(800, 450); // over the grid, clear of the panel
            p.frame();
            io.MouseDown[button] = true;
            p.frame();
            for (int k = 1; k <= 5; ++k) { // 10 px steps: past ImGui's 6 px drag threshold at once
                io.MousePos = ImVec2(800 + by.x * k / 5, 450 + by.y * k / 5);
                p.frame();
            }
            io.MouseDown[button] = false;
            p.frame();
        };
        drag(0, ImVec2(50, -25)); // 0.4 deg a pixel, both ways
        CHECK(p.scene.camera_yaw_deg == doctest::Approx(20));
        CHECK(p.scene.camera_pitch_deg == doctest::Approx(-10));
        const double theta = p.scene.light_theta_deg, phi = p.scene.light_phi_deg;
        drag(1, ImVec2(50, 50)); // phi 0.4 deg a pixel the other way, theta 0.3
        CHECK(p.scene.light_phi_deg == doctest::Approx(phi - 20));
        CHECK(p.scene.light_theta_deg == doctest::Approx(theta + 15));
        // Over the panel, ImGui keeps the mouse: the same drag moves nothing.
        const double yaw = p.scene.camera_yaw_deg;
        io.MousePos = ImVec2(200, 300);
        p.frame();
        io.MouseDown[0] = true;
        p.frame();
        io.MousePos = ImVec2(260, 300);
        p.frame();
        io.MouseDown[0] = false;
        p.frame();
        CHECK(p.scene.camera_yaw_deg == yaw);
    }

    TEST_CASE("the difference figures are cached until what they depend on changes")
    {
        GridScene scene;
        scene.difference_rows = {0};
        ui::DifferenceCache cache;
        const DifferenceStats& first = cache.get(scene, 0);
        const DifferenceStats direct = difference_stats(scene, 0);
        CHECK(first.max == direct.max);
        CHECK(first.rms == direct.rms);
        CHECK(&cache.get(scene, 0) == &first); // the same entry: not recomputed
        scene.light_theta_deg = 70;
        const DifferenceStats moved = difference_stats(scene, 0);
        REQUIRE(moved.max != direct.max);
        CHECK(cache.get(scene, 0).max == moved.max);
        scene.cell_models[{0, 1}] = {parse_model("on-full"), "a budget's choice"};
        CHECK(cache.get(scene, 0).max == difference_stats(scene, 0).max);
    }

    TEST_CASE("the overlay draws each difference row's colour bar a pixel column at a time")
    {
        Panels p;
        const Frame frame{1280, 900, 400};
        ui::DifferenceCache cache;
        // The background list's vertices without and with a difference row; what the layout
        // fits is what the overlay must draw.
        const auto vertices = [&](const GridScene& scene, int& bar_columns) {
            ImGui::NewFrame();
            ui::overlay(scene, frame, cache);
            const FittedLabels fitted = fit_labels(scene, frame, ui::window_label_font(),
                                                   [&](int row) { return cache.get(scene, row); });
            bar_columns = 0;
            for (const ColourBar& b : fitted.bars)
                bar_columns += int(std::lround(b.bar.x1) - std::lround(b.bar.x0));
            const int n = ImGui::GetBackgroundDrawList()->VtxBuffer.Size;
            ImGui::Render();
            return n;
        };
        GridScene scene;
        scene.labels = true;
        int none = 0, some = 0;
        const int plain = vertices(scene, none);
        CHECK(none == 0);
        CHECK(plain > 0); // the row and column labels
        scene.difference_rows = {1};
        scene.difference_scale = 1e-4; // every error beyond the top: the bar ends in a triangle
        const int with_bar = vertices(scene, some);
        REQUIRE(some > 20);
        CHECK(with_bar >= plain + 4 * some + 3); // a quad a column, and the triangle
    }
}
