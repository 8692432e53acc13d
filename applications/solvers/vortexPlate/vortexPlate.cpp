// vortexPlate: 2D vortex method for a rigid plate in forced motion (the seed study's Cases 1, 2 and 3), or free
// on a heave spring (motion type free, FreeHeave.hpp), in unbounded fluid or in a tank under a linear or nonlinear
// free surface (system/vortexSchemes freeSurface).
//
//   read the case: controlDict, constant/fluidProperties, constant/bodyProperties, system/vortexSchemes, and the
//   start folder's state when the run continues from a written time folder (VortexRestart.hpp)
//   while t < endTime:
//       solve the panel potential; release the bound sheet as blobs (Case 2, 3); convect (Heun); diffuse
//       force (impulse of all vorticity, or the linear pressure force; in unbounded fluid also by pressure
//       integration with the vorticity) -> postProcessing/forces/<startTime>/force.dat
//       free surface: volume and gauges -> postProcessing/freeSurface/<startTime>/surface.dat
//       function objects (controlDict functions { }, e.g. hydrodynamicCoefficients: added mass and damping per period)
//       write vortex elements and panels (and the vorticity grid, if set) at write times
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>

#include "core/app/CommandLine.hpp"
#include "core/app/Log.hpp"
#include "core/app/RunGuarded.hpp"
#include "core/app/StepLimit.hpp"
#include "core/time/Time.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "functionObjects/OutputFile.hpp"
#include "vortex/case/VortexCase.hpp"
#include "vortex/case/VortexOutput.hpp"
#include "vortex/case/VortexRestart.hpp"

