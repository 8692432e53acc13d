#include "core/time/Time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <sstream>

#include "core/Error.hpp"

namespace op {

namespace {

std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

double cpuSeconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

const KeyReference& controlDictKeys() {
    static const KeyReference& reference =
        KeyReference::add(
            {
                .name = "controlDict",
                .file = "system/controlDict",
                .summary = "Time control, output and function objects, with the keys and meanings OpenFOAM users know",
                .usedBy = {"deltaSphFluid", "sphSolidFoam", "fsiCoupled", "vortexPlate", "genParticles"},
                .keys =
                    {
                        {.name = "application",
                         .type = "word",
                         .fallback = "\"\"",
                         .meaning = "informational: Allrun's getApplication reads it"},
                        {.name = "startFrom",
                         .type = "word",
                         .fallback = "latestTime",
                         .choices = {"firstTime", "startTime", "latestTime"},
                         .meaning =
                             "the time folder a run starts from (latestTime: the newest; a restart continues it)"},
                        {.name = "startTime",
                         .type = "scalar",
                         .fallback = "0",
                         .units = "s",
                         .meaning = "the start time with startFrom startTime"},
                        {.name = "stopAt",
                         .type = "word",
                         .fallback = "endTime",
                         .choices = {"endTime", "writeNow", "noWriteNow", "nextWrite"},
                         .meaning = "when the run stops; edit it during a run to stop it at the next step or write"},
                        {.name = "endTime",
                         .type = "scalar",
                         .example = "1",
                         .units = "s",
                         .meaning = "the time at which the run stops (stopAt endTime)"},
                        {.name = "deltaT",
                         .type = "scalar",
                         .example = "1e-4",
                         .range = greaterThan(0),
                         .units = "s",
                         .meaning = "the first time step (with adjustTimeStep) or the fixed one"},
                        {.name = "writeControl",
                         .type = "word",
                         .fallback = "timeStep",
                         .choices = {"timeStep", "runTime", "adjustableRunTime", "clockTime", "cpuTime"},
                         .meaning =
                             "what writeInterval counts: steps, simulated seconds (adjustableRunTime shortens the "
                             "step to land on each write time), wall-clock or CPU seconds"},
                        {.name = "writeInterval",
                         .type = "scalar",
                         .example = "100",
                         .range = greaterThan(0),
                         .units = "s or steps",
                         .meaning =
                             "between writes: a whole number of steps (>= 1) with writeControl timeStep, seconds "
                             "otherwise"},
                        {.name = "writeFrequency",
                         .type = "scalar",
                         .meaning = "read when writeInterval is absent",
                         .aliasOf = "writeInterval"},
                        {.name = "purgeWrite",
                         .type = "integer",
                         .fallback = "0",
                         .range = atLeast(0),
                         .meaning = "keep only the newest N time folders (0: keep all)"},
                        {.name = "writeFormat",
                         .type = "word",
                         .fallback = "binary",
                         .choices = {"ascii", "binary"},
                         .meaning = "VTK arrays as binary (exact doubles) or as text"},
                        {.name = "writeCompression",
                         .type = "switch",
                         .fallback = "on",
                         .meaning =
                             "binary .vtp arrays compressed by zlib (VTK's own format: ParaView reads it; values "
                             "exact; ascii output is never compressed)"},
                        {.name = "writePrecision",
                         .type = "integer",
                         .fallback = "6",
                         .range = between(1, 17),
                         .meaning = "digits of ascii output"},
                        {.name = "timeFormat",
                         .type = "word",
                         .fallback = "general",
                         .choices = {"general", "fixed", "scientific"},
                         .meaning = "how time folders are named"},
                        {.name = "timePrecision",
                         .type = "integer",
                         .fallback = "6",
                         .range = between(1, 17),
                         .meaning = "digits of time-folder names; grows by itself where two names would collide"},
                        {.name = "adjustTimeStep",
                         .type = "switch",
                         .fallback = "off",
                         .meaning = "the time step from the solver's stability limits and maxCo, at most maxDeltaT"},
                        {.name = "maxCo",
                         .type = "scalar",
                         .fallback = "1",
                         .range = greaterThan(0),
                         .units = "-",
                         .meaning = "Courant number limit with adjustTimeStep (SPH solvers: acoustic, c0 + |u|)"},
                        {.name = "maxDeltaT",
                         .type = "scalar",
                         .fallback = "1e300",
                         .range = greaterThan(0),
                         .units = "s",
                         .meaning = "largest time step with adjustTimeStep (1e300: no limit)"},
                        {.name = "minDeltaTRatio",
                         .type = "scalar",
                         .fallback = "1e-3",
                         .range = between(0, 1),
                         .units = "-",
                         .meaning = "SPH solvers with adjustTimeStep: a stable step under this fraction of the run's "
                                    "first one stops the run (a diverging state or a trapped particle); 0: no check"},
                        {.name = "runTimeModifiable",
                         .type = "switch",
                         .fallback = "on",
                         .meaning = "re-read this file at write times"},
                        {.name = "logControl",
                         .type = "word",
                         .fallback = "timeStep",
                         .choices = {"timeStep", "runTime"},
                         .meaning = "what logInterval counts for the per-step block of the log (Time =, deltaT =, "
                                    "Courant Number, ExecutionTime =)"},
                        {.name = "logInterval",
                         .type = "scalar",
                         .fallback = "1",
                         .range = greaterThan(0),
                         .units = "steps or s",
                         .meaning = "the per-step block every N steps (logControl timeStep: a whole number) or every T "
                                    "seconds of simulated time (logControl runTime: then required); the first and last "
                                    "steps always"},
                        {.name = "functions",
                         .type = "dictionary",
                         .fallback = "{}",
                         .meaning = "function objects, each a sub-dictionary with its type, run after each step "
                                    "(-noFunctionObjects: none); -listFunctionObjects names them"},
                        {.name = "solidFunctions",
                         .type = "dictionary",
                         .fallback = "{}",
                         .meaning =
                             "fsiCoupled: the function objects of the solid (the solid's own kinds), as functions"},
                    },
                .reader = [](const Dictionary& d) { (void)TimeControls::read(d); },
            });
    return reference;
}

namespace {

const KeyReference& registeredControlDictKeys = controlDictKeys();

}  // namespace

TimeControls TimeControls::read(const Dictionary& d) {
    const KeyReference& keys = controlDictKeys();
    TimeControls c;
    c.application = keys.get<std::string>(d, "application");
    c.startFrom = keys.choiceIndex<StartFrom>(d, "startFrom");
    c.startTime = keys.get<double>(d, "startTime");
    c.stopAt = keys.choiceIndex<StopAt>(d, "stopAt");
    c.endTime = keys.get<double>(d, "endTime");
    c.deltaT = keys.get<double>(d, "deltaT");
    c.writeControl = keys.choiceIndex<WriteControl>(d, "writeControl");
    const std::string intervalKey =
        d.found("writeInterval") || !d.found("writeFrequency") ? "writeInterval" : "writeFrequency";
    if (c.writeControl == WriteControl::timeStep) {
        c.writeInterval = static_cast<double>(keys.require<long>(d, intervalKey, atLeast(1)));
    } else {
        c.writeInterval = keys.require<double>(d, intervalKey, greaterThan(0));
    }
    c.purgeWrite = keys.get<int>(d, "purgeWrite");
    c.binary = keys.choice(d, "writeFormat") == "binary";
    c.writePrecision = keys.get<int>(d, "writePrecision");
    c.compress = keys.get<bool>(d, "writeCompression");  // zlib inside the binary .vtp (VtpWriter.hpp)
    c.timeFormat = keys.choiceIndex<TimeFormat>(d, "timeFormat");
    c.timePrecision = keys.get<int>(d, "timePrecision");
    c.adjustTimeStep = keys.get<bool>(d, "adjustTimeStep");
    c.maxCo = keys.get<double>(d, "maxCo");
    c.maxDeltaT = keys.get<double>(d, "maxDeltaT");
    c.minDeltaTRatio = keys.get<double>(d, "minDeltaTRatio");
    c.runTimeModifiable = keys.get<bool>(d, "runTimeModifiable");
    if (keys.choice(d, "logControl") == "runTime") {
        c.log.seconds = keys.require<double>(d, "logInterval", greaterThan(0));
    } else {
        c.log.steps = keys.get<long>(d, "logInterval", atLeast(1));
    }
    if (c.stopAt == StopAt::endTime && c.endTime < c.startTime && c.startFrom == StartFrom::startTime)
        d.failAt("endTime", "endTime " + exact(c.endTime) + " is before startTime " + exact(c.startTime));
    keys.markUsed(d, "functions");
    keys.markUsed(d, "solidFunctions");
    d.checkUnused({"FoamFile", "functions", "solidFunctions"});
    return c;
}

std::string formatTimeName(double t, TimeFormat format, int precision) {
    std::ostringstream os;
    if (format == TimeFormat::fixed)
        os.setf(std::ios::fixed, std::ios::floatfield);
    else if (format == TimeFormat::scientific)
        os.setf(std::ios::scientific, std::ios::floatfield);
    os.precision(precision);
    if (std::abs(t) < 1e-14 * std::max(1.0, std::abs(t))) t = 0;  // avoid "-0" and round-off names like 1e-17
    os << t;
    return os.str();
}

std::vector<TimeDirectory> findTimeDirectories(const std::filesystem::path& caseDir) {
    std::vector<TimeDirectory> dirs;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(caseDir, ec)) {
        if (!entry.is_directory()) continue;
        const std::string name = entry.path().filename().string();
        if (name.empty() || !(std::isdigit(static_cast<unsigned char>(name[0])) || name[0] == '-' || name[0] == '.'))
            continue;
        char* end = nullptr;
        const double v = std::strtod(name.c_str(), &end);
        if (end != name.c_str() + name.size() || !std::isfinite(v)) continue;
        dirs.push_back({v, name});
    }
    std::sort(dirs.begin(), dirs.end(),
              [](const TimeDirectory& a, const TimeDirectory& b) { return a.value < b.value; });
    return dirs;
}

Time::Time(const std::filesystem::path& caseDir)
    : caseDir_(caseDir), controlDictPath_(caseDir / "system" / "controlDict") {
    if (!std::filesystem::is_regular_file(controlDictPath_))
        throw InputError("cannot find " + controlDictPath_.string() + " (is the case directory right? use -case DIR)");
    controlDict_ = Dictionary::fromFile(controlDictPath_);
    applyControls(TimeControls::read(controlDict_));
    controlDictMTime_ = std::filesystem::last_write_time(controlDictPath_);
    selectStartTime();
    // A run of zero steps that exits 0 looks like a finished run; a fixed step longer than the run is one step.
    const double remaining = controls_.endTime - value_;
    if (controls_.stopAt == StopAt::endTime && !(remaining > 0))
        controlDict_.failAt("endTime", "endTime " + exact(controls_.endTime) + " is not after the start time " +
                                           exact(value_) + " (time folder " + startTimeName_ +
                                           "): the run would take no step; raise endTime to run or continue it");
    if (controls_.stopAt == StopAt::endTime && !controls_.adjustTimeStep &&
        controls_.deltaT > remaining + 1e-12 * std::max(1.0, std::abs(controls_.endTime)))
        controlDict_.failAt("deltaT", "the fixed deltaT " + exact(controls_.deltaT) +
                                          " s is longer than the run, endTime - start = " + exact(remaining) + " s");
    if (controls_.stopAt == StopAt::endTime && !(remaining > 0.5 * deltaT_))
        controlDict_.failAt("deltaT", "the first step " + exact(deltaT_) +
                                          " s is more than twice the run, endTime - "
                                          "start = " +
                                          exact(remaining) + " s: it would take no step; lower deltaT");
}

Time::Time(const std::filesystem::path& caseDir, const TimeControls& controls)
    : caseDir_(caseDir), controlDictPath_(caseDir / "system" / "controlDict") {
    applyControls(controls);
    selectStartTime();
}

void Time::applyControls(const TimeControls& c) {
    controls_ = c;
    timePrecision_ = std::max(timePrecision_, c.timePrecision);
    clockStart_ = std::chrono::steady_clock::now();
    cpuStart_ = cpuSeconds();
}

const Dictionary& Time::functions(const std::string& key) const {
    const Dictionary* f = controlDict_.subDictPtr(key);
    return f ? *f : emptyFunctions_;
}

void Time::selectStartTime() {
    const auto dirs = findTimeDirectories(caseDir_);
    double start = 0;
    std::string name;
    switch (controls_.startFrom) {
        case StartFrom::firstTime:
            if (!dirs.empty()) start = dirs.front().value, name = dirs.front().name;
            break;
        case StartFrom::latestTime:
            if (!dirs.empty()) start = dirs.back().value, name = dirs.back().name;
            break;
        case StartFrom::startTime:
            start = controls_.startTime;
            for (const auto& d : dirs)
                if (std::abs(d.value - start) <= 1e-12 * std::max(1.0, std::abs(start))) name = d.name;
            break;
    }
    if (name.empty()) name = formatTimeName(start, controls_.timeFormat, timePrecision_);
    startTimeName_ = name;
    lastTimeName_ = name;
    value_ = startTimeValue_ = timeOrigin_ = start;
    deltaT_ = deltaT0_ = controls_.deltaT;
    index_ = startIndex_ = 0;
    writeTimeIndex_ = 0;
    const auto restart = caseDir_ / name / "uniform" / "time";
    if (std::filesystem::is_regular_file(restart)) readRestartDictionary(restart);
}

std::string Time::timeName() const {
    return formatTimeName(value_, controls_.timeFormat, timePrecision_);
}

bool Time::run() const {
    if (stopRequested_) return false;
    if (controls_.stopAt == StopAt::endTime || controls_.stopAt == StopAt::nextWrite)
        return value_ < controls_.endTime - 0.5 * deltaT_;
    return true;  // writeNow: one more step, which writes and ends
}

void Time::setDeltaT(double dt) {
    if (!(dt > 0) || !std::isfinite(dt))
        throw FatalError("time step " + exact(dt) + " at time " + exact(value_) + " is not a positive number");
    dt = std::min(dt, controls_.maxDeltaT);
    // Shorten the step so that a whole number of steps reaches the target exactly.
    auto landOn = [&](double target) {
        const double remaining = target - value_;
        if (remaining <= 0) return;
        const double n = std::ceil(remaining / dt - 1e-9);
        if (n >= 1 && n < 1e15) dt = std::min(dt, remaining / n);
    };
    // Only the nearer target counts: shortening for a farther one would spoil the landing on the nearer.
    double target = controls_.stopAt == StopAt::endTime ? controls_.endTime : 1e300;
    if (controls_.writeControl == WriteControl::adjustableRunTime)
        target = std::min(target, timeOrigin_ + static_cast<double>(writeTimeIndex_ + 1) * controls_.writeInterval);
    if (target < 1e300) landOn(target);
    deltaT_ = dt;
}

Time& Time::operator++() {
    deltaT0_ = deltaT_;
    value_ += deltaT_;
    ++index_;
    writeTime_ = false;

    switch (controls_.writeControl) {
        case WriteControl::timeStep:
            writeTime_ = index_ % static_cast<long>(controls_.writeInterval) == 0;
            break;
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime: {
            const long wi = static_cast<long>((value_ - timeOrigin_ + 0.5 * deltaT_) / controls_.writeInterval);
            if (wi > writeTimeIndex_) writeTime_ = true, writeTimeIndex_ = wi;
            break;
        }
        case WriteControl::clockTime:
        case WriteControl::cpuTime: {
            const double elapsed =
                controls_.writeControl == WriteControl::clockTime ? elapsedClockTime() : elapsedCpuTime();
            const long wi = static_cast<long>(elapsed / controls_.writeInterval);
            if (wi > writeTimeIndex_) writeTime_ = true, writeTimeIndex_ = wi;
            break;
        }
    }
    checkControlDictModified();
    if (controls_.stopAt == StopAt::writeNow) writeTime_ = true, stopRequested_ = true;
    if (controls_.stopAt == StopAt::noWriteNow) writeTime_ = false, stopRequested_ = true;
    if (controls_.stopAt == StopAt::nextWrite && writeTime_) stopRequested_ = true;
    if (endAfterThisWrite_) writeTime_ = true, stopRequested_ = true;
    // The last step of a run always writes, so the run can be continued from where it ended.
    if (!run() && !(controls_.stopAt == StopAt::noWriteNow)) writeTime_ = true;

    if (writeTime_) {
        // Never give two successive writes the same folder name.
        while (timeName() == lastTimeName_ && timePrecision_ < 17) {
            ++timePrecision_;
            std::cout << "Increased the timePrecision from " << timePrecision_ - 1 << " to " << timePrecision_
                      << " to distinguish between timeNames at time " << exact(value_) << "\n";
        }
        lastTimeName_ = timeName();
    }
    return *this;
}

void Time::writeAndEnd() {
    endAfterThisWrite_ = true;
}

void Time::checkControlDictModified() {
    if (!controls_.runTimeModifiable || controlDict_.entries().empty()) return;
    // Re-read at write times, and at most once a second otherwise so an edited stopAt takes effect soon.
    const auto now = std::chrono::steady_clock::now();
    if (!writeTime_ && now - lastModifiedCheck_ < std::chrono::seconds(1)) return;
    lastModifiedCheck_ = now;
    std::error_code ec;
    const auto mtime = std::filesystem::last_write_time(controlDictPath_, ec);
    if (ec || mtime == controlDictMTime_) return;
    controlDictMTime_ = mtime;
    try {
        Dictionary fresh = Dictionary::fromFile(controlDictPath_);
        TimeControls c = TimeControls::read(fresh);
        c.startFrom = controls_.startFrom;
        c.startTime = controls_.startTime;
        if (!controls_.adjustTimeStep && c.deltaT != controls_.deltaT) deltaT_ = c.deltaT;
        controls_ = c;
        timePrecision_ = std::max(timePrecision_, c.timePrecision);
        controlDict_ = std::move(fresh);
        std::cout << "Re-reading controlDict (modified during the run)\n";
    } catch (const InputError& e) {
        std::cout << "--> WARNING: the modified controlDict is not valid and was ignored:\n    " << e.what() << "\n";
    }
}

std::string Time::restartDictionary() const {
    std::ostringstream os;
    os << "FoamFile\n{\n    format      ascii;\n    class       dictionary;\n    location    \"" << timeName()
       << "/uniform\";\n    object      time;\n}\n\n";
    os << "value           " << exact(value_) << ";\n";
    os << "name            \"" << timeName() << "\";\n";
    os << "index           " << index_ << ";\n";
    os << "deltaT          " << exact(deltaT_) << ";\n";
    os << "deltaT0         " << exact(deltaT0_) << ";\n";
    os << "writeTimeIndex  " << writeTimeIndex_ << ";\n";
    os << "timeOrigin      " << exact(timeOrigin_) << ";\n";
    os << "timePrecision   " << timePrecision_ << ";\n";
    return os.str();
}

void Time::readRestartDictionary(const std::filesystem::path& file) {
    const Dictionary d = Dictionary::fromFile(file);
    value_ = startTimeValue_ = d.get<double>("value");
    index_ = startIndex_ = d.get<long>("index");
    const double storedDeltaT = d.get<double>("deltaT", greaterThan(0));
    deltaT0_ = d.getOrDefault<double>("deltaT0", storedDeltaT);
    if (controls_.adjustTimeStep) deltaT_ = storedDeltaT;
    const WriteControl wc = controls_.writeControl;
    const bool sameSchedule = wc == WriteControl::runTime || wc == WriteControl::adjustableRunTime;
    writeTimeIndex_ = sameSchedule ? d.getOrDefault<long>("writeTimeIndex", 0) : 0;
    timeOrigin_ = d.getOrDefault<double>("timeOrigin", value_);
    timePrecision_ = std::max(timePrecision_, d.getOrDefault<int>("timePrecision", timePrecision_));
    d.markUsed("name");
}

double Time::elapsedClockTime() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - clockStart_).count();
}

double Time::elapsedCpuTime() const {
    return cpuSeconds() - cpuStart_;
}

}  // namespace op
