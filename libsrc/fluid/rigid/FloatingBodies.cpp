#include "fluid/rigid/FloatingBodies.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "core/Error.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"
#include "fluid/rigid/InertiaTensor.hpp"
#include "fluid/rigid/MooringLine.hpp"

namespace op {

namespace {

void readRigidBodiesKeys(const Dictionary& rigidBodies);  // every body as the solver reads it (the reference's reader)

// constant/rigidBodies' keys, read through these descriptions by readBodySettings (one entry per body).
const KeyReference& rigidBodiesKeys() {
    static const KeyReference& reference = []() -> const KeyReference& {
        const std::string spring = "springDashpot";
        std::vector<KeyDescription> keys{
            {.name = "<body>",
             .type = "dictionary",
             .example = "box",
             .meaning = "one rigid body made of a wall region's particles; its name is yours (the rigidBodies "
                        "function object, a restart's uniform/rigidBodies)"},
            {.name = "<body>/region",
             .type = "word",
             .example = "box",
             .meaning = "the wall region (kind wall in genParticlesDict) the body is made of; one body per region"},
            {.name = "<body>/density",
             .type = "scalar",
             .example = "500",
             .range = greaterThan(0),
             .units = "kg/m^3",
             .meaning = "the body's density over its particles' volume (the fluid sees the particles with its own "
                        "mass: the density enters the body's mass and inertia only)"},
            {.name = "<body>/mass",
             .type = "scalar",
             .example = "12.5",
             .range = greaterThan(0),
             .units = "kg",
             .meaning = "the body's mass (2D: per metre of span)",
             .alternativeTo = "density"},
            {.name = "<body>/centreOfMass",
             .type = "vector",
             .example = "(3 0.27)",
             .units = "m",
             .meaning = "default: the particles' centroid",
             .optional = true},
            {.name = "<body>/inertia",
             .type = "scalar or tensor",
             .example = "0.05",
             .units = "kg m^2",
             .meaning = "about the centre of mass: a scalar in 2D (per metre of span), a tensor (xx xy xz yx ... zz) "
                        "in 3D, symmetric, positive definite, its principal moments I1 + I2 >= I3 (refused "
                        "otherwise); default: the particles' own, each a cube of its volume (a solid block's "
                        "continuum value)",
             .optional = true},
            {.name = "<body>/velocity",
             .type = "vector",
             .example = "(0 0)",
             .units = "m/s",
             .meaning = "the velocity at the start (default: at rest)",
             .optional = true},
            {.name = "<body>/fixed",
             .type = "switch",
             .fallback = "no",
             .meaning = "held in place (the fluid force on it is still measured)"},
            {.name = "<body>/fixedAxes",
             .type = "list",
             .fallback = "()",
             .meaning = "translation locked along these axes (x y, and z in 3D)"},
            {.name = "<body>/fixedRotation", .type = "switch", .fallback = "no", .meaning = "the body does not turn"},
            {.name = "<body>/motion",
             .type = "dictionary",
             .meaning = "a prescribed translation (no rotation) instead of a free body: a forced-oscillation test; "
                        "the fluid force is still measured; not with fixed",
             .optional = true},
            {.name = "<body>/motion/type",
             .type = "word",
             .example = "sinusoidal",
             .choices = {"sinusoidal", "table"},
             .meaning = "sinusoidal: x = x0 + A sin(omega t + phase), ramped in; table: displacements from a file"},
            {.name = "<body>/motion/amplitude",
             .type = "vector",
             .example = "(0 0.01)",
             .units = "m",
             .meaning = "the displacement's amplitude A",
             .onlyWith = "sinusoidal"},
            {.name = "<body>/motion/period",
             .type = "scalar",
             .example = "0.5",
             .range = greaterThan(0),
             .units = "s",
             .meaning = "the period",
             .onlyWith = "sinusoidal"},
            {.name = "<body>/motion/phase",
             .type = "scalar",
             .fallback = "0",
             .units = "rad",
             .meaning = "the phase at t = 0",
             .onlyWith = "sinusoidal"},
            {.name = "<body>/motion/rampTime",
             .type = "scalar",
             .fallback = "0",
             .range = atLeast(0),
             .units = "s",
             .meaning = "the motion ramps in as 0.5 (1 - cos(pi t / rampTime)); 0: no ramp",
             .onlyWith = "sinusoidal"},
            {.name = "<body>/motion/file",
             .type = "word",
             .example = "\"constant/bodyMotion.csv\"",
             .meaning = "rows t dx dy [dz], times increasing, at least two; linear in between; relative to the case",
             .onlyWith = "table"},
            {.name = "<body>/contact",
             .type = "dictionary",
             .meaning = "contact with the other walls and bodies (BodyContact.hpp): a spring-dashpot between the "
                        "body's particles and theirs, with Coulomb friction; on with its defaults when absent",
             .optional = true},
            {.name = "<body>/contact/type",
             .type = "word",
             .fallback = "springDashpot",
             .choices = {"springDashpot", "none"},
             .meaning = "none: the body may pass through walls"},
            {.name = "<body>/contact/stiffness",
             .type = "scalar or auto",
             .fallback = "auto",
             .units = "N/m",
             .meaning = "the spring per particle pair; auto: 100 M max(g, 9.81) / (dx N_face), which holds the "
                        "body's weight with a small overlap",
             .onlyWith = spring},
            {.name = "<body>/contact/restitution",
             .type = "scalar",
             .fallback = "0.5",
             .range = between(0, 1),
             .units = "-",
             .meaning = "the rebound speed over the impact speed, which sets the dashpot",
             .onlyWith = spring},
            {.name = "<body>/contact/distance",
             .type = "scalar",
             .example = "0.01",
             .range = greaterThan(0),
             .units = "m",
             .meaning = "the particles touch within this distance (default: the particle spacing)",
             .optional = true,
             .onlyWith = spring},
            {.name = "<body>/contact/friction",
             .type = "scalar",
             .fallback = "0.3",
             .range = atLeast(0),
             .units = "-",
             .meaning = "Coulomb's friction coefficient",
             .onlyWith = spring},
            {.name = "<body>/contact/slipSpeed",
             .type = "scalar",
             .fallback = "0.01",
             .range = greaterThan(0),
             .units = "m/s",
             .meaning = "below this sliding speed the friction is viscous (regularised Coulomb)",
             .onlyWith = spring},
            {.name = "<body>/wallAcceleration",
             .type = "word",
             .fallback = "implicit",
             .choices = {"implicit", "zero"},
             .meaning = "implicit: the body's acceleration in its Adami wall pressure, solved with its motion (an "
                        "added-mass matrix: stable however light the body); zero: left out (the earlier treatment)"},
            {.name = "<body>/pretension",
             .type = "switch",
             .fallback = "no",
             .meaning = "yes: the lines' rest lengths set so that they balance the body's net load at the start "
                        "(its static equilibrium) instead of untensioned lines"},
            {.name = "<body>/pretensionOffset",
             .type = "vector",
             .example = "(0.01 0)",
             .units = "m",
             .meaning = "the equilibrium is the start shifted by this: the body starts displaced from it (a free-"
                        "decay test)",
             .optional = true,
             .onlyWith = "pretension=yes"},
            {.name = "<body>/moorings",
             .type = "dictionary",
             .meaning = "mooring lines on the body, each a sub-dictionary named as you like",
             .optional = true},
            {.name = "<body>/moorings/<line>",
             .type = "dictionary",
             .example = "left",
             .meaning = "one line (fairlead: a world point at the start, where the line holds the body)"},
        };
        for (KeyDescription& k : mooringLineKeys("<body>/moorings/<line>/")) keys.push_back(std::move(k));
        return KeyReference::add({
            .name = "rigidBodies",
            .file = "constant/rigidBodies",
            .summary = "Floating and forced rigid bodies made of wall particles, with their moorings and contact",
            .usedBy = {"deltaSphFluid", "fsiCoupled"},
            .keys = std::move(keys),
            .reader = readRigidBodiesKeys,
        });
    }();
    return reference;
}

const bool rigidBodiesDescribed = (rigidBodiesKeys(), true);

const std::string at = "<body>/";

// A body's settings as constant/rigidBodies gives them; what is absent is computed from the particles.
template <int Dim>
struct BodySettings {
    std::optional<double> mass, density;
    std::optional<Vec<Dim>> centre, velocity, pretensionOffset;
    std::optional<typename RotationTraits<Dim>::Inertia> inertia;
    bool fixed = false, fixedRotation = false, pretension = false, implicitWall = true;
    std::vector<std::string> fixedAxes;
    std::unique_ptr<MotionLaw<Dim>> motion;
    bool contact = true;
    double restitution = 0.5, friction = 0.3, slipSpeed = 0.01;
    std::optional<double> contactDistance, contactStiffness;  // default: the spacing; automatic
    std::vector<MooringLine<Dim>> lines;
};

// An optional key without a default, read through its description when given; when absent its name still counts as
// asked for (getOr registers it), so that a misspelt one is told the nearest valid name.
template <class T>
std::optional<T> optionalKey(const KeyReference& keys, const Dictionary& d, const std::string& path, const T& unused,
                             const Range& range) {
    const bool given = d.found(path.substr(path.rfind('/') + 1));
    const T value = keys.getOr<T>(d, path, unused, range);
    return given ? std::optional<T>(value) : std::nullopt;
}

// Reads one body's keys through rigidBodiesKeys; loadFiles false: a motion table's key without its file.
template <int Dim>
BodySettings<Dim> readBodySettings(const Dictionary& d, const Vec<Dim>& gravity, const std::filesystem::path& caseDir,
                                   bool loadFiles) {
    const KeyReference& keys = rigidBodiesKeys();
    BodySettings<Dim> b;
    (void)keys.get<std::string>(d, at + "region");  // checked by the caller against the case's regions
    const Vec<Dim> zero = Vec<Dim>::Zero();
    b.mass = optionalKey<double>(keys, d, at + "mass", 1.0, greaterThan(0));
    if (!b.mass) b.density = keys.get<double>(d, at + "density");
    b.centre = optionalKey<Vec<Dim>>(keys, d, at + "centreOfMass", zero, {});
    if constexpr (Dim == 2) {
        b.inertia = optionalKey<double>(keys, d, at + "inertia", 1.0, greaterThan(0));
    } else if (d.found("inertia")) {
        (void)keys.key(at + "inertia");
        b.inertia = d.get<Eigen::Matrix3d>("inertia");
        requirePhysicalInertia(d, "inertia", *b.inertia);
    }
    b.velocity = optionalKey<Vec<Dim>>(keys, d, at + "velocity", zero, {});
    b.fixed = keys.get<bool>(d, at + "fixed");
    b.fixedAxes = keys.get<std::vector<std::string>>(d, at + "fixedAxes");
    b.fixedRotation = keys.get<bool>(d, at + "fixedRotation");
    if (const Dictionary* md = keys.subDictPtr(d, at + "motion")) {
        if (b.fixed) d.failAt("motion", "a body is either fixed or follows a prescribed motion, not both");
        b.motion = makeTranslationLaw<Dim>(*md, caseDir, keys, at + "motion/", loadFiles);
    }
    const Dictionary* cd = keys.subDictPtr(d, at + "contact");
    b.contact = !cd || keys.choice(*cd, at + "contact/type") == "springDashpot";
    if (cd && b.contact) {
        b.restitution = keys.get<double>(*cd, at + "contact/restitution");
        b.contactDistance = optionalKey<double>(keys, *cd, at + "contact/distance", 1.0, greaterThan(0));
        b.friction = keys.get<double>(*cd, at + "contact/friction");
        b.slipSpeed = keys.get<double>(*cd, at + "contact/slipSpeed");
        const Entry* k = cd->findEntry("stiffness");
        if (k && !k->startsWithWord("auto"))
            b.contactStiffness = keys.require<double>(*cd, at + "contact/stiffness", greaterThan(0));
        else
            keys.markUsed(*cd, at + "contact/stiffness");
    }
    if (cd) cd->checkUnused();
    b.implicitWall = keys.choice(d, at + "wallAcceleration") == "implicit";
    b.pretension = keys.get<bool>(d, at + "pretension");
    b.pretensionOffset = optionalKey<Vec<Dim>>(keys, d, at + "pretensionOffset", zero, {});
    if (b.pretensionOffset && !b.pretension) d.failAt("pretensionOffset", "pretensionOffset needs pretension yes");
    if (const Dictionary* moorings = keys.subDictPtr(d, at + "moorings")) {
        for (const auto& me : moorings->entries()) {
            if (!me.isDict()) moorings->failAt(me.keyword(), "each mooring line is a dictionary { anchor ...; }");
            moorings->markUsed(me.keyword());
            b.lines.push_back(readMooringLine<Dim>(me.dict(), gravity, keys, at + "moorings/<line>/"));
            me.dict().checkUnused();
        }
    }
    d.checkUnused();
    return b;
}

void readRigidBodiesKeys(const Dictionary& rigidBodies) {
    for (const auto& e : rigidBodies.entries()) {
        rigidBodies.markUsed(e.keyword());
        (void)readBodySettings<2>(e.dict(), Vec<2>(0, -9.81), {}, false);
    }
}

}  // namespace

template <int Dim>
FloatingBodies<Dim>::FloatingBodies(const std::filesystem::path& caseDir, ParticleSet<Dim>& particles,
                                    const Vec<Dim>& gravity, const std::filesystem::path& restartFolder)
    : gravity_(gravity) {
    const auto file = caseDir / "constant" / "rigidBodies";
    if (!std::filesystem::is_regular_file(file)) return;
    const Dictionary dict = Dictionary::fromFile(file);
    const bool restart = !restartFolder.empty();
    if (restart && !particles.findField("bodyOffset"))
        dict.fail("restarting from " + restartFolder.string() +
                  ", whose particles have no bodyOffset field: it was not written by a run with floating bodies; "
                  "start from time 0 (startFrom startTime; startTime 0;)");
    const Dictionary info = Dictionary::fromFile(caseDir / "constant" / "particles" / "particleInfo");
    const Dictionary& regions = info.subDict("regions");
    const double spacing = info.get<double>("spacing", greaterThan(0));
    const std::vector<std::string> regionNames = regions.keys();
    bodyOfRegion_.assign(regionNames.size(), -1);
    // addField first: it may move the other fields, so references to them are taken after it.
    Field& offset = particles.addField("bodyOffset", FieldType::vector);
    const IntField& region = particles.intField("region");
    const Field& volume = particles.field("volume");
    const std::vector<std::string> axisNames =
        Dim == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
    for (const auto& e : dict.entries()) {
        if (!e.isDict()) dict.failAt(e.keyword(), "each floating body is a dictionary { region ...; density ...; }");
        dict.markUsed(e.keyword());
        const Dictionary& d = e.dict();
        BodySettings<Dim> settings = readBodySettings<Dim>(d, gravity, caseDir, true);
        Body body;
        body.rb.name = e.keyword();
        body.region = d.getChoice("region", regionNames);
        const Dictionary& r = regions.subDict(body.region);
        if (r.get<std::string>("kind") != "wall")
            d.failAt("region", "region '" + body.region + "' is of kind " + r.get<std::string>("kind") +
                                   "; a floating body is made of wall particles (kind wall in genParticlesDict)");
        const int index = r.get<int>("index");
        if (bodyOfRegion_[static_cast<std::size_t>(index)] >= 0)
            d.failAt("region", "region '" + body.region + "' already belongs to another body");

        // Geometry from the particles: volume, centre, inertia per unit density (each particle a cube of its
        // volume, whose own inertia V dx^2/6 is added so that a solid block gets the continuum value). Summed in
        // the order of the particles' ids, not of their place in the set (which each re-sort changes), so that a
        // restart gets the mass and inertia of the original start to the last bit.
        std::vector<std::size_t> members;
        for (std::size_t i = particles.kindBegin(ParticleKind::wall); i < particles.kindEnd(ParticleKind::wall); ++i)
            if (region.values[i] == index) members.push_back(i);
        std::sort(members.begin(), members.end(),
                  [&](std::size_t a, std::size_t b) { return particles.ids()[a] < particles.ids()[b]; });
        double V = 0;
        Vec<Dim> c = Vec<Dim>::Zero();
        for (std::size_t i : members) V += volume(i), c += volume(i) * particles.position(i), ++body.particles;
        if (body.particles == 0) d.failAt("region", "region '" + body.region + "' has no particles");
        c /= V;
        const double density = settings.mass ? *settings.mass / V : *settings.density;
        body.rb.mass = density * V;
        body.rb.centre = settings.centre.value_or(c);
        typename RotationTraits<Dim>::Inertia I{};
        if constexpr (Dim == 3) I.setZero();
        for (std::size_t i : members) {
            Vec<Dim> s;
            for (int k = 0; k < Dim; ++k) s[k] = offset.comp[k][i];
            if (!restart) s = particles.position(i) - body.rb.centre;  // at the start the body frame is the world's
            const double m = density * volume(i), a2 = std::pow(volume(i), 2.0 / Dim);
            for (int k = 0; k < Dim; ++k) offset.comp[k][i] = s[k];
            body.radius = std::max(body.radius, s.norm());
            if constexpr (Dim == 2)
                I += m * (s.squaredNorm() + a2 / 6);
            else
                I += m * ((s.squaredNorm() + a2 / 6) * Eigen::Matrix3d::Identity() - s * s.transpose());
        }
        body.rb.inertia = settings.inertia.value_or(I);
        body.rb.velocity = settings.velocity.value_or(Vec<Dim>::Zero());
        const bool fixed = settings.fixed;
        for (const auto& axis : settings.fixedAxes) {
            const auto it = std::find(axisNames.begin(), axisNames.end(), axis);
            if (it == axisNames.end())
                d.failAt("fixedAxes", "unknown axis '" + axis + "' (valid: x y" + (Dim == 3 ? " z)" : ")"));
            body.rb.translationFixed[static_cast<std::size_t>(it - axisNames.begin())] = true;
        }
        if (fixed) body.rb.translationFixed.fill(true);
        body.rb.rotationFixed = fixed || settings.fixedRotation;
        if (settings.motion) {
            body.motion = std::move(settings.motion);
            body.motionOrigin = body.rb.centre;
            body.rb.translationFixed.fill(true);  // the integrators leave it to the law
            body.rb.rotationFixed = true;
        }
        if (settings.contact) {
            const double distance = settings.contactDistance.value_or(spacing);
            body.contact = BodyContact<Dim>::automatic(body.rb.mass, body.particles, spacing, gravity.norm(),
                                                       settings.restitution, distance);
            body.contact.friction = settings.friction;
            body.contact.slipSpeed = settings.slipSpeed;
            if (settings.contactStiffness) {
                body.contact.stiffness = *settings.contactStiffness;
                body.contact.damping = BodyContact<Dim>::dampingFor(
                    body.contact.stiffness, body.rb.mass / BodyContact<Dim>::faceParticles(body.particles),
                    settings.restitution);
            }
        }
        body.implicitWall = settings.implicitWall;
        body.pretension = settings.pretension;
        body.pretensionOffset = settings.pretensionOffset.value_or(Vec<Dim>::Zero());
        for (MooringLine<Dim>& line : settings.lines) {
            // Body frame = world frame at the start, from the body's centre.
            if (line.catenary) {
                line.hangingLine.fairlead = line.fairlead - body.rb.centre;
                body.catenaries.push_back(line.hangingLine);
            } else {
                line.spring.fairlead = line.fairlead - body.rb.centre;
                body.moorings.push_back(line.spring);
            }
        }
        body.regionIndex = index;
        bodyOfRegion_[static_cast<std::size_t>(index)] = static_cast<int>(bodies_.size());
        updateAccelerations(body);
        bodies_.push_back(std::move(body));
    }
    if (restart) readState(restartFolder / "uniform" / "rigidBodies");
}

namespace {

template <class V>
std::string exactVector(const V& v) {
    std::ostringstream os;
    os << std::setprecision(17) << '(';
    for (int k = 0; k < static_cast<int>(v.size()); ++k) os << (k ? " " : "") << v[k];
    return os.str() + ')';
}

std::string exactScalar(double v) {
    std::ostringstream os;
    os << std::setprecision(17) << v;
    return os.str();
}

}  // namespace

template <int Dim>
std::string FloatingBodies<Dim>::stateDictionary(const std::string& timeName) const {
    std::ostringstream os;
    os << "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n    location    \"" << timeName
       << "/uniform\";\n    object      rigidBodies;\n}\n\n";
    auto angular = [](const AngularVector& a) {
        if constexpr (Dim == 2)
            return exactScalar(a);
        else
            return exactVector(a);
    };
    for (const auto& b : bodies_) {
        os << b.rb.name << "\n{\n";
        os << "    centre        " << exactVector(b.rb.centre) << ";\n";
        os << "    velocity      " << exactVector(b.rb.velocity) << ";\n";
        if constexpr (Dim == 2)
            os << "    orientation   " << exactScalar(b.rb.orientation) << ";\n";
        else
            os << "    orientation   " << exactVector(b.rb.orientation.coeffs()) << ";   // quaternion (x y z w)\n";
        os << "    omega         " << angular(b.rb.omega) << ";\n";
        os << "    acceleration  " << exactVector(b.A) << ";\n";
        os << "    angularAcceleration " << angular(b.alpha) << ";\n";
        os << "    fluidForce    " << exactVector(b.fluidForce) << ";\n";
        os << "    fluidTorque   " << angular(b.fluidTorque) << ";\n";
        os << "    contactForce  " << exactVector(b.contactForce) << ";\n";
        os << "    contactTorque " << angular(b.contactTorque) << ";\n";
        std::vector<double> rest;
        for (const auto& m : b.moorings) rest.push_back(m.restLength);
        os << "    restLengths   " << exactVector(rest) << ";\n";
        // The lines' fairleads in the body frame: fixed at the start from constant/rigidBodies (world = body frame
        // then), so a restart, whose body has moved and turned, takes them from here.
        std::vector<double> fairleads;
        for (const auto& m : b.moorings)
            for (int k = 0; k < Dim; ++k) fairleads.push_back(m.fairlead[k]);
        for (const auto& c : b.catenaries)
            for (int k = 0; k < Dim; ++k) fairleads.push_back(c.fairlead[k]);
        os << "    fairleads     " << exactVector(fairleads) << ";\n";
        if (b.motion) os << "    motionOrigin  " << exactVector(b.motionOrigin) << ";\n";
        std::vector<double> hv;  // the catenaries' last (H, V): Newton's start, so that a restart is exact
        for (const auto& c : b.catenaries) hv.push_back(c.last.H), hv.push_back(c.last.V);
        os << "    catenaryTensions " << exactVector(hv) << ";\n}\n\n";
    }
    return os.str();
}

template <int Dim>
void FloatingBodies<Dim>::readState(const std::filesystem::path& file) {
    if (!std::filesystem::is_regular_file(file))
        throw InputError(file.string() +
                         ": missing: the floating bodies' state of the restart folder; restart from a "
                         "folder written by a run with floating bodies, or from time 0");
    const Dictionary dict = Dictionary::fromFile(file);
    auto angular = [](const Dictionary& d, const std::string& key) {
        if constexpr (Dim == 2)
            return d.get<double>(key);
        else
            return d.get<Vec<3>>(key);
    };
    for (auto& b : bodies_) {
        const Dictionary& d = dict.subDict(b.rb.name);
        b.rb.centre = d.get<Vec<Dim>>("centre");
        b.rb.velocity = d.get<Vec<Dim>>("velocity");
        if constexpr (Dim == 2) {
            b.rb.orientation = d.get<double>("orientation");
        } else {
            const auto q = d.get<std::vector<double>>("orientation");
            if (q.size() != 4) d.failAt("orientation", "a quaternion is four numbers (x y z w)");
            b.rb.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
        }
        b.rb.omega = angular(d, "omega");
        b.A = d.get<Vec<Dim>>("acceleration");
        b.alpha = angular(d, "angularAcceleration");
        b.fluidForce = d.get<Vec<Dim>>("fluidForce");
        b.fluidTorque = angular(d, "fluidTorque");
        b.contactForce = d.get<Vec<Dim>>("contactForce");
        b.contactTorque = angular(d, "contactTorque");
        const auto rest = d.get<std::vector<double>>("restLengths");
        if (rest.size() != b.moorings.size())
            d.failAt("restLengths", "the state has " + std::to_string(rest.size()) +
                                        " mooring lines, constant/rigidBodies " + std::to_string(b.moorings.size()));
        for (std::size_t k = 0; k < rest.size(); ++k) b.moorings[k].restLength = rest[k];
        const auto fairleads = d.get<std::vector<double>>("fairleads");
        if (fairleads.size() != Dim * (b.moorings.size() + b.catenaries.size()))
            d.failAt("fairleads", "the state has " + std::to_string(fairleads.size() / Dim) +
                                      " fairleads, constant/rigidBodies " +
                                      std::to_string(b.moorings.size() + b.catenaries.size()) + " lines");
        std::size_t f = 0;
        for (auto& m : b.moorings)
            for (int k = 0; k < Dim; ++k) m.fairlead[k] = fairleads[f++];
        for (auto& c : b.catenaries)
            for (int k = 0; k < Dim; ++k) c.fairlead[k] = fairleads[f++];
        if (b.motion) b.motionOrigin = d.get<Vec<Dim>>("motionOrigin");
        const auto hv = d.get<std::vector<double>>("catenaryTensions");
        if (hv.size() != 2 * b.catenaries.size())
            d.failAt("catenaryTensions", "the state has " + std::to_string(hv.size() / 2) +
                                             " catenary lines, constant/rigidBodies " +
                                             std::to_string(b.catenaries.size()));
        for (std::size_t k = 0; k < b.catenaries.size(); ++k) b.catenaries[k].last = {hv[2 * k], hv[2 * k + 1]};
        b.pretension = false;  // done at the start of the original run
        d.checkUnused();
    }
}

template <int Dim>
void FloatingBodies<Dim>::checkNotPrescribed(const WallMotion<Dim>& motion) const {
    for (const auto& b : bodies_)
        if (motion.moves(b.regionIndex))
            throw InputError("constant/rigidBodies: body '" + b.rb.name + "': region '" + b.region +
                             "' is also moved by constant/wallMotion; a region either follows a prescribed motion "
                             "(wallMotion) or moves freely (rigidBodies), not both");
}

template <int Dim>
void FloatingBodies<Dim>::updateAccelerations(Body& b) const {
    Vec<Dim> F = b.fluidForceAtRest + b.contactForce + b.rb.mass * gravity_;
    AngularVector T = b.fluidTorqueAtRest + b.contactTorque;
    for (const auto& s : b.moorings) {
        const Vec<Dim> f = s.force(b.rb);
        F += f;
        T += b.rb.torque(s.fairleadPosition(b.rb), f);
    }
    for (const auto& c : b.catenaries) {
        const Vec<Dim> f = c.force(b.rb);
        F += f;
        T += b.rb.torque(c.fairleadPosition(b.rb), f);
    }
    if (b.implicitWall && !b.motion)
        b.rb.accelerations(F + b.centripetalForce, T + b.centripetalTorque, b.addedMass, b.A, b.alpha);
    else
        b.rb.accelerations(F, T, b.A, b.alpha);
}

template <int Dim>
double FloatingBodies<Dim>::wallPressureChange(const Body& body, std::size_t k, const Vec<Dim>& xk,
                                               const Vec<Dim>& A, const AngularVector& alpha) const {
    const Vec<Dim> r = xk - body.rb.centre;
    const Vec<Dim> a = A + RigidBody<Dim>::cross(alpha, r) +
                       RigidBody<Dim>::cross(body.rb.omega, RigidBody<Dim>::cross(body.rb.omega, r));
    double dp = 0;
    for (int d = 0; d < Dim; ++d) dp -= pressureSlope_[Dim * k + d] * a[d];
    return dp;
}

template <int Dim>
bool FloatingBodies<Dim>::pretension() {
    bool changed = false;
    for (auto& b : bodies_) {
        if (!b.pretension || b.moorings.empty()) continue;
        changed = true;
        // Tensions T >= 0 along the unit vectors towards the anchors that sum to -(fluid force + weight), less what
        // catenary lines carry (their tension follows from their own length). The fluid force at rest: what the
        // wall pressure adds for the body's acceleration vanishes at the equilibrium.
        Vec<Dim> load = -(b.fluidForceAtRest + b.rb.mass * gravity_);
        for (const auto& c : b.catenaries) load -= c.force(b.rb);
        // The lines' geometry at the equilibrium position (the start shifted by pretensionOffset); the fluid load is
        // the one measured at the start.
        const RigidBody<Dim> atStart = b.rb;
        b.rb.centre += b.pretensionOffset;
        // The minimum-norm tensions T_k = u_k . (sum_l u_l u_l^T)^-1 load along the unit vectors u_k towards the
        // anchors (exact for two lines in 2D); with all lines parallel each takes its share along them. Fixed-size
        // algebra only: Eigen's dynamic products trip g++ 12's -Wmaybe-uninitialized under AVX-512.
        std::vector<Vec<Dim>> u;
        Eigen::Matrix<double, Dim, Dim> UUt = Eigen::Matrix<double, Dim, Dim>::Zero();
        for (const auto& line : b.moorings) {
            u.push_back((line.anchor - line.fairleadPosition(b.rb)).normalized());
            UUt += u.back() * u.back().transpose();
        }
        const bool spans = std::abs(UUt.determinant()) > 1e-12;
        const Vec<Dim> w = spans ? Vec<Dim>(UUt.inverse() * load) : Vec<Dim>(load / static_cast<double>(u.size()));
        std::vector<double> T;
        for (const auto& uk : u) T.push_back(uk.dot(w));
        for (std::size_t k = 0; k < b.moorings.size(); ++k) {
            auto& line = b.moorings[k];
            const double length = (line.fairleadPosition(b.rb) - line.anchor).norm();
            line.restLength = length - std::max(T[k], 0.0) / line.stiffness;
        }
        b.rb = atStart;
        updateAccelerations(b);
    }
    return changed;
}

template <int Dim>
void FloatingBodies<Dim>::prescribe(double t) {
    for (auto& b : bodies_) {
        if (!b.motion) continue;
        Vec<Dim> x, u, a;
        b.motion->evaluate(t, b.motionOrigin, x, u, a);
        b.rb.centre = x, b.rb.velocity = u, b.A = a, b.motionAcceleration = a;
    }
}

template <int Dim>
void FloatingBodies<Dim>::place(FluidFields<Dim>& f, const ParticleSet<Dim>& ps) const {
    if (bodies_.empty()) return;
    const IntField& region = ps.intField("region");
    const Field& offset = ps.field("bodyOffset");
    const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(f.wallBegin), e = static_cast<std::ptrdiff_t>(f.wallEnd);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t kk = b; kk < e; ++kk) {
        const int r = region.values[static_cast<std::size_t>(kk)];
        if (!isBodyRegion(r)) continue;
        const Body& body = bodies_[static_cast<std::size_t>(bodyOfRegion_[r])];
        Vec<Dim> s;
        for (int d = 0; d < Dim; ++d) s[d] = offset.comp[d][static_cast<std::size_t>(kk)];
        const Vec<Dim> x = body.rb.pointPosition(s), u = body.rb.pointVelocity(s);
        // The acceleration Adami's wall pressure sees is left zero here: with the body's last acceleration there
        // the feedback would be explicit and diverge for light bodies. computeForces adds it implicitly (header).
        for (int d = 0; d < Dim; ++d) f.x[d][kk] = x[d], f.u[d][kk] = u[d], f.a[d][kk] = 0.0;
    }
}

