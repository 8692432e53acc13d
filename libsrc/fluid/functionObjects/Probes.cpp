#include "fluid/functionObjects/Probes.hpp"

#include <cmath>
#include <sstream>

#include "fluid/functionObjects/KernelFunction.hpp"
#include "fluid/functionObjects/PointGrid.hpp"
#include "fluid/functionObjects/SceneAccess.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// Two unit vectors spanning the plane perpendicular to the unit normal n (3D): the first is the coordinate
// axis least aligned with n, made orthogonal to it, so a wall-normal sensor has edges along the other axes.
void sensorAxes(const Vec3& n, Vec3& t1, Vec3& t2) {
    int k = 0;
    for (int d = 1; d < 3; ++d)
        if (std::abs(n[d]) < std::abs(n[k])) k = d;
    Vec3 a = Vec3::Zero();
    a[k] = 1;
    t1 = (a - a.dot(n) * n).normalized();
    t2 = n.cross(t1);
}

}  // namespace

namespace {

// The keys the constructor below reads.
const KeyReference& probesKeys() {
    static const KeyReference& reference = []() -> const KeyReference& {
        std::vector<KeyDescription> keys{
            {.name = "<name>/fields",
             .type = "list",
             .example = "(pressure)",
             .meaning = "the fluid fields to sample (pressure, velocity, density, ...), one file each"},
            {.name = "<name>/probeLocations",
             .type = "list",
             .example = "((1.6 0.05))",
             .units = "m",
             .meaning = "the points, ((x y) ...) in 2D, ((x y z) ...) in 3D"},
            {.name = "<name>/fixedLocations",
             .type = "switch",
             .fallback = "yes",
             .meaning = "OpenFOAM's key: these probes never move (no is refused)"},
            {.name = "<name>/sensorSize",
             .type = "scalar",
             .fallback = "0",
             .range = atLeast(0),
             .units = "m",
             .meaning = "> 0: each probe is the mean over a sensor of this size centred at its point, perpendicular "
                        "to sensorNormal (a segment in 2D, a square in 3D), like a pressure transducer"},
            {.name = "<name>/sensorNormal",
             .type = "vector",
             .example = "(-1 0)",
             .meaning = "the sensor's normal (needed with sensorSize)",
             .optional = true},
            {.name = "<name>/sensorPoints",
             .type = "integer",
             .fallback = "5",
             .range = between(1, 1000),
             .meaning = "sample points per side of a sensor"},
            {.name = "<name>/sensorFilter",
             .type = "dictionary",
             .meaning = "a sensor's response, fed every time step; <field>Filtered.dat beside <field>.dat",
             .optional = true},
        };
        for (KeyDescription& k : sensorFilterKeys("<name>/sensorFilter")) keys.push_back(std::move(k));
        return addFunctionObjectKeys(
            "probes", "Fluid fields at fixed points or over sensors, by Shepard-normalised kernel interpolation",
            {"deltaSphFluid", "fsiCoupled"}, std::move(keys), constructs<Probes<2>>());
    }();
    return reference;
}

}  // namespace

