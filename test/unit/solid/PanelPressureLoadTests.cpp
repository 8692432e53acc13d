// A recorded panel pressure on a 2D solid (PanelPressureLoad.hpp): every panel's force reaches the particles whole,
// whether its panels are shorter or longer than the particles' spacing; the record is interpolated in time, ramped
// and held as asked, the frame's inertia added; a solid that does not go round the contour, a held time outside
// the record and a malformed record are refused with their cause.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/Error.hpp"
#include "solid/PanelPressureLoad.hpp"

using namespace op;
namespace fs = std::filesystem;

namespace {

constexpr double dx = 0.005, width = 0.2, thick = 0.02, rhoS = 7850;

struct Panel {
    Vec<2> start, end;
};

// A rectangle width x thick round the origin, counter-clockwise: faces of uneven panels (some below dx, some
// above), one panel per end.
std::vector<Panel> contour() {
    std::vector<double> cuts{-0.1, -0.097, -0.09, -0.06, -0.05, -0.002, 0.0, 0.031, 0.08, 0.099, 0.1};
    std::vector<Panel> panels;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) panels.push_back({{cuts[k], -0.01}, {cuts[k + 1], -0.01}});
    panels.push_back({{0.1, -0.01}, {0.1, 0.01}});
    for (std::size_t k = cuts.size() - 1; k > 0; --k) panels.push_back({{cuts[k], 0.01}, {cuts[k - 1], 0.01}});
    panels.push_back({{-0.1, 0.01}, {-0.1, -0.01}});
    return panels;
}

double pressure(std::size_t j, double t) {
    return 1000.0 * std::sin(0.7 * j + 1.0) + 300.0 * t * j;
}

// Writes a record of two rows (t = 1 and 3) in vortexPlate's layout; returns its path.
fs::path writeRecord(const std::string& name, const std::vector<Panel>& panels) {
    const fs::path file = fs::temp_directory_path() / ("opPanelLoad_" + name + std::to_string(::getpid()) + ".dat");
    std::ofstream out(file);
    out.precision(17);
    out << "# panelPressure: test\n";
    auto line = [&](const char* label, auto f) {
        out << "# " << label;
        for (const Panel& p : panels) out << '\t' << f(p);
        out << '\n';
    };
    auto normal = [](const Panel& p) {
        const Vec<2> t = (p.end - p.start).normalized();
        return Vec<2>(t.y(), -t.x());  // outward for a counter-clockwise contour
    };
    line("x[m]", [](const Panel& p) { return 0.5 * (p.start + p.end).x(); });
    line("z[m]", [](const Panel& p) { return 0.5 * (p.start + p.end).y(); });
    line("nx", [&](const Panel& p) { return normal(p).x(); });
    line("nz", [&](const Panel& p) { return normal(p).y(); });
    line("length[m]", [](const Panel& p) { return (p.end - p.start).norm(); });
    out << "# time[s]\tax\taz\tp...\n";
    for (const double t : {1.0, 3.0}) {
        out << t << "\t0\t" << -0.5 * t;
        for (std::size_t j = 0; j < panels.size(); ++j) out << '\t' << pressure(j, t);
        out << '\n';
    }
    return file;
}

// The plate as particles at cell centres, shifted by origin, region 0 (and region 1 left of x = xCut).
ParticleSet<2> plate(const Vec<2>& origin, double xCut = -1) {
    ParticleSet<2> p;
    std::int64_t id = 0;
    for (int i = 0; i < static_cast<int>(std::lround(width / dx)); ++i)
        for (int j = 0; j < static_cast<int>(std::lround(thick / dx)); ++j)
            p.append(origin + Vec<2>(-0.5 * width + (i + 0.5) * dx, -0.5 * thick + (j + 0.5) * dx), ParticleKind::solid,
                     1000 + 7 * id++);
    p.addField("mass", FieldType::scalar, rhoS * dx * dx);
    p.addField("externalForce", FieldType::vector);
    p.addIntField("region", 0);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.x(0)[i] - origin.x() < xCut) p.intField("region").values[i] = 1;
    return p;
}

Vec<2> total(const ParticleSet<2>& p) {
    Vec<2> f = Vec<2>::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) f += vectorAt<2>(p.field("externalForce"), i);
    return f;
}

PanelPressureLoad load(const fs::path& file, const std::string& keys,
                       const std::vector<std::string>& regions = {"plate"}) {
    const Dictionary d = Dictionary::fromString("type panelPressure; file \"" + file.string() + "\"; " + keys,
                                                "constant/solidProperties");
    return PanelPressureLoad("vortex", d, fs::temp_directory_path(), regions);
}

}  // namespace

