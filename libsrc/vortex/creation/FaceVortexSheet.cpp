#include "vortex/creation/VorticityCreation.hpp"

#include <cmath>

#include "vortex/case/VortexKeys.hpp"

namespace op::vortex {

static const bool registeredNone = VorticityCreationRegistry::add<NoVorticityCreation>("none");
static const bool registeredFaces = VorticityCreationRegistry::add(
    "faceSheet", [](const Dictionary& dict) { return std::make_unique<FaceVortexSheet>(dict, false); });
static const bool registeredCorners = VorticityCreationRegistry::add(
    "faceSheetAndCorners", [](const Dictionary& dict) { return std::make_unique<FaceVortexSheet>(dict, true); });

std::unique_ptr<VorticityCreation> selectVorticityCreation(const Dictionary& dict) {
    return VorticityCreationRegistry::select(dict, "type", dict);
}

std::vector<KeyDescription> vorticityCreationKeys() {
    return {
        {.name = "vorticityCreation", .type = "dictionary", .meaning = "how the body's bound sheet becomes blobs"},
        {.name = "vorticityCreation/type",
         .type = "word",
         .example = "faceSheetAndCorners",
         .choices = {"none", "faceSheet", "faceSheetAndCorners"},
         .meaning = "the seed's Case 1 (no vorticity), Case 2 (the flat faces' sheet released each step), Case 3 "
                    "(faces and shedding at the corners)"},
        {.name = "vorticityCreation/cornerModel",
         .type = "word",
         .fallback = "sheetAtCorner",
         .choices = {"shearLayerFlux", "sheetAtCorner"},
         .meaning = "sheetAtCorner: the sheet of the face panel running into the edge released at the edge (the "
                    "edge flux counted once); shearLayerFlux: the classical dGamma/dt = u_s |u_s| / 2 added on top of those panels' sheet (the edge flux counted twice)",
         .onlyWith = "faceSheetAndCorners"},
        {.name = "vorticityCreation/cornerOffset",
         .type = "scalar",
         .fallback = "1",
         .range = greaterThan(0),
         .units = "-",
         .meaning = "the nascent corner blob's distance from the edge, in nascent cores",
         .onlyWith = "faceSheetAndCorners"},
    };
}

FaceVortexSheet::FaceVortexSheet(const Dictionary& dict, bool shedAtCorners)
    : FaceVortexSheet(shedAtCorners,
                      shedAtCorners ? vortexSchemesKeys().get<double>(dict, "vorticityCreation/cornerOffset") : 1.0,
                      shedAtCorners ? vortexSchemesKeys().choiceIndex<CornerModel>(dict, "vorticityCreation/cornerModel")
                                    : CornerModel::sheetAtCorner) {}

FaceVortexSheet::FaceVortexSheet(bool shedAtCorners, double cornerOffset, CornerModel cornerModel)
    : shedAtCorners_(shedAtCorners), cornerOffset_(cornerOffset), cornerModel_(cornerModel) {}

CreationReport FaceVortexSheet::create(const CreationContext& c, VortexBlobs& blobs) const {
    const auto& panels = c.contour.panels;
    const int n = static_cast<int>(panels.size());
    const double before = blobs.totalCirculation();
    CreationReport report;

    // The sheet gamma = slip on the faces (positive counter-clockwise: the jump from wall to outer flow).
    std::vector<double> strength(n, 0.0);
    double faceLength = 0.0;
    for (int j = 0; j < n; ++j)
        if (c.contour.roles[j] == PanelRole::face || c.contour.roles[j] == PanelRole::curved) {
            strength[j] = c.slip[j] * panels[j].length();
            faceLength += panels[j].length();
        }
    if (faceLength == 0.0) return report;

    // Corner shedding. shearLayerFlux: the shear layer arriving at an edge carries circulation at the rate
    // u_s |u_s| / 2, added to the face sheet. sheetAtCorner: the sheet of the face panel running into the edge is
    // released at the edge instead of above its panel (the edge flux counted once, where the layer separates).
    std::vector<std::pair<Vec2, double>> cornerBlobs;
    if (shedAtCorners_) {
        for (const Corner& corner : c.contour.corners) {
            double gamma = 0.0;
            for (int j : {corner.arriving, corner.leaving}) {
                const bool toward = j == corner.arriving ? c.slip[j] > 0.0 : c.slip[j] < 0.0;
                if (!toward) continue;
                if (cornerModel_ == CornerModel::shearLayerFlux) {
                    gamma += 0.5 * c.slip[j] * std::abs(c.slip[j]) * c.dt;
                } else {
                    gamma += strength[j];
                    strength[j] = 0.0;
                }
            }
            if (gamma == 0.0) continue;
            const Vec2 x = c.bodyPosition + corner.point + cornerOffset_ * c.core * corner.outward;
            cornerBlobs.push_back({x, gamma});
            report.cornerCirculation += gamma;
        }
    }

    // Kelvin: with the new circulation the flow's total vorticity, the turning body's 2 Omega A counted, is zero
    // exactly (the sheet's circulation is -(before + 2 Omega A) up to the discretisation's residual).
    double created = report.cornerCirculation;
    for (double s : strength) created += s;
    const double residual = created + before + c.bodyVorticity;
    report.bodyVorticity = c.bodyVorticity;
    report.kelvinCorrection = residual;
    for (int j = 0; j < n; ++j) {
        if (c.contour.roles[j] == PanelRole::end) continue;
        const double gamma = strength[j] - residual * panels[j].length() / faceLength;
        blobs.add(c.bodyPosition + panels[j].midpoint() + c.releaseHeight * panels[j].normal(), gamma, c.core);
        report.released += gamma;
    }
    for (const auto& [x, gamma] : cornerBlobs) {
        blobs.add(x, gamma, c.core);
        report.released += gamma;
    }
    return report;
}

}  // namespace op::vortex
