#include "vortex/case/VortexCase.hpp"

#include "vortex/case/VortexKeys.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/Error.hpp"
#include "vortex/diffusion/Diffusion.hpp"
#include "vortex/diffusion/ParticleStrengthExchange.hpp"
#include "vortex/motion/FreeHeave.hpp"

namespace op::vortex {

namespace {

Dictionary readFile(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file)) throw InputError(file.string() + ": file not found");
    return Dictionary::fromFile(file);
}

// The body's extent over its whole motion must stay in the water, below the vortex elements' clearance under the
// still-water line (else blobs released above it would be put back into it), inside the walls and off the bottom:
// checked before a run, so that an impossible amplitude is refused before any output is written.
// Without vorticity creation no vortex element exists, and only the still-water line itself bounds the body.
void checkBodyStaysInTank(const BodyContour& contour, const BodyMotion& motion, const FreeSurface& surface,
                          bool releasesVortices, const Dictionary& motionDict) {
    double top = -1e300, bottom = 1e300, side = 0.0;
    for (const Panel& p : contour.panels)
        for (const Vec2& x : {p.start, p.end}) {
            top = std::max(top, x.y());
            bottom = std::min(bottom, x.y());
            side = std::max(side, std::abs(x.x()));
        }
    if (motion.rotates()) {  // any angle: the circle through the body's farthest point
        double radius = 0.0;
        for (const Panel& p : contour.panels) radius = std::max({radius, p.start.norm(), p.end.norm()});
        top = side = radius;
        bottom = -radius;
    }
    const Vec2 mean = motion.meanPosition(), excursion = motion.excursion();
    const double highest = mean.y() + excursion.y() + top, lowest = mean.y() - excursion.y() + bottom;
    const double clearance = releasesVortices ? surface.vortexClearance() : 0.0;
    const double ceiling = -clearance;
    const std::string below =
        releasesVortices ? "the vortex elements' clearance under the still-water line" : "the still-water line";
    const Tank& tank = surface.tank();
    auto metres = [](double v) { return std::to_string(v) + " m"; };
    if (mean.y() + top >= ceiling)
        motionDict.failAt("submergence", "the body's top at its mean position, z = " + metres(mean.y() + top) +
                                             ", is not below " + below + ", z = " + metres(ceiling) +
                                             (releasesVortices ? " (freeSurface/vortexClearance)" : ""));
    if (highest >= ceiling)
        motionDict.failAt(
            excursion.y() > 0.0 ? "amplitude" : "submergence",
            "the body's top would rise to z = " + metres(highest) + ", above z = " + metres(ceiling) +
                (releasesVortices
                     ? " (the still-water line less freeSurface/vortexClearance " + metres(surface.vortexClearance()) +
                           "): the plate would leave the water or bury the vortex elements above it"
                     : " (the still-water line): the plate would leave the water") +
                "; keep the amplitude below " + metres(ceiling - mean.y() - top) + " at this submergence" +
                (releasesVortices ? ", or reduce vortexClearance in system/vortexSchemes" : ""));
    if (lowest <= -tank.depth)
        motionDict.failAt(excursion.y() > 0.0 ? "amplitude" : "submergence",
                          "the body's bottom would reach z = " + metres(lowest) + ", the tank is " +
                              metres(tank.depth) + " deep (freeSurface/depth)");
    if (std::abs(mean.x()) + excursion.x() + side >= 0.5 * tank.length)
        motionDict.failAt("amplitude", "the body would reach the tank's end walls at x = +-" +
                                           metres(0.5 * tank.length) + " (freeSurface/length)");
}

}  // namespace

