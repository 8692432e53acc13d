// genParticles: fills the regions of system/genParticlesDict with particles (the blockMesh analogue).
// Writes constant/particles/<kind>.vtp (the geometry), constant/particles/particleInfo (regions, counts, spacing),
// 0/<kind>.vtp (geometry and initial fields) and the series files, so ParaView shows the initial state at once.
#include <cstdio>
#include <iostream>

#include "core/app/CommandLine.hpp"
#include "core/app/Log.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/time/Time.hpp"
#include "io/AtomicFile.hpp"
#include "io/case/CaseWriter.hpp"
#include "io/vtk/VtpReader.hpp"
#include "io/vtk/VtpWriter.hpp"
#include "particles/generation/ParticleGenerator.hpp"

namespace {

// A VTK point set: its points, and each point array as a column genParticles checks against the region's kind.
// (read as the case's dimension: a 2D case's own .vtp files are 2D)
template <int Dim>
op::PointSet loadVtkPoints(const std::filesystem::path& file) {
    op::ParticleSet<Dim> set;
    op::readVtp(file, set);
    op::PointSet points;
    points.positions.resize(set.size());
    for (std::size_t i = 0; i < set.size(); ++i)
        points.positions[i] = {set.x(0)[i], set.x(1)[i], Dim == 3 ? set.x(Dim - 1)[i] : 0.0};
    for (const auto& f : set.fields()) {
        if (f.name == "position") continue;
        op::PointSet::Column c{f.name, f.nComp(), {}};
        for (std::size_t i = 0; i < set.size(); ++i)
            for (int k = 0; k < f.nComp(); ++k) c.values.push_back(f(i, k));
        points.fields.push_back(std::move(c));
    }
    return points;
}

template <int Dim>
void report(const op::GeneratedParticles<Dim>& g) {
    std::printf("\n%-20s %-6s %-16s %12s   %s\n", "Region", "kind", "material", "particles", "extent [m]");
    for (const auto& r : g.regions) {
        std::string extent;
        for (int d = 0; d < Dim; ++d) {
            char buf[80];
            std::snprintf(buf, sizeof buf, "%s%c %g..%g", d ? "  " : "", "xyz"[d], r.extentLo[d], r.extentHi[d]);
            extent += buf;
        }
        std::printf("%-20s %-6s %-16s %12zu   %s\n", r.name.c_str(), op::kindName(r.kind), r.material.c_str(), r.count,
                    extent.c_str());
    }
    std::printf("\nTotal: %zu particles (", g.particles.size());
    bool first = true;
    for (int k = 0; k < op::nParticleKinds; ++k) {
        const auto kind = static_cast<op::ParticleKind>(k);
        if (g.particles.count(kind) == 0) continue;
        std::printf("%s%s %zu", first ? "" : ", ", op::kindName(kind), g.particles.count(kind));
        first = false;
    }
    std::printf("), spacing %g, %d wall layers\n\n", g.settings.spacing, g.settings.wallLayers);
    const auto notes = op::movedFaceNotes(g);
    for (const auto& note : notes) std::printf("Note: %s\n", note.c_str());
    if (!notes.empty()) std::printf("\n");
}

template <int Dim>
int generate(const op::CommandLine& cmd, const op::Dictionary& dict, op::VtpFormat format) {
    const auto g = op::generateParticles<Dim>(dict, cmd.caseDir(), loadVtkPoints<Dim>);
    dict.checkUnused({"FoamFile"});
    report(g);
    if (cmd.dryRun()) {
        std::cout << "Dry run: nothing written\n\nEnd\n";
        return 0;
    }
    const auto& ps = g.particles;
    // constant/particles: the geometry alone (positions, ids, kinds, regions, volumes).
    op::ParticleSet<Dim> geometry = ps;
    for (const auto& f : ps.fields())
        if (f.name != "position" && f.name != "volume") geometry.removeField(f.name);
    const auto constantDir = cmd.caseDir() / "constant" / "particles";
    std::filesystem::create_directories(constantDir);
    for (int k = 0; k < op::nParticleKinds; ++k) {
        const auto kind = static_cast<op::ParticleKind>(k);
        std::error_code ec;
        std::filesystem::remove(constantDir / (std::string(op::kindName(kind)) + ".vtp"), ec);
        if (ps.count(kind) == 0) continue;
        op::VtpWriteOptions options;
        options.format = format;
        options.begin = ps.kindBegin(kind);
        options.end = ps.kindEnd(kind);
        op::writeVtp(constantDir / (std::string(op::kindName(kind)) + ".vtp"), geometry, options);
    }
    op::writeFileAtomically(constantDir / "particleInfo", op::particleInfoDictionary(g));
    // 0/: the initial state, the first entry of each series.
    op::CaseWriter<Dim> writer(cmd.caseDir(), format);
    writer.writeFolder("0", 0.0, ps, "", false);
    std::cout << "Wrote constant/particles and 0/\n\nEnd\n";
    return 0;
}

int run(int argc, char** argv) {
    op::CommandLine cmd("genParticles", "Fill the regions of system/genParticlesDict with particles.");
    cmd.addOption("dict", "file", "the generation dictionary (default: system/genParticlesDict)");
    if (!cmd.parse(argc, argv)) return 0;
    op::printBanner(std::cout, cmd);

    std::filesystem::path dictPath = cmd.caseDir() / "system" / "genParticlesDict";
    if (auto d = cmd.option("dict")) dictPath = cmd.caseDir() / *d;  // an absolute *d replaces the case folder
    if (!std::filesystem::is_regular_file(dictPath)) throw op::InputError("cannot find " + dictPath.string());
    const op::Dictionary dict = op::Dictionary::fromFile(dictPath);

    op::VtpFormat format = op::VtpFormat::compressed;
    const auto controlDict = cmd.caseDir() / "system" / "controlDict";
    if (std::filesystem::is_regular_file(controlDict)) {
        const auto cd = op::Dictionary::fromFile(controlDict);
        const op::KeyReference& keys = op::controlDictKeys();
        format = op::vtpFormat(keys.choice(cd, "writeFormat") == "binary", keys.get<bool>(cd, "writeCompression"));
    }
    return op::readDimension(dict) == 2 ? generate<2>(cmd, dict, format) : generate<3>(cmd, dict, format);
}

}  // namespace

int main(int argc, char** argv) {
    return op::runGuarded([&] { return run(argc, argv); });
}
