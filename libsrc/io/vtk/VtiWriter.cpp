#include "io/vtk/VtiWriter.hpp"

#include <bit>
#include <charconv>
#include <cstdint>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/vtk/VtpLayout.hpp"
#include "io/vtk/XmlEscape.hpp"

namespace op {

static_assert(std::endian::native == std::endian::little, "the .vti writer emits the host's bytes as LittleEndian");

namespace {

// Shortest text that reads back to the same double, so origin, spacing and ascii values round-trip exactly.
std::string number(double v) {
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

std::string triple(const std::array<double, 3>& v) {
    return number(v[0]) + ' ' + number(v[1]) + ' ' + number(v[2]);
}

void writeAscii(std::ostream& os, const std::vector<double>& values, int components, const std::string& indent) {
    const std::size_t perLine = components == 1 ? 8 : static_cast<std::size_t>(components);
    std::string line;
    for (std::size_t k = 0; k < values.size(); ++k) {
        line += k % perLine == 0 ? indent : " ";
        line += number(values[k]);
        if (k % perLine == perLine - 1 || k + 1 == values.size()) {
            line += '\n';
            os << line;
            line.clear();
        }
    }
}

}  // namespace

void writeVti(std::ostream& os, const ImageGrid& grid, const std::vector<ImageArray>& arrays,
              const VtiWriteOptions& options) {
    for (std::size_t d = 0; d < 3; ++d)
        if (grid.points[d] < 1) throw FatalError("image grid with no points in direction " + std::to_string(d));
    const std::size_t n = grid.size();
    for (const ImageArray& a : arrays)
        if (a.components < 1 || a.values.size() != n * static_cast<std::size_t>(a.components))
            throw FatalError("image array '" + a.name + "' has " + std::to_string(a.values.size()) + " values for " +
                             std::to_string(n) + " points of " + std::to_string(a.components) + " components");

    const bool ascii = options.format == VtpFormat::ascii;
    const std::vector<double> time{options.time};
    std::uint64_t offset = 0;  // from the byte after '_' in AppendedData
    auto header = [&](const std::string& name, int components, const std::vector<double>& values,
                      const std::string& indent, bool fieldData) {
        os << indent << "<DataArray type=\"Float64\" Name=\"" << xmlEscape(name) << '"';
        if (fieldData) os << " NumberOfTuples=\"" << values.size() / static_cast<std::size_t>(components) << '"';
        os << " NumberOfComponents=\"" << components << '"';
        if (ascii) {
            os << " format=\"ascii\">\n";
            writeAscii(os, values, components, indent + "  ");
            os << indent << "</DataArray>\n";
        } else {
            os << " format=\"appended\" offset=\"" << offset << "\"/>\n";
            offset += sizeof(std::uint64_t) + values.size() * sizeof(double);
        }
    };

    std::string extent;
    for (std::size_t d = 0; d < 3; ++d) extent += (d ? " 0 " : "0 ") + std::to_string(grid.points[d] - 1);
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
       << "  <ImageData WholeExtent=\"" << extent << "\" Origin=\"" << triple(grid.origin) << "\" Spacing=\""
       << triple(grid.spacing) << "\">\n"
       << "    <FieldData>\n";
    header(vtp::timeName, 1, time, "      ", true);
    os << "    </FieldData>\n"
       << "    <Piece Extent=\"" << extent << "\">\n"
       << "      <PointData>\n";
    for (const ImageArray& a : arrays) header(a.name, a.components, a.values, "        ", false);
    os << "      </PointData>\n"
       << "      <CellData>\n"
       << "      </CellData>\n"
       << "    </Piece>\n"
       << "  </ImageData>\n";
    if (!ascii) {
        os << "  <AppendedData encoding=\"raw\">\n   _";
        auto block = [&os](const std::vector<double>& values) {
            const std::uint64_t nBytes = values.size() * sizeof(double);
            os.write(reinterpret_cast<const char*>(&nBytes), sizeof nBytes);
            os.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(nBytes));
        };
        block(time);
        for (const ImageArray& a : arrays) block(a.values);
        os << "\n  </AppendedData>\n";
    }
    os << "</VTKFile>\n";
}

void writeVti(const std::filesystem::path& file, const ImageGrid& grid, const std::vector<ImageArray>& arrays,
              const VtiWriteOptions& options) {
    AtomicFile out(file);
    writeVti(out.stream(), grid, arrays, options);
    out.commit();
}

}  // namespace op