const KeyReference& bodyPropertiesKeys() {
    static const KeyReference& reference = []() -> const KeyReference& {
        std::vector<KeyDescription> keys{
            {.name = "body", .type = "dictionary", .meaning = "the body's shape, centred on the origin"},
            {.name = "body/type",
             .type = "word",
             .example = "flatPlate",
             .choices = {"circle", "flatPlate"},
             .meaning = "flatPlate: a plate with rounded ends (the seed's); circle: a cylinder"},
        };
        for (auto* part : {&flatPlateKeys, &circleKeys, &bodyMotionKeys})
            for (KeyDescription& k : (*part)()) keys.push_back(std::move(k));
        return KeyReference::add({
            .name = "bodyProperties",
            .file = "constant/bodyProperties",
            .summary = "The body and its motion",
            .usedBy = {"vortexPlate"},
            .keys = std::move(keys),
            .reader =
                [](const Dictionary& d) {
                    (void)selectBodyShape(d.subDict("body"));
                    (void)selectBodyMotion(d.subDict("motion"));
                },
        });
    }();
    return reference;
}

const KeyReference& vortexFluidPropertiesKeys() {
    static const KeyReference& reference = KeyReference::add({
        .name = "vortexFluidProperties",
        .file = "constant/fluidProperties",
        .summary = "vortexPlate's water",
        .usedBy = {"vortexPlate"},
        .keys =
            {
                {.name = "rho",
                 .type = "scalar",
                 .example = "1000",
                 .range = Range{0.0, 1e5, false, true},
                 .units = "kg/m^3",
                 .meaning = "the density (a dimension set before the value is checked; above 1e5, four times the "
                            "densest metal's, is a typo)"},
                {.name = "nu",
                 .type = "scalar",
                 .example = "1e-6",
                 .range = atLeast(0),
                 .units = "m^2/s",
                 .meaning = "the kinematic viscosity the diffusion spreads vorticity with (0: inviscid)"},
            },
        .reader = [](const Dictionary& d) { (void)readVortexFluid(d); },
    });
    return reference;
}

namespace {

const bool described = (bodyPropertiesKeys(), vortexFluidPropertiesKeys(), vortexSchemesKeys(), true);

}  // namespace

const KeyReference& vortexSchemesKeys() {
    static const KeyReference& reference = [] {
        std::vector<KeyDescription> keys;
        for (auto* part : {&summationKeys, &vorticityCreationKeys, &diffusionKeys})
            for (KeyDescription& k : (*part)()) keys.push_back(std::move(k));
        keys.push_back({.name = "nascentCore",
                        .type = "scalar",
                        .example = "0.04",
                        .range = greaterThan(0),
                        .units = "m",
                        .meaning = "the released blobs' core sigma_0, about the mean face panel length"});
        keys.push_back({.name = "releaseHeight",
                        .type = "scalar",
                        .example = "0.02",
                        .units = "m",
                        .meaning = "sheet blobs are released this far above their panel (default: nascentCore; > 0)",
                        .optional = true});
        keys.push_back({.name = "interiorVorticity",
                        .type = "word",
                        .fallback = "exclude",
                        .choices = {"exclude", "include"},
                        .meaning = "the impulse without (exclude) or with (include, builds before 2026-12-17) the "
                                   "part of the blobs' vorticity that lies behind the wall, inside the body"});
        keys.push_back({.name = "pressureForce",
                        .type = "word",
                        .fallback = "none",
                        .choices = {"none", "bernoulliFunction"},
                        .meaning = "bernoulliFunction: also the force by pressure integration with the vorticity "
                                   "(force.dat's FzPressure; unbounded fluid, a body that does not turn)"});
        for (auto* part : {&freeSurfaceKeys, &mergingKeys, &vorticityGridKeys})
            for (KeyDescription& k : (*part)()) keys.push_back(std::move(k));
        return KeyReference::add({
            .name = "vortexSchemes",
            .file = "system/vortexSchemes",
            .summary = "The vortex method's numerics: summation, vorticity creation, diffusion, free surface, output",
            .usedBy = {"vortexPlate"},
            .keys = std::move(keys),
            .reader = [](const Dictionary& d) { (void)readVortexSchemes(d); },
        });
    }();
    return reference;
}

