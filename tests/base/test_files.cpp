// base/files.h: an output file is written whole or not at all. When the temporary cannot be
// made or cannot be renamed into place, the error names the path asked for and nothing is left
// behind under that name.
#include <doctest/doctest.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <system_error>

#include "base/files.h"
#include "support.h"
#include "usage_error.h"

using onlab::test::usage_error;

using namespace onlab;
namespace fs = std::filesystem;

TEST_SUITE("files")
{
    TEST_CASE("write_text_file writes the text under the name, and no temporary beside it")
    {
        const test::TempDir dir("files_write");
        write_text_file(dir / "a.txt", "one\ntwo\n");
        CHECK(test::read_file(dir / "a.txt") == "one\ntwo\n");
        CHECK(!fs::exists(temporary_sibling(dir / "a.txt")));
    }

    TEST_CASE("write_text_file: a temporary that cannot be opened is one line, nothing written")
    {
        // The temporary's name taken by a directory: fopen fails though the folder is writable
        // (root writes anywhere, so no permission could make it fail).
        const test::TempDir dir("files_fopen");
        const fs::path path = dir / "a.txt";
        fs::create_directory(temporary_sibling(path));
        CHECK(usage_error([&] { write_text_file(path, "text"); }) ==
              "cannot write '" + path.string() + "'");
        CHECK(!fs::exists(path));
        CHECK(!fs::exists(temporary_sibling(path))); // the failed temporary is removed
    }

    TEST_CASE(
        "write_text_file: a folder that does not exist or is a file is refused before writing")
    {
        const test::TempDir dir("files_folder");
        CHECK(usage_error([&] { write_text_file(dir / "no" / "a.txt", "text"); }) ==
              "cannot write '" + (dir / "no" / "a.txt").string() + "': directory '" +
                  (dir / "no").string() + "' does not exist");
        test::write_file(dir / "f", "a file");
        CHECK(usage_error([&] { write_text_file(dir / "f" / "a.txt", "text"); }) ==
              "cannot write '" + (dir / "f" / "a.txt").string() + "': directory '" +
                  (dir / "f").string() + "' does not exist");
        CHECK(test::read_file(dir / "f") == "a file");
    }

    TEST_CASE("commit_temporary: a rename onto a directory names the path and the system's reason")
    {
        const test::TempDir dir("files_rename");
        const fs::path path = dir / "out.png";
        fs::create_directory(path);
        test::write_file(path / "kept", "x"); // a directory the rename must not replace
        const fs::path tmp = temporary_sibling(path);
        test::write_file(tmp, "new bytes");
        CHECK(usage_error([&] { commit_temporary(tmp, path); }) ==
              "cannot write '" + path.string() + "': " + std::generic_category().message(EISDIR));
        CHECK(!fs::exists(tmp));
        CHECK(fs::is_directory(path));
        CHECK(test::read_file(path / "kept") == "x");
    }

    TEST_CASE("commit_temporary: a temporary that is gone names the path")
    {
        const test::TempDir dir("files_gone");
        const fs::path path = dir / "out.txt";
        CHECK(usage_error([&] { commit_temporary(temporary_sibling(path), path); }) ==
              "cannot write '" + path.string() + "': " + std::generic_category().message(ENOENT));
        CHECK(!fs::exists(path));
    }
}
