#include "particles/generation/ParticleGenerator.hpp"

#include "particles/generation/InitialFields.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_set>

#include "particles/generation/Shape.hpp"
#include "particles/kernels/KernelSelection.hpp"

namespace op {

int readDimension(const Dictionary& dict) {
    const int dim = dict.get<int>("dimension");
    if (dim != 2 && dim != 3) dict.failAt("dimension", "dimension must be 2 or 3, found " + std::to_string(dim));
    return dim;
}

GeneratorSettings readGeneratorSettings(const Dictionary& dict) {
    GeneratorSettings s;
    s.dimension = readDimension(dict);
    s.spacing = dict.get<double>("spacing", greaterThan(0));
    s.maxParticles = dict.getOrDefault<double>("maxParticles", 2e7, greaterThan(0));
    if (const Dictionary* k = dict.subDictPtr("kernel")) {
        const std::string type = k->getChoice("type", kernelNames());
        const double hdx = k->get<double>("hdx", greaterThan(0));
        s.supportRadius = kernelInfo(type).supportFactor * hdx * s.spacing;
        k->checkUnused();
    }
    const Entry* layers = dict.findEntry("wallLayers");
    if (!layers || layers->startsWithWord("auto")) {
        dict.markUsed("wallLayers");
        if (s.supportRadius <= 0 && layers)
            dict.failAt("wallLayers", "wallLayers auto needs the kernel { type ...; hdx ...; } to size the walls");
        s.wallLayers = s.supportRadius > 0 ? static_cast<int>(std::ceil(s.supportRadius / s.spacing - 1e-9)) : 1;
    } else {
        s.wallLayers = dict.get<int>("wallLayers", atLeast(1));
    }
    return s;
}

std::vector<std::array<double, 3>> loadCsvPoints(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError("cannot open point file " + file.string());
    std::vector<std::array<double, 3>> points;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        for (char& c : line)
            if (c == ',' || c == ';' || c == '\t') c = ' ';
        std::istringstream is(line);
        std::string first;
        if (!(is >> first) || first[0] == '#') continue;
        std::array<double, 3> p{0, 0, 0};
        std::istringstream row(line);
        int n = 0;
        double v;
        while (n < 3 && row >> v) p[n++] = v;
        if (n < 2) {
            if (points.empty() && lineNo == 1) continue;  // a header line
            throw InputError(file.string() + ", line " + std::to_string(lineNo) + ": expected x y [z], found '" + line +
                             "'");
        }
        points.push_back(p);
    }
    return points;
}

namespace {

// One region's initial field values: a number is a scalar, Dim numbers a vector, 3 (2D) or 6 (3D) a symmetric
// tensor, Dim*Dim a full tensor.
template <int Dim>
struct InitialValue {
    std::string name;
    FieldType type;
    std::vector<double> values;
};

template <int Dim>
std::vector<InitialValue<Dim>> readInitialValues(const Dictionary* fields, ParticleKind kind) {
    std::vector<InitialValue<Dim>> result;
    if (!fields) return result;
    const std::vector<std::string> valid = initialFieldNames(kind);
    for (const auto& e : fields->entries()) {
        InitialValue<Dim> v;
        v.name = e.keyword();
        if (v.name == "position") fields->failAt(e.keyword(), "position is set by the region's shape, not as a field");
        if (std::find(valid.begin(), valid.end(), v.name) == valid.end()) {
            std::string list;
            for (const std::string& n : valid) list += (list.empty() ? "" : " ") + n;
            const std::string near = nearestMatch(v.name, valid);
            fields->failAt(e.keyword(),
                           "no solver reads a field '" + v.name + "' at the start of " + kindName(kind) +
                               " particles (valid: " + (list.empty() ? "none" : list) + ")" +
                               (v.name == "pressure" ? "; the fluid's pressure comes from its density by the "
                                                       "equation of state: give density"
                                : near.empty()       ? ""
                                                     : "; did you mean '" + near + "'?"));
        }
        if (!e.isDict() && !e.tokens().empty() && e.tokens()[0].text == "(")
            v.values = fields->get<std::vector<double>>(e.keyword());
        else
            v.values = {fields->get<double>(e.keyword())};
        const int n = static_cast<int>(v.values.size());
        if (n == 1)
            v.type = FieldType::scalar;
        else if (n == Dim)
            v.type = FieldType::vector;
        else if (n == nComponents(FieldType::symmTensor, Dim))
            v.type = FieldType::symmTensor;
        else if (n == Dim * Dim)
            v.type = FieldType::tensor;
        else
            fields->failAt(e.keyword(), "expected 1 (scalar), " + std::to_string(Dim) + " (vector), " +
                                            std::to_string(nComponents(FieldType::symmTensor, Dim)) +
                                            " (symmTensor) or " + std::to_string(Dim * Dim) +
                                            " (tensor) numbers, found " + std::to_string(n));
        result.push_back(std::move(v));
    }
    return result;
}

std::uint64_t latticeKey(const long* idx, int dim) {
    std::uint64_t key = 0;
    for (int d = 0; d < dim; ++d) key = (key << 21) | (static_cast<std::uint64_t>(idx[d] + (1 << 20)) & 0x1FFFFF);
    return key;
}

}  // namespace

