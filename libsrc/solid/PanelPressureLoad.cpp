#include "solid/PanelPressureLoad.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <ostream>
#include <sstream>

#include "core/Error.hpp"
#include "solid/SolidPropertiesKeys.hpp"

namespace op {

namespace {

// The numbers after a header line's label ("# x[m]\t..."), or none when the line has another label.
bool headerValues(const std::string& line, const std::string& label, std::vector<double>& values) {
    std::istringstream in(line);
    std::string hash, word;
    if (!(in >> hash >> word) || hash != "#" || word != label) return false;
    values.clear();
    for (double v; in >> v;) values.push_back(v);
    return true;
}

}  // namespace

std::vector<KeyDescription> panelPressureLoadKeys() {
    return {
        {.name = "loads",
         .type = "dictionary",
         .meaning = "loads from a record, each a sub-dictionary named as you like",
         .optional = true},
        {.name = "loads/<load>", .type = "dictionary", .example = "vortex", .meaning = "one recorded load"},
        {.name = "loads/<load>/type",
         .type = "word",
         .example = "panelPressure",
         .choices = {"panelPressure"},
         .meaning = "panelPressure: the pressure on a body's contour, as vortexPlate's panelPressure "
                    "function object records it"},
        {.name = "loads/<load>/file",
         .type = "word",
         .example = "\"../vortex/postProcessing/pressure/0/panelPressure.dat\"",
         .meaning = "the record, relative to the case (or absolute)"},
        {.name = "loads/<load>/regions",
         .type = "list",
         .example = "(plate)",
         .meaning = "the solid regions it loads (absent: all); their particles within a spacing of the "
                    "contour carry the pressure and must go round it",
         .optional = true},
        {.name = "loads/<load>/origin",
         .type = "vector",
         .fallback = "(0 0)",
         .units = "m",
         .meaning = "the body's centre (the record's origin) in the solid's coordinates"},
        {.name = "loads/<load>/time",
         .type = "scalar",
         .example = "4.6",
         .units = "s",
         .meaning = "hold the record's load of this instant (a quasi-static analysis; within the record); "
                    "absent: the load follows the solid's clock",
         .optional = true},
        {.name = "loads/<load>/ramp",
         .type = "scalar",
         .fallback = "0",
         .range = atLeast(0),
         .units = "s",
         .meaning = "the load grows as (1 - cos(pi t / ramp)) / 2 over this time (0: at once)"},
        {.name = "loads/<load>/frameInertia",
         .type = "switch",
         .fallback = "yes",
         .meaning = "the solid is held in the body's frame: every loaded particle also feels -m a_b, the "
                    "body's acceleration from the record"},
    };
}

PanelPressureLoad::Settings PanelPressureLoad::readSettings(const Dictionary& dict) {
    const KeyReference& keys = solidPropertiesKeys();
    Settings s;
    (void)keys.choice(dict, "loads/<load>/type");
    s.file = keys.get<std::string>(dict, "loads/<load>/file");
    // optional keys without a default: read where given
    if (dict.found("regions")) s.regions = keys.require<std::vector<std::string>>(dict, "loads/<load>/regions", {});
    s.origin = keys.get<Vec<2>>(dict, "loads/<load>/origin");
    s.ramp = keys.get<double>(dict, "loads/<load>/ramp");
    s.frameInertia = keys.get<bool>(dict, "loads/<load>/frameInertia");
    if (dict.found("time")) {
        s.held = true;
        s.time = keys.require<double>(dict, "loads/<load>/time", {});
    }
    return s;
}

PanelPressureLoad::PanelPressureLoad(const std::string& name, const Dictionary& dict,
                                     const std::filesystem::path& caseDir, const std::vector<std::string>& regionNames)
    : name_(name) {
    const Settings settings = readSettings(dict);
    const std::filesystem::path given = settings.file;
    file_ = given.is_absolute() ? given : caseDir / given;
    for (const auto& r : settings.regions) {
        const auto it = std::find(regionNames.begin(), regionNames.end(), r);
        if (r.empty() || it == regionNames.end()) {
            std::string known;
            for (const auto& n : regionNames)
                if (!n.empty()) known += (known.empty() ? "" : " ") + n;
            dict.failAt("regions", "no solid region '" + r + "'; regions: " + known);
        }
        regions_.push_back(static_cast<int>(it - regionNames.begin()));
    }
    settings_ = settings;

    std::ifstream in(file_);
    if (!in)
        dict.failAt("file", "cannot read " + file_.string() +
                                " (vortexPlate's panelPressure function object writes it: "
                                "postProcessing/<name>/<startTime>/panelPressure.dat)");
    std::vector<double> x, z, nx, nz, len;
    std::string line;
    int lineNo = 0;
    auto bad = [&](const std::string& why) {
        throw InputError(file_.string() + ":" + std::to_string(lineNo) + ": " + why + " (load '" + name_ + "')");
    };
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        if (line[0] == '#') {
            std::vector<double> v;
            if (headerValues(line, "x[m]", v)) x = v;
            if (headerValues(line, "z[m]", v)) z = v;
            if (headerValues(line, "nx", v)) nx = v;
            if (headerValues(line, "nz", v)) nz = v;
            if (headerValues(line, "length[m]", v)) len = v;
            continue;
        }
        const std::size_t n = x.size();
        if (n == 0 || z.size() != n || nx.size() != n || nz.size() != n || len.size() != n)
            bad("the panels' header lines (x[m], z[m], nx, nz, length[m], one value per panel) must come first");
        std::istringstream row(line);
        std::vector<double> v;
        for (double value; row >> value;) v.push_back(value);
        if (v.size() != 3 + n)
            bad("a row holds " + std::to_string(v.size()) + " numbers; time, ax, az and " + std::to_string(n) +
                " pressures expected");
        for (const double value : v)
            if (!std::isfinite(value)) bad("a value is not finite");
        if (!times_.empty() && !(v[0] > times_.back())) bad("the times must increase");
        times_.push_back(v[0]);
        acceleration_.emplace_back(v[1], v[2]);
        pressure_.insert(pressure_.end(), v.begin() + 3, v.end());
    }
    if (times_.empty()) bad("no rows: the record is empty");
    for (std::size_t j = 0; j < x.size(); ++j) {
        midpoint_.emplace_back(x[j], z[j]);
        normal_.push_back(Vec<2>(nx[j], nz[j]).normalized());
        length_.push_back(len[j]);
    }
    if (settings_.held) {
        if (settings_.time < times_.front() || settings_.time > times_.back())
            dict.failAt("time", "the record " + file_.string() + " covers t = " + std::to_string(times_.front()) +
                                    " .. " + std::to_string(times_.back()) + " s");
    }
}

