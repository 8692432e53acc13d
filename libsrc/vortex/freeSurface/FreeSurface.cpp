#include "vortex/freeSurface/FreeSurface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "vortex/case/VortexKeys.hpp"

namespace op::vortex {

namespace {

// The surface point that index i (up to two beyond either end) mirrors to in the walls, where d/dx = 0.
int mirrored(int i, int n) {
    return i < 0 ? -1 - i : (i >= n ? 2 * n - 1 - i : i);
}

TankGeometry readGeometry(const Dictionary& d) {
    const KeyReference& keys = vortexSchemesKeys();
    TankGeometry g;
    g.length = keys.get<double>(d, "freeSurface/length");
    g.depth = keys.get<double>(d, "freeSurface/depth");
    g.spacing = keys.get<double>(d, "freeSurface/spacing");
    g.farSpacing = keys.getOr<double>(d, "freeSurface/farSpacing", g.spacing, atLeast(g.spacing));
    g.stretchStart = keys.get<double>(d, "freeSurface/stretchStart");
    g.growth = keys.get<double>(d, "freeSurface/growth");
    g.wallSpacing = keys.getOr<double>(d, "freeSurface/wallSpacing", g.farSpacing, greaterThan(0.0));
    if (g.spacing > 0.25 * g.length) d.failAt("spacing", "must be at most a quarter of the tank length");
    // The fewest panels the tank can have (every surface panel at most farSpacing, the walls and bottom at
    // wallSpacing): refused above what a dense panel system holds, before the panels are laid (which would not end).
    const double fewest = g.length / g.farSpacing + (g.length + 2 * g.depth) / g.wallSpacing;
    constexpr double maxPanels = 1e5;
    if (!(fewest <= maxPanels)) {
        std::ostringstream os;
        os << "a tank " << g.length << " m long and " << g.depth << " m deep needs at least " << fewest
           << " panels at farSpacing and wallSpacing, more than " << maxPanels
           << " (a dense panel system that size does not fit in memory); check length, depth and the spacings";
        d.failAt("length", os.str());
    }
    return g;
}

// `none` leaves the tank's keys unread (and unflagged), so that a case switches with the one word `type`
const bool registeredNone = FreeSurfaceRegistry::add("none", [](const Dictionary& dict) {
    for (const std::string& key : dict.keys()) dict.markUsed(key);
    return std::unique_ptr<FreeSurface>();
});
const bool registeredLinear = FreeSurfaceRegistry::add(
    "linear", [](const Dictionary& dict) { return std::make_unique<FreeSurface>(dict, false); });
const bool registeredNonlinear = FreeSurfaceRegistry::add(
    "nonlinear", [](const Dictionary& dict) { return std::make_unique<FreeSurface>(dict, true); });

}  // namespace

std::unique_ptr<FreeSurface> selectFreeSurface(const Dictionary& dict) {
    return FreeSurfaceRegistry::select(dict, "type", dict);
}

std::vector<KeyDescription> freeSurfaceKeys() {
    const std::string tank = "linear nonlinear";
    return {
        {.name = "freeSurface", .type = "dictionary", .meaning = "unbounded fluid, or a tank under a free surface"},
        {.name = "freeSurface/type",
         .type = "word",
         .example = "linear",
         .choices = {"none", "linear", "nonlinear"},
         .meaning = "none: unbounded fluid (the other keys are left unread, so a case switches by this word); "
                    "linear: the linearised conditions on z = 0; nonlinear: the kinematic and Bernoulli conditions "
                    "where the surface is"},
        {.name = "freeSurface/g",
         .type = "scalar",
         .fallback = "9.81",
         .range = Range{0.0, 1e4, false, true},
         .units = "m/s^2",
         .meaning = "gravity (at most 1e4, a thousand times the Earth's: more is a typo)",
         .onlyWith = tank},
        {.name = "freeSurface/length",
         .type = "scalar",
         .example = "44",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "the tank's length, centred on x = 0",
         .onlyWith = tank},
        {.name = "freeSurface/depth",
         .type = "scalar",
         .example = "5",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "the still water's depth below z = 0",
         .onlyWith = tank},
        {.name = "freeSurface/spacing",
         .type = "scalar",
         .example = "0.1",
         .range = greaterThan(0),
         .units = "m",
         .meaning = "the surface panels' length over the body, up to |x| = stretchStart (at most a quarter of "
                    "length)",
         .onlyWith = tank},
        {.name = "freeSurface/stretchStart",
         .type = "scalar",
         .fallback = "0",
         .range = atLeast(0),
         .units = "m",
         .meaning = "beyond |x| = stretchStart the surface panels grow by `growth` a panel up to farSpacing",
         .onlyWith = tank},
        {.name = "freeSurface/growth",
         .type = "scalar",
         .fallback = "1",
         .range = atLeast(1),
         .units = "-",
         .meaning = "the ratio of one surface panel's length to the last beyond stretchStart",
         .onlyWith = tank},
        {.name = "freeSurface/farSpacing",
         .type = "scalar",
         .example = "0.2",
         .units = "m",
         .meaning = "the longest surface panel (default: spacing; at least spacing)",
         .optional = true,
         .onlyWith = tank},
        {.name = "freeSurface/wallSpacing",
         .type = "scalar",
         .example = "1",
         .units = "m",
         .meaning = "the end walls' and the bottom's panel length (default: farSpacing; > 0)",
         .optional = true,
         .onlyWith = tank},
        {.name = "freeSurface/dampingLength",
         .type = "scalar",
         .example = "12.5",
         .range = atLeast(0),
         .units = "m",
         .meaning = "the absorbing zone at each end (2 dampingLength < length)",
         .onlyWith = tank},
        {.name = "freeSurface/dampingStrength",
         .type = "scalar",
         .fallback = "3",
         .range = atLeast(0),
         .units = "-",
         .meaning = "the absorbing zones' strength: their damping rate rises to dampingStrength sqrt(g / "
                    "dampingLength) at the walls",
         .onlyWith = tank},
        {.name = "freeSurface/bodyPosition",
         .type = "word",
         .fallback = "moving",
         .choices = {"mean", "moving"},
         .meaning = "moving: the body condition where the body is; mean: at its mean position (the linear "
                    "radiation problem; no vorticity; linear surface only)",
         .onlyWith = tank},
        {.name = "freeSurface/smoothingInterval",
         .type = "integer",
         .fallback = "5",
         .range = atLeast(0),
         .units = "-",
         .meaning = "the nonlinear surface is smoothed every this many steps (0: never)",
         .onlyWith = "nonlinear"},
        {.name = "freeSurface/gauges",
         .type = "list",
         .fallback = "()",
         .units = "m",
         .meaning = "wave gauges at these x, inside the tank: their elevation in postProcessing/freeSurface",
         .onlyWith = tank},
        {.name = "freeSurface/vortexClearance",
         .type = "scalar",
         .example = "0.3",
         .units = "m",
         .meaning = "vortex elements stay this far below the surface (default: 2 farSpacing; >= 0)",
         .optional = true,
         .onlyWith = tank},
        {.name = "freeSurface/breakingSlope",
         .type = "scalar",
         .fallback = "0.57735026918962573",
         .range = greaterThan(0),
         .units = "-",
         .meaning = "a surface steeper than this stops the run with a message (tan 30 deg, Stokes' steepest wave)",
         .onlyWith = tank},
    };
}

FreeSurface::FreeSurface(const Dictionary& d, bool nonlinear)
    : FreeSurface(readGeometry(d), vortexSchemesKeys().get<double>(d, "freeSurface/g"),
                  vortexSchemesKeys().get<double>(d, "freeSurface/dampingLength"),
                  vortexSchemesKeys().get<double>(d, "freeSurface/dampingStrength"),
                  vortexSchemesKeys().choice(d, "freeSurface/bodyPosition") == "mean", nonlinear) {
    const KeyReference& keys = vortexSchemesKeys();
    if (nonlinear && bodyAtMean_)
        d.failAt("bodyPosition",
                 "bodyPosition mean is the linear radiation problem; the nonlinear surface needs the "
                 "body where it is (bodyPosition moving)");
    if (nonlinear) smoothingInterval_ = keys.get<int>(d, "freeSurface/smoothingInterval");
    if (2.0 * d.get<double>("dampingLength") >= d.get<double>("length"))
        d.failAt("dampingLength", "the two absorbing zones must leave room for the body (2 dampingLength < length)");
    gauges_ = keys.get<std::vector<double>>(d, "freeSurface/gauges");
    clearance_ = keys.getOr<double>(d, "freeSurface/vortexClearance", clearance_, atLeast(0.0));
    breakingSlope_ = keys.get<double>(d, "freeSurface/breakingSlope");
    for (double x : gauges_)
        if (std::abs(x) >= 0.5 * tank_.length)
            d.failAt("gauges", "every gauge must lie inside the tank, |x| < length / 2");
}

FreeSurface::FreeSurface(const TankGeometry& geometry, double g, double dampingLength, double dampingStrength,
                         bool bodyAtMeanPosition, bool nonlinear)
    : tank_(buildTank(geometry)),
      g_(g),
      bodyAtMean_(bodyAtMeanPosition),
      nu_(Eigen::VectorXd::Zero(tank_.surfacePanels)),
      clearance_(2.0 * geometry.farSpacing),
      nonlinear_(nonlinear) {
    for (int i = 0; i < tank_.surfacePanels; ++i) midpointX_.push_back(tank_.panels[i].midpoint().x());
    if (dampingLength <= 0.0) return;
    const double numax = dampingStrength * std::sqrt(g / dampingLength);
    const double start = 0.5 * tank_.length - dampingLength;
    for (int i = 0; i < tank_.surfacePanels; ++i) {
        const double s = (std::abs(tank_.panels[i].midpoint().x()) - start) / dampingLength;
        if (s > 0.0) nu_[i] = numax * s * s;
    }
}

SurfaceState FreeSurface::still() const {
    return {Eigen::VectorXd::Zero(surfacePanels()), Eigen::VectorXd::Zero(surfacePanels())};
}

SurfaceState FreeSurface::rates(const SurfaceState& s, const Eigen::VectorXd& dphidz,
                                const Eigen::VectorXd& wOmega) const {
    SurfaceState r;
    r.eta = dphidz + wOmega - nu_.cwiseProduct(s.eta - beachLevel(s));
    r.potential = potentialRate(s);
    return r;
}

Eigen::VectorXd FreeSurface::potentialRate(const SurfaceState& s) const {
    return -g_ * s.eta - nu_.cwiseProduct(s.potential);
}

double FreeSurface::volume(const SurfaceState& s) const {
    double v = 0.0;
    for (int i = 0; i < surfacePanels(); ++i) v += s.eta[i] * tank_.panels[i].length();
    return v;
}

Eigen::VectorXd FreeSurface::beachLevel(const SurfaceState& s) const {
    // the nu-weighted mean elevation of each zone (left, right), where nu > 0
    double sum[2] = {0.0, 0.0}, weight[2] = {0.0, 0.0};
    for (int i = 0; i < surfacePanels(); ++i) {
        const int side = tank_.panels[i].midpoint().x() > 0.0 ? 1 : 0;
        const double w = nu_[i] * tank_.panels[i].length();
        sum[side] += w * s.eta[i];
        weight[side] += w;
    }
    Eigen::VectorXd level(surfacePanels());
    for (int i = 0; i < surfacePanels(); ++i) {
        const int side = tank_.panels[i].midpoint().x() > 0.0 ? 1 : 0;
        level[i] = weight[side] > 0.0 ? sum[side] / weight[side] : 0.0;
    }
    return level;
}

double FreeSurface::beachVolumeRate(const SurfaceState& s) const {
    const Eigen::VectorXd level = beachLevel(s);
    double rate = 0.0;
    for (int i = 0; i < surfacePanels(); ++i) rate -= nu_[i] * (s.eta[i] - level[i]) * tank_.panels[i].length();
    return rate;
}

double FreeSurface::maxTimeStep() const {
    double shortest = tank_.length;
    for (int i = 0; i < surfacePanels(); ++i) shortest = std::min(shortest, tank_.panels[i].length());
    const double k = std::numbers::pi / shortest;
    return 0.9 * 2.8 / std::sqrt(g_ * k * std::tanh(k * tank_.depth));
}

FreeSurface::Steepest FreeSurface::steepest(const SurfaceState& s) const {
    Steepest result{0.0, 0.0};
    const auto& p = tank_.panels;
    for (int i = 0; i + 1 < surfacePanels(); ++i) {
        const double x0 = p[i].midpoint().x(), x1 = p[i + 1].midpoint().x();
        const double slope = std::abs((s.eta[i + 1] - s.eta[i]) / (x1 - x0));
        if (slope > result.slope || !std::isfinite(slope)) result = {slope, 0.5 * (x0 + x1)};
        if (!std::isfinite(slope)) break;
    }
    return result;
}

double FreeSurface::elevationAt(const SurfaceState& s, double x) const {
    // linear between the midpoints (a binary search: the nonlinear surface asks this for every vortex element)
    const int n = surfacePanels();
    if (x <= midpointX_[0]) return s.eta[0];
    const int j = static_cast<int>(std::lower_bound(midpointX_.begin(), midpointX_.end(), x) - midpointX_.begin());
    if (j >= n) return s.eta[n - 1];
    const double x0 = midpointX_[j - 1], x1 = midpointX_[j];
    return s.eta[j - 1] + (s.eta[j] - s.eta[j - 1]) * (x - x0) / (x1 - x0);
}

}  // namespace op::vortex

