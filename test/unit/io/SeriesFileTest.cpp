// The ParaView .series file: exact JSON, restart semantics, tolerant loading.
#include <catch2/catch.hpp>

#include "VtpTestSupport.hpp"
#include "core/Error.hpp"
#include "io/series/SeriesFile.hpp"

using namespace op;
using op::test::ScratchDir;

TEST_CASE("series JSON text is exact", "[series]") {
    SeriesFile s("fluid.vtp.series");
    CHECK(s.text() == "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n  ]\n}\n");
    s.addEntry("0/fluid.vtp", 0);
    s.addEntry("0.1/fluid.vtp", 0.1);
    s.addEntry("0.30000000000000004/fluid.vtp", 0.1 + 0.2);
    s.addEntry("2e-05/fluid.vtp", 2e-5 + 1);
    CHECK(s.text() ==
          "{\n"
          "  \"file-series-version\" : \"1.0\",\n"
          "  \"files\" : [\n"
          "    { \"name\" : \"0/fluid.vtp\", \"time\" : 0 },\n"
          "    { \"name\" : \"0.1/fluid.vtp\", \"time\" : 0.1 },\n"
          "    { \"name\" : \"0.30000000000000004/fluid.vtp\", \"time\" : 0.30000000000000004 },\n"
          "    { \"name\" : \"2e-05/fluid.vtp\", \"time\" : 1.00002 }\n"
          "  ]\n"
          "}\n");
}

TEST_CASE("series times round trip exactly", "[series]") {
    for (double t : {0.0, 0.1, 1.0 / 3.0, 1e-300, 123456789.123456789, 5e-324, 2.5e10}) {
        SeriesFile s("x.vtp.series");
        s.addEntry("a.vtp", t);
        const auto back = SeriesFile::parse(s.text(), "x");
        REQUIRE(back.size() == 1);
        CHECK(back[0].time == t);
    }
    CHECK(formatTimeValue(0.001) == "0.001");
    CHECK(formatTimeValue(1e-5) == "1e-05");
    CHECK_THROWS_AS(formatTimeValue(std::numeric_limits<double>::quiet_NaN()), FatalError);
}

TEST_CASE("series addEntry drops later entries (restart) and removeEntry purges", "[series]") {
    SeriesFile s("x.vtp.series");
    for (int k = 0; k <= 5; ++k) s.addEntry(std::to_string(k) + "/f.vtp", 0.1 * k);
    REQUIRE(s.entries().size() == 6);
    s.addEntry("0.25/f.vtp", 0.25);  // restart from 0.25: 0.3, 0.4, 0.5 go
    REQUIRE(s.entries().size() == 4);
    CHECK(s.entries().back() == SeriesFile::Entry{"0.25/f.vtp", 0.25});
    CHECK(s.entries()[2].time == 0.2);
    s.addEntry("0.2/f.vtp", 0.2);  // same time again replaces
    REQUIRE(s.entries().size() == 3);
    CHECK(s.entries().back().name == "0.2/f.vtp");
    CHECK(s.removeEntry("0/f.vtp"));
    CHECK_FALSE(s.removeEntry("0/f.vtp"));
    REQUIRE(s.entries().size() == 2);
    CHECK(s.entries().front().name == "1/f.vtp");
    s.truncateFrom(0.1);
    CHECK(s.empty());
}

TEST_CASE("series load, write atomically, reload", "[series]") {
    ScratchDir dir("series");
    const auto path = dir / "fluid.vtp.series";
    SeriesFile missing = SeriesFile::load(path);
    CHECK(missing.empty());
    missing.addEntry("0/fluid.vtp", 0);
    missing.addEntry("0.5/fluid.vtp", 0.5);
    missing.write();
    const std::string first = test::readText(path);
    SeriesFile again = SeriesFile::load(path);
    CHECK(again.entries() == missing.entries());
    again.addEntry("1/fluid.vtp", 1);
    again.write();
    CHECK(SeriesFile::load(path).entries().size() == 3);
    CHECK(test::readText(path) != first);
    int files = 0;
    for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
    CHECK(files == 1);  // no temporary left behind
}

TEST_CASE("series parser is tolerant where ParaView is", "[series]") {
    const auto e = SeriesFile::parse(
        "{\"files\":[{\"time\":1.5,\"name\":\"a \\\"q\\\".vtp\",\"extra\":[1,{\"x\":null}]},\n"
        "\"b.vtp\",\n{ \"name\" : \"c.vtp\", \"time\" : -2E+1 },],\"file-series-version\":\"1.0\",\"other\":true}",
        "s");
    REQUIRE(e.size() == 3);
    CHECK(e[0] == SeriesFile::Entry{"a \"q\".vtp", 1.5});
    CHECK(e[1] == SeriesFile::Entry{"b.vtp", 1.0});  // bare names take their index as time
    CHECK(e[2] == SeriesFile::Entry{"c.vtp", -20.0});
    SeriesFile s("q.vtp.series");
    s.addEntry("a \"q\".vtp", 1.5);
    CHECK(SeriesFile::parse(s.text(), "s") == s.entries());
}

TEST_CASE("series parser errors name the file and line", "[series]") {
    CHECK_THROWS_WITH(SeriesFile::parse("{ \"files\" : [] }", "my.series"),
                      Catch::Contains("my.series") && Catch::Contains("both required"));
    CHECK_THROWS_WITH(
        SeriesFile::parse("{\n\"file-series-version\" : \"1.0\",\n\"files\" : [ { \"name\" : \"a\" } ] }", "my.series"),
        Catch::Contains("line 3") && Catch::Contains("no \"time\""));
    CHECK_THROWS_AS(SeriesFile::parse("", "s"), InputError);
    CHECK_THROWS_AS(SeriesFile::parse("{ \"files\" : [ { \"name\" : \"a\", \"time\" : 1 } ", "s"), InputError);
    CHECK_THROWS_AS(SeriesFile::parse("{ \"file-series-version\" : \"1.0\", \"files\" : [] } x", "s"), InputError);
    ScratchDir dir("series");
    test::writeText(dir / "bad.vtp.series", "garbage");
    CHECK_THROWS_WITH(SeriesFile::load(dir / "bad.vtp.series"), Catch::Contains("bad.vtp.series"));
}
