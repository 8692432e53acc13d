// The shared command line: single-dash long options, the standard options, clear errors.
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/app/CommandLine.hpp"
#include "core/selection/Registry.hpp"

namespace {

op::CommandLine parsed(std::vector<const char*> args, bool* help = nullptr) {
    op::CommandLine cmd("solverX", "A test application.");
    cmd.addOption("dict", "file", "a dictionary");
    cmd.addFlag("overwrite", "overwrite things");
    args.insert(args.begin(), "solverX");
    const bool ok = cmd.parse(static_cast<int>(args.size()), args.data());
    if (help) *help = !ok;
    return cmd;
}

}  // namespace

TEST_CASE("options are single-dash long options, double dash accepted", "[commandLine]") {
    const auto tmp = std::filesystem::temp_directory_path();
    auto cmd = parsed({"-case", tmp.c_str(), "-threads", "1", "-dry-run", "--dict", "a/b", "-overwrite"});
    CHECK(cmd.caseDir() == std::filesystem::canonical(tmp));
    CHECK(cmd.threads() == 1);
    CHECK(cmd.dryRun());
    CHECK(cmd.option("dict") == std::optional<std::string>("a/b"));
    CHECK(cmd.flag("overwrite"));
    CHECK(cmd.functionObjects());
    CHECK(parsed({"-noFunctionObjects"}).functionObjects() == false);
    CHECK(parsed({}).caseDir() == std::filesystem::current_path());
}

TEST_CASE("bad command lines give clear errors", "[commandLine]") {
    CHECK_THROWS_WITH(parsed({"-cse", "x"}), Catch::Contains("unknown option '-cse'") && Catch::Contains("did you mean '-case'"));
    CHECK_THROWS_WITH(parsed({"-threads", "two"}), Catch::Contains("-threads"));
    CHECK_THROWS_WITH(parsed({"-threads", "0"}), Catch::Contains("-threads"));
    CHECK_THROWS_WITH(parsed({"-case", "/no/such/folder"}), Catch::Contains("/no/such/folder"));
    CHECK_THROWS_WITH(parsed({"-parallel"}), Catch::Contains("not available yet"));
    CHECK_THROWS_WITH(parsed({"stray"}), Catch::Contains("unexpected argument 'stray'"));
    CHECK_THROWS_AS(parsed({"-dict"}), op::InputError);
}

TEST_CASE("the help option prints the sorted options and stops", "[commandLine]") {
    bool help = false;
    parsed({"-help"}, &help);
    CHECK(help);
    op::CommandLine cmd("solverX", "A test application.");
    const std::string u = cmd.usage();
    CHECK(u.find("Usage: solverX [OPTIONS]") != std::string::npos);
    CHECK(u.find("-case <dir>") < u.find("-dry-run"));
    CHECK(u.find("-threads <N>") < u.find("-help"));
}

namespace {
struct Model {
    virtual ~Model() = default;
    virtual int value() const = 0;
};
struct One : Model {
    explicit One(int k) : k_(k) {}
    int value() const override { return k_; }
    int k_;
};
struct Two : Model {
    explicit Two(int k) : k_(k) {}
    int value() const override { return 2 * k_; }
    int k_;
};
using ModelRegistry = op::Registry<Model, int>;
const bool registered = ModelRegistry::add<One>("one") && ModelRegistry::add<Two>("two");
}  // namespace

TEST_CASE("run-time selection picks a model by name and lists the valid ones", "[registry]") {
    REQUIRE(registered);
    const auto d = op::Dictionary::fromString("a { type two; }\nb\n{\n    type tow;\n}\n", "constant/models");
    CHECK(ModelRegistry::select(d.subDict("a"), "type", 21)->value() == 42);
    CHECK(ModelRegistry::names() == std::vector<std::string>{"one", "two"});
    CHECK_THROWS_WITH(ModelRegistry::select(d.subDict("b"), "type", 1),
                      Catch::Contains("constant/models") && Catch::Contains(":4:") && Catch::Contains("tow") &&
                          Catch::Contains("one") && Catch::Contains("two"));
}