namespace op::vortex {

std::vector<Panel> FreeSurface::panels(const SurfaceState& s) const {
    std::vector<Panel> panels = tank_.panels;
    if (!nonlinear_) return panels;
    const int n = surfacePanels();
    // node heights: linear between the neighbouring midpoints, the end panels' own heights at the walls
    std::vector<double> node(n + 1);
    node[0] = s.eta[0];
    node[n] = s.eta[n - 1];
    for (int k = 1; k < n; ++k) {
        const double xa = tank_.panels[k - 1].midpoint().x(), xb = tank_.panels[k].midpoint().x();
        const double x = tank_.panels[k].start.x();
        node[k] = s.eta[k - 1] + (s.eta[k] - s.eta[k - 1]) * (x - xa) / (xb - xa);
    }
    for (int k = 0; k < n; ++k) {
        panels[k].start.y() = node[k];
        panels[k].end.y() = node[k + 1];
    }
    // the right wall starts and the left wall ends at the surface
    panels[n].start.y() = node[n];
    panels.back().end.y() = node[0];
    return panels;
}

Eigen::VectorXd FreeSurface::slope(const Eigen::VectorXd& f) const {
    // three points on the uneven abscissae; at the ends the values mirrored in the walls (d/dx = 0 there)
    const int n = surfacePanels();
    const double a = 0.5 * tank_.length;
    auto x = [&](int i) {
        return i < 0 ? -2 * a - tank_.panels[0].midpoint().x()
                     : (i >= n ? 2 * a - tank_.panels[n - 1].midpoint().x() : tank_.panels[i].midpoint().x());
    };
    auto value = [&](int i) { return f[mirrored(i, n)]; };
    Eigen::VectorXd d(n);
    for (int i = 0; i < n; ++i) {
        const double h1 = x(i) - x(i - 1), h2 = x(i + 1) - x(i);
        d[i] = (-h2 / (h1 * (h1 + h2))) * value(i - 1) + ((h2 - h1) / (h1 * h2)) * value(i) +
               (h1 / (h2 * (h1 + h2))) * value(i + 1);
    }
    return d;
}

SurfaceState FreeSurface::nonlinearRates(const SurfaceState& s, const Eigen::VectorXd& normalVelocity) const {
    // With the slope e = d(eta)/dx of the panel through (x_i, eta_i) and V_n the water's speed out of it, the
    // surface rises at d(eta)/dt = w - u e = V_n sqrt(1 + e^2) (the flux through the panel per unit of x: the
    // volume then changes by the panels' flux alone), and Phi~ = Phi(x, eta(x)) has Phi~_x = u + w e: together
    // they give (u, w).
    const int n = surfacePanels();
    const std::vector<Panel> p = panels(s);
    const Eigen::VectorXd phiX = slope(s.potential), level = beachLevel(s);
    SurfaceState r;
    r.eta.resize(n);
    r.potential.resize(n);
    for (int i = 0; i < n; ++i) {
        const Vec2 d = p[i].end - p[i].start;
        const double e = d.y() / d.x();
        const double rise = normalVelocity[i] * std::sqrt(1.0 + e * e);
        const double u = (phiX[i] - e * rise) / (1.0 + e * e), w = (rise + e * phiX[i]) / (1.0 + e * e);
        r.eta[i] = rise - nu_[i] * (s.eta[i] - level[i]);
        r.potential[i] = -g_ * s.eta[i] - 0.5 * (u * u + w * w) + w * rise - nu_[i] * s.potential[i];
    }
    return r;
}

void FreeSurface::smooth(SurfaceState& s) const {
    const int n = surfacePanels();
    if (n < 5) return;
    const double before = volume(s);
    // the walls are lines of symmetry of the surface (d/dx = 0 there): the values mirrored beyond them
    auto at = [n](const Eigen::VectorXd& f, int i) { return f[mirrored(i, n)]; };
    for (Eigen::VectorXd* f : {&s.eta, &s.potential}) {
        const Eigen::VectorXd g = *f;
        for (int i = 0; i < n; ++i)
            (*f)[i] = (-at(g, i - 2) + 4.0 * at(g, i - 1) + 10.0 * g[i] + 4.0 * at(g, i + 1) - at(g, i + 2)) / 16.0;
    }
    s.eta.array() += (before - volume(s)) / tank_.length;  // the panels are uneven: keep int eta dx exactly
}

}  // namespace op::vortex
