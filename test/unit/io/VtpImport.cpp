// Plain VTK point sets (as ParaView or another tool saves them) import as bare positions.
#include <catch2/catch.hpp>

#include "VtpTestSupport.hpp"
#include "io/vtk/VtpReader.hpp"

using namespace op;
using op::test::ScratchDir;

namespace {

std::string base64(const std::string& bytes) {
    static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t w = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) w |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) w |= std::uint8_t(bytes[i + 2]);
        out += abc[(w >> 18) & 63];
        out += abc[(w >> 12) & 63];
        out += i + 1 < bytes.size() ? abc[(w >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? abc[w & 63] : '=';
    }
    return out;
}

template <class T>
std::string bytesOf(const std::vector<T>& v) {
    return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

const std::vector<float> pts{0.5f, 1.0f, 0.0f, -2.25f, 3.0f, 0.0f, 1e-3f, 7.0f, 0.0f};

template <int Dim>
void checkPoints(const ParticleSet<Dim>& s) {
    REQUIRE(s.size() == 3);
    for (std::size_t i = 0; i < 3; ++i)
        for (int d = 0; d < Dim; ++d) CHECK(s.x(d)[i] == static_cast<double>(pts[3 * i + d]));
}

}  // namespace

TEST_CASE("vtp import: ascii Float32 points, no ids or kinds", "[vtk]") {
    ScratchDir dir("vtp");
    test::writeText(dir / "p.vtp",
                    "<?xml version=\"1.0\"?>\n<!-- made by hand -->\n<VTKFile type='PolyData' version='0.1'>\n"
                    "<PolyData><Piece NumberOfPoints=\"3\" NumberOfVerts=\"0\">\n"
                    "<PointData><DataArray type=\"Float32\" Name=\"foreign\" format=\"ascii\">1 2 3</DataArray>"
                    "</PointData>\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">\n"
                    "0.5 1 0 -2.25 3 0\n0.001 7 0\n</DataArray></Points></Piece></PolyData></VTKFile>\n");
    ParticleSet<2> s;
    s.append(Vec2(9, 9), ParticleKind::fluid, 41);
    const VtpFileInfo info = readVtp(dir / "p.vtp", s, {.append = true, .defaultKind = ParticleKind::wall});
    CHECK_FALSE(info.hasTime);
    CHECK_FALSE(info.hasIds);
    CHECK(info.dimension == 0);
    REQUIRE(s.size() == 4);
    CHECK(s.ids() == std::vector<std::int64_t>{41, 42, 43, 44});  // ids continue after the largest
    CHECK(s.count(ParticleKind::wall) == 3);
    CHECK(s.fields().size() == 1);  // foreign arrays are not imported
    CHECK(s.x(0)[1] == 0.5);
    CHECK(s.x(1)[3] == 7.0);
}

TEST_CASE("vtp import: inline base64, header and data encoded together", "[vtk]") {
    ScratchDir dir("vtp");
    std::vector<double> p(pts.begin(), pts.end());
    const std::uint32_t n = static_cast<std::uint32_t>(p.size() * 8);
    const std::string block = bytesOf(std::vector<std::uint32_t>{n}) + bytesOf(p);
    test::writeText(dir / "p.vtp",
                    "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "<PolyData><Piece NumberOfPoints=\"3\"><Points><DataArray type=\"Float64\" "
                    "NumberOfComponents=\"3\" format=\"binary\">\n  " +
                        base64(block) + "\n</DataArray></Points></Piece></PolyData></VTKFile>\n");
    ParticleSet<3> s;
    readVtp(dir / "p.vtp", s);
    checkPoints(s);
    CHECK(s.ids() == std::vector<std::int64_t>{0, 1, 2});
}

TEST_CASE("vtp import: appended base64 with a separately encoded UInt64 header", "[vtk]") {
    ScratchDir dir("vtp");
    const std::uint64_t n = pts.size() * 4;
    const std::string data = base64(bytesOf(std::vector<std::uint64_t>{n})) + base64(bytesOf(pts));
    test::writeText(dir / "p.vtp",
                    "<VTKFile type=\"PolyData\" version=\"1.0\" header_type=\"UInt64\">\n"
                    "<PolyData><Piece NumberOfPoints=\"3\"><Points><DataArray type=\"Float32\" "
                    "NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points></Piece></PolyData>\n"
                    "<AppendedData encoding=\"base64\">\n  _" +
                        data + "\n</AppendedData></VTKFile>\n");
    ParticleSet<2> s;
    readVtp(dir / "p.vtp", s);
    checkPoints(s);
}

TEST_CASE("vtp import: appended raw with UInt32 headers", "[vtk]") {
    ScratchDir dir("vtp");
    const std::vector<std::int32_t> other{5, 6, 7};
    const std::string data = bytesOf(std::vector<std::uint32_t>{12}) + bytesOf(other) +
                             bytesOf(std::vector<std::uint32_t>{36}) + bytesOf(pts);
    test::writeText(dir / "p.vtp",
                    "<VTKFile type=\"PolyData\" version=\"0.1\">\n"
                    "<PolyData><Piece NumberOfPoints=\"3\"><PointData><DataArray type=\"Int32\" Name=\"x\" "
                    "format=\"appended\" offset=\"0\"/></PointData><Points><DataArray type=\"Float32\" "
                    "NumberOfComponents=\"3\" format=\"appended\" offset=\"16\"/></Points></Piece></PolyData>\n"
                    "<AppendedData encoding=\"raw\">\n  _" +
                        data + "\n</AppendedData></VTKFile>\n");
    ParticleSet<3> s;
    readVtp(dir / "p.vtp", s);
    checkPoints(s);
}
