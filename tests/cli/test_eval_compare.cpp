// cli/eval_compare.h: --backend, and eval's and compare's options checked into their jobs.
#include <doctest/doctest.h>

#include "cli_helpers.h"

using namespace onlab;
using test::parse_words;
using test::starts_with;
using test::usage_error;

TEST_SUITE("eval_compare")
{
    TEST_CASE("--backend is cpu or gl, and nothing else")
    {
        CHECK(parse_backend("cpu") == Backend::cpu);
        CHECK(parse_backend("gl") == Backend::gl);
        CHECK(usage_error([] { parse_backend("cuda"); }) == "--backend 'cuda': expected cpu or gl");
        CHECK_THROWS_AS(parse_backend("GL"), UsageError);
        CHECK_THROWS_AS(parse_backend(""), UsageError);
    }

    TEST_CASE("eval's job: defaults, options, and a bad value named by its option")
    {
        const EvalJob d = eval_job(parse_words({"eval"}).eval);
        CHECK(d.backend == Backend::cpu);
        CHECK(d.models == all_models());
        CHECK(d.lut_size == 512);

        const EvalJob j = eval_job(
            parse_words({"eval", "--backend", "gl", "--models", "eon,lambert", "--lut-size", "64"})
                .eval);
        CHECK(j.backend == Backend::gl);
        CHECK(j.models == std::vector<Model>{parse_model("eon"), parse_model("lambert")});
        CHECK(j.lut_size == 64);

        for (const char* size : {"abc", "1", "8193", "-3", "2.5"}) {
            CAPTURE(size);
            const EvalArgs a = parse_words({"eval", "--lut-size", size}).eval;
            CHECK(starts_with(usage_error([&] { eval_job(a); }),
                              std::string("--lut-size '") + size + "': "));
        }
        const EvalArgs oren = parse_words({"eval", "--models", "lambert,oren"}).eval;
        CHECK(starts_with(usage_error([&] { eval_job(oren); }),
                          "--models 'lambert,oren': unknown model 'oren'"));
        const EvalArgs vulkan = parse_words({"eval", "--backend", "vulkan"}).eval;
        CHECK(usage_error([&] { eval_job(vulkan); }) == "--backend 'vulkan': expected cpu or gl");
    }

    TEST_CASE("compare's job: every model against on-full unless told")
    {
        const CompareJob d = compare_job(parse_words({"compare"}).compare);
        CHECK(d.backend == Backend::cpu);
        CHECK(d.models == all_models());
        CHECK(d.reference == parse_model("on-full"));

        const CompareJob j = compare_job(
            parse_words({"compare", "--models", "eon", "--reference", "lambert", "--backend", "gl"})
                .compare);
        CHECK(j.backend == Backend::gl);
        CHECK(j.models == std::vector<Model>{parse_model("eon")});
        CHECK(j.reference == parse_model("lambert"));

        const CompareArgs nope = parse_words({"compare", "--reference", "nope"}).compare;
        CHECK(usage_error([&] { compare_job(nope); }).find("unknown model 'nope'") !=
              std::string::npos);
        const CompareArgs cuda = parse_words({"compare", "--backend", "cuda"}).compare;
        CHECK(usage_error([&] { compare_job(cuda); }) == "--backend 'cuda': expected cpu or gl");
    }
}
