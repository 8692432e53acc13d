#include "solid/functionObjects/SolidBodyMotion.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "functionObjects/FunctionObjectKeys.hpp"

namespace op {

namespace {

// The keys the constructor below reads.
const KeyReference& solidBodyMotionKeys() {
    static const KeyReference& reference = addFunctionObjectKeys(
        "solidBodyMotion", "A deformable body's rigid motion: its mass centre and mean rotation (surge, heave, pitch)",
        {"sphSolidFoam", "fsiCoupled"},
        {{.name = "<name>/bodies",
          .type = "list",
          .fallback = "()",
          .meaning = "the bodies (solidProperties' bodies); () or absent: every body"}},
        constructs<SolidBodyMotion<2>>(), "solidFunctionObject");
    return reference;
}

}  // namespace

template <int Dim>
RigidMotionFit<Dim> fitRigidMotion(const ParticleSet<Dim>& p, int body) {
    const auto& b = p.intField("body").values;
    const Field& m = p.field("mass");
    const Field& u = p.field("displacement");
    Vec<Dim> c = Vec<Dim>::Zero(), c0 = Vec<Dim>::Zero();
    double mass = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (b[i] != body) continue;
        const Vec<Dim> x = p.position(i);
        mass += m(i), c += m(i) * x, c0 += m(i) * (x - vectorAt<Dim>(u, i));
    }
    RigidMotionFit<Dim> fit;
    if (mass == 0) return fit;
    c /= mass, c0 /= mass;
    fit.centre = c;
    // Cross-covariance S = sum m (x - c) (X - c0)^T; the rotation R maximising tr(R^T S) (Kabsch).
    Eigen::Matrix<double, Dim, Dim> S = Eigen::Matrix<double, Dim, Dim>::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (b[i] != body) continue;
        const Vec<Dim> x = p.position(i);
        S += m(i) * (x - c) * (x - vectorAt<Dim>(u, i) - c0).transpose();
    }
    if constexpr (Dim == 2) {
        fit.rotation[0] = std::atan2(S(1, 0) - S(0, 1), S(0, 0) + S(1, 1));
    } else {
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
        if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
        const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
        const Eigen::AngleAxisd aa(R);
        fit.rotation = aa.angle() * aa.axis();
    }
    return fit;
}

template <int Dim>
SolidBodyMotion<Dim>::SolidBodyMotion(const std::string& name, const Dictionary& dict, const Time& time)
    : FunctionObject<SolidScene<Dim>>(name, dict, time), fileName_(dict.fileName()) {
    names_ = solidBodyMotionKeys().get<std::vector<std::string>>(dict, "<name>/bodies");
}

template <int Dim>
void SolidBodyMotion<Dim>::start(const Time& time, const SolidScene<Dim>& scene) {
    if (names_.empty()) names_ = scene.bodyNames;
    bodies_.clear();
    for (const auto& n : names_) {
        const auto it = std::find(scene.bodyNames.begin(), scene.bodyNames.end(), n);
        if (it == scene.bodyNames.end()) {
            std::string valid;
            for (const auto& b : scene.bodyNames) valid += (valid.empty() ? "" : " ") + b;
            throw InputError(fileName_ + ": function object '" + this->name() + "': bodies: no solid body '" + n +
                             "'; bodies: " + valid);
        }
        bodies_.push_back(static_cast<int>(it - scene.bodyNames.begin()));
    }
    FunctionObject<SolidScene<Dim>>::start(time, scene);
}

template <int Dim>
void SolidBodyMotion<Dim>::execute(const Time& time, const SolidScene<Dim>& scene) {
    if (!file_) {
        std::string header = "Time[s]";
        for (const auto& n : names_) {
            for (int d = 0; d < Dim; ++d) header += "\t" + n + "_" + "xyz"[d] + "[m]";
            if constexpr (Dim == 2)
                header += "\t" + n + "_angle[rad]";
            else
                for (int d = 0; d < 3; ++d) header += "\t" + n + "_r" + "xyz"[d] + "[rad]";
        }
        file_.emplace(this->caseDir(), this->name(), this->startTimeName(), "motion.dat", header);
    }
    auto& out = file_->stream();
    out << time.value();
    for (const int b : bodies_) {
        const RigidMotionFit<Dim> fit = fitRigidMotion(scene.particles, b);
        for (int d = 0; d < Dim; ++d) out << '\t' << fit.centre[d];
        for (int d = 0; d < (Dim == 2 ? 1 : 3); ++d) out << '\t' << fit.rotation[d];
    }
    out << '\n';
    out.flush();
}

template RigidMotionFit<2> fitRigidMotion<2>(const ParticleSet<2>&, int);
template RigidMotionFit<3> fitRigidMotion<3>(const ParticleSet<3>&, int);
template class SolidBodyMotion<2>;
template class SolidBodyMotion<3>;

namespace {
const bool registered = FunctionObjectRegistry<SolidScene<2>>::add<SolidBodyMotion<2>>("solidBodyMotion") &&
                        FunctionObjectRegistry<SolidScene<3>>::add<SolidBodyMotion<3>>("solidBodyMotion");
const bool described = (solidBodyMotionKeys(), true);
}

}  // namespace op