VortexSchemes readVortexSchemes(const Dictionary& schemes) {
    const KeyReference& keys = vortexSchemesKeys();
    VortexSchemes s;
    s.summation = selectVelocitySummation(keys.subDict(schemes, "summation"));
    s.creation = selectVorticityCreation(keys.subDict(schemes, "vorticityCreation"));
    s.diffusion = selectDiffusion(keys.subDict(schemes, "diffusion"));
    s.core = keys.get<double>(schemes, "nascentCore");
    s.releaseHeight = keys.getOr<double>(schemes, "releaseHeight", s.core, greaterThan(0.0));
    s.freeSurface = selectFreeSurface(keys.subDict(schemes, "freeSurface"));
    // the impulse without (exclude) or with (include, the earlier builds) the blobs' vorticity inside the body
    s.excludeInteriorVorticity = keys.choice(schemes, "interiorVorticity") == "exclude";
    // the force by pressure integration beside the impulse force (BernoulliPressure.hpp): a diagnostic that costs
    // one more back-substitution and a panels x elements sum per step
    s.pressureForce = keys.choice(schemes, "pressureForce") == "bernoulliFunction";
    if (const Dictionary* m = keys.subDictPtr(schemes, "merging")) s.merging = std::make_unique<BlobMerging>(*m);
    if (const Dictionary* g = keys.subDictPtr(schemes, "vorticityGrid")) s.grid = VorticityGrid::fromDictionary(*g);
    return s;
}

VortexFlowParameters readVortexFluid(const Dictionary& fluid) {
    VortexFlowParameters p;
    p.rho = vortexFluidPropertiesKeys().getDimensioned(fluid, "rho", DimensionSet(1, -3, 0, 0, 0, 0, 0));
    p.nu = vortexFluidPropertiesKeys().getDimensioned(fluid, "nu", DimensionSet(0, 2, -1, 0, 0, 0, 0));
    return p;
}

