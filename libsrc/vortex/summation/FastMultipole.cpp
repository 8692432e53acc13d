#include "vortex/summation/FastMultipole.hpp"

#include "vortex/case/VortexKeys.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "core/math/VectorisableExp.hpp"
#include "vortex/summation/Quadtree.hpp"

namespace op::vortex {

static const bool registered = VelocitySummationRegistry::add<FastMultipole>("fastMultipole");

namespace {

using Complex = std::complex<double>;
constexpr int maxOrder = 60;

Complex complexOf(const Vec2& x) {
    return {x.x(), x.y()};
}
// 1 / z without the inf/nan handling of the library's complex division (z is never 0 or non-finite here)
Complex inverse(const Complex& z) {
    return std::conj(z) / std::norm(z);
}

}  // namespace

// The trees, the expansions and the sums at the targets, all in tree order; kept between evaluations so that
// their memory is reused.
class FastMultipole::Workspace {
public:
    void prepare(const VortexBlobs& blobs, const std::vector<Vec2>& targets, bool targetsAreBlobs, double theta,
                 int order, int leafSize) {
        p_ = order;
        theta_ = theta;
        cutoff_ = std::sqrt((order + 1) * std::log(1.0 / theta));
        sources_.rebuild(blobs.position, leafSize);
        if (!targetsAreBlobs) ownTargets_.rebuild(targets, leafSize);
        targetTree_ = targetsAreBlobs ? &sources_ : &ownTargets_;
        targetNodes_ = &targetTree_->nodes();
        const long nS = static_cast<long>(blobs.size()), nT = static_cast<long>(targets.size());
        for (auto* v : {&sx_, &sy_, &gamma_, &sigma_, &inverseSigma2_}) v->resize(nS);
        for (auto* v : {&tx_, &ty_, &nearU_, &nearW_}) v->resize(nT);
        far_.resize(nT);
        const std::vector<int>& sourceOrder = sources_.order();
        const std::vector<Vec2>& sourcePoints = sources_.sortedPoints();
        const std::vector<Vec2>& targetPoints = targetTree_->sortedPoints();
#pragma omp parallel
        {
#pragma omp for schedule(static) nowait
            for (long i = 0; i < nS; ++i) {
                const int k = sourceOrder[i];
                sx_[i] = sourcePoints[i].x();
                sy_[i] = sourcePoints[i].y();
                gamma_[i] = blobs.circulation[k];
                sigma_[i] = blobs.core[k];
                inverseSigma2_[i] = 1.0 / (blobs.core[k] * blobs.core[k]);
            }
#pragma omp for schedule(static)
            for (long i = 0; i < nT; ++i) {
                tx_[i] = targetPoints[i].x();
                ty_[i] = targetPoints[i].y();
                nearU_[i] = nearW_[i] = 0.0;
                far_[i] = 0.0;
            }
        }
        multipole_.assign(sources_.nodes().size() * (p_ + 1), 0.0);
        local_.assign(targetNodes_->size() * (p_ + 1), 0.0);
        sigmaMax_.assign(sources_.nodes().size(), 0.0);
        binomial_.assign((2 * p_ + 1) * (2 * p_ + 1), 0.0);
        for (int n = 0; n <= 2 * p_; ++n) {
            binomial(n, 0) = 1.0;
            for (int k = 1; k <= n; ++k) binomial(n, k) = binomial(n - 1, k - 1) + (k < n ? binomial(n - 1, k) : 0.0);
        }
    }

    void run(std::vector<Vec2>& velocity) {
        const std::vector<int>& targetOrder = targetTree_->order();
        if (sources_.empty() || targetNodes_->empty()) return;
        upward();
        const std::vector<int> tasks = frontier(64);
        const long n = static_cast<long>(tasks.size());
#pragma omp parallel for schedule(dynamic, 1)
        for (long i = 0; i < n; ++i) {
            interact(tasks[i], 0);
            downward(tasks[i]);
        }
        const double inv2pi = 0.5 / std::numbers::pi;
        const long nT = static_cast<long>(tx_.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < nT; ++i)  // u - i w = far / (2 pi i)
            velocity[targetOrder[i]] = Vec2(nearU_[i] + inv2pi * far_[i].imag(), nearW_[i] + inv2pi * far_[i].real());
    }

private:
    double& binomial(int n, int k) {
        return binomial_[n * (2 * p_ + 1) + k];
    }
    double binomial(int n, int k) const {
        return binomial_[n * (2 * p_ + 1) + k];
    }
    Complex* multipole(int node) {
        return &multipole_[static_cast<std::size_t>(node) * (p_ + 1)];
    }
    Complex* local(int node) {
        return &local_[static_cast<std::size_t>(node) * (p_ + 1)];
    }

