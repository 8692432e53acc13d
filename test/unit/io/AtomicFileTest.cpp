// Files and folders appear whole or not at all, and nothing temporary is left behind.
#include <catch2/catch.hpp>

#include "VtpTestSupport.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

using namespace op;
using op::test::ScratchDir;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> listing(const fs::path& dir) {
    std::vector<std::string> names;
    for (auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST_CASE("writeFileAtomically writes and replaces, leaving no temporary", "[atomic]") {
    ScratchDir dir("atomic");
    writeFileAtomically(dir / "a.txt", std::string_view("first"));
    CHECK(test::readText(dir / "a.txt") == "first");
    const std::string big(1 << 20, 'x');
    writeFileAtomically(dir / "a.txt", big);
    CHECK(test::readText(dir / "a.txt") == big);
    const std::vector<std::byte> bytes{std::byte{0}, std::byte{255}, std::byte{10}};
    writeFileAtomically(dir / "b.bin", bytes);
    CHECK(test::readText(dir / "b.bin") == std::string("\0\xff\n", 3));
    CHECK(listing(dir.path()) == std::vector<std::string>{"a.txt", "b.bin"});
    CHECK(temporarySibling(dir / "a.txt").filename().string().rfind("a.txt.tmp", 0) == 0);
}

TEST_CASE("AtomicFile: the target changes only at commit", "[atomic]") {
    ScratchDir dir("atomic");
    writeFileAtomically(dir / "a.txt", std::string_view("old"));
    {
        AtomicFile f(dir / "a.txt");
        f.stream() << "new contents";
        CHECK(test::readText(dir / "a.txt") == "old");  // readers still see the complete old file
        CHECK(fs::exists(f.temporary()));
        f.commit();
        CHECK_FALSE(fs::exists(f.temporary()));
    }
    CHECK(test::readText(dir / "a.txt") == "new contents");
    {
        AtomicFile f(dir / "a.txt");
        f.stream() << "abandoned (an exception while writing)";
    }
    CHECK(test::readText(dir / "a.txt") == "new contents");
    CHECK(listing(dir.path()) == std::vector<std::string>{"a.txt"});
    CHECK_THROWS_WITH(AtomicFile(dir / "no" / "such" / "folder.txt"), Catch::Contains("folder.txt"));
}

TEST_CASE("AtomicDirectory: a time folder appears whole", "[atomic]") {
    ScratchDir dir("atomic");
    const fs::path target = dir / "0.1";
    {
        auto d = atomicDirectory(target);
        writeFileAtomically(d.path() / "fluid.vtp", std::string_view("v1"));
        CHECK_FALSE(fs::exists(target));
        d.commit();
    }
    CHECK(test::readText(target / "fluid.vtp") == "v1");

    {  // replacing an existing, non-empty folder
        auto d = atomicDirectory(target);
        writeFileAtomically(d.path() / "wall.vtp", std::string_view("v2"));
        CHECK(test::readText(target / "fluid.vtp") == "v1");
        d.commit();
    }
    CHECK(listing(target) == std::vector<std::string>{"wall.vtp"});
    CHECK(test::readText(target / "wall.vtp") == "v2");

    {  // abandoned: the old folder stays, the temporary goes
        auto d = atomicDirectory(target);
        writeFileAtomically(d.path() / "half.vtp", std::string_view("x"));
    }
    CHECK(listing(target) == std::vector<std::string>{"wall.vtp"});
    CHECK(listing(dir.path()) == std::vector<std::string>{"0.1"});

    writeFileAtomically(dir / "plain", std::string_view("file"));
    auto d = atomicDirectory(dir / "plain");
    CHECK_THROWS_WITH(d.commit(), Catch::Contains("not a folder"));
}
