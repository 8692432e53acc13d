// Proof that ParaView can open our grid files: VTK's own XML reader reads what VtiWriter writes, with the same
// dimensions, origin, spacing, array names, component counts and values, and puts the vorticity grid's point
// (i, k) at (x, z, 0) as the .vtp files put a 2D point. Exits non-zero, listing every mismatch, otherwise.
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "io/vtk/VtiWriter.hpp"
#include "vortex/case/VorticityGrid.hpp"

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
    if (!ok) {
        ++failures;
        std::cerr << "MISMATCH: " << what << '\n';
    }
}

std::vector<op::ImageArray> randomArrays(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    op::ImageArray w{"vorticity", 1, std::vector<double>(n)}, v{"velocity", 3, std::vector<double>(3 * n)};
    for (double& x : w.values) x = u(rng);
    for (double& x : v.values) x = u(rng);
    return {w, v};
}

// Reads `file` with VTK and compares it with what was written; returns the image for further checks.
vtkSmartPointer<vtkImageData> compare(const std::filesystem::path& file, const op::ImageGrid& g,
                                      const std::vector<op::ImageArray>& arrays, double time) {
    const std::string tag = file.filename().string() + ": ";
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkSmartPointer<vtkImageData> image = reader->GetOutput();
    int dims[3];
    double origin[3], spacing[3];
    image->GetDimensions(dims);
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    for (int d = 0; d < 3; ++d) {
        check(dims[d] == static_cast<int>(g.points[d]), tag + "dimension " + std::to_string(d));
        check(origin[d] == g.origin[d], tag + "origin " + std::to_string(d));
        check(spacing[d] == g.spacing[d], tag + "spacing " + std::to_string(d));
    }
    check(image->GetNumberOfPoints() == static_cast<vtkIdType>(g.size()), tag + "point count");
    vtkDataArray* t = image->GetFieldData()->GetArray("TimeValue");
    check(t && t->GetNumberOfTuples() == 1 && t->GetTuple1(0) == time, tag + "TimeValue");
    vtkPointData* point = image->GetPointData();
    check(point->GetNumberOfArrays() == static_cast<int>(arrays.size()), tag + "number of point arrays");
    for (const op::ImageArray& a : arrays) {
        vtkDataArray* r = point->GetArray(a.name.c_str());
        check(r != nullptr, tag + "array " + a.name + " present");
        if (!r) continue;
        check(r->GetDataType() == VTK_DOUBLE, tag + a.name + " is double");
        check(r->GetNumberOfComponents() == a.components, tag + a.name + " components");
        if (r->GetNumberOfComponents() != a.components || r->GetNumberOfTuples() != static_cast<vtkIdType>(g.size()))
            continue;
        for (std::size_t p = 0; p < g.size(); ++p)
            for (int c = 0; c < a.components; ++c)
                check(r->GetComponent(static_cast<vtkIdType>(p), c) == a.values[p * a.components + c],
                      tag + a.name + " value at point " + std::to_string(p));
    }
    return image;
}

}  // namespace

int main(int argc, char** argv) {
    const std::filesystem::path dir = argc > 1 ? argv[1] : "vtkReadsOurVti.d";
    std::filesystem::create_directories(dir);

    // a 2D grid as vortexPlate writes it, and a 3D one, in both formats
    const op::vortex::VorticityGrid plate(op::Vec2(-1.01, -1.76), op::Vec2(1.01, -0.24), 7, 5);
    op::ImageGrid cube;
    cube.origin = {0.5, -2.0, 3.25};
    cube.spacing = {0.1, 0.3, 0.7};
    cube.points = {4, 3, 2};
    for (const auto& [name, grid] :
         std::vector<std::pair<std::string, op::ImageGrid>>{{"plane", plate.image()}, {"cube", cube}}) {
        for (auto format : {op::VtpFormat::binary, op::VtpFormat::ascii}) {
            const auto arrays = randomArrays(grid.size(), static_cast<unsigned>(grid.size()));
            const double time = 0.1 * static_cast<double>(grid.size());
            const auto file = dir / (name + (format == op::VtpFormat::ascii ? "_ascii" : "_binary") + ".vti");
            op::writeVti(file, grid, arrays, {.format = format, .time = time});
            auto image = compare(file, grid, arrays, time);
            if (name != "plane" || image->GetNumberOfPoints() != 8 * 6) continue;
            // ParaView's (x, y, z) of the grid point (i, k) is (x, z, 0), where the .vtp files put that 2D point
            for (int k = 0; k <= 5; ++k)
                for (int i = 0; i <= 7; ++i) {
                    double p[3];
                    image->GetPoint(image->ComputePointId(std::array<int, 3>{i, k, 0}.data()), p);
                    const op::Vec2 x = plate.point(static_cast<std::size_t>(i), static_cast<std::size_t>(k));
                    check(std::abs(p[0] - x.x()) < 1e-15 && std::abs(p[1] - x.y()) < 1e-15 && p[2] == 0.0,
                          file.filename().string() + ": point (" + std::to_string(i) + ", " + std::to_string(k) + ")");
                }
        }
    }
    if (failures > 0) {
        std::cerr << failures << " mismatches\n";
        return 1;
    }
    std::cout << "VTK read every grid file as written\n";
    return 0;
}