TEST_CASE("panelPressure load: every panel's force reaches the solid whole, interpolated, ramped and held",
          "[solid][loads]") {
    const auto panels = contour();
    const fs::path file = writeRecord("whole", panels);
    auto resultant = [&](double t) {
        Vec<2> f = Vec<2>::Zero();
        for (std::size_t j = 0; j < panels.size(); ++j) {
            const Vec<2> s = panels[j].end - panels[j].start;
            f -= pressure(j, t) * Vec<2>(s.y(), -s.x());  // -p n l
        }
        return f;
    };
    const Vec<2> origin(0.3, -1.2);
    ParticleSet<2> p = plate(origin);
    const double mass = rhoS * width * thick;

    PanelPressureLoad following = load(file, "origin (0.3 -1.2); frameInertia no;");
    following.attach(p, dx);
    CHECK(following.loadedParticles() == 2 * 40 + 2 * 2);  // both faces' rows and the ends' middle particles
    following.addTo(2.0, p);                               // the middle of the record: the mean of its two rows
    const Vec<2> expected = 0.5 * (resultant(1.0) + resultant(3.0));
    CHECK(total(p).x() == Approx(expected.x()).margin(1e-10 * expected.norm()));
    CHECK(total(p).y() == Approx(expected.y()).margin(1e-10 * expected.norm()));

    // held at t = 3 and ramped over 4 s: at 2 s half of the load, with the frame's inertia -M a_z (a_z = -1.5)
    for (auto& c : p.field("externalForce").comp) std::fill(c.begin(), c.end(), 0.0);
    PanelPressureLoad held = load(file, "origin (0.3 -1.2); time 3; ramp 4;");
    held.attach(p, dx);
    held.addTo(2.0, p);
    const Vec<2> heldLoad = 0.5 * (resultant(3.0) + Vec<2>(0, 1.5 * mass));
    CHECK(total(p).x() == Approx(heldLoad.x()).margin(1e-10 * heldLoad.norm()));
    CHECK(total(p).y() == Approx(heldLoad.y()).margin(1e-10 * heldLoad.norm()));

    // a restart reads positions and displacements with the run's round-off in them: reference positions off by
    // 1e-15 m give the same shares, and so the same loads, to the bit (the corner particles lie as near one face as
    // the other: the round-off alone would choose the face)
    {
        ParticleSet<2> exact = plate(Vec<2>::Zero()), off = plate(Vec<2>::Zero());
        for (std::size_t i = 0; i < off.size(); ++i) off.x(0)[i] += 1e-15, off.x(1)[i] -= 1e-15;
        PanelPressureLoad a = load(file, "time 3;"), b = load(file, "time 3;");
        a.attach(exact, dx);
        b.attach(off, dx);
        a.addTo(2.0, exact);
        b.addTo(2.0, off);
        for (std::size_t i = 0; i < exact.size(); ++i)
            for (int d = 0; d < 2; ++d) CHECK(off.field("externalForce")(i, d) == exact.field("externalForce")(i, d));
    }

    // the clock past the record's end stops the run with the load's name and the record's span
    CHECK_THROWS_WITH(following.addTo(3.5, p),
                      Catch::Contains("load 'vortex'") && Catch::Contains("outside the record"));
    fs::remove(file);
}

TEST_CASE("panelPressure load: a solid short of the contour, a time outside the record and bad records are refused",
          "[solid][loads]") {
    const auto panels = contour();
    const fs::path file = writeRecord("refused", panels);
    // only the region right of x = -0.05 is loaded: the left part of the contour has no particle
    ParticleSet<2> p = plate(Vec<2>::Zero(), -0.05);
    PanelPressureLoad part = load(file, "regions (plate);", {"plate", "rest"});
    CHECK_THROWS_WITH(part.attach(p, dx), Catch::Contains("must go round the whole body"));
    // the contour somewhere else than the solid
    PanelPressureLoad away = load(file, "origin (5 5);");
    CHECK_THROWS_WITH(away.attach(p, dx), Catch::Contains("is origin the body's centre"));
    CHECK_THROWS_WITH(load(file, "time 5;"), Catch::Contains("time") && Catch::Contains("covers t = "));
    CHECK_THROWS_WITH(load(file, "regions (plates);"), Catch::Contains("no solid region 'plates'"));
    CHECK_THROWS_WITH(load(fs::temp_directory_path() / "noSuchRecord.dat", ""), Catch::Contains("cannot read"));
    // a row short of a pressure names the file and its line
    { std::ofstream(file, std::ios::app) << "5\t0\t0\t1\t2\n"; }
    CHECK_THROWS_WITH(load(file, ""), Catch::Contains(file.string() + ":10:") && Catch::Contains("pressures expected"));
    fs::remove(file);
}
