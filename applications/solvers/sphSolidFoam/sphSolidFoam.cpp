// sphSolidFoam: updated-Lagrangian SPH for elastic-plastic solids (the seed study's solid solver).
//
//   read the case: controlDict, constant/solidProperties (materials, constraints), system/sphSchemes, the start folder
//   while t < endTime:
//       dt = CFL h / (c_p + |u|max)                         (or deltaT when adjustTimeStep is off: the seed's 1e-8 s)
//       advance: kick, drift, strain rate + stress update, force, kick   (or the seed's forward Euler)
//       function objects; write at write times
#include <iostream>

#include "core/app/CommandLine.hpp"
#include "core/app/Log.hpp"
#include "core/time/Time.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "io/case/CaseWriter.hpp"
#include "io/case/ParticleInfo.hpp"
#include "solid/SolidSetup.hpp"
#include "solid/SolidSolver.hpp"

namespace {

template <int Dim>
int solve(const op::CommandLine& cmd) {
    op::Time time(cmd.caseDir());
    const auto dicts = op::SolidCaseDictionaries::read(cmd.caseDir());
    op::SolidCaseSetup<Dim> setup = op::readSolidCase<Dim>(dicts);
    dicts.checkUnused();

    std::cout << "Reading the particles of time " << time.startTimeName() << "\n";
    setup.scene.particles = op::readCaseState<Dim>(cmd.caseDir(), time.startTimeName());
    op::assignRegions(setup, setup.scene.particles);
    op::SolidSolver<Dim> solver(std::move(setup.scene), time.value());
    solver.describe(std::cout);

    op::FunctionObjectList<op::SolidScene<Dim>> functions(time, cmd.functionObjects());
    const auto& controls = time.controls();
    std::cout << "Time step limits at the start: stable dt " << solver.stableDeltaT(controls.maxCo) << " s"
              << (controls.adjustTimeStep ? " (adjustable, maxCo " : " (fixed deltaT ")
              << (controls.adjustTimeStep ? controls.maxCo : controls.deltaT) << ")\n";
    if (cmd.dryRun()) {
        std::cout << "\nDry run: every dictionary read and checked; nothing written\n\nEnd\n";
        return 0;
    }
    op::CaseWriter<Dim> writer(time);
    functions.start(time, solver.scene());

    std::cout << "\nStarting time loop\n\n";
    op::RunMonitor monitor(std::cout, time.startTime(), time.endTime());
    while (time.run()) {
        time.setDeltaT(controls.adjustTimeStep ? solver.stableDeltaT(controls.maxCo) : controls.deltaT);
        const double t0 = time.value();
        ++time;
        monitor.timeStep(time.value(), time.deltaT(), controls.adjustTimeStep);
        solver.step(time.deltaT(), t0);
        functions.step(time, solver.scene());
        if (time.writeTime()) writer.write(time, solver.scene().particles);
        monitor.endStep(time.value(), solver.particleCount(), time.elapsedCpuTime(), time.elapsedClockTime());
    }
    std::cout << "Steps: " << monitor.steps() << ", particle-steps/s: " << monitor.particleStepsPerSecond() << "\n";
    monitor.end();
    return 0;
}

int run(int argc, char** argv) {
    op::CommandLine cmd("sphSolidFoam", "Updated-Lagrangian SPH for elastic-plastic solids.");
    if (!cmd.parse(argc, argv)) return 0;
    op::printBanner(std::cout, cmd);
    int dimension = 2;
    (void)op::readParticleSpacing(cmd.caseDir(), dimension);
    return dimension == 2 ? solve<2>(cmd) : solve<3>(cmd);
}

}  // namespace

int main(int argc, char** argv) {
    return op::runGuarded([&] { return run(argc, argv); });
}
