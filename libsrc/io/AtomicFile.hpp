#pragma once
// Crash-safe output. A file (or a whole time folder) is written under a temporary name next to its target and
// renamed into place only when complete, so a reader (ParaView reloading, a restart) never sees half of it.
// rename(2) within one folder is atomic; we do not fsync, which protects against a crashed process but not a
// crashed machine, a trade-off that keeps frequent writes cheap.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <string_view>

namespace op {

// Name of the temporary sibling used while writing `target`: "<name>.tmp<pid>".
std::filesystem::path temporarySibling(const std::filesystem::path& target);

// Writes the whole of `contents` to `path` atomically; throws FatalError naming the file on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view contents);
void writeFileAtomically(const std::filesystem::path& path, std::span<const std::byte> bytes);

// Streaming variant: write to stream(), then commit(). Destroying it without commit() removes the temporary file and
// leaves any existing target untouched.
class AtomicFile {
public:
    // Opens "<path>.tmp<pid>" for binary writing; the parent folder must exist.
    explicit AtomicFile(std::filesystem::path path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return out_; }
    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temporary() const { return tmp_; }

    // Closes the temporary file, checks every write succeeded and renames it over the target.
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path tmp_;
    std::ofstream out_;
    bool committed_ = false;
};

// A folder written in one piece: fill path() (a fresh temporary folder next to the target), then commit() moves it
// into place, replacing an existing target folder. Destroying it without commit() removes the temporary folder.
class AtomicDirectory {
public:
    explicit AtomicDirectory(std::filesystem::path target);
    ~AtomicDirectory();
    AtomicDirectory(AtomicDirectory&& other) noexcept;
    AtomicDirectory& operator=(AtomicDirectory&&) = delete;
    AtomicDirectory(const AtomicDirectory&) = delete;
    AtomicDirectory& operator=(const AtomicDirectory&) = delete;

    // The temporary folder to write into.
    const std::filesystem::path& path() const { return tmp_; }
    const std::filesystem::path& target() const { return target_; }

    // Renames the temporary folder to the target. An existing target is swapped out in one atomic step where the
    // file system supports it (renameat2 RENAME_EXCHANGE), else moved aside first; the old contents are then deleted.
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path tmp_;
    bool committed_ = false;
};

inline AtomicDirectory atomicDirectory(const std::filesystem::path& target) {
    return AtomicDirectory(target);
}

}  // namespace op