bool PanelPressureLoad::inRegions(int region) const {
    return regions_.empty() || std::find(regions_.begin(), regions_.end(), region) != regions_.end();
}

void PanelPressureLoad::attach(const ParticleSet<2>& p, double dx) {
    // the contour's chain: panel j runs from start_j = m_j - t_j l_j / 2, the tangent t the normal turned by 90
    // degrees one way or the other, whichever the chain's order follows
    const std::size_t np = midpoint_.size();
    std::vector<Vec<2>> tangent(np);
    double turn = 1.0;
    if (np > 1) {
        const Vec<2> t0(-normal_[0].y(), normal_[0].x());
        if ((midpoint_[1] - midpoint_[0]).dot(t0) < 0) turn = -1.0;
    }
    std::vector<double> arcStart(np + 1, 0.0);
    for (std::size_t j = 0; j < np; ++j) {
        tangent[j] = turn * Vec<2>(-normal_[j].y(), normal_[j].x());
        arcStart[j + 1] = arcStart[j] + length_[j];
    }
    const double perimeter = arcStart[np];
    for (std::size_t j = 0; j < np; ++j) {
        const Vec<2> end = midpoint_[j] + 0.5 * length_[j] * tangent[j];
        const Vec<2> next = midpoint_[(j + 1) % np] - 0.5 * length_[(j + 1) % np] * tangent[(j + 1) % np];
        if ((end - next).norm() > 1e-6 * perimeter)
            throw InputError(file_.string() + ": the panels do not form a closed chain (panel " +
                             std::to_string(j + 1) + " ends " + std::to_string((end - next).norm()) +
                             " m from where the next begins)");
    }

    // the particles within a spacing of the contour, by their place along it
    const Field& x = p.field("position");
    const Field* u = p.findField("displacement");
    const auto& region = p.intField("region").values;
    struct Loaded {
        double s;
        std::int64_t id;
    };
    std::vector<Loaded> near;
    for (std::size_t i = p.kindBegin(ParticleKind::solid); i < p.kindEnd(ParticleKind::solid); ++i) {
        if (!inRegions(region[i])) continue;
        Vec<2> xb(x(i, 0), x(i, 1));
        if (u) xb -= Vec<2>((*u)(i, 0), (*u)(i, 1));
        // x - u carries the round-off of the run so far: on a grid of 1e-6 dx the reference position is the same
        // after a restart as at the start, and so are the shares (a restart continues bit for bit)
        const double grid = 1e-6 * dx;
        for (int d = 0; d < 2; ++d) xb[d] = std::round(xb[d] / grid) * grid;
        xb -= settings_.origin;
        double best = 1e300, s = 0;
        for (std::size_t j = 0; j < np; ++j) {
            const Vec<2> a = midpoint_[j] - 0.5 * length_[j] * tangent[j];
            const double along = std::clamp((xb - a).dot(tangent[j]), 0.0, length_[j]);
            const double d = (xb - a - along * tangent[j]).norm();
            if (d < best) best = d, s = arcStart[j] + along;
        }
        if (best < dx) near.push_back({s, p.ids()[i]});
    }
    if (near.size() < 2)
        throw InputError("load '" + name_ + "': " + std::to_string(near.size()) +
                         " solid particles lie within a spacing of the contour of " + file_.string() +
                         "; is origin the body's centre in the solid's coordinates?");
    // by place along the contour, then by id: the order of the particle set (which a restart's sort changes) does
    // not enter
    std::sort(near.begin(), near.end(),
              [](const Loaded& a, const Loaded& b) { return a.s < b.s || (a.s == b.s && a.id < b.id); });
    const std::size_t n = near.size();
    for (std::size_t k = 0; k < n; ++k) {
        const double gap = k + 1 < n ? near[k + 1].s - near[k].s : near[0].s + perimeter - near[k].s;
        if (gap > 3 * dx)
            throw InputError("load '" + name_ + "': no solid particle within a spacing of " + std::to_string(gap) +
                             " m of the contour after arc length " + std::to_string(near[k].s) +
                             " m: the solid must go round the whole body of " + file_.string());
    }
    // each particle's share: from the midpoint to its neighbour behind to the midpoint to the one ahead
    loaded_.clear();
    shareStart_.assign(1, 0);
    sharePanel_.clear();
    shareLength_.clear();
    for (std::size_t k = 0; k < n; ++k) {
        const double behind = k > 0 ? near[k - 1].s : near[n - 1].s - perimeter;
        const double ahead = k + 1 < n ? near[k + 1].s : near[0].s + perimeter;
        const double lo = 0.5 * (behind + near[k].s), hi = 0.5 * (near[k].s + ahead);
        for (std::size_t j = 0; j < np; ++j) {
            double overlap = 0;
            for (const double shift : {-perimeter, 0.0, perimeter})
                overlap += std::max(0.0, std::min(hi, arcStart[j + 1] + shift) - std::max(lo, arcStart[j] + shift));
            if (overlap > 0) sharePanel_.push_back(j), shareLength_.push_back(overlap);
        }
        loaded_[near[k].id] = k;
        shareStart_.push_back(sharePanel_.size());
    }
}

