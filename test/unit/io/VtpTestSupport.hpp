#pragma once
// Helpers shared by the .vtp tests: a scratch folder, particle sets with every kind of field, bitwise comparison.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <unistd.h>
#include <catch2/catch.hpp>

#include "particles/ParticleSet.hpp"

namespace op::test {

// A fresh folder under the system temp folder, removed at the end of the test.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag) {
        static int counter = 0;
        path_ = std::filesystem::temp_directory_path() /
                ("op_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
    std::filesystem::path path_;
};

inline std::string readText(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void writeText(const std::filesystem::path& p, const std::string& s) {
    std::ofstream out(p, std::ios::binary);
    out << s;
}

// Values that stress an exact round trip: wide exponents, negative zero, subnormals, long mantissas.
inline double awkwardValue(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> pick(0, 9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    switch (pick(rng)) {
        case 0:
            return -0.0;
        case 1:
            return 4.9e-324 * (1 + pick(rng));
        case 2:
            return u(rng) * 1e300;
        case 3:
            return u(rng) * 1e-300;
        case 4:
            return 0.1 + u(rng) * 1e-16;
        default:
            return u(rng) * std::pow(10.0, pick(rng) - 5);
    }
}

// n particles of mixed kinds (sorted by kind) with a field of every type and an integer field.
template <int Dim>
ParticleSet<Dim> makeSet(std::size_t n, unsigned seed = 1) {
    std::mt19937_64 rng(seed);
    ParticleSet<Dim> set;
    set.addField("velocity", FieldType::vector);
    set.addField("pressure", FieldType::scalar);
    set.addField("stress", FieldType::symmTensor);
    set.addField("gradU", FieldType::tensor);
    set.addIntField("body");
    set.resize(n);
    for (auto& f : set.fields())
        for (auto& c : f.comp)
            for (auto& v : c) v = awkwardValue(rng);
    for (std::size_t i = 0; i < n; ++i) {
        set.ids()[i] = static_cast<std::int64_t>(rng() >> 2) - (std::int64_t{1} << 60);
        set.kinds()[i] = static_cast<std::uint8_t>(i * nParticleKinds / std::max<std::size_t>(n, 1));
        set.intFields()[0].values[i] = static_cast<std::int64_t>(rng());
    }
    set.updateKindOffsets();
    return set;
}

inline bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Every field, id, kind and integer field equal bit for bit, particles [begin, begin + b.size()) of a against b.
template <int Dim>
void requireSameParticles(const ParticleSet<Dim>& a, const ParticleSet<Dim>& b, std::size_t begin = 0) {
    const std::size_t n = b.size();
    REQUIRE(a.fields().size() == b.fields().size());
    for (std::size_t k = 0; k < a.fields().size(); ++k) {
        const Field& fa = a.fields()[k];
        const Field& fb = b.fields()[k];
        INFO("field " << fa.name);
        REQUIRE(fa.name == fb.name);
        REQUIRE(fa.type == fb.type);
        REQUIRE(fa.nComp() == fb.nComp());
        for (int c = 0; c < fa.nComp(); ++c) {
            std::vector<double> part(fa.comp[c].begin() + begin, fa.comp[c].begin() + begin + n);
            REQUIRE(sameBits(part, fb.comp[c]));
        }
    }
    REQUIRE(std::equal(b.ids().begin(), b.ids().end(), a.ids().begin() + begin));
    REQUIRE(std::equal(b.kinds().begin(), b.kinds().end(), a.kinds().begin() + begin));
    REQUIRE(a.intFields().size() == b.intFields().size());
    for (std::size_t k = 0; k < a.intFields().size(); ++k) {
        REQUIRE(a.intFields()[k].name == b.intFields()[k].name);
        REQUIRE(std::equal(b.intFields()[k].values.begin(), b.intFields()[k].values.end(),
                           a.intFields()[k].values.begin() + begin));
    }
}

}  // namespace op::test