VortexCase readVortexCase(const std::filesystem::path& caseDir, double startTime) {
    const Dictionary fluid = readFile(caseDir / "constant" / "fluidProperties");
    const Dictionary body = readFile(caseDir / "constant" / "bodyProperties");
    const Dictionary schemes = readFile(caseDir / "system" / "vortexSchemes");

    VortexFlowParameters p = readVortexFluid(fluid);

    auto shape = selectBodyShape(body.subDict("body"));
    auto motion = selectBodyMotion(body.subDict("motion"));
    VortexSchemes chosen = readVortexSchemes(schemes);
    auto summation = std::move(chosen.summation);
    auto creation = std::move(chosen.creation);
    auto diffusion = std::move(chosen.diffusion);
    p.core = chosen.core;
    p.releaseHeight = chosen.releaseHeight;
    auto freeSurface = std::move(chosen.freeSurface);
    p.excludeInteriorVorticity = chosen.excludeInteriorVorticity;
    p.pressureForce = chosen.pressureForce;
    if (p.pressureForce && freeSurface)
        schemes.failAt("pressureForce",
                       "bernoulliFunction is for unbounded fluid (freeSurface { type none; }); "
                       "under a free surface use none");
    if (p.pressureForce && motion->rotates())
        schemes.failAt("pressureForce", "bernoulliFunction is for a body that does not turn; with roll use none");
    // merged blobs leave the remeshing lattice and grow their cores: the two do not mix
    if (chosen.merging && dynamic_cast<const ParticleStrengthExchange*>(diffusion.get()))
        schemes.failAt("merging",
                       "merging does not mix with particleStrengthExchange diffusion (it moves blobs off "
                       "the remeshing lattice and grows their cores); remove merging or use coreSpreading");
    std::unique_ptr<BlobMerging> merging = std::move(chosen.merging);
    std::optional<VorticityGrid> grid = std::move(chosen.grid);

    fluid.checkUnused();
    body.checkUnused();
    schemes.checkUnused();

    BodyContour contour = shape->contour();
    std::ostringstream s;
    s << "Body: " << contour.description << "\n"
      << "Vorticity creation: " << schemes.subDict("vorticityCreation").get<std::string>("type")
      << ", diffusion: " << schemes.subDict("diffusion").get<std::string>("type")
      << ", summation: " << schemes.subDict("summation").get<std::string>("type") << "\n"
      << "rho " << p.rho << " kg/m^3, nu " << p.nu << " m^2/s, nascent core " << p.core << " m, release height "
      << p.releaseHeight << " m";
    if (!motion->responds()) s << ", motion period " << motion->period() << " s";
    s << "\n";
    if (freeSurface) {
        const Tank& tank = freeSurface->tank();
        s << (freeSurface->nonlinear() ? "Nonlinear" : "Linear") << " free surface: tank " << tank.length << " m x "
          << tank.depth << " m, " << tank.surfacePanels << " surface panels, "
          << tank.panels.size() - tank.surfacePanels << " wall and bottom panels, g " << freeSurface->g()
          << " m/s^2, body condition at its " << (freeSurface->bodyAtMeanPosition() ? "mean" : "moving") << " position";
        if (freeSurface->nonlinear())
            s << ", smoothed every " << freeSurface->smoothingInterval() << " steps (0: never)";
        s << "\n";
    } else {
        s << "Unbounded fluid (freeSurface none)\n";
    }
    if (const auto* pse = dynamic_cast<const ParticleStrengthExchange*>(diffusion.get())) {
        const ExchangeSettings& e = pse->settings();
        s << "Particle strength exchange: area (" << e.spacing << " m)^2 per element; ";
        if (e.remeshInterval > 0)
            s << "remeshing every " << e.remeshInterval << " steps onto a lattice of " << e.spacing << " m, cores "
              << e.coreRatio * e.spacing << " m, lattice points below " << e.dropThreshold
              << " of the largest |Gamma| dropped\n";
        else
            s << "no remeshing (remeshInterval 0)\n";
    }
    if (merging)
        s << "Merging: blobs of one sign closer than " << merging->separation() << " of their mean core, beyond "
          << merging->bodyDistance() << " m of the body\n";
    else
        s << "No merging (no merging in system/vortexSchemes)\n";
    s << "Force: "
      << (freeSurface && freeSurface->bodyAtMeanPosition() ? "the linear pressure integral (acceleration potential)"
          : p.excludeInteriorVorticity                     ? "impulse of the vorticity in the water"
                                                           : "impulse of all vorticity (interiorVorticity "
                                                             "include)")
      << (p.pressureForce
              ? "; and by pressure integration (pressureForce bernoulliFunction, columns FxPressure FzPressure)"
              : "")
      << "\n";
    s << (grid ? grid->description() : "No vorticity grid (no vorticityGrid in system/vortexSchemes)") << "\n";
    VortexCase c;
    const bool releases = creation->releases();
    c.flow = std::make_unique<VortexFlow>(std::move(contour), std::move(motion), std::move(summation),
                                          std::move(creation), std::move(diffusion), p, startTime);
    try {
        c.flow->setFreeSurface(std::move(freeSurface));
    } catch (const InputError& e) {
        schemes.subDict("freeSurface").failAt("bodyPosition", e.what());
    }
    c.flow->setMerging(std::move(merging));
    // after the flow's set-up: a free body's excursion bound needs the added mass the flow gives it
    if (c.flow->freeSurface())
        checkBodyStaysInTank(c.flow->potential().contour(), c.flow->motion(), *c.flow->freeSurface(), releases,
                             body.subDict("motion"));
    if (const auto* free = dynamic_cast<const FreeHeave*>(&c.flow->motion())) {
        const FreeHeaveProperties& f = free->properties();
        s << "Free heave on a spring: mass " << f.mass << " kg/m, stiffness " << f.stiffness << " N/m^2, damping "
          << f.damping << " N s/m^2; added mass taken out of the force " << free->addedMass() << " kg/m ("
          << (c.flow->freeSurface() ? "the tank's, the surface held at Phi = 0" : "the panel method's")
          << "): natural period " << free->period() << " s without vorticity; rest at z = "
          << f.equilibrium << " m, start " << f.initialDisplacement << " m from it at " << f.initialVelocity
          << " m/s\n";
    }
    c.grid = std::move(grid);
    c.summary = s.str();
    return c;
}

}  // namespace op::vortex
