// onlab check's item 8, the cost: a bench frame the renderer refuses leaves the cost out with
// the renderer's reason, in the Markdown and the JSON, and every other figure stays; a cost whose
// shading does not show above the unlit floor says so rather than print a ratio of noise.
#include <doctest/doctest.h>

#include <string>

#include "brdf/models.h"
#include "gl/shader_source.h"
#include "platform/headless.h"
#include "studies/check.h"
#include "support.h"

using namespace onlab;

namespace {

bool contains(const std::string& text, const std::string& part)
{
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_SUITE("check")
{
    TEST_CASE("check: a bench frame too large for this GL leaves the cost out, with the reason")
    {
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const Model model{ModelId::on_simple};
        // Wider than any GL's framebuffer (llvmpipe's is 16384): the renderer's own refusal.
        const CheckReport r = check_gl(context, library, model, {}, CheckCostOptions{100000, 8, 1});
        const std::string prefix = "100000x8: each side must be 1 to ";
        CHECK(r.cost_note.rfind(prefix, 0) == 0);
        CHECK(contains(r.cost_note, " (this GL's largest framebuffer)"));
        CHECK(!r.cost_ratio_to_lambert);
        CHECK(!r.cost_ratio_to_closest);
        // The other items are measured: on-simple's GLSL is closest to on-simple's reference.
        CHECK(r.closest_model().model == model);
        CHECK(r.closest_model().max < 1e-3);

        const std::string md = check_markdown(r, std::nullopt, std::nullopt);
        CHECK(contains(md, "\n- 8. cost: not measured (" + r.cost_note + ")\n"));
        CHECK(contains(md, "- 7. white-furnace albedo: max "));
        CHECK(contains(check_json(r, std::nullopt, std::nullopt),
                       "\"cost_note\": \"" + r.cost_note + "\""));

        // Without the cost asked for there is no item 8 at all, nor a note.
        CheckReport no_cost = r;
        no_cost.cost_note.clear();
        CHECK(!contains(check_markdown(no_cost, std::nullopt, std::nullopt), "- 8. cost"));
        CHECK(contains(check_json(no_cost, std::nullopt, std::nullopt), "\"cost_note\": null"));

        // Timed, but the shading not above the floor's noise: the whole-frame ratios only.
        CheckReport timed = no_cost;
        timed.cost_ratio_to_lambert = 1.5;
        timed.cost_ratio_to_closest = 1.25;
        CHECK(contains(check_markdown(timed, std::nullopt, std::nullopt),
                       "- 8. cost: 1.5x lambert, 1.25x on-simple (whole-frame median times, the "
                       "unlit floor included, bench frame); shading above the floor: not shown "
                       "beyond the floor's noise\n"));
    }
}