namespace {

int run(int argc, char** argv) {
    op::CommandLine cmd("vortexPlate", "2D vortex method for a plate in forced motion (Cases 1, 2 and 3).");
    op::addTimeLoopOptions(cmd);
    cmd.addListing("listFunctionObjects", "print the types of function object controlDict's functions { } can hold",
                   op::FunctionObjectRegistry<op::vortex::VortexFlow>::names());
    if (!cmd.parse(argc, argv)) return 0;
    const long maxSteps = op::stepLimit(cmd);
    op::printBanner(std::cout, cmd);
    op::Time time(cmd.caseDir());
    const bool restart = op::vortex::startsFromTimeFolder(time);
    op::vortex::VortexCase vortexCase = op::vortex::readVortexCase(cmd.caseDir(), time.value());
    op::vortex::VortexFlow& flow = *vortexCase.flow;
    std::cout << vortexCase.summary;
    if (restart) {
        flow.restoreState(op::vortex::readVortexRestart(time, flow));
        std::cout << "Continuing from time folder " << time.startTimeName() << ": " << flow.blobs().size()
                  << " vortex elements\n";
    }
    const Eigen::Matrix2d addedMass = flow.potential().addedMass(flow.parameters().rho);
    std::cout << "Potential-flow added mass per unit span: a11 " << addedMass(0, 0) << " kg/m, a33 " << addedMass(1, 1)
              << " kg/m, m66 " << flow.potential().addedMomentOfInertia(flow.parameters().rho) << " kg m\n";
    const auto& controls = time.controls();
    if (controls.adjustTimeStep)
        throw op::InputError(time.controlDictPath().string() +
                             ": key 'adjustTimeStep': vortexPlate uses the fixed deltaT");
    if (flow.freeSurface() && controls.deltaT > flow.freeSurface()->maxTimeStep())
        throw op::InputError(time.controlDictPath().string() + ": key 'deltaT': " + std::to_string(controls.deltaT) +
                             " s exceeds the free surface's stability limit " +
                             std::to_string(flow.freeSurface()->maxTimeStep()) +
                             " s (RK4 on the shortest surface wave, two panels long); reduce deltaT or enlarge "
                             "freeSurface/spacing in system/vortexSchemes");
    // controlDict's functions { }, their keys checked before a dry run ends, started before any output is written
    op::FunctionObjectList<op::vortex::VortexFlow> functions(time, cmd.functionObjects());
    if (cmd.dryRun()) {
        std::cout << "\nDry run: every dictionary read and checked; nothing written\n\nEnd\n";
        return 0;
    }
    functions.start(time, flow);
    op::vortex::VortexOutput output(time, vortexCase.grid);
    op::OutputFile forces(
        cmd.caseDir(), "forces", time.startTimeName(), "force.dat",
        // One token per column, its unit in brackets: the force per unit span from the impulse, the body's motion,
        // the blobs and their circulation, the moment about the body centre (counter-clockwise in (x z)), the
        // angle, and the force by pressure integration with the vorticity (nan where not available).
        "time[s]\tFx[N/m]\tFz[N/m]\tbody_x[m]\tbody_z[m]\tU_x[m/s]\tU_z[m/s]\ta_x[m/s^2]\ta_z[m/s^2]\t"
        "elements[-]\ttotalCirculation[m^2/s]\tsumAbsCirculation[m^2/s]\tsheetCirculation[m^2/s]\t"
        "kelvinCorrection[m^2/s]\tmoment[N*m/m]\tangle[rad]\tFxPressure[N/m]\tFzPressure[N/m]");

    std::unique_ptr<op::OutputFile> surfaceFile;
    if (const op::vortex::FreeSurface* fs = flow.freeSurface()) {
        // The volume int eta dx, its fraction of the tank's, the beach's rate -int nu eta dx, eta at each gauge.
        std::string header = "time[s]\tvolume[m^2]\tvolumeFraction[-]\tbeachVolumeRate[m^2/s]";
        for (double x : fs->gauges()) {
            std::ostringstream name;
            name << "\teta_x=" << x << "[m]";
            header += name.str();
        }
        surfaceFile =
            std::make_unique<op::OutputFile>(cmd.caseDir(), "freeSurface", time.startTimeName(), "surface.dat", header);
    }

    // One row of force.dat: the force over the last step, at its middle (forceTime), with the body's motion there.
    auto writeForceRow = [&] {
        const double t = flow.forceTime();
        const op::Vec2 F = flow.force(), x = flow.motion().position(t), U = flow.motion().velocity(t),
                       a = flow.motion().acceleration(t);
        if (!std::isfinite(F.x()) || !std::isfinite(F.y()))
            throw op::FatalError("vortexPlate: the force is not finite at time " + std::to_string(t) +
                                 "; reduce deltaT");
        double sumAbs = 0.0;
        for (double g : flow.blobs().circulation) sumAbs += std::abs(g);
        const op::Vec2 Fp = flow.hasBernoulliForce() ? flow.bernoulliForce()
                                                     : op::Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
        forces.row(t, F.x(), F.y(), x.x(), x.y(), U.x(), U.y(), a.x(), a.y(), flow.blobs().size(),
                   flow.totalCirculation(), sumAbs, flow.sheetCirculation(), flow.lastCreation().kelvinCorrection,
                   flow.moment(), flow.motion().angle(t), Fp.x(), Fp.y());
    };

    std::cout << "\nStarting time loop\n\n";
    op::RunMonitor monitor(std::cout, time.startTime(), time.endTime(), 10.0, controls.log);
    while (time.run()) {
        time.setDeltaT(controls.deltaT);
        ++time;
        monitor.timeStep(time.value(), time.deltaT(), false);
        flow.step(time.deltaT());
        functions.step(time, flow);
        if (const std::string report = flow.diffusion().lastStepReport(); !report.empty()) std::cout << report << '\n';
        // The first step of a run has no last step (a restart's was written by the run it continues).
        if (time.timeIndex() > time.startTimeIndex() + 1) writeForceRow();
        if (surfaceFile) {
            const op::vortex::FreeSurface& fs = *flow.freeSurface();
            auto& out = surfaceFile->stream();
            const double volume = fs.volume(flow.surface());
            out << flow.time() << '\t' << volume << '\t' << volume / fs.tankVolume() << '\t'
                << fs.beachVolumeRate(flow.surface());
            for (double x : fs.gauges()) out << '\t' << fs.elevationAt(flow.surface(), x);
            out << '\n';
            out.flush();
        }
        if (time.writeTime()) output.write(time, flow);
        monitor.endStep(time.value(), flow.blobs().size(), time.elapsedCpuTime(), time.elapsedClockTime());
        if (maxSteps > 0 && monitor.steps() >= maxSteps) {
            std::cout << "Stopped after " << maxSteps << " steps (-steps)\n";
            break;
        }
    }
    if (time.timeIndex() > time.startTimeIndex()) {  // the last step's force (step() evaluates at the next start)
        flow.evaluateForceAtEnd();
        writeForceRow();
        // the function objects see that last force too (hydrodynamicCoefficients closes the last period with it;
        // what they saw at this time already is not counted twice)
        functions.step(time, flow);
    }
    monitor.end();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return op::runGuarded([&] { return run(argc, argv); });
}
