// studies/scaling.h through the mesh geometry (bench --scaling --geometry mesh): one draw a sphere,
// each sphere tessellated more coarsely as the spheres shrink, and the framebuffer named as the
// mesh's; the impostor run is bench's own end-to-end test.
#include <doctest/doctest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "platform/headless.h"
#include "studies/scaling.h"
#include "support.h"

using namespace onlab;

TEST_SUITE("bench")
{
    TEST_CASE("bench --scaling through the mesh: a draw a sphere, coarser as they shrink")
    {
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        const ScalingReport report = run_scaling(context, library, 1, 1, Geometry::mesh);
        const std::string markdown = scaling_markdown(report), text = scaling_json(report);
        CHECK(markdown.find("; tessellated mesh, one draw per sphere, RGBA32F, 1x MSAA; ") !=
              std::string::npos);
        CHECK(markdown.find("(impostor)") == std::string::npos);
        const nlohmann::json j = nlohmann::json::parse(text);
        const nlohmann::json& rows = j["sphere_count"];
        REQUIRE(rows.size() == 5);
        int last_segments = 1 << 30;
        for (const nlohmann::json& row : rows) {
            const int spheres = row["spheres"], segments = row["segments"], draws = row["draws"];
            CAPTURE(spheres);
            CHECK(draws == spheres);
            CHECK(segments > 0);
            CHECK(segments < last_segments); // smaller spheres, fewer segments
            last_segments = segments;
            CHECK(row["drawn_as"] == "mesh");
            // The Markdown row says the same: spheres, (the cell,) segments each, draws.
            const std::string start = "\n| " + std::to_string(spheres) + " | ";
            const std::string cells = " | " + std::to_string(segments) + " segments each | " +
                                      std::to_string(draws) + " | ";
            const size_t at = markdown.find(start);
            REQUIRE(at != std::string::npos);
            CHECK(markdown.find(cells, at) + 1 == markdown.find('|', at + start.size()));
        }
    }
}
