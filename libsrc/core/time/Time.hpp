#pragma once
// Simulation time and its control by system/controlDict, with the keys and meanings OpenFOAM users know: each key is
// described in controlDictKeys() (Time.cpp), which `-doc controlDict` prints and etc/caseDicts/annotated/controlDict
// holds; minDeltaTRatio is applied by functionObjects/StepCollapseGuard.hpp.
//
// A solver's loop reads:
//   op::Time time(cmd.caseDir());
//   while (time.run()) {
//       time.setDeltaT(dtFromStabilityLimits);   // clipped by maxDeltaT; lands on write times if adjustable
//       ++time;                                  // t += dt; decides whether this step writes
//       ... advance the state to time.value() ...
//       if (time.writeTime()) output.write(time, particles);
//   }
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/app/LogInterval.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/KeyReference.hpp"

namespace op {

enum class StartFrom { firstTime, startTime, latestTime };
enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };
enum class WriteControl { timeStep, runTime, adjustableRunTime, clockTime, cpuTime };
enum class TimeFormat { general, fixed, scientific };

// The settings of controlDict; re-read at write times when runTimeModifiable is on.
struct TimeControls {
    StartFrom startFrom = StartFrom::latestTime;
    double startTime = 0;
    StopAt stopAt = StopAt::endTime;
    double endTime = 0;
    double deltaT = 0;
    WriteControl writeControl = WriteControl::timeStep;
    double writeInterval = 1;
    int purgeWrite = 0;
    bool binary = true;
    bool compress = true;  // writeCompression: zlib inside binary .vtp files (ParaView reads them natively)
    int writePrecision = 6;
    TimeFormat timeFormat = TimeFormat::general;
    int timePrecision = 6;
    bool adjustTimeStep = false;
    double maxCo = 1.0;
    double maxDeltaT = 1e300;
    double minDeltaTRatio = 1e-3;  // with adjustTimeStep: a stable step under this fraction of the first stops the run
    bool runTimeModifiable = true;
    LogInterval log;
    std::string application;

    // Reads and validates every key; unknown keys are reported (with the nearest valid one) except inside
    // `functions` and `solidFunctions`, whose entries belong to the function objects (a solver without a solid
    // beside its fluid refuses solidFunctions: functionObjects/SphTimeLoop.hpp).
    static TimeControls read(const Dictionary& controlDict);
};

// The description of every controlDict key, by which TimeControls::read reads them.
const KeyReference& controlDictKeys();

// Formats a time as OpenFOAM names its folders: std::ostream with the given floatfield and precision.
std::string formatTimeName(double t, TimeFormat format, int precision);

// Numeric time folders of a case (excluding constant/ and system/), sorted by value.
struct TimeDirectory {
    double value;
    std::string name;
};
std::vector<TimeDirectory> findTimeDirectories(const std::filesystem::path& caseDir);

class Time {
public:
    // Reads <caseDir>/system/controlDict and picks the start time (startFrom).
    explicit Time(const std::filesystem::path& caseDir);
    // For tests and tools: controls given directly.
    Time(const std::filesystem::path& caseDir, const TimeControls& controls);

    const std::filesystem::path& caseDir() const { return caseDir_; }
    const std::filesystem::path& controlDictPath() const { return controlDictPath_; }
    const TimeControls& controls() const { return controls_; }
    const Dictionary& controlDict() const { return controlDict_; }
    // The controlDict's `functions` sub-dictionary (empty if none), or another list of function objects by its
    // key (fsiCoupled's `solidFunctions`, whose function objects see the solid).
    const Dictionary& functions(const std::string& key = "functions") const;

    double value() const { return value_; }
    long timeIndex() const { return index_; }
    long startTimeIndex() const { return startIndex_; }  // the index the run started from (restarts continue it)
    double deltaT() const { return deltaT_; }
    double deltaT0() const { return deltaT0_; }
    double startTime() const { return startTimeValue_; }
    double endTime() const { return controls_.endTime; }
    // The name of the current time folder; never equal to the previous write's name (precision grows if needed).
    std::string timeName() const;
    // The folder the run started from ("0", or the restart time) and its value.
    const std::string& startTimeName() const { return startTimeName_; }

    // True while the run should go on: before endTime and no stop requested.
    bool run() const;
    // Sets the next step. Clipped to maxDeltaT and, with adjustableRunTime, shortened so a step ends exactly
    // on the next write time (and on endTime).
    void setDeltaT(double dt);
    // Advances by deltaT and decides whether this step writes.
    Time& operator++();
    bool writeTime() const { return writeTime_; }
    // Asks the run to write at this step and stop (e.g. on a signal or divergence guard).
    void writeAndEnd();
    // Marks the run as ended without writing.
    void stopNow() { stopRequested_ = true; }

    // State for an exact restart, written to <time>/uniform/time and read back when starting from that time.
    std::string restartDictionary() const;
    void readRestartDictionary(const std::filesystem::path& file);

    // Wall-clock and CPU seconds since construction.
    double elapsedClockTime() const;
    double elapsedCpuTime() const;

private:
    void selectStartTime();
    void checkControlDictModified();
    void applyControls(const TimeControls& c);

    std::filesystem::path caseDir_, controlDictPath_;
    Dictionary controlDict_;
    Dictionary emptyFunctions_;
    TimeControls controls_;
    std::filesystem::file_time_type controlDictMTime_{};

    double value_ = 0, deltaT_ = 0, deltaT0_ = 0;
    double startTimeValue_ = 0;
    double timeOrigin_ = 0;  // the value write times are counted from; kept across restarts for exact restarts
    long index_ = 0;
    long startIndex_ = 0;
    long writeTimeIndex_ = 0;
    bool writeTime_ = false;
    bool stopRequested_ = false;
    bool endAfterThisWrite_ = false;
    mutable int timePrecision_ = 6;
    mutable std::string lastTimeName_;
    std::string startTimeName_;
    std::chrono::steady_clock::time_point clockStart_, lastModifiedCheck_;
    double cpuStart_ = 0;
};

}  // namespace op
