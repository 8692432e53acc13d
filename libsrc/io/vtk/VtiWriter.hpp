#pragma once
// Writes point data on a uniform grid as a VTK XML ImageData (.vti) file that ParaView opens directly, in the style
// of VtpWriter: every array Float64, the time as FieldData "TimeValue", raw appended binary with UInt64 size headers
// by default, ascii on request. Points are numbered x fastest, then y, then z (VTK's order). A 2D grid is an image
// one point thick in z (WholeExtent "0 nx 0 ny 0 0"): ParaView shows it as a plane of nx x ny cells.
#include <array>
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "io/vtk/VtpWriter.hpp"

namespace op {

struct ImageGrid {
    std::array<double, 3> origin{0.0, 0.0, 0.0};   // the first point
    std::array<double, 3> spacing{1.0, 1.0, 1.0};  // between neighbouring points
    std::array<std::size_t, 3> points{1, 1, 1};    // per direction, each >= 1

    std::size_t size() const { return points[0] * points[1] * points[2]; }
};

struct ImageArray {
    std::string name;
    int components = 1;          // 1 (scalar) or 3 (vector: ParaView wants 3 whatever the dimension)
    std::vector<double> values;  // components values per point, interleaved, in the grid's point order
};

struct VtiWriteOptions {
    VtpFormat format = VtpFormat::binary;
    double time = 0.0;  // FieldData "TimeValue"
};

// Writes the file atomically (temporary file + rename); throws FatalError naming the file on failure, and
// FatalError if an array's size does not match the grid.
void writeVti(const std::filesystem::path& file, const ImageGrid& grid, const std::vector<ImageArray>& arrays,
              const VtiWriteOptions& options = {});
void writeVti(std::ostream& os, const ImageGrid& grid, const std::vector<ImageArray>& arrays,
              const VtiWriteOptions& options = {});

}  // namespace op
