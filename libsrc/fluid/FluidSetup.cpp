#include "fluid/FluidSetup.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "particles/kernels/KernelSelection.hpp"

namespace op {

namespace {

Dictionary readRequired(const std::filesystem::path& file, const std::string& what) {
    if (!std::filesystem::is_regular_file(file)) throw InputError("cannot find " + file.string() + " (" + what + ")");
    return Dictionary::fromFile(file);
}

}  // namespace

FluidCaseDictionaries FluidCaseDictionaries::read(const std::filesystem::path& caseDir) {
    FluidCaseDictionaries d;
    d.g = readRequired(caseDir / "constant" / "g", "gravity: value (0 -9.81);");
    d.fluidProperties = readRequired(caseDir / "constant" / "fluidProperties", "rho0, c0, equation of state");
    d.sphSchemes = readRequired(caseDir / "system" / "sphSchemes", "kernel, diffusion, viscosity, integrator");
    return d;
}

void FluidCaseDictionaries::checkUnused() const {
    g.checkUnused({"FoamFile", "dimensions"});
    fluidProperties.checkUnused({"FoamFile"});
    sphSchemes.checkUnused({"FoamFile"});
}

const KeyReference& gravityKeys() {
    static const KeyReference& reference = KeyReference::add({
        .name = "g",
        .file = "constant/g",
        .summary = "Gravity",
        .usedBy = {"deltaSphFluid", "fsiCoupled"},
        .keys =
            {
                {.name = "value",
                 .type = "vector",
                 .example = "(0 -9.81)",
                 .units = "m/s^2",
                 .meaning = "the acceleration of gravity, (x y) in 2D or (x y z) in 3D; |g| at most 1e4 (a thousand "
                            "times the Earth's: more is a typo)"},
                {.name = "dimensions",
                 .type = "dimension set",
                 .fallback = "[0 1 -2 0 0 0 0]",
                 .meaning = "informational, as OpenFOAM writes it"},
            },
        .reader = [](const Dictionary& d) { (void)readGravity<2>(d); },
    });
    return reference;
}

const KeyReference& fluidPropertiesKeys() {
    static const KeyReference& reference = []() -> const KeyReference& {
        std::vector<KeyDescription> keys{
            {.name = "rho0",
             .type = "scalar",
             .example = "1000",
             .range = Range{0.0, 1e5, false, true},
             .units = "kg/m^3",
             .meaning = "the reference density (a dimension set before the value is checked; above 1e5, four times "
                        "the densest metal's, is a typo)"},
            {.name = "c0",
             .type = "scalar",
             .example = "20",
             .range = Range{0.0, 1e5, false, true},
             .units = "m/s",
             .meaning = "the numerical sound speed, about ten times the fastest flow (or soundSpeed { }; above 1e5, "
                        "eight times sound in diamond, is a typo)"},
            {.name = "soundSpeed",
             .type = "dictionary",
             .meaning = "c0 = factor sqrt(|g| referenceHeight)",
             .alternativeTo = "c0"},
            {.name = "soundSpeed/factor",
             .type = "scalar",
             .example = "10",
             .range = greaterThan(0),
             .units = "-",
             .meaning = "c0 over the long-wave speed of the reference height"},
            {.name = "soundSpeed/referenceHeight",
             .type = "scalar",
             .example = "0.6",
             .range = greaterThan(0),
             .units = "m",
             .meaning = "the water depth or column height of the scene"},
            {.name = "equationOfState", .type = "dictionary", .meaning = "the pressure from the density"},
            {.name = "equationOfState/type",
             .type = "word",
             .example = "tait",
             .choices = {"linear", "tait"},
             .meaning = "linear: p = c0^2 (rho - rho0); tait: p = rho0 c0^2 / gamma ((rho/rho0)^gamma - 1)"},
            {.name = "equationOfState/gamma",
             .type = "scalar",
             .fallback = "7",
             .range = greaterThan(1),
             .units = "-",
             .meaning = "Tait's exponent"},
            {.name = "equationOfState/backgroundPressure",
             .type = "scalar",
             .fallback = "0",
             .units = "Pa",
             .meaning = "added to the pressure of both equations"},
            {.name = "initialisation",
             .type = "dictionary",
             .meaning = "the start state's density (absent: rho0 everywhere)",
             .optional = true},
            {.name = "initialisation/type",
             .type = "word",
             .example = "hydrostatic",
             .choices = {"hydrostatic", "none"},
             .meaning = "hydrostatic: the density of the weight above"},
            {.name = "initialisation/freeSurfaceLevel",
             .type = "scalar",
             .fallback = "0",
             .units = "m",
             .meaning = "the still-water level along -g (0: the top of the fluid)"},
            {.name = "domain",
             .type = "dictionary",
             .meaning = "a box the fluid must stay in (a particle leaving it stops the run) or comes back into "
                        "through its periodic axes",
             .optional = true},
            {.name = "domain/min", .type = "vector", .example = "(0 0)", .units = "m", .meaning = "its lower corner"},
            {.name = "domain/max",
             .type = "vector",
             .example = "(4 2)",
             .units = "m",
             .meaning = "its upper corner, above min on every axis"},
            {.name = "domain/periodic",
             .type = "list of words",
             .fallback = "()",
             .choices = {"x", "y", "z"},
             .meaning = "the axes on which a particle leaving through max comes back at min"},
        };
        for (KeyDescription& k : dampingZoneKeys()) keys.push_back(std::move(k));
        return KeyReference::add({
            .name = "fluidProperties",
            .file = "constant/fluidProperties",
            .summary = "The fluid's physics: density, sound speed, equation of state, start state, domain, damping",
            .usedBy = {"deltaSphFluid", "fsiCoupled"},
            .keys = std::move(keys),
            .reader =
                [](const Dictionary& d) {
                    FluidParameters p;
                    FluidNumerics num;
                    readFluidProperties<2>(d, 9.81, p, num);
                },
        });
    }();
    return reference;
}

const KeyReference& sphSchemesKeys() {
    static const KeyReference& reference =
        KeyReference::add(
            {
                .name = "sphSchemes",
                .file = "system/sphSchemes",
                .summary =
                    "The fluid's numerics: kernel, density diffusion, viscosity, turbulence, walls, time integration",
                .usedBy = {"deltaSphFluid", "fsiCoupled"},
                .keys =
                    {
                        {.name = "kernel", .type = "dictionary", .meaning = "the smoothing kernel"},
                        {.name = "kernel/type",
                         .type = "word",
                         .example = "renormalisedGaussian",
                         .choices = kernelNames(),
                         .meaning =
                             "renormalisedGaussian: support 3h (the seed's); wendlandC2: 2h, cheaper; cubicSpline: 2h"},
                        {.name = "kernel/hdx",
                         .type = "scalar",
                         .example = "1.33",
                         .range = between(0.5, 4),
                         .units = "-",
                         .meaning = "the smoothing length h over the particle spacing"},
                        {.name = "densityDiffusion", .type = "dictionary", .meaning = "the delta-SPH diffusive term"},
                        {.name = "densityDiffusion/type",
                         .type = "word",
                         .example = "antuono",
                         .choices = {"none", "molteniColagrossi", "antuono", "fourtakas"},
                         .meaning = "antuono: with the renormalised density gradient; fourtakas: about the hydrostatic "
                                    "density"},
                        {.name = "densityDiffusion/delta",
                         .type = "scalar",
                         .example = "0.1",
                         .range = atLeast(0),
                         .units = "-",
                         .meaning = "its coefficient (not read with type none; 0 skips the pass)"},
                        {.name = "viscosity", .type = "dictionary", .meaning = "the momentum diffusion"},
                        {.name = "viscosity/type",
                         .type = "word",
                         .example = "artificial",
                         .choices = {"none", "artificial", "laminar"},
                         .meaning = "artificial: Monaghan's alpha term; laminar: Morris et al. (1997) with nu"},
                        {.name = "viscosity/alpha",
                         .type = "scalar",
                         .example = "0.02",
                         .range = atLeast(0),
                         .units = "-",
                         .meaning = "the artificial viscosity (read with type artificial only)"},
                        {.name = "viscosity/nu",
                         .type = "scalar",
                         .example = "1e-6",
                         .range = atLeast(0),
                         .units = "m^2/s",
                         .meaning = "the kinematic viscosity (read with type laminar only; water "
                                    "at 20 C: 1e-6)"},
                        {.name = "turbulence",
                         .type = "dictionary",
                         .meaning = "sub-particle-scale eddy viscosity on top of the viscosity (SpsTurbulence.hpp)",
                         .optional = true},
                        {.name = "turbulence/type",
                         .type = "word",
                         .example = "sps",
                         .choices = {"none", "sps"},
                         .meaning = "sps: Dalrymple & Rogers (2006)"},
                        {.name = "turbulence/smagorinsky",
                         .type = "scalar",
                         .fallback = "0.12",
                         .range = between(0, 1),
                         .units = "-",
                         .meaning = "the Smagorinsky constant"},
                        {.name = "turbulence/blin",
                         .type = "scalar",
                         .fallback = "0",
                         .range = between(0, 1),
                         .units = "-",
                         .meaning = "the isotropic C_I term (0.0066 in Dalrymple & Rogers; 0 by default: with it the "
                                    "no-slip dam break's energy rises)"},
                        {.name = "boundary", .type = "dictionary", .meaning = "the walls"},
                        {.name = "boundary/type",
                         .type = "word",
                         .example = "adami",
                         .choices = {"adami", "mdbc", "marrone"},
                         .meaning =
                             "the wall particles' pressure: adami, extrapolated from the fluid around each (Adami "
                             "et al. 2012); from the fluid at each one's mirror image across the face: mdbc, its "
                             "density extrapolated back with the gradient (English et al. 2022, DualSPHysics' "
                             "mDBC), marrone, its pressure plus the hydrostatic part (Marrone et al. 2011)"},
                        {.name = "boundary/slip",
                         .type = "word",
                         .fallback = "noSlip",
                         .choices = {"noSlip", "freeSlip"},
                         .meaning = "the wall's tangential condition for the viscous terms"},
                        {.name = "boundary/repulsionRange",
                         .type = "scalar",
                         .fallback = "0",
                         .range = between(0, 1),
                         .units = "dx",
                         .meaning =
                             "a wall repulsion within this fraction of dx of each wall particle (0: Adami alone; "
                             "the dam breaks use 0.75)"},
                        {.name = "boundary/repulsionStrength",
                         .type = "scalar",
                         .fallback = "1",
                         .range = between(0, 100),
                         .units = "c0^2",
                         .meaning = "its potential scale D"},
                        {.name = "timeIntegration", .type = "dictionary", .meaning = "the time integrator"},
                        {.name = "timeIntegration/type",
                         .type = "word",
                         .example = "symplectic",
                         .choices = {"forwardEuler", "symplectic", "verlet"},
                         .meaning = "symplectic: predictor-corrector; verlet: with an Euler step every eulerEvery; "
                                    "forwardEuler: the seed's"},
                        {.name = "timeIntegration/eulerEvery",
                         .type = "integer",
                         .fallback = "40",
                         .range = between(1, 1000000),
                         .meaning = "Verlet's steps between Euler steps",
                         .onlyWith = "verlet"},
                        {.name = "neighbourSearch",
                         .type = "dictionary",
                         .meaning = "the neighbour lists",
                         .optional = true},
                        {.name = "neighbourSearch/skin",
                         .type = "scalar",
                         .fallback = "0.1",
                         .range = between(0, 1),
                         .units = "-",
                         .meaning =
                             "the lists' extra reach as a fraction of the support radius (rebuilt when a particle "
                             "has moved half of it)"},
                        {.name = "neighbourSearch/cellsPerRadius",
                         .type = "integer",
                         .example = "2",
                         .range = between(1, 4),
                         .meaning =
                             "cells across one support radius (plus skin), as DualSPHysics' CellMode: smaller cells "
                             "fit the searched block closer to the support, so the pair loops test fewer "
                             "candidates, at more loop overhead per row of cells. Absent: 2 where a support-wide "
                             "cell holds 32 particles or more ((support / dx)^dimension: the Gaussian kernel in "
                             "3D, 1.4 times faster there), else 1 (2D, and Wendland's 2h in 3D, where 2 is slower: "
                             "test/benchmarks/README.md)",
                         .optional = true},
                        {.name = "shifting", .type = "dictionary", .meaning = "particle shifting", .optional = true},
                        {.name = "shifting/type",
                         .type = "word",
                         .example = "deltaPlus",
                         .choices = {"none", "deltaPlus"},
                         .meaning = "deltaPlus: Sun et al. (2017), off at the free surface"},
                        {.name = "shifting/R",
                         .type = "scalar",
                         .fallback = "0.2",
                         .range = atLeast(0),
                         .units = "-",
                         .meaning = "the anti-clumping term's coefficient"},
                        {.name = "shifting/n",
                         .type = "integer",
                         .fallback = "4",
                         .range = between(1, 8),
                         .meaning = "the anti-clumping term's exponent"},
                        {.name = "shifting/maxShift",
                         .type = "scalar",
                         .fallback = "0.1",
                         .range = between(0, 0.5),
                         .units = "dx",
                         .meaning = "the largest shift in one step"},
                    },
                .reader =
                    [](const Dictionary& d) {
                        FluidParameters p;
                        FluidNumerics num;
                        readSphSchemes(d, 0.01, 2, p, num);
                    },
            });
    return reference;
}

namespace {

const bool described = (gravityKeys(), fluidPropertiesKeys(), sphSchemesKeys(), true);

std::string number(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

}  // namespace

template <int Dim>
Vec<Dim> readGravity(const Dictionary& g) {
    gravityKeys().markUsed(g, "dimensions");
    const Vec<Dim> value = gravityKeys().get<Vec<Dim>>(g, "value");
    // a thousand Earth gravities: more would overflow the pressure scale rho0 c0^2 it sets, or is a typo
    if (!(value.norm() <= 1e4)) {
        std::string components;
        for (int d = 0; d < Dim; ++d) components += (d ? " " : "") + number(value[d]);
        g.failAt("value", "g = (" + components + ") m/s^2: |g| is above 1e4, a thousand times the Earth's");
    }
    return value;
}

template <int Dim>
void readFluidProperties(const Dictionary& fp, double gMag, FluidParameters& p, FluidNumerics& num) {
    const KeyReference& keys = fluidPropertiesKeys();
    p.rho0 = keys.getDimensioned(fp, "rho0", dimDensity);
    if (fp.found("c0") == fp.found("soundSpeed"))
        fp.fail("give the sound speed either as c0 <value>; or as soundSpeed { factor F; referenceHeight H; }");
    if (fp.found("c0")) {
        p.c0 = keys.getDimensioned(fp, "c0", dimVelocity);
    } else {
        const Dictionary& s = keys.subDict(fp, "soundSpeed");
        const double factor = keys.get<double>(s, "soundSpeed/factor");
        const double height = keys.get<double>(s, "soundSpeed/referenceHeight");
        if (gMag <= 0) s.fail("c0 from factor sqrt(g H) needs gravity; give c0 directly");
        p.c0 = factor * std::sqrt(gMag * height);
        // the same bound as c0's, named by the keys that make it
        if (!(p.c0 <= keys.key("c0").range->max.value()))
            s.fail("factor " + number(factor) + " sqrt(|g| " + number(gMag) + " referenceHeight " +
                   number(height) + ") gives c0 = " + number(p.c0) +
                   " m/s, above 1e5 (eight times sound in diamond): check factor and referenceHeight");
    }
    const Dictionary& eos = keys.subDict(fp, "equationOfState");
    p.eos.type = keys.choice(eos, "equationOfState/type") == "linear" ? EquationOfState::Type::linear
                                                                      : EquationOfState::Type::tait;
    p.eos.rho0 = p.rho0;
    p.eos.c0 = p.c0;
    p.eos.gamma = keys.get<double>(eos, "equationOfState/gamma");
    p.eos.backgroundPressure = keys.get<double>(eos, "equationOfState/backgroundPressure");

    if (const Dictionary* init = keys.subDictPtr(fp, "initialisation")) {
        num.hydrostaticInit = keys.choice(*init, "initialisation/type") == "hydrostatic";
        if (num.hydrostaticInit)
            num.freeSurfaceLevel = keys.get<double>(*init, "initialisation/freeSurfaceLevel");
        else
            keys.markUsed(*init, "initialisation/freeSurfaceLevel");
    }
    if (const Dictionary* damping = keys.subDictPtr(fp, "damping")) num.damping = readDampingZones<Dim>(*damping);
    if (const Dictionary* domain = keys.subDictPtr(fp, "domain")) {
        num.hasDomain = true;
        const Vec<Dim> lo = keys.get<Vec<Dim>>(*domain, "domain/min"), hi = keys.get<Vec<Dim>>(*domain, "domain/max");
        for (int d = 0; d < Dim; ++d) num.domainMin[d] = lo[d], num.domainMax[d] = hi[d];
        for (int d = 0; d < Dim; ++d)
            if (!(hi[d] > lo[d])) domain->failAt("max", "the domain's max must exceed its min on every axis");
        const std::vector<std::string> axisNames{"x", "y", "z"};
        for (const std::string& axis : keys.get<std::vector<std::string>>(*domain, "domain/periodic")) {
            const auto it = std::find(axisNames.begin(), axisNames.begin() + Dim, axis);
            if (it == axisNames.begin() + Dim) {
                const std::vector<std::string> valid(axisNames.begin(), axisNames.begin() + Dim);
                const std::string near = nearestMatch(axis, valid);
                domain->failAt("periodic", "'" + axis + "' is not an axis of this " + std::to_string(Dim) +
                                               "D case (valid: x y" + (Dim == 3 ? " z" : "") + ")" +
                                               (near.empty() ? "" : "; did you mean '" + near + "'?"));
            }
            num.periodic[static_cast<std::size_t>(it - axisNames.begin())] = true;
        }
    }
}

void readSphSchemes(const Dictionary& sc, double dx, int dimension, FluidParameters& p, FluidNumerics& num) {
    const KeyReference& keys = sphSchemesKeys();
    const Dictionary& kernel = keys.subDict(sc, "kernel");
    p.kernel = keys.choice(kernel, "kernel/type");
    p.h = keys.get<double>(kernel, "kernel/hdx") * dx;
    p.supportRadius = kernelInfo(p.kernel).supportFactor * p.h;

    const Dictionary& diff = keys.subDict(sc, "densityDiffusion");
    const std::string dt = keys.choice(diff, "densityDiffusion/type");
    p.diffusion = dt == "none"                ? DensityDiffusion::none
                  : dt == "molteniColagrossi" ? DensityDiffusion::molteniColagrossi
                  : dt == "antuono"           ? DensityDiffusion::antuono
                                              : DensityDiffusion::fourtakas;
    p.delta = p.diffusion == DensityDiffusion::none ? 0.0 : keys.get<double>(diff, "densityDiffusion/delta");
    if (p.diffusion == DensityDiffusion::none) keys.markUsed(diff, "densityDiffusion/delta");
    if (p.delta == 0) p.diffusion = DensityDiffusion::none;  // delta = 0 skips the pass and its gradient pre-pass

    const Dictionary& visc = keys.subDict(sc, "viscosity");
    const std::string vt = keys.choice(visc, "viscosity/type");
    p.viscosity = vt == "none"         ? ViscosityModel::none
                  : vt == "artificial" ? ViscosityModel::artificial
                                       : ViscosityModel::laminar;
    p.alpha = vt == "artificial" ? keys.get<double>(visc, "viscosity/alpha") : 0.0;
    if (vt == "laminar") {
        p.nu = keys.getDimensioned(visc, "viscosity/nu", dimKinematicViscosity);
        if (!std::isfinite(p.nu)) visc.failAt("nu", "the kinematic viscosity must be finite [m^2/s]");
    }
    if (vt != "artificial") keys.markUsed(visc, "viscosity/alpha");
    if (vt != "laminar") keys.markUsed(visc, "viscosity/nu");

    if (const Dictionary* tu = keys.subDictPtr(sc, "turbulence")) {
        p.sps = keys.choice(*tu, "turbulence/type") == "sps";
        p.smagorinsky = keys.get<double>(*tu, "turbulence/smagorinsky");
        p.blin = keys.get<double>(*tu, "turbulence/blin");  // 0: SpsTurbulence.hpp says why
    }

    const Dictionary& bc = keys.subDict(sc, "boundary");
    const std::string wallModel = keys.choice(bc, "boundary/type");
    p.wallModel = wallModel == "mdbc" ? WallModel::mdbc : wallModel == "marrone" ? WallModel::marrone : WallModel::adami;
    p.slip = keys.choice(bc, "boundary/slip") == "noSlip" ? WallSlip::noSlip : WallSlip::freeSlip;
    // Not the default: with the repulsion, floatingBox's sinking box does not come to rest on the floor (the fluid
    // it traps under itself, held out of both walls, keeps it bouncing 2.4e-2 m in the last 0.5 s), and the wall
    // pressure it leaves is noisier (at damBreakImpact's sensor the impact burst is 10-40 rho g H against 1-2 with
    // Adami alone; its README's table). WallPairAcceleration.hpp has the potential.
    p.repulsionRange = keys.get<double>(bc, "boundary/repulsionRange") * dx;
    p.repulsionStrength = keys.get<double>(bc, "boundary/repulsionStrength") * p.c0 * p.c0;

    const Dictionary& ti = keys.subDict(sc, "timeIntegration");
    num.integrator = keys.choice(ti, "timeIntegration/type");
    if (num.integrator == "verlet") num.eulerEvery = keys.get<int>(ti, "timeIntegration/eulerEvery");
    // Sub-cells pay where a support-wide cell holds many particles (benchmarked: test/benchmarks/README.md).
    num.cellsPerRadius = std::pow(p.supportRadius / dx, dimension) >= 32.0 ? 2 : 1;
    if (const Dictionary* ns = keys.subDictPtr(sc, "neighbourSearch")) {
        num.skinFraction = keys.get<double>(*ns, "neighbourSearch/skin");
        num.cellsPerRadius = keys.getOr<int>(*ns, "neighbourSearch/cellsPerRadius", num.cellsPerRadius, between(1, 4));
    }
    if (const Dictionary* sh = keys.subDictPtr(sc, "shifting")) {
        num.shifting.enabled = keys.choice(*sh, "shifting/type") == "deltaPlus";
        num.shifting.R = keys.get<double>(*sh, "shifting/R");
        num.shifting.n = keys.get<int>(*sh, "shifting/n");
        num.shifting.maxShiftFraction = keys.get<double>(*sh, "shifting/maxShift");
    }
}

template <int Dim>
FluidNumerics readFluidSettings(const FluidCaseDictionaries& dicts, double dx, FluidScene<Dim>& scene) {
    FluidNumerics num;
    FluidParameters& p = scene.parameters;
    p.dx = dx;
    scene.gravity = readGravity<Dim>(dicts.g);
    readFluidProperties<Dim>(dicts.fluidProperties, scene.gravity.norm(), p, num);
    readSphSchemes(dicts.sphSchemes, dx, Dim, p, num);
    return num;
}

template Vec<2> readGravity<2>(const Dictionary&);
template Vec<3> readGravity<3>(const Dictionary&);
template void readFluidProperties<2>(const Dictionary&, double, FluidParameters&, FluidNumerics&);
template void readFluidProperties<3>(const Dictionary&, double, FluidParameters&, FluidNumerics&);
template FluidNumerics readFluidSettings<2>(const FluidCaseDictionaries&, double, FluidScene<2>&);
template FluidNumerics readFluidSettings<3>(const FluidCaseDictionaries&, double, FluidScene<3>&);

bool functionObjectRequested(const Dictionary& functions, const std::string& type) {
    for (const auto& e : functions.entries()) {
        if (!e.isDict()) continue;
        const Dictionary& d = e.dict();
        const Entry* t = d.findEntry("type");
        // `enabled` as FunctionObjectList reads it (a switch, default yes)
        if (t && t->startsWithWord(type) && d.getOrDefault<bool>("enabled", true)) return true;
    }
    return false;
}

}  // namespace op
