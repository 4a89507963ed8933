// The renderer drawing a frame's plan (scene/frame_plan.h): the scene's form is its plan drawn,
// the tables are what the plan names (a study's own in place of the product's, kept per sampler
// and replaced when the plan names another), and the programs' keys (render/program_key.h) order
// every field apart.
#include <doctest/doctest.h>

#include <map>
#include <string>

#include "platform/headless.h"
#include "render/program_key.h"
#include "render/renderer.h"
#include "scene/frame_plan.h"
#include "support.h"

using namespace onlab;

TEST_SUITE("render")
{
    TEST_CASE("ProgramKey: keys that differ in any one field are apart, in a strict order")
    {
        const ProgramKey base{ModelId::on_simple, false, std::nullopt, -1, false};
        std::vector<ProgramKey> keys = {base};
        ProgramKey k = base;
        k.model = ModelId::on_full;
        keys.push_back(k);
        k = base;
        k.model = std::nullopt; // the uniform switch's
        keys.push_back(k);
        k = base;
        k.lut = true;
        keys.push_back(k);
        k = base;
        k.reference = ModelId::on_full;
        keys.push_back(k);
        k = base;
        k.model = std::nullopt;
        k.user = 0;
        keys.push_back(k);
        k.user = 1;
        keys.push_back(k);
        k = base;
        k.tiles = true;
        keys.push_back(k);
        std::map<ProgramKey, size_t> map;
        for (size_t i = 0; i < keys.size(); ++i)
            map.emplace(keys[i], i);
        CHECK(map.size() == keys.size());
        for (size_t i = 0; i < keys.size(); ++i)
            for (size_t j = 0; j < keys.size(); ++j) {
                CAPTURE(i);
                CAPTURE(j);
                CHECK((keys[i] == keys[j]) == (i == j));
                CHECK(!(keys[i] < keys[j] && keys[j] < keys[i]));
                if (i != j)
                    CHECK((keys[i] < keys[j] || keys[j] < keys[i]));
            }
        CHECK(keys[5].is_user());
        CHECK(!base.is_user());
    }

    TEST_CASE("a plan's tables are what its frame samples, and the scene's form draws its own plan")
    {
        platform::HeadlessContext context;
        const ShaderLibrary library(test::glsl_dir());
        GridScene scene;
        scene.rows = parse_model_list("on-simple+lut,lambert");
        scene.sigmas = {0.3, 0.9};
        Renderer renderer(library, 320, 180);
        RenderInfo info;
        const Image product = renderer.render(scene, &info);
        FramePlan plan = plan_frame(scene, renderer.frame(), {true});
        CHECK(renderer.render(plan).rgb == product.rgb);
        REQUIRE(info.textures.size() == 1);
        CHECK(info.textures[0].size == 512);

        // A coarse table, nearest, half floats: the frame samples it, and says so.
        plan.tables = {{TableSpec::Kind::sin_tan, LutMapping::sqrt_centred, 8, TexelFormat::r16f,
                        true, "u_sin_tan_lut"}};
        RenderInfo coarse_info;
        const Image coarse = renderer.render(plan, &coarse_info);
        REQUIRE(coarse_info.textures.size() == 1);
        CHECK(coarse_info.textures[0].size == 8);
        CHECK(std::string(coarse_info.textures[0].format) == "R16F");
        CHECK(coarse_info.textures[0].bytes == 8 * 8 * 2);
        CHECK(coarse.rgb != product.rgb);
        // The product's plan again: its table back in the sampler's place.
        CHECK(renderer.render(scene).rgb == product.rgb);
    }
}
