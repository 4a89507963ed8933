// render/image_output.h: each writer refuses a name it does not write, and a write that
// OpenImageIO cannot make is one line naming the path, with nothing left under that name or
// the temporary's.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "base/files.h"
#include "render/image_output.h"
#include "support.h"
#include "usage_error.h"

using onlab::test::usage_error;

using namespace onlab;
namespace fs = std::filesystem;

namespace {

Image grey(int width, int height)
{
    return {width, height, std::vector<float>(size_t(width) * height * 3, 0.5f)};
}

bool starts_with(const std::string& text, const std::string& prefix)
{
    return text.rfind(prefix, 0) == 0;
}

// The temporary's name taken by a directory, so that OpenImageIO cannot open it for writing,
// though the folder is writable (as root every permission is). Returns that directory.
fs::path block_temporary(const fs::path& path)
{
    const fs::path tmp = temporary_sibling(path);
    fs::create_directory(tmp);
    return tmp;
}

// The message that `write` throws: "cannot write 'PATH': " and OpenImageIO's reason after it.
template <typename F> void check_oiio_refusal(const fs::path& path, F&& write)
{
    const fs::path tmp = block_temporary(path);
    const std::string message = usage_error(write);
    const std::string prefix = "cannot write '" + path.string() + "': ";
    CHECK(starts_with(message, prefix));
    CHECK(message.size() > prefix.size()); // OpenImageIO says why
    CHECK(message.find('\n') == std::string::npos);
    CHECK(!fs::exists(path));
    CHECK(!fs::exists(tmp)); // the empty directory in the temporary's place is removed too
}

} // namespace

TEST_SUITE("image_output")
{
    TEST_CASE("write_float_exr writes only .exr, in any case, refusing before it writes")
    {
        const test::TempDir dir("image_output_exr");
        for (const char* name : {"lut.png", "lut", "lut.tif", "lut.exr.png"}) {
            CAPTURE(name);
            CHECK(usage_error([&] {
                      write_float_exr(2, 2, {0, 1, 2, 3}, dir / name, {});
                  }) == "'" + (dir / name).string() + "': a lookup table is written as .exr");
            CHECK(!fs::exists(dir / name));
        }
        write_float_exr(2, 2, {0, 1, 2, 3}, dir / "lut.EXR", {});
        CHECK(test::subimages_of(dir / "lut.EXR") == 1);
    }

    TEST_CASE("write_gif writes only .gif, and an animation of no frame is refused")
    {
        const test::TempDir dir("image_output_gif");
        for (const char* name : {"a.png", "a", "a.gif.exr"}) {
            CAPTURE(name);
            CHECK(usage_error([&] { write_gif({grey(4, 4)}, dir / name, {}, 10); }) ==
                  "'" + (dir / name).string() + "': an animation is written as .gif");
            CHECK(!fs::exists(dir / name));
        }
        CHECK(usage_error([&] { write_gif({}, dir / "a.gif", {}, 10); }) ==
              "'" + (dir / "a.gif").string() + "': an animation needs a frame");
        CHECK(!fs::exists(dir / "a.gif"));
        write_gif({grey(4, 4), grey(4, 4)}, dir / "a.GIF", {}, 10);
        CHECK(test::subimages_of(dir / "a.GIF") == 2);
    }

    TEST_CASE("an image OpenImageIO cannot write is one line naming the path, nothing left")
    {
        const test::TempDir dir("image_output_oiio");
        SUBCASE("png")
        {
            check_oiio_refusal(dir / "a.png", [&] { write_image(grey(4, 4), dir / "a.png", {}); });
        }
        SUBCASE("exr")
        {
            check_oiio_refusal(dir / "a.exr", [&] { write_image(grey(4, 4), dir / "a.exr", {}); });
        }
        SUBCASE("lookup table")
        {
            check_oiio_refusal(dir / "t.exr",
                               [&] { write_float_exr(1, 1, {1}, dir / "t.exr", {}); });
        }
        SUBCASE("window framebuffer")
        {
            check_oiio_refusal(dir / "w.png", [&] {
                write_srgb8_png(1, 1, {255, 0, 0}, dir / "w.png", {});
            });
        }
        SUBCASE("gif")
        {
            check_oiio_refusal(dir / "a.gif",
                               [&] { write_gif({grey(4, 4)}, dir / "a.gif", {}, 10); });
        }
    }

    TEST_CASE("a folder that does not exist is refused before any pixel is converted")
    {
        const test::TempDir dir("image_output_folder");
        const fs::path path = dir / "no" / "a.gif";
        CHECK(usage_error([&] { write_gif({grey(4, 4)}, path, {}, 10); }) ==
              "cannot write '" + path.string() + "': directory '" + (dir / "no").string() +
                  "' does not exist");
        CHECK(usage_error([&] { write_image(grey(4, 4), dir / "no" / "a.png", {}); }) ==
              "cannot write '" + (dir / "no" / "a.png").string() + "': directory '" +
                  (dir / "no").string() + "' does not exist");
    }
}