template <int Dim>
void FloatingBodies<Dim>::saveStart() {
    for (auto& b : bodies_) b.start = b.rb;
}

template <int Dim>
void FloatingBodies<Dim>::restoreStart() {
    for (auto& b : bodies_) b.rb = b.start;
}

template <int Dim>
void FloatingBodies<Dim>::kick(double dt) {
    for (auto& b : bodies_) b.rb.kick(dt, b.A, b.alpha);
}

template <int Dim>
void FloatingBodies<Dim>::drift(double dt) {
    for (auto& b : bodies_) b.rb.drift(dt);
}

template <int Dim>
double FloatingBodies<Dim>::maxPointSpeed() const {
    double v = 0;
    for (const auto& b : bodies_) {
        double w;
        if constexpr (Dim == 2)
            w = std::abs(b.rb.omega);
        else
            w = b.rb.omega.norm();
        v = std::max(v, b.rb.velocity.norm() + w * b.radius);
    }
    return v;
}

template <int Dim>
void FloatingBodies<Dim>::report(std::vector<FloatingBodyReport<Dim>>& out) const {
    out.resize(bodies_.size());
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
        const Body& b = bodies_[k];
        FloatingBodyReport<Dim>& r = out[k];
        r.name = b.rb.name;
        r.centre = b.rb.centre, r.velocity = b.rb.velocity, r.fluidForce = b.fluidForce;
        r.contactForce = b.contactForce;
        r.mooringForce.setZero();
        r.mooringTensions.clear();
        for (const auto& s : b.moorings) r.mooringForce += s.force(b.rb), r.mooringTensions.push_back(s.tension(b.rb));
        for (const auto& c : b.catenaries) {
            double tension = 0;
            r.mooringForce += c.force(b.rb, &tension);
            r.mooringTensions.push_back(tension);
        }
        if constexpr (Dim == 2) {
            r.rotation[0] = b.rb.orientation, r.omega[0] = b.rb.omega, r.fluidTorque[0] = b.fluidTorque;
        } else {
            const Eigen::AngleAxisd aa(b.rb.orientation);
            r.rotation = aa.angle() * aa.axis(), r.omega = b.rb.omega, r.fluidTorque = b.fluidTorque;
        }
    }
}

template <int Dim>
std::vector<std::string> FloatingBodies<Dim>::describe() const {
    std::vector<std::string> lines;
    for (const auto& b : bodies_) {
        std::ostringstream s;
        s << b.rb.name << " (region " << b.region << ", " << b.particles << " particles, mass " << b.rb.mass
          << ", centre (" << b.rb.centre.transpose() << ")";
        if (b.rb.rotationFixed &&
            std::all_of(b.rb.translationFixed.begin(), b.rb.translationFixed.end(), [](bool x) { return x; }))
            s << ", held fixed";
        s << ", " << b.moorings.size() + b.catenaries.size() << " mooring lines, wall acceleration "
          << (b.implicitWall ? "implicit (added mass)" : "zero") << ")";
        lines.push_back(s.str());
    }
    return lines;
}

template class FloatingBodies<2>;
template class FloatingBodies<3>;

}  // namespace op