template <int Dim>
GeneratedParticles<Dim> generateParticles(const Dictionary& dict, const std::filesystem::path& caseDir,
                                          const PointLoader& vtkLoader) {
    GeneratedParticles<Dim> g;
    g.settings = readGeneratorSettings(dict);
    if (g.settings.dimension != Dim) dict.failAt("dimension", "internal: generator dimension mismatch");
    const double dx = g.settings.spacing;
    Vec<Dim> origin = Vec<Dim>::Zero();
    if (dict.found("origin")) origin = readPoint<Dim>(dict, "origin");
    const ShapeContext ctx{dx, g.settings.wallLayers};

    const Dictionary& regions = dict.subDict("regions");
    if (regions.entries().empty()) regions.fail("no regions: add at least one region { type ...; kind ...; }");

    ParticleSet<Dim>& ps = g.particles;
    std::vector<Vec<Dim>> points;
    std::vector<std::uint8_t> kinds;
    std::vector<std::int64_t> regionOf;
    std::unordered_set<std::uint64_t> occupied;
    const double cellVolume = std::pow(dx, Dim);
    struct Pending {
        std::size_t begin, end;
        std::vector<InitialValue<Dim>> values;
    };
    std::vector<Pending> pending;

    for (const auto& entry : regions.entries()) {
        if (!entry.isDict())
            regions.failAt(entry.keyword(), "each region must be a dictionary { type ...; kind ...; }");
        regions.markUsed(entry.keyword());
        const Dictionary& rd = entry.dict();
        RegionInfo info;
        info.name = entry.keyword();
        info.index = static_cast<int>(g.regions.size());
        info.kind = kindFromName(rd.getChoice("kind", {"fluid", "wall", "solid", "rigid"}));
        info.material = rd.getOrDefault<std::string>("material", info.name);
        Pending p;
        p.begin = points.size();
        p.values = readInitialValues<Dim>(rd.subDictPtr("fields"), info.kind);

        auto add = [&](const Vec<Dim>& r) {
            points.push_back(r);
            kinds.push_back(static_cast<std::uint8_t>(info.kind));
            regionOf.push_back(info.index);
        };

        const Entry* typeEntry = rd.findEntry("type");
        if (typeEntry && !typeEntry->tokens().empty() && typeEntry->tokens()[0].text == "points") {
            rd.markUsed("type");
            std::filesystem::path file = rd.get<std::string>("file");
            if (file.is_relative()) file = caseDir / file;
            if (!std::filesystem::is_regular_file(file)) rd.failAt("file", "no such point file: " + file.string());
            const std::string ext = file.extension().string();
            std::vector<std::array<double, 3>> pts;
            if (ext == ".vtp" || ext == ".vtk" || ext == ".vtu") {
                if (!vtkLoader) rd.failAt("file", "reading VTK point sets is not available here");
                pts = vtkLoader(file);
            } else {
                pts = loadCsvPoints(file);
            }
            for (const auto& q : pts) {
                Vec<Dim> r;
                for (int d = 0; d < Dim; ++d) r[d] = q[d];
                add(r);
            }
        } else {
            auto shape = makeShape<Dim>(rd, ctx);
            Vec<Dim> lo, hi;
            shape->bounds(lo, hi);
            // The size check first: the face and loop bounds below are long integers, which a huge box overflows.
            double latticePoints = 1;  // in the region's bounding box: what the loop below visits
            for (int d = 0; d < Dim; ++d) latticePoints *= (hi[d] - lo[d]) / dx + 3;
            if (!(latticePoints + static_cast<double>(points.size()) <= g.settings.maxParticles)) {
                std::ostringstream os;
                os << "region '" << info.name << "' at spacing " << dx << " m spans " << latticePoints
                   << " lattice points (its bounding box), with the earlier regions' " << points.size()
                   << " particles over maxParticles " << g.settings.maxParticles
                   << "; check spacing, or raise maxParticles in this dictionary if you mean it";
                rd.fail(os.str());
            }
            Vec<Dim> faceLo, faceHi;
            if (shape->faces(faceLo, faceHi)) {
                // Where the lattice puts each face: half a spacing beyond the last lattice point on the lower side
                // of it (the comparison the shapes make: a point at or above lo is inside a box, a tank's wall
                // below it).
                info.hasFaces = true;
                for (int d = 0; d < Dim; ++d) {
                    const auto below = [&](double face) {
                        long i = static_cast<long>(std::floor((face - origin[d]) / dx - 0.5)) - 2;
                        // A few steps from the estimate (bounded: far from the origin a spacing can be below the
                        // coordinates' round-off, and the sum would never pass the face).
                        for (int n = 0; n < 8 && origin[d] + (static_cast<double>(i + 1) + 0.5) * dx < face; ++n) ++i;
                        return origin[d] + (static_cast<double>(i) + 1.0) * dx;  // lattice point i's upper face
                    };
                    info.givenLo[d] = faceLo[d], info.givenHi[d] = faceHi[d];
                    info.facesLo[d] = below(faceLo[d]), info.facesHi[d] = below(faceHi[d]);
                }
            }
            long ilo[Dim], ihi[Dim], idx[Dim];
            for (int d = 0; d < Dim; ++d) {
                ilo[d] = static_cast<long>(std::floor((lo[d] - origin[d]) / dx - 0.5)) - 1;
                ihi[d] = static_cast<long>(std::ceil((hi[d] - origin[d]) / dx)) + 1;
            }
            for (int d = 0; d < Dim; ++d) idx[d] = ilo[d];
            while (true) {
                Vec<Dim> r;
                for (int d = 0; d < Dim; ++d) r[d] = origin[d] + (static_cast<double>(idx[d]) + 0.5) * dx;
                if (shape->contains(r) && occupied.insert(latticeKey(idx, Dim)).second) add(r);
                int d = 0;
                while (d < Dim && ++idx[d] > ihi[d]) idx[d] = ilo[d], ++d;
                if (d == Dim) break;
            }
        }
        p.end = points.size();
        info.count = p.end - p.begin;
        for (int d = 0; d < Dim; ++d) {
            info.extentLo[d] = std::numeric_limits<double>::max(), info.extentHi[d] = -info.extentLo[d];
            for (std::size_t i = p.begin; i < p.end; ++i)
                info.extentLo[d] = std::min(info.extentLo[d], points[i][d] - 0.5 * dx),
                info.extentHi[d] = std::max(info.extentHi[d], points[i][d] + 0.5 * dx);
        }
        if (info.count == 0)
            regions.failAt(entry.keyword(), "region '" + info.name + "' holds no particle at spacing " +
                                                std::to_string(dx) +
                                                "; is it smaller than the spacing or covered by an earlier region?");
        rd.checkUnused();
        g.regions.push_back(info);
        pending.push_back(std::move(p));
    }

    ps.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        ps.setPosition(i, points[i]);
        ps.ids()[i] = static_cast<std::int64_t>(i);
        ps.kinds()[i] = kinds[i];
    }
    ps.addIntField("region").values = regionOf;
    ps.updateKindOffsets();
    ps.addField("volume", FieldType::scalar, cellVolume);
    for (const auto& p : pending)
        for (const auto& v : p.values) {
            Field& f = ps.addField(v.name, v.type);
            for (int c = 0; c < f.nComp(); ++c)
                for (std::size_t i = p.begin; i < p.end; ++i) f.comp[c][i] = v.values[c];
        }
    ps.sortByKind();
    return g;
}

