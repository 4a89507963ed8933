// render/image_output.h: each writer refuses a name it does not write (and "-"), its bytes
// (encoded in memory) read back as the image, and a write that fails (a file size limit: the same
// code path as a full disk) is one line naming the path, with no partial file and an old file kept.
#include <doctest/doctest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "base/files.h"
#include "render/image_output.h"

#include "support.h"
#include "usage_error.h"
#include <OpenImageIO/imagebuf.h>

using onlab::test::usage_error;

using namespace onlab;
namespace fs = std::filesystem;

namespace {

Image grey(int width, int height)
{
    return {width, height, std::vector<float>(size_t(width) * height * 3, 0.5f)};
}

// Pixels no encoder compresses much: a cut at 1 KiB falls inside any format's bytes.
Image noise(int width, int height)
{
    Image image = grey(width, height);
    std::minstd_rand random(1);
    for (float& v : image.rgb)
        v = float(random() % 1000) / 1000.0f;
    return image;
}

// What write() throws with this process's writes to files stopped at `bytes` (RLIMIT_FSIZE's soft
// limit, SIGXFSZ ignored: the write fails with EFBIG), over an old file at `path`; checks the
// message, that the old file is kept byte for byte and that nothing else is left in its folder.
// In this process, not a forked child: OpenImageIO's thread pool does not survive a fork.
template <typename F> void check_cut_short(const fs::path& path, rlim_t bytes, F&& write)
{
    test::write_file(path, "old bytes");
    struct Cap { // restored however the write ends, a failed REQUIRE in it included
        rlimit old{};
        void (*handler)(int) = SIG_DFL;
        explicit Cap(rlim_t bytes)
        {
            getrlimit(RLIMIT_FSIZE, &old);
            handler = std::signal(SIGXFSZ, SIG_IGN);
            const rlimit cap{std::min(bytes, old.rlim_max), old.rlim_max};
            setrlimit(RLIMIT_FSIZE, &cap);
        }
        ~Cap()
        {
            setrlimit(RLIMIT_FSIZE, &old);
            std::signal(SIGXFSZ, handler);
        }
    };
    std::string message;
    {
        const Cap cap(bytes);
        message = usage_error(write);
    }
    CHECK(message ==
          "cannot write '" + path.string() + "': " + std::generic_category().message(EFBIG));
    CHECK(test::read_file(path) == "old bytes");
    CHECK(std::distance(fs::directory_iterator(path.parent_path()), fs::directory_iterator()) == 1);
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

    TEST_CASE("an image cut short is one line naming the path, the old file kept, nothing left")
    {
        // 1 KiB: less than each image below, more than "old bytes".
        const test::TempDir dir("image_output_cut");
        SUBCASE("png")
        {
            check_cut_short(dir / "a.png", 1024,
                            [&] { write_image(noise(64, 64), dir / "a.png", {}); });
        }
        SUBCASE("exr")
        {
            check_cut_short(dir / "a.exr", 1024,
                            [&] { write_image(noise(64, 64), dir / "a.exr", {}); });
        }
        SUBCASE("lookup table")
        {
            check_cut_short(dir / "t.exr", 1024,
                            [&] { write_float_exr(64, 64, noise(64, 64).rgb, dir / "t.exr", {}); });
        }
        SUBCASE("window framebuffer")
        {
            std::vector<unsigned char> noise(64 * 64 * 3);
            std::minstd_rand random(1);
            for (unsigned char& v : noise)
                v = static_cast<unsigned char>(random());
            check_cut_short(dir / "w.png", 1024,
                            [&] { write_srgb8_png(64, 64, noise, dir / "w.png", {}); });
        }
        SUBCASE("gif")
        {
            check_cut_short(dir / "a.gif", 1024, [&] {
                write_gif({noise(64, 64), noise(64, 64)}, dir / "a.gif", {}, 10);
            });
        }
    }

    TEST_CASE("what is encoded in memory reads back: size, metadata, a GIF's frames")
    {
        const test::TempDir dir("image_output_bytes");
        Image image = grey(16, 8);
        for (size_t k = 0; k < image.rgb.size(); ++k)
            image.rgb[k] = float(k % 7) / 7.0f;
        for (const char* name : {"a.png", "a.exr"}) {
            CAPTURE(name);
            write_image(image, dir / name, {{"k", "v"}});
            namespace OIIO = OIIO_NAMESPACE;
            OIIO::ImageBuf read((dir / name).string());
            REQUIRE(read.read());
            CHECK(read.spec().width == 16);
            CHECK(read.spec().get_string_attribute("onlab:k") == "v");
        }
        write_gif({grey(4, 4), grey(4, 4)}, dir / "a.gif", {}, 10);
        CHECK(test::subimages_of(dir / "a.gif") == 2);
    }

    TEST_CASE("no image goes to standard output: '-' is refused before any pixel is converted")
    {
        const std::string refusal = "'-': an image is written to a file, not to standard output";
        CHECK(usage_error([] { write_image(grey(4, 4), "-", {}); }) == refusal);
        CHECK(usage_error([] { write_srgb8_png(1, 1, {0, 0, 0}, "-", {}); }) == refusal);
        CHECK(usage_error([] { write_gif({grey(4, 4)}, "-", {}, 10); }) == refusal);
        CHECK(usage_error([] { write_float_exr(1, 1, {1}, "-", {}); }) == refusal);
        CHECK(usage_error([] { check_writable("-"); }) == refusal);
    }

    TEST_CASE("an image and a report staged together: the report that fails leaves no image")
    {
        const test::TempDir dir("image_output_together");
        {
            Outputs outputs;
            write_image(outputs, grey(4, 4), dir / "a.png", {});
            CHECK(usage_error([&] {
                      outputs.stage(dir / "no" / "r.json", "{}");
                  }).rfind("cannot write '" + (dir / "no" / "r.json").string() + "'", 0) == 0);
        }
        CHECK(fs::is_empty(dir.path()));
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
