#pragma once
// Writes and reads a case's time folders: <case>/<time>/<kind>.vtp for every kind of particle present (all state in
// double, so a restart continues bit for bit), <time>/uniform/time (the time state), and <case>/<kind>.vtp.series
// for ParaView. Each folder is written under a temporary name and renamed into place, so a crash never leaves half a
// time folder; purgeWrite keeps only the newest N folders this run wrote.
#include <deque>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/time/Time.hpp"
#include "io/series/SeriesFile.hpp"
#include "io/vtk/VtpWriter.hpp"
#include "particles/ParticleSet.hpp"

namespace op {

template <int Dim>
class CaseWriter {
public:
    // Loads the series files of the case and drops their entries after the run's start time (a restart).
    explicit CaseWriter(const Time& time);
    // Outside a run (genParticles): series entries after time 0 are dropped, nothing is purged.
    CaseWriter(const std::filesystem::path& caseDir, VtpFormat format);

    // Writes the state at the current time into the folder time.timeName(), with extra <time>/uniform/<name> files
    // (a solver's other state, e.g. its floating bodies) inside the same atomic folder.
    void write(const Time& time, const ParticleSet<Dim>& particles,
               const std::map<std::string, std::string>& uniformFiles = {});
    // The same for a solver that keeps its kinds in separate sets (fsiCoupled: fluid and walls, solid); no kind may
    // be in two of them.
    void write(const Time& time, const std::vector<const ParticleSet<Dim>*>& sets,
               const std::map<std::string, std::string>& uniformFiles = {});

    // Writes the particle files of a state folder and adds them to the series. With replaceFolder the folder is
    // built under a temporary name and swapped in whole (time folders); without, only its particle files are
    // replaced, each atomically, and other files in it stay (0/ may hold the user's dictionaries).
    void writeFolder(const std::string& folderName, double timeValue, const ParticleSet<Dim>& particles,
                     const std::string& uniformTime = "", bool replaceFolder = true,
                     const std::map<std::string, std::string>& uniformFiles = {});
    void writeFolder(const std::string& folderName, double timeValue, const std::vector<const ParticleSet<Dim>*>& sets,
                     const std::string& uniformTime, bool replaceFolder,
                     const std::map<std::string, std::string>& uniformFiles);

    const std::filesystem::path& caseDir() const { return caseDir_; }

private:
    SeriesFile& series(ParticleKind kind);
    void purge();
    void loadSeries();

    std::filesystem::path caseDir_;
    VtpFormat format_;
    int purgeWrite_;
    double startTime_;
    std::map<int, SeriesFile> series_;
    std::deque<std::string> written_;
};

// The state of folder <case>/<folderName>: every <kind>.vtp in it (or only those of `kinds`, if given), sorted by
// kind. Throws InputError when the folder holds no particle file, naming the folder.
template <int Dim>
ParticleSet<Dim> readCaseState(const std::filesystem::path& caseDir, const std::string& folderName,
                               const std::vector<ParticleKind>& kinds = {});

extern template class CaseWriter<2>;
extern template class CaseWriter<3>;

}  // namespace op