template <int Dim>
std::vector<std::string> movedFaceNotes(const GeneratedParticles<Dim>& g) {
    std::vector<std::string> notes;
    const double dx = g.settings.spacing;
    for (const auto& r : g.regions) {
        if (!r.hasFaces) continue;
        for (int d = 0; d < Dim; ++d)
            for (int side = 0; side < 2; ++side) {
                const double given = side ? r.givenHi[d] : r.givenLo[d], at = side ? r.facesHi[d] : r.facesLo[d];
                if (std::abs(at - given) <= 1e-6 * dx) continue;
                std::ostringstream os;
                os << "region '" << r.name << "': its " << (side ? "upper " : "lower ") << "xyz"[d] << " face is at "
                   << at << ", not at the given " << given << " (moved by " << at - given
                   << " m to the lattice, whose particles sit at origin + (i + 1/2) spacing)";
                notes.push_back(os.str());
            }
    }
    return notes;
}

template <int Dim>
std::string particleInfoDictionary(const GeneratedParticles<Dim>& g) {
    std::ostringstream os;
    os.precision(17);
    os << "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n    location    \"constant/particles\";\n"
       << "    object      particleInfo;\n}\n\n";
    os << "dimension       " << Dim << ";\n";
    os << "spacing         " << g.settings.spacing << ";\n";
    os << "wallLayers      " << g.settings.wallLayers << ";\n";
    os << "nParticles      " << g.particles.size() << ";\n\n";
    os << "regions\n{\n";
    for (const auto& r : g.regions)
        os << "    " << r.name << "\n    {\n        index       " << r.index << ";\n        kind        "
           << kindName(r.kind) << ";\n        material    " << r.material << ";\n        count       " << r.count
           << ";\n    }\n";
    os << "}\n";
    return os.str();
}

template GeneratedParticles<2> generateParticles<2>(const Dictionary&, const std::filesystem::path&,
                                                    const PointLoader&);
template GeneratedParticles<3> generateParticles<3>(const Dictionary&, const std::filesystem::path&,
                                                    const PointLoader&);
template std::vector<std::string> movedFaceNotes<2>(const GeneratedParticles<2>&);
template std::vector<std::string> movedFaceNotes<3>(const GeneratedParticles<3>&);
template std::string particleInfoDictionary<2>(const GeneratedParticles<2>&);
template std::string particleInfoDictionary<3>(const GeneratedParticles<3>&);

}  // namespace op
