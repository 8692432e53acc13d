#include "solid/SolidSetup.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "core/dictionary/DimensionSet.hpp"
#include "particles/kernels/KernelSelection.hpp"
#include "solid/SolidPropertiesKeys.hpp"

namespace op {

namespace {

Dictionary readRequired(const std::filesystem::path& file, const std::string& what) {
    if (!std::filesystem::is_regular_file(file))
        throw InputError("cannot find " + file.string() + " (it holds " + what + ")");
    return Dictionary::fromFile(file);
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
    return s;
}

// One material { density; youngsModulus; poissonsRatio | shearModulus; constitutiveModel { ... } }.
SolidMaterial readSolidMaterial(const std::string& name, const Dictionary& m) {
    SolidMaterial mat;
    mat.name = name;
    mat.density = solidPropertiesKeys().getDimensioned(m, "materials/<material>/density", dimDensity);
    mat.model = selectConstitutiveModel(m);
    return mat;
}

// contact { }: its keys (the caller checks it against the bodies and the kernel).
SolidContact readContact(const Dictionary& contact, double dx) {
    const KeyReference& keys = solidPropertiesKeys();
    SolidContact c;
    c.enabled = keys.choice(contact, "contact/type") == "penalty";
    if (!c.enabled) return c;  // its other keys are unknown then
    const Entry* distance = contact.findEntry("distance");
    if (distance && distance->startsWithWord("auto")) contact.markUsed("distance");  // auto: one particle spacing
    c.distance = distance && !distance->startsWithWord("auto")
                     ? keys.require<double>(contact, "contact/distance", greaterThan(0))
                     : dx;
    c.stiffnessFactor = keys.get<double>(contact, "contact/stiffness");
    c.dampingRatio = keys.get<double>(contact, "contact/damping");
    c.friction = keys.get<double>(contact, "contact/friction");
    c.slipVelocity = keys.get<double>(contact, "contact/slipVelocity");
    return c;
}

// One region's constraint { type fixed; } or { type prescribedVelocity; times (...); values (...); }: 0 fixed, 1 with
// the table in `velocity`.
template <int Dim>
int readConstraint(const Dictionary& c, PrescribedVelocity<Dim>& velocity) {
    const KeyReference& keys = solidPropertiesKeys();
    if (keys.choice(c, "constraints/<region>/type") == "fixed") return 0;
    velocity.times = keys.get<std::vector<double>>(c, "constraints/<region>/times");
    keys.markUsed(c, "constraints/<region>/values");
    velocity.values = c.get<std::vector<Vec<Dim>>>("values");
    if (velocity.times.empty() || velocity.times.size() != velocity.values.size())
        c.failAt("values", "give one velocity per entry of 'times' (" + std::to_string(velocity.times.size()) + ")");
    for (std::size_t k = 1; k < velocity.times.size(); ++k)
        if (!(velocity.times[k] > velocity.times[k - 1])) c.failAt("times", "the times must increase");
    return 1;
}

// One symmetry plane { normal x | y | z; position; }.
template <int Dim>
SymmetryPlane readSymmetryPlane(const Dictionary& d) {
    const KeyReference& keys = solidPropertiesKeys();
    const std::string normal = keys.choice(d, "symmetryPlanes/<plane>/normal");
    if (Dim == 2 && normal == "z") d.failAt("normal", "a 2D case's planes are normal to x or y (valid: x y)");
    return {normal[0] - 'x', keys.get<double>(d, "symmetryPlanes/<plane>/position")};
}

// bodies { <name> { regions (...); } } and contact { ... }: every region in exactly one body; contact only between
// bodies, so it needs two of them, and two bodies need a contact choice (without one they would pass through).
template <int Dim>
void readBodies(const Dictionary& sp, const std::vector<std::string>& regionNames, SolidCaseSetup<Dim>& setup,
                double dx) {
    SolidScene<Dim>& scene = setup.scene;
    setup.regionBody.assign(setup.regionMaterial.size(), -1);
    const Dictionary* bodies = solidPropertiesKeys().subDictPtr(sp, "bodies");
    const Dictionary* contact = solidPropertiesKeys().subDictPtr(sp, "contact");
    if (!bodies) {
        scene.bodyNames = {"solid"};
        for (auto& b : setup.regionBody) b = 0;
        if (contact) sp.failAt("contact", "contact acts between bodies: list two or more in bodies { }");
        return;
    }
    auto regionIndex = [&](const std::string& name) {
        for (std::size_t r = 0; r < scene.regionNames.size(); ++r)
            if (scene.regionNames[r] == name) return static_cast<int>(r);
        return -1;
    };
    for (const auto& e : bodies->entries()) {
        if (!e.isDict()) bodies->failAt(e.keyword(), "each body is a dictionary { regions (...); }");
        bodies->markUsed(e.keyword());
        const int body = static_cast<int>(scene.bodyNames.size());
        scene.bodyNames.push_back(e.keyword());
        for (const auto& name :
             solidPropertiesKeys().get<std::vector<std::string>>(e.dict(), "bodies/<body>/regions")) {
            const int r = regionIndex(name);
            if (r < 0) e.dict().failAt("regions", "no region '" + name + "'; regions: " + joined(regionNames));
            if (setup.regionBody[r] >= 0)
                e.dict().failAt("regions", "region '" + name + "' is already in body '" +
                                               scene.bodyNames[static_cast<std::size_t>(setup.regionBody[r])] + "'");
            setup.regionBody[r] = body;
        }
    }
    for (const auto& name : regionNames)
        if (setup.regionBody[regionIndex(name)] < 0)
            bodies->fail("region '" + name + "' is in no body; give each region to one body");
    if (scene.bodyNames.size() < 2) {
        if (contact) sp.failAt("contact", "contact acts between bodies: list two or more in bodies { }");
        return;
    }
    if (!contact)
        bodies->fail(
            "two or more bodies need contact { type penalty; } (or type none, and they pass through "
            "each other)");
    SolidContact& c = scene.contact;
    c = readContact(*contact, dx);
    if (!c.enabled) return;
    if (c.distance > 2 * scene.numerics.h)
        contact->failAt("distance", "the contact distance must not exceed the kernel support 2h = " +
                                        std::to_string(2 * scene.numerics.h) + " m");
}

}  // namespace

const KeyReference& solidPropertiesKeys() {
    static const KeyReference& reference = []() -> const KeyReference& {
        std::vector<KeyDescription> keys{
            {.name = "materials",
             .type = "dictionary",
             .meaning = "the materials, each a sub-dictionary named as genParticlesDict's regions name them"},
            {.name = "materials/<material>", .type = "dictionary", .example = "steel", .meaning = "one material"},
            {.name = "materials/<material>/density",
             .type = "scalar",
             .example = "7850",
             .range = greaterThan(0),
             .units = "kg/m^3",
             .meaning = "the reference density rho0 (a dimension set before the value is checked)"},
        };
        for (KeyDescription& k : elasticConstantsKeys("materials/<material>/")) keys.push_back(std::move(k));
        for (KeyDescription& k : constitutiveModelKeys("materials/<material>/")) keys.push_back(std::move(k));
        const std::vector<KeyDescription> rest{
            {.name = "constraints",
             .type = "dictionary",
             .meaning = "held regions, each a sub-dictionary named after its region (absent: none)",
             .optional = true},
            {.name = "constraints/<region>", .type = "dictionary", .example = "clamp", .meaning = "one region's"},
            {.name = "constraints/<region>/type",
             .type = "word",
             .example = "fixed",
             .choices = {"fixed", "prescribedVelocity"},
             .meaning = "fixed: clamped; prescribedVelocity: moved with a velocity piecewise linear in time "
                        "(constant beyond the table's ends)"},
            {.name = "constraints/<region>/times",
             .type = "list",
             .example = "(0 0.001)",
             .units = "s",
             .meaning = "the table's times, increasing",
             .onlyWith = "prescribedVelocity"},
            {.name = "constraints/<region>/values",
             .type = "list",
             .example = "((0 0) (0 -1))",
             .units = "m/s",
             .meaning = "the velocity at each time (a vector of the case's dimension)",
             .onlyWith = "prescribedVelocity"},
            {.name = "bodies",
             .type = "dictionary",
             .meaning = "bodies of regions, between which contact acts (absent: one body of all regions)",
             .optional = true},
            {.name = "bodies/<body>", .type = "dictionary", .example = "plate", .meaning = "one body"},
            {.name = "bodies/<body>/regions",
             .type = "list",
             .example = "(plate)",
             .meaning = "its regions; every region in exactly one body"},
            {.name = "contact",
             .type = "dictionary",
             .meaning = "contact between bodies (two or more bodies need it)",
             .optional = true},
            {.name = "contact/type",
             .type = "word",
             .example = "penalty",
             .choices = {"none", "penalty"},
             .meaning = "penalty: particles of different bodies closer than distance repel by a spring-dashpot; "
                        "none: bodies pass through each other"},
            {.name = "contact/distance",
             .type = "scalar",
             .example = "0.005",
             .range = greaterThan(0),
             .units = "m",
             .meaning = "the contact distance, at most the kernel support 2h (auto or absent: one spacing)",
             .optional = true,
             .onlyWith = "penalty"},
            {.name = "contact/stiffness",
             .type = "scalar",
             .fallback = "1",
             .range = greaterThan(0),
             .units = "-",
             .meaning = "the spring's stiffness over the material's own: k = stiffness M d^(Dim-2)",
             .onlyWith = "penalty"},
            {.name = "contact/damping",
             .type = "scalar",
             .fallback = "0.1",
             .range = between(0, 1),
             .units = "-",
             .meaning = "the dashpot, as a fraction of the pair's critical damping",
             .onlyWith = "penalty"},
            {.name = "contact/friction",
             .type = "scalar",
             .fallback = "0",
             .range = atLeast(0),
             .units = "-",
             .meaning = "Coulomb's friction coefficient",
             .onlyWith = "penalty"},
            {.name = "contact/slipVelocity",
             .type = "scalar",
             .fallback = "0.001",
             .range = greaterThan(0),
             .units = "m/s",
             .meaning = "below this slip the friction grows in proportion to it (the regularisation)",
             .onlyWith = "penalty"},
            {.name = "symmetryPlanes",
             .type = "dictionary",
             .meaning = "planes the model is mirrored in, at most one per axis (absent: none)",
             .optional = true},
            {.name = "symmetryPlanes/<plane>", .type = "dictionary", .example = "mid", .meaning = "one plane"},
            {.name = "symmetryPlanes/<plane>/normal",
             .type = "word",
             .example = "x",
             .choices = {"x", "y", "z"},
             .meaning = "the axis the plane is normal to (z only in 3D)"},
            {.name = "symmetryPlanes/<plane>/position",
             .type = "scalar",
             .example = "0",
             .units = "m",
             .meaning = "where it crosses that axis"},
        };
        keys.insert(keys.end(), rest.begin(), rest.end());
        for (KeyDescription& k : solidMooringKeys()) keys.push_back(std::move(k));
        for (KeyDescription& k : panelPressureLoadKeys()) keys.push_back(std::move(k));
        return KeyReference::add({
            .name = "solidProperties",
            .file = "constant/solidProperties",
            .summary = "The solid's materials, constraints, bodies and contact, symmetry planes, mooring lines and "
                       "recorded loads",
            .usedBy = {"sphSolidFoam", "fsiCoupled"},
            .keys = std::move(keys),
            .reader = [](const Dictionary& d) { readSolidPropertiesKeys(d); },
        });
    }();
    return reference;
}

void readSolidPropertiesKeys(const Dictionary& sp) {
    const KeyReference& keys = solidPropertiesKeys();
    const Dictionary& materials = keys.subDict(sp, "materials");
    for (const auto& e : materials.entries()) {
        materials.markUsed(e.keyword());
        (void)readSolidMaterial(e.keyword(), e.dict());
    }
    if (const Dictionary* constraints = keys.subDictPtr(sp, "constraints"))
        for (const auto& e : constraints->entries()) {
            constraints->markUsed(e.keyword());
            PrescribedVelocity<2> pv;
            (void)readConstraint<2>(e.dict(), pv);
        }
    if (const Dictionary* bodies = keys.subDictPtr(sp, "bodies"))
        for (const auto& e : bodies->entries()) {
            bodies->markUsed(e.keyword());
            (void)keys.get<std::vector<std::string>>(e.dict(), "bodies/<body>/regions");
        }
    if (const Dictionary* contact = keys.subDictPtr(sp, "contact")) (void)readContact(*contact, 0.01);
    if (const Dictionary* planes = keys.subDictPtr(sp, "symmetryPlanes"))
        for (const auto& e : planes->entries()) {
            planes->markUsed(e.keyword());
            (void)readSymmetryPlane<2>(e.dict());
        }
    (void)readSolidMoorings<2>(sp, Vec<2>(0, -9.81));
    if (const Dictionary* loads = keys.subDictPtr(sp, "loads"))
        for (const auto& e : loads->entries()) {
            loads->markUsed(e.keyword());
            (void)PanelPressureLoad::readSettings(e.dict());
        }
}

namespace {

const bool propertiesDescribed = (solidPropertiesKeys(), true);

}  // namespace

const KeyReference& solidSchemesKeys() {
    static const KeyReference& reference = KeyReference::add({
        .name = "solidSchemes",
        .file = "system/sphSchemes",
        .summary = "The solid's numerics: kernel, artificial viscosity and stress, integrator (sphSolidFoam's "
                   "system/sphSchemes; fsiCoupled's system/solidSchemes, beside the fluid's sphSchemes)",
        .usedBy = {"sphSolidFoam", "fsiCoupled"},
        .keys =
            {
                {.name = "kernel", .type = "dictionary", .meaning = "the smoothing kernel"},
                {.name = "kernel/type", .type = "word", .example = "wendlandC2", .choices = kernelNames(),
                 .meaning = "the kernel's shape"},
                {.name = "kernel/hdx", .type = "scalar", .example = "1.3", .range = between(0.5, 4), .units = "-",
                 .meaning = "the smoothing length h over the particle spacing"},
                {.name = "artificialViscosity", .type = "dictionary",
                 .meaning = "Monaghan's artificial viscosity (absent: alpha 1, beta 0)", .optional = true},
                {.name = "artificialViscosity/alpha", .type = "scalar", .fallback = "1", .range = atLeast(0),
                 .units = "-", .meaning = "its linear (bulk) coefficient"},
                {.name = "artificialViscosity/beta", .type = "scalar", .fallback = "0", .range = atLeast(0),
                 .units = "-", .meaning = "its quadratic coefficient"},
                {.name = "artificialStress", .type = "dictionary",
                 .meaning = "Monaghan's (2000) artificial stress against the tensile instability (absent: none)",
                 .optional = true},
                {.name = "artificialStress/epsilon", .type = "scalar", .fallback = "0.3", .range = between(0, 1),
                 .units = "-", .meaning = "its strength"},
                {.name = "artificialStress/n", .type = "integer", .fallback = "4", .range = between(1, 8),
                 .meaning = "its exponent"},
                {.name = "integrator", .type = "word", .fallback = "symplectic",
                 .choices = {"forwardEuler", "symplectic"},
                 .meaning = "symplectic: predictor-corrector; forwardEuler: the seed's"},
                {.name = "kernelGradientCorrection", .type = "word", .fallback = "none", .choices = {"bonetLok", "none"},
                 .meaning = "bonetLok: the kernel gradient corrected so that a linear field's gradient is exact"},
                {.name = "neighbourSkin", .type = "scalar", .example = "0.013", .range = atLeast(0), .units = "m",
                 .meaning = "the neighbour lists' extra reach, at most 2 h (default 0.1 h)", .optional = true},
            },
        .reader =
            [](const Dictionary& d) {
                SolidNumerics nm;
                readSolidSchemes(d, 0.01, nm);
            },
    });
    return reference;
}

namespace {

const bool described = (solidSchemesKeys(), true);

}  // namespace

void readSolidSchemes(const Dictionary& sc, double dx, SolidNumerics& nm) {
    const KeyReference& keys = solidSchemesKeys();
    const Dictionary& kernel = keys.subDict(sc, "kernel");
    nm.kernel = keys.choice(kernel, "kernel/type");
    nm.dx = dx;
    nm.h = keys.get<double>(kernel, "kernel/hdx") * dx;
    if (const Dictionary* av = keys.subDictPtr(sc, "artificialViscosity")) {
        nm.alpha = keys.get<double>(*av, "artificialViscosity/alpha");
        nm.beta = keys.get<double>(*av, "artificialViscosity/beta");
    }
    if (const Dictionary* as = keys.subDictPtr(sc, "artificialStress")) {
        nm.artificialStressEpsilon = keys.get<double>(*as, "artificialStress/epsilon");
        nm.artificialStressExponent = keys.get<int>(*as, "artificialStress/n");
    }
    nm.integrator = keys.choice(sc, "integrator") == "forwardEuler" ? SolidIntegrator::forwardEuler
                                                                    : SolidIntegrator::symplectic;
    nm.kernelGradientCorrection = keys.choice(sc, "kernelGradientCorrection") == "bonetLok";
    nm.neighbourSkin = keys.getOr<double>(sc, "neighbourSkin", 0.1 * nm.h, between(0, 2 * nm.h));
}

SolidCaseDictionaries SolidCaseDictionaries::read(const std::filesystem::path& caseDir, const std::string& schemes) {
    SolidCaseDictionaries d;
    d.caseDir = caseDir;
    const auto info = caseDir / "constant" / "particles" / "particleInfo";
    if (!std::filesystem::is_regular_file(info))
        throw InputError("cannot find " + info.string() + ": run genParticles first");
    d.particleInfo = Dictionary::fromFile(info);
    d.solidProperties = readRequired(caseDir / "constant" / "solidProperties", "materials and constraints");
    d.sphSchemes = readRequired(caseDir / "system" / schemes, "kernel, artificial viscosity, integrator");
    return d;
}

void SolidCaseDictionaries::checkUnused() const {
    solidProperties.checkUnused();
    sphSchemes.checkUnused();
}

template <int Dim>
SolidCaseSetup<Dim> readSolidCase(const SolidCaseDictionaries& dicts, const Vec<Dim>& gravity) {
    SolidCaseSetup<Dim> setup;
    SolidScene<Dim>& scene = setup.scene;
    scene.gravity = gravity;
    const Dictionary& info = dicts.particleInfo;
    const double dx = info.get<double>("spacing", greaterThan(0));
    info.markUsed("dimension");

    readSolidSchemes(dicts.sphSchemes, dx, scene.numerics);

    // Materials.
    const Dictionary& sp = dicts.solidProperties;
    const KeyReference& keys = solidPropertiesKeys();
    const Dictionary& materials = keys.subDict(sp, "materials");
    std::vector<std::string> materialNames;
    for (const auto& e : materials.entries()) {
        if (!e.isDict()) materials.failAt(e.keyword(), "each material is a dictionary { density ...; }");
        materials.markUsed(e.keyword());
        const Dictionary& m = e.dict();
        scene.materials.push_back(readSolidMaterial(e.keyword(), m));
        materialNames.push_back(e.keyword());
    }
    if (scene.materials.empty()) materials.fail("no materials given");

    // Regions: material by name, constraints by region name.
    const Dictionary& regions = info.subDict("regions");
    const Dictionary* constraints = keys.subDictPtr(sp, "constraints");
    std::vector<std::string> regionNames;
    for (const auto& e : regions.entries()) {
        regions.markUsed(e.keyword());
        const Dictionary& r = e.dict();
        const int index = r.get<int>("index");
        r.markUsed("count");
        if (r.get<std::string>("kind") != "solid") continue;  // fsiCoupled's fluid and wall regions
        const std::string material = r.get<std::string>("material");
        if (index < 0) r.failAt("index", "negative region index");
        if (static_cast<std::size_t>(index) >= setup.regionMaterial.size()) {
            setup.regionMaterial.resize(index + 1, -1);
            setup.regionConstraint.resize(index + 1, -1);
        }
        const auto it = std::find(materialNames.begin(), materialNames.end(), material);
        if (it == materialNames.end())
            materials.fail("region '" + e.keyword() + "' has material '" + material +
                           "', which constant/solidProperties does not define");
        setup.regionMaterial[index] = static_cast<int>(it - materialNames.begin());
        if (static_cast<std::size_t>(index) >= scene.regionNames.size()) scene.regionNames.resize(index + 1);
        scene.regionNames[index] = e.keyword();
        regionNames.push_back(e.keyword());
        if (!constraints || !constraints->found(e.keyword())) continue;
        const Dictionary& c = constraints->subDict(e.keyword());
        PrescribedVelocity<Dim> pv;
        if (readConstraint<Dim>(c, pv) == 0) {
            setup.regionConstraint[index] = 0;
            continue;
        }
        scene.prescribed.push_back(std::move(pv));
        setup.regionConstraint[index] = static_cast<int>(scene.prescribed.size());
    }
    if (constraints)
        for (const auto& e : constraints->entries())
            if (std::find(regionNames.begin(), regionNames.end(), e.keyword()) == regionNames.end())
                constraints->failAt(
                    e.keyword(), "no region of this name in constant/particles/particleInfo; regions: " + [&] {
                        std::string s;
                        for (const auto& n : regionNames) s += (s.empty() ? "" : " ") + n;
                        return s;
                    }());
    readBodies(sp, regionNames, setup, dx);
    if (const Dictionary* planes = keys.subDictPtr(sp, "symmetryPlanes")) {
        for (const auto& e : planes->entries()) {
            if (!e.isDict()) planes->failAt(e.keyword(), "each plane is a dictionary { normal x|y|z; position; }");
            planes->markUsed(e.keyword());
            scene.symmetryPlanes.push_back(readSymmetryPlane<Dim>(e.dict()));
        }
        if (scene.symmetryPlanes.size() > 3) planes->fail("at most one plane per axis");
        for (std::size_t a = 0; a < scene.symmetryPlanes.size(); ++a)
            for (std::size_t b = 0; b < a; ++b)
                if (scene.symmetryPlanes[a].axis == scene.symmetryPlanes[b].axis)
                    planes->fail("two symmetry planes with the same normal");
    }
    if (const Dictionary* loads = keys.subDictPtr(sp, "loads")) {
        if constexpr (Dim != 2) loads->fail("loads are 2D (a panelPressure record is vortexPlate's plane)");
        for (const auto& e : loads->entries()) {
            if (!e.isDict()) loads->failAt(e.keyword(), "each load is a dictionary { type panelPressure; file ...; }");
            loads->markUsed(e.keyword());
            scene.panelLoads.emplace_back(e.keyword(), e.dict(), dicts.caseDir, scene.regionNames);
        }
    }
    scene.moorings = readSolidMoorings<Dim>(sp, gravity);
    if (!scene.moorings.empty() && !scene.symmetryPlanes.empty())
        sp.failAt("moorings", "mooring lines and symmetry planes together are not supported (a line on a half model "
                              "would stand for two)");
    return setup;
}

template <int Dim>
void assignRegions(const SolidCaseSetup<Dim>& setup, ParticleSet<Dim>& particles) {
    // Add both fields before taking references: addIntField may reallocate the list of int fields.
    particles.addIntField("material");
    particles.addIntField("constraint", -1);
    particles.addIntField("body");
    const auto& region = particles.intField("region").values;
    auto& material = particles.intField("material").values;
    auto& constraint = particles.intField("constraint").values;
    auto& body = particles.intField("body").values;
    for (std::size_t i = particles.kindBegin(ParticleKind::solid); i < particles.kindEnd(ParticleKind::solid); ++i) {
        const auto r = static_cast<std::size_t>(region[i]);
        if (r >= setup.regionMaterial.size() || setup.regionMaterial[r] < 0)
            throw InputError("particle " + std::to_string(particles.ids()[i]) + " has region " + std::to_string(r) +
                             ", which constant/particles/particleInfo does not list");
        material[i] = setup.regionMaterial[r];
        constraint[i] = setup.regionConstraint[r];
        body[i] = setup.regionBody[r];
    }
}

template SolidCaseSetup<2> readSolidCase<2>(const SolidCaseDictionaries&, const Vec<2>&);
template SolidCaseSetup<3> readSolidCase<3>(const SolidCaseDictionaries&, const Vec<3>&);
template void assignRegions<2>(const SolidCaseSetup<2>&, ParticleSet<2>&);
template void assignRegions<3>(const SolidCaseSetup<3>&, ParticleSet<3>&);

}  // namespace op