    // Multipole moments a_m = sum Gamma_k (zeta_k - c)^m: from the blobs at the leaves (P2M, in parallel), then
    // from the children's moments (M2M, the binomial shift of the centre), children before parents (reverse
    // pre-order).
    void upward() {
        const auto& nodes = sources_.nodes();
        const long n = static_cast<long>(nodes.size());
#pragma omp parallel for schedule(dynamic, 64)
        for (long id = 0; id < n; ++id) {
            const QuadtreeNode& node = nodes[id];
            if (!node.leaf()) continue;
            const Complex c = complexOf(node.centre);
            Complex* a = multipole(static_cast<int>(id));
            for (int k = node.begin; k < node.end; ++k) {
                sigmaMax_[id] = std::max(sigmaMax_[id], sigma_[k]);
                const Complex d = Complex(sx_[k], sy_[k]) - c;
                Complex power = gamma_[k];
                for (int m = 0; m <= p_; ++m, power *= d) a[m] += power;
            }
        }
        for (int id = static_cast<int>(n) - 1; id >= 0; --id) {
            const QuadtreeNode& node = nodes[id];
            if (node.leaf()) continue;
            const Complex c = complexOf(node.centre);
            Complex* a = multipole(id);
            for (int child : node.child) {
                if (child < 0) continue;
                sigmaMax_[id] = std::max(sigmaMax_[id], sigmaMax_[child]);
                const Complex d = complexOf(nodes[child].centre) - c;
                std::array<Complex, maxOrder + 1> dPower;
                dPower[0] = 1.0;
                for (int m = 1; m <= p_; ++m) dPower[m] = dPower[m - 1] * d;
                const Complex* b = multipole(child);
                for (int m = 0; m <= p_; ++m)
                    for (int j = 0; j <= m; ++j) a[m] += binomial(m, j) * b[j] * dPower[m - j];
            }
        }
    }

    // Target nodes that split the targets into about `count` disjoint subtrees: the parallel tasks.
    std::vector<int> frontier(std::size_t count) const {
        const auto& nodes = *targetNodes_;
        std::vector<int> tasks{0};
        while (tasks.size() < count) {
            auto largest = std::max_element(tasks.begin(), tasks.end(), [&](int a, int b) {
                const bool splitA = !nodes[a].leaf(), splitB = !nodes[b].leaf();
                return splitA != splitB ? splitB : nodes[a].size() < nodes[b].size();
            });
            if (nodes[*largest].leaf()) break;
            const int parent = *largest;
            tasks.erase(largest);
            for (int child : nodes[parent].child)
                if (child >= 0) tasks.push_back(child);
        }
        return tasks;
    }

    void interact(int t, int s) {
        const QuadtreeNode& T = (*targetNodes_)[t];
        const QuadtreeNode& S = sources_.nodes()[s];
        const Vec2 d = T.centre - S.centre;
        const double R = d.norm();
        if (T.radius + S.radius < theta_ * R && R - T.radius - S.radius > cutoff_ * sigmaMax_[s]) {
            farField(t, s);
        } else if (T.leaf() && S.leaf()) {
            direct(T, S);
        } else if (S.leaf() || (!T.leaf() && T.radius > S.radius)) {
            for (int child : T.child)
                if (child >= 0) interact(child, s);
        } else {
            for (int child : S.child)
                if (child >= 0) interact(t, child);
        }
    }

    // A well-separated pair by the cheapest of its four forms (operation counts, a complex multiply-add = 1).
    void farField(int t, int s) {
        const QuadtreeNode& T = (*targetNodes_)[t];
        const QuadtreeNode& S = sources_.nodes()[s];
        const double terms = p_ + 1, nT = T.size(), nS = S.size();
        const double m2l = terms * terms / 2.0, m2p = nT * terms, p2l = nS * terms, p2p = 1.5 * nT * nS;
        const double cheapest = std::min({m2l, m2p, p2l, p2p});
        if (p2p == cheapest) {
            direct(T, S);
        } else if (m2p == cheapest) {
            multipoleToTargets(T, s);
        } else if (p2l == cheapest) {
            blobsToLocal(t, S);
        } else {
            multipoleToLocal(t, s);
        }
    }

    // M2L: sum a_m / (zeta - c_S)^(m+1) with zeta = c_T + z, D = c_T - c_S, is
    //   sum_l z^l (-1)^l / D^(l+1) sum_m C(m+l, l) a_m / D^m.
    void multipoleToLocal(int t, int s) {
        const Complex inverseD = inverse(complexOf((*targetNodes_)[t].centre) - complexOf(sources_.nodes()[s].centre));
        const Complex* a = multipole(s);
        std::array<Complex, maxOrder + 1> b;
        Complex power = 1.0;
        for (int m = 0; m <= p_; ++m, power *= inverseD) b[m] = a[m] * power;
        Complex* L = local(t);
        Complex scale = inverseD;
        for (int l = 0; l <= p_; ++l, scale *= -inverseD) {
            Complex sum = 0.0;
            for (int m = 0; m <= p_; ++m) sum += binomial(m + l, l) * b[m];
            L[l] += scale * sum;
        }
    }

