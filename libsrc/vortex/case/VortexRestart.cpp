#include "vortex/case/VortexRestart.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/Error.hpp"
#include "io/vtk/VtpReader.hpp"
#include "particles/ParticleSet.hpp"

namespace op::vortex {

namespace {

std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string exact(const Vec2& v) {
    return "(" + exact(v.x()) + " " + exact(v.y()) + ")";
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
    throw InputError(file.string() + ": " + what);
}

// A .vtp of the restart folder with the named scalar fields; a missing or damaged file is the user's input.
ParticleSet<2> readStateFile(const std::filesystem::path& file, const std::vector<std::string>& fields,
                             const std::string& purpose) {
    if (!std::filesystem::is_regular_file(file))
        fail(file, "missing: a vortexPlate restart folder holds " + purpose +
                       " in it; restart from a folder vortexPlate wrote, or from time 0");
    ParticleSet<2> set;
    try {
        readVtp(file, set);
    } catch (const InputError&) {
        throw;
    } catch (const FatalError& e) {
        throw InputError(std::string(e.what()) + ": the restart folder is damaged; restart from another time folder");
    }
    for (const std::string& name : fields) {
        const Field* f = set.findField(name);
        if (!f || f->type != FieldType::scalar) fail(file, "no scalar point field '" + name + "'");
    }
    for (std::size_t k = 0; k < set.size(); ++k)
        if (set.ids()[k] != static_cast<std::int64_t>(k))
            fail(file, "point " + std::to_string(k) + " has the id " + std::to_string(set.ids()[k]) +
                           ": the points must be in the order vortexPlate wrote them (ids 0, 1, 2, ...)");
    return set;
}

void checkFinite(const std::filesystem::path& file, const std::string& what, std::size_t k, double v) {
    if (!std::isfinite(v)) fail(file, what + " of point " + std::to_string(k) + " is not finite");
}

}  // namespace

bool startsFromTimeFolder(const Time& time) {
    const auto folder = time.caseDir() / time.startTimeName();
    if (std::filesystem::is_regular_file(folder / "uniform" / "time")) return true;
    if (time.startTime() != 0.0)
        throw InputError(time.controlDictPath().string() + ": the run starts at time " + time.startTimeName() +
                         " but " + (folder / "uniform" / "time").string() +
                         " is missing: vortexPlate starts from rest at time 0 or continues from a time folder it "
                         "wrote (startFrom latestTime, or startTime with the time of such a folder)");
    return false;
}

std::string vortexFlowDictionary(const VortexFlow& flow, const std::string& timeName) {
    const VortexFlowState s = flow.state();
    std::ostringstream os;
    os << "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n    location    \"" << timeName
       << "/uniform\";\n    object      vortexFlow;\n}\n\n";
    os << "// The vortex flow's state besides the blobs (vortexElements.vtp) and the free surface (freeSurface.vtp)\n"
          "// for an exact restart: the force is the change of impulse over a step.\n";
    os << "time                " << exact(s.time) << ";\n";
    os << "elements            " << s.blobs.size() << ";\n";
    os << "bodyPanels          " << flow.potential().size() << ";\n";
    os << "surfacePanels       " << (flow.freeSurface() ? flow.freeSurface()->surfacePanels() : 0) << ";\n";
    os << "haveImpulse         " << (s.haveImpulse ? "true" : "false") << ";\n";
    os << "impulse             " << exact(s.impulse) << ";   // [kg/s per m] at impulseTime\n";
    os << "impulseTime         " << exact(s.impulseTime) << ";\n";
    os << "force               " << exact(s.force) << ";   // [N/m] at forceTime\n";
    os << "forceTime           " << exact(s.forceTime) << ";\n";
    os << "angularImpulse      " << exact(s.angularImpulse)
       << ";   // [kg m/s per m] at impulseTime, about the origin\n";
    os << "moment              " << exact(s.moment) << ";   // [N m/m] at forceTime, about the body's centre\n";
    os << "pressureForceAtStart " << exact(s.pressureForceAtStart)
       << ";   // [N/m] by pressure integration, at impulseTime\n";
    os << "pressureForce       " << exact(s.pressureForce) << ";   // [N/m] the same at forceTime\n";
    os << "pressureForceSamples " << s.pressureForceSamples << ";\n";
    os << "sheetCirculation    " << exact(s.sheetCirculation) << ";\n";
    os << "released            " << exact(s.lastCreation.released) << ";\n";
    os << "kelvinCorrection    " << exact(s.lastCreation.kelvinCorrection) << ";\n";
    os << "cornerCirculation   " << exact(s.lastCreation.cornerCirculation) << ";\n";
    os << "bodyVorticity       " << exact(s.lastCreation.bodyVorticity)
       << ";   // 2 Omega A at the last release: the blobs' part in the water is minus it\n";
    os << "interiorCirculation " << exact(s.lastCreation.interiorCirculation)
       << ";   // the blobs' circulation behind the wall then\n";
    os << "diffusionSteps      " << s.diffusionSteps << ";   // particleStrengthExchange remeshes by this count\n";
    os << "surfaceSteps        " << s.surface.steps << ";   // the nonlinear free surface is smoothed by this count\n";
    if (flow.motion().responds()) {
        os << "// the free body's motion over the last step: constant acceleration from bodySegmentStart\n";
        os << "bodySegmentStart    " << exact(s.bodySegment.start) << ";\n";
        os << "bodyPosition        " << exact(s.bodySegment.position) << ";   // [m] at bodySegmentStart\n";
        os << "bodyVelocity        " << exact(s.bodySegment.velocity) << ";   // [m/s]\n";
        os << "bodyAcceleration    " << exact(s.bodySegment.acceleration) << ";   // [m/s^2]\n";
    }
    return os.str();
}

VortexFlowState readVortexRestart(const Time& time, const VortexFlow& flow) {
    const auto folder = time.caseDir() / time.startTimeName();
    VortexFlowState s;

    // uniform/vortexFlow first: it says what the other files must hold
    const auto uniformFile = folder / "uniform" / "vortexFlow";
    if (!std::filesystem::is_regular_file(uniformFile))
        fail(uniformFile,
             "missing: the vortex flow's state of the restart folder (the impulse the next force is "
             "differenced from); restart from a folder vortexPlate wrote, or from time 0");
    const Dictionary d = Dictionary::fromFile(uniformFile);
    s.time = d.get<double>("time");
    if (s.time != time.value())
        d.failAt("time", "the state's time " + exact(s.time) + " differs from the value " + exact(time.value()) +
                             " in " + (folder / "uniform" / "time").string());
    const auto elements = d.get<std::size_t>("elements");
    const int bodyPanels = d.get<int>("bodyPanels");
    if (bodyPanels != flow.potential().size())
        d.failAt("bodyPanels", "the restart state's body has " + std::to_string(bodyPanels) +
                                   " panels, constant/bodyProperties gives " + std::to_string(flow.potential().size()));
    const int surfacePanels = d.get<int>("surfacePanels");
    const int caseSurfacePanels = flow.freeSurface() ? flow.freeSurface()->surfacePanels() : 0;
    if (surfacePanels != caseSurfacePanels)
        d.failAt("surfacePanels", "the restart state has " + std::to_string(surfacePanels) +
                                      " free-surface panels, system/vortexSchemes freeSurface gives " +
                                      std::to_string(caseSurfacePanels) +
                                      (flow.freeSurface() ? "" : " (type none: unbounded fluid)"));
    s.haveImpulse = d.get<bool>("haveImpulse");
    s.impulse = d.get<Vec2>("impulse");
    s.impulseTime = d.get<double>("impulseTime");
    s.force = d.get<Vec2>("force");
    s.forceTime = d.get<double>("forceTime");
    // absent from folders written before the moment was computed
    s.angularImpulse = d.getOrDefault<double>("angularImpulse", 0.0);
    s.moment = d.getOrDefault<double>("moment", 0.0);
    // absent from folders written before the pressure-integration force (its first row after such a restart is nan)
    s.pressureForceAtStart = d.getOrDefault<Vec2>("pressureForceAtStart", Vec2::Zero());
    s.pressureForce = d.getOrDefault<Vec2>("pressureForce", Vec2::Zero());
    s.pressureForceSamples = d.getOrDefault<int>("pressureForceSamples", 0, atLeast(0));
    s.sheetCirculation = d.get<double>("sheetCirculation");
    s.lastCreation.released = d.get<double>("released");
    s.lastCreation.kelvinCorrection = d.get<double>("kelvinCorrection");
    s.lastCreation.cornerCirculation = d.get<double>("cornerCirculation");
    // absent from folders written before a turning body could shed (zero for any other)
    s.lastCreation.bodyVorticity = d.getOrDefault<double>("bodyVorticity", 0.0);
    s.lastCreation.interiorCirculation = d.getOrDefault<double>("interiorCirculation", 0.0);
    // absent from folders written before the count was kept, all by models that need no count
    s.diffusionSteps = d.getOrDefault<long>("diffusionSteps", 0, atLeast(0));
    s.surface.steps = d.getOrDefault<long>("surfaceSteps", 0, atLeast(0));
    if (flow.motion().responds()) {
        if (!d.found("bodyPosition"))
            fail(uniformFile, "has no bodyPosition: it was written by a run whose body moved by a prescribed law, "
                              "and constant/bodyProperties now makes it free; restart that run with its own motion, "
                              "or start the free body from time 0");
        s.bodySegment.start = d.get<double>("bodySegmentStart");
        s.bodySegment.position = d.get<Vec2>("bodyPosition");
        s.bodySegment.velocity = d.get<Vec2>("bodyVelocity");
        s.bodySegment.acceleration = d.get<Vec2>("bodyAcceleration");
    }
    d.checkUnused();

    const auto elementsFile = folder / "vortexElements.vtp";
    const ParticleSet<2> blobs = readStateFile(elementsFile, {"circulation", "core"}, "the vortex elements");
    if (blobs.size() != elements)
        fail(elementsFile, "holds " + std::to_string(blobs.size()) + " vortex elements, " + uniformFile.string() +
                               " says " + std::to_string(elements));
    const Field& circulation = blobs.field("circulation");
    const Field& core = blobs.field("core");
    for (std::size_t k = 0; k < blobs.size(); ++k) {
        const Vec2 x = blobs.position(k);
        checkFinite(elementsFile, "the position", k, x.x());
        checkFinite(elementsFile, "the position", k, x.y());
        checkFinite(elementsFile, "the circulation", k, circulation(k));
        if (!(core(k) > 0.0) || !std::isfinite(core(k)))
            fail(elementsFile, "the core of point " + std::to_string(k) + " is " + exact(core(k)) + ", not > 0");
        s.blobs.add(x, circulation(k), core(k));
    }

    const auto surfaceFile = folder / "freeSurface.vtp";
    if (flow.freeSurface()) {
        const ParticleSet<2> surface = readStateFile(surfaceFile, {"eta", "potential"}, "the free surface's state");
        if (static_cast<int>(surface.size()) != caseSurfacePanels)
            fail(surfaceFile, "holds " + std::to_string(surface.size()) +
                                  " free-surface panels, system/vortexSchemes freeSurface gives " +
                                  std::to_string(caseSurfacePanels));
        s.surface.eta.resize(caseSurfacePanels);
        s.surface.potential.resize(caseSurfacePanels);
        for (int i = 0; i < caseSurfacePanels; ++i) {
            s.surface.eta[i] = surface.field("eta")(i);
            s.surface.potential[i] = surface.field("potential")(i);
            checkFinite(surfaceFile, "eta", i, s.surface.eta[i]);
            checkFinite(surfaceFile, "the potential", i, s.surface.potential[i]);
        }
    } else if (std::filesystem::exists(surfaceFile)) {
        fail(surfaceFile,
             "the restart folder holds a free surface, but system/vortexSchemes has freeSurface "
             "type none (unbounded fluid): a run cannot continue without its free surface");
    }
    return s;
}

}  // namespace op::vortex
