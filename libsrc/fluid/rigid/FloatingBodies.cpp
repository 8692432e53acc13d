#include "fluid/rigid/FloatingBodies.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/Error.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "fluid/rigid/MooringLine.hpp"

namespace op {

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
        const bool hasMass = d.found("mass");
        const double density =
            hasMass ? d.get<double>("mass", greaterThan(0)) / V : d.get<double>("density", greaterThan(0));
        body.rb.mass = density * V;
        body.rb.centre = d.found("centreOfMass") ? d.get<Vec<Dim>>("centreOfMass") : c;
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
        body.rb.inertia = I;
        if (d.found("inertia")) {
            if constexpr (Dim == 2)
                body.rb.inertia = d.get<double>("inertia", greaterThan(0));
            else
                body.rb.inertia = d.get<Eigen::Matrix3d>("inertia");
        }
        body.rb.velocity = d.found("velocity") ? d.get<Vec<Dim>>("velocity") : Vec<Dim>::Zero();
        const bool fixed = d.getOrDefault<bool>("fixed", false);
        for (const auto& axis : d.getOrDefault<std::vector<std::string>>("fixedAxes", {})) {
            const auto it = std::find(axisNames.begin(), axisNames.end(), axis);
            if (it == axisNames.end())
                d.failAt("fixedAxes", "unknown axis '" + axis + "' (valid: x y" + (Dim == 3 ? " z)" : ")"));
            body.rb.translationFixed[static_cast<std::size_t>(it - axisNames.begin())] = true;
        }
        if (fixed) body.rb.translationFixed.fill(true);
        body.rb.rotationFixed = fixed || d.getOrDefault<bool>("fixedRotation", false);
        if (const Dictionary* md = d.subDictPtr("motion")) {
            if (fixed) d.failAt("motion", "a body is either fixed or follows a prescribed motion, not both");
            body.motion = makeTranslationLaw<Dim>(*md, caseDir);
            body.motionOrigin = body.rb.centre;
            body.rb.translationFixed.fill(true);  // the integrators leave it to the law
            body.rb.rotationFixed = true;
        }
        const Dictionary* cd = d.subDictPtr("contact");
        if (!cd || cd->getChoice("type", {"springDashpot", "none"}, "springDashpot") == "springDashpot") {
            const double restitution = cd ? cd->getOrDefault<double>("restitution", 0.5, between(0, 1)) : 0.5;
            const double distance = cd ? cd->getOrDefault<double>("distance", spacing, greaterThan(0)) : spacing;
            body.contact = BodyContact<Dim>::automatic(body.rb.mass, body.particles, spacing, gravity.norm(),
                                                       restitution, distance);
            body.contact.friction = cd ? cd->getOrDefault<double>("friction", 0.3, atLeast(0)) : 0.3;
            body.contact.slipSpeed = cd ? cd->getOrDefault<double>("slipSpeed", 0.01, greaterThan(0)) : 0.01;
            const Entry* k = cd ? cd->findEntry("stiffness") : nullptr;
            if (k && !k->startsWithWord("auto")) {
                body.contact.stiffness = cd->get<double>("stiffness", greaterThan(0));
                body.contact.damping = BodyContact<Dim>::dampingFor(
                    body.contact.stiffness, body.rb.mass / BodyContact<Dim>::faceParticles(body.particles),
                    restitution);
            } else if (cd) {
                cd->markUsed("stiffness");
            }
        }
        if (cd) cd->checkUnused();
        body.implicitWall = d.getChoice("wallAcceleration", {"implicit", "zero"}, "implicit") == "implicit";
        body.pretension = d.getOrDefault<bool>("pretension", false);
        if (d.found("pretensionOffset")) {
            if (!body.pretension) d.failAt("pretensionOffset", "pretensionOffset needs pretension yes");
            body.pretensionOffset = d.get<Vec<Dim>>("pretensionOffset");
        }
        if (const Dictionary* moorings = d.subDictPtr("moorings")) {
            for (const auto& me : moorings->entries()) {
                if (!me.isDict()) moorings->failAt(me.keyword(), "each mooring line is a dictionary { anchor ...; }");
                moorings->markUsed(me.keyword());
                const Dictionary& md = me.dict();
                MooringLine<Dim> line = readMooringLine<Dim>(md, gravity);
                md.checkUnused();
                // Body frame = world frame at the start, from the body's centre.
                if (line.catenary) {
                    line.hangingLine.fairlead = line.fairlead - body.rb.centre;
                    body.catenaries.push_back(line.hangingLine);
                } else {
                    line.spring.fairlead = line.fairlead - body.rb.centre;
                    body.moorings.push_back(line.spring);
                }
            }
        }
        d.checkUnused();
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