PanelPressureLoad::Sample PanelPressureLoad::sampleAt(double t) const {
    const double tr = settings_.held ? settings_.time : t;
    const double slack = 1e-9 * std::max(1.0, std::abs(tr));
    if (tr < times_.front() - slack || tr > times_.back() + slack)
        throw FatalError("load '" + name_ + "': the solid's time " + std::to_string(tr) + " s is outside the record " +
                         file_.string() + " (t = " + std::to_string(times_.front()) + " .. " +
                         std::to_string(times_.back()) + " s)");
    if (times_.size() == 1) return {1.0, 0};
    const auto it = std::upper_bound(times_.begin(), times_.end(), tr);
    const std::size_t row =
        std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times_.begin(), 1)) - 1, times_.size() - 2);
    const double w = std::clamp((times_[row + 1] - tr) / (times_[row + 1] - times_[row]), 0.0, 1.0);
    return {w, row};
}

double PanelPressureLoad::rampFactor(double t) const {
    if (settings_.ramp <= 0 || t >= settings_.ramp) return 1.0;
    return 0.5 * (1.0 - std::cos(std::numbers::pi * std::max(t, 0.0) / settings_.ramp));
}

void PanelPressureLoad::addTo(double t, ParticleSet<2>& p) const {
    const Sample s = sampleAt(t);
    const std::size_t np = midpoint_.size();
    const double r = rampFactor(t);
    const double* p0 = pressure_.data() + s.row * np;
    const double* p1 = times_.size() > 1 ? p0 + np : p0;
    const Vec<2> a = s.weight * acceleration_[s.row] +
                     (1.0 - s.weight) * acceleration_[std::min(s.row + 1, acceleration_.size() - 1)];
    Field& load = p.field("externalForce");
    const Field& m = p.field("mass");
    const auto& region = p.intField("region").values;
    const auto& ids = p.ids();
    for (std::size_t i = p.kindBegin(ParticleKind::solid); i < p.kindEnd(ParticleKind::solid); ++i) {
        if (!inRegions(region[i])) continue;
        Vec<2> f = settings_.frameInertia ? Vec<2>(-m(i) * a) : Vec<2>::Zero();
        if (const auto it = loaded_.find(ids[i]); it != loaded_.end())
            for (std::size_t k = shareStart_[it->second]; k < shareStart_[it->second + 1]; ++k) {
                const std::size_t j = sharePanel_[k];
                f -= (s.weight * p0[j] + (1.0 - s.weight) * p1[j]) * shareLength_[k] * normal_[j];
            }
        load(i, 0) += r * f.x();
        load(i, 1) += r * f.y();
    }
}

void PanelPressureLoad::describe(std::ostream& os) const {
    os << "  load " << name_ << ": panelPressure from " << file_.string() << " (" << midpoint_.size()
       << " panels, t = " << times_.front() << " .. " << times_.back() << " s), on " << loaded_.size()
       << " surface particles";
    if (settings_.held) os << ", held at t = " << settings_.time << " s";
    if (settings_.ramp > 0) os << ", ramped over " << settings_.ramp << " s";
    os << (settings_.frameInertia ? ", with the frame's inertia -m a_b" : "") << "\n";
}

}  // namespace op