template <int Dim>
Probes<Dim>::Probes(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<FluidScene<Dim>>(name, dict, time),
      fields_(probesKeys().get<std::vector<std::string>>(dict, "<name>/fields")),
      locations_(probesKeys().get<std::vector<Vec<Dim>>>(dict, "<name>/probeLocations")),
      sensorSize_(probesKeys().get<double>(dict, "<name>/sensorSize")) {
    const KeyReference& keys = probesKeys();
    if (fields_.empty()) dict.failAt("fields", "list at least one field");
    if (locations_.empty()) dict.failAt("probeLocations", "list at least one point");
    // OpenFOAM's probes accept it; these probes never move.
    if (!keys.get<bool>(dict, "<name>/fixedLocations"))
        dict.failAt("fixedLocations", "probes are fixed in space; moving probes are not supported");
    const int perSide = keys.get<int>(dict, "<name>/sensorPoints");
    if (const Dictionary* f = keys.subDictPtr(dict, "<name>/sensorFilter")) filter_.emplace(*f, 1);
    sensorNormal_ = keys.getOr<Vec<Dim>>(dict, "<name>/sensorNormal", Vec<Dim>::Zero(), {});
    if (sensorSize_ > 0) {
        if (!dict.found("sensorNormal")) dict.failAt("sensorSize", "a sensor needs its sensorNormal (nx ny[ nz])");
        if (sensorNormal_.norm() == 0) dict.failAt("sensorNormal", "the sensor normal must not be zero");
        sensorNormal_.normalize();
    }
    // Sample points at the centres of perSide equal parts of each sensor side.
    std::vector<double> offsets;
    for (int k = 0; k < perSide; ++k) offsets.push_back(sensorSize_ * ((k + 0.5) / perSide - 0.5));
    for (const auto& x : locations_) {
        std::vector<Vec<Dim>> pts;
        if (sensorSize_ == 0)
            pts.push_back(x);
        else if constexpr (Dim == 2) {
            const Vec2 t(-sensorNormal_[1], sensorNormal_[0]);
            for (double a : offsets) pts.push_back(x + a * t);
        } else {
            Vec3 t1, t2;
            sensorAxes(sensorNormal_, t1, t2);
            for (double a : offsets)
                for (double b : offsets) pts.push_back(x + a * t1 + b * t2);
        }
        samplePoints_.push_back(std::move(pts));
    }
}

template <int Dim>
std::vector<double> Probes<Dim>::sample(const FluidScene<Dim>& scene, const std::string& fieldName) const {
    const auto& ps = scene.particles;
    const Field& f = requireField(ps, fieldName, this->name());
    const Field& m = requireField(ps, "mass", this->name());
    const Field& rho = requireField(ps, "density", this->name());
    const KernelFunction k = kernelFunction<Dim>(scene.parameters);
    const PointGrid<Dim> grid(ps, scene.fluidBegin(), scene.fluidEnd(), k.support);
    const int nc = f.nComp();
    std::vector<double> out(locations_.size() * nc, 0.0);
    std::vector<double> sum(nc);
    for (std::size_t p = 0; p < locations_.size(); ++p) {
        for (const auto& x : samplePoints_[p]) {
            double sumW = 0;
            std::fill(sum.begin(), sum.end(), 0.0);
            grid.forEachWithin(x, k.support, [&](std::size_t j, const Vec<Dim>&, double r2) {
                const double wv = k.W(std::sqrt(r2), k.h) * m(j) / rho(j);
                sumW += wv;
                for (int c = 0; c < nc; ++c) sum[c] += f(j, c) * wv;
            });
            if (sumW > 0)  // a dry sample point adds 0
                for (int c = 0; c < nc; ++c) out[p * nc + c] += sum[c] / sumW;
        }
        for (int c = 0; c < nc; ++c) out[p * nc + c] /= static_cast<double>(samplePoints_[p].size());
    }
    return out;
}

template <int Dim>
std::string Probes<Dim>::header(int nComp, bool filtered) const {
    // OutputFile writes the first "# "; the other lines carry their own.
    std::ostringstream h;
    h << "Kernel interpolation of the fluid particles (Shepard); a point with no fluid particle in reach reads 0";
    if (sensorSize_ > 0)
        h << "\n# Mean over a sensor of size " << sensorSize_ << " normal to " << formatPoint(sensorNormal_) << ", "
          << samplePoints_[0].size() << " sample points";
    if (filtered) h << "\n# Filtered every time step by the sensor's response: " << filters_.begin()->second.describe();
    if (nComp > 1) h << "\n# Values with several components are written (c0 c1 ...)";
    for (std::size_t p = 0; p < locations_.size(); ++p) h << "\n# Probe " << p << ' ' << formatPoint(locations_[p]);
    h << "\n# Time";
    for (std::size_t p = 0; p < locations_.size(); ++p) h << '\t' << p;
    return h.str();
}

template <int Dim>
void Probes<Dim>::observe(const Time& time, const FluidScene<Dim>& scene) {
    if (!filter_) return;
    for (const auto& fieldName : fields_) {
        std::vector<double> v = sample(scene, fieldName);
        auto it = filters_.find(fieldName);
        if (it == filters_.end()) it = filters_.emplace(fieldName, filter_->forChannels(v.size())).first;
        it->second.add(time.value(), v);
        lastSample_[fieldName] = std::move(v);
    }
    lastSampleTime_ = time.value();
}

template <int Dim>
void Probes<Dim>::writeRow(const std::string& fileName, const Time& time, const std::vector<double>& v,
                           bool filtered) {
    const int nc = static_cast<int>(v.size() / locations_.size());
    auto it = files_.find(fileName);
    if (it == files_.end())
        it = files_
                 .emplace(fileName, OutputFile(this->caseDir(), this->name(), this->startTimeName(),
                                               fileName + ".dat", header(nc, filtered)))
                 .first;
    std::ostream& out = it->second.stream();
    out << time.value();
    for (std::size_t p = 0; p < locations_.size(); ++p) {
        out << '\t';
        if (nc == 1)
            out << v[p];
        else {
            out << '(';
            for (int c = 0; c < nc; ++c) out << (c ? " " : "") << v[p * nc + c];
            out << ')';
        }
    }
    out << '\n';
    out.flush();
}

template <int Dim>
void Probes<Dim>::execute(const Time& time, const FluidScene<Dim>& scene) {
    // observe() has sampled this step already when there is a filter.
    const bool observed = lastSampleTime_ && *lastSampleTime_ == time.value();
    for (const auto& fieldName : fields_) {
        writeRow(fieldName, time, observed ? lastSample_.at(fieldName) : sample(scene, fieldName), false);
        if (observed) writeRow(fieldName + "Filtered", time, filters_.at(fieldName).output(), true);
    }
}

template class Probes<2>;
template class Probes<3>;

namespace {
const bool registered = FunctionObjectRegistry<FluidScene<2>>::add<Probes<2>>("probes") &&
                        FunctionObjectRegistry<FluidScene<3>>::add<Probes<3>>("probes");
const bool described = (probesKeys(), true);
}

}  // namespace op