    // P2L: Gamma / (zeta - zeta_k) = Gamma / (D + z) = sum_l Gamma (-1)^l z^l / D^(l+1), D = c_T - zeta_k.
    void blobsToLocal(int t, const QuadtreeNode& S) {
        const Complex c = complexOf((*targetNodes_)[t].centre);
        Complex* L = local(t);
        for (int k = S.begin; k < S.end; ++k) {
            const Complex inverseD = inverse(c - Complex(sx_[k], sy_[k]));
            Complex term = gamma_[k] * inverseD;
            for (int l = 0; l <= p_; ++l, term *= -inverseD) L[l] += term;
        }
    }

    // M2P: the multipole series at each target, w sum a_m w^m with w = 1 / (zeta - c_S).
    void multipoleToTargets(const QuadtreeNode& T, int s) {
        const Complex c = complexOf(sources_.nodes()[s].centre);
        const Complex* a = multipole(s);
        for (int i = T.begin; i < T.end; ++i) {
            const Complex w = inverse(Complex(tx_[i], ty_[i]) - c);
            Complex horner = a[p_];
            for (int m = p_ - 1; m >= 0; --m) horner = a[m] + w * horner;
            far_[i] += w * horner;
        }
    }

    // P2P with the Gaussian blob kernel (BlobKernel.hpp), the 1/(2 pi) applied once per target.
    void direct(const QuadtreeNode& T, const QuadtreeNode& S) {
        const double* sx = sx_.data() + S.begin;
        const double* sy = sy_.data() + S.begin;
        const double* g = gamma_.data() + S.begin;
        const double* inverseSigma2 = inverseSigma2_.data() + S.begin;
        const int n = S.size();
        const double inv2pi = 0.5 / std::numbers::pi;
        for (int i = T.begin; i < T.end; ++i) {
            const double x = tx_[i], y = ty_[i];
            double u = 0.0, w = 0.0;
#pragma omp simd reduction(+ : u, w)
            for (int k = 0; k < n; ++k) {
                const double dx = x - sx[k], dy = y - sy[k], r2 = dx * dx + dy * dy;
                // straight-line code that vectorises: a blob on the target has core factor 1 - exp(0) = 0
                const double s = r2 * inverseSigma2[k];
                const double core = s < 38.0 ? 1.0 - vectorisableExp(-s) : 1.0;
                const double f = g[k] * core / std::max(r2, 1e-300);
                u -= f * dy;
                w += f * dx;
            }
            nearU_[i] += inv2pi * u;
            nearW_[i] += inv2pi * w;
        }
    }

    // L2L down the subtree (the Taylor shift by the child's offset, Horner's scheme in place) and L2P at its leaves.
    void downward(int t) {
        const QuadtreeNode& T = (*targetNodes_)[t];
        const Complex* L = local(t);
        if (T.leaf()) {
            const Complex c = complexOf(T.centre);
            for (int i = T.begin; i < T.end; ++i) {
                const Complex z = Complex(tx_[i], ty_[i]) - c;
                Complex horner = L[p_];
                for (int l = p_ - 1; l >= 0; --l) horner = L[l] + z * horner;
                far_[i] += horner;
            }
            return;
        }
        for (int child : T.child) {
            if (child < 0) continue;
            const Complex e = complexOf((*targetNodes_)[child].centre) - complexOf(T.centre);
            std::array<Complex, maxOrder + 1> shifted;
            std::copy(L, L + p_ + 1, shifted.begin());
            for (int k = 0; k < p_; ++k)
                for (int j = p_ - 1; j >= k; --j) shifted[j] += e * shifted[j + 1];
            Complex* Lc = local(child);
            for (int l = 0; l <= p_; ++l) Lc[l] += shifted[l];
            downward(child);
        }
    }

    int p_ = 0;
    double theta_ = 0.5, cutoff_ = 0.0;
    Quadtree sources_, ownTargets_;
    const Quadtree* targetTree_ = nullptr;
    const std::vector<QuadtreeNode>* targetNodes_ = nullptr;
    std::vector<double> sx_, sy_, gamma_, sigma_, inverseSigma2_, tx_, ty_, nearU_, nearW_, binomial_;
    std::vector<Complex> far_, multipole_, local_;
    std::vector<double> sigmaMax_;
};

FastMultipole::FastMultipole(const Dictionary& dict)
    : FastMultipole(vortexSchemesKeys().get<double>(dict, "summation/theta"),
                    vortexSchemesKeys().get<int>(dict, "summation/order"),
                    vortexSchemesKeys().get<int>(dict, "summation/leafSize")) {}

FastMultipole::FastMultipole(double theta, int order, int leafSize)
    : theta_(theta), order_(order), leafSize_(leafSize), workspace_(std::make_unique<Workspace>()) {}

FastMultipole::~FastMultipole() = default;

void FastMultipole::velocities(const VortexBlobs& blobs, const std::vector<Vec2>& targets,
                               std::vector<Vec2>& velocity) const {
    velocity.assign(targets.size(), Vec2::Zero());
    workspace_->prepare(blobs, targets, &targets == &blobs.position, theta_, order_, leafSize_);
    workspace_->run(velocity);
}

}  // namespace op::vortex
