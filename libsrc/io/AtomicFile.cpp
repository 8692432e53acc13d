#include "io/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "core/Error.hpp"

namespace op {

namespace fs = std::filesystem;

namespace {

// Built by appending: g++ 12 warns falsely (-Wrestrict) on "'" + std::string.
std::string quoted(const fs::path& p) {
    std::string s(1, '\'');
    s += p.string();
    s += '\'';
    return s;
}

}  // namespace

fs::path temporarySibling(const fs::path& target) {
    fs::path t = target;
    if (!t.has_filename()) t = t.parent_path();  // "dir/" names the folder "dir"
    return t.string() + ".tmp" + std::to_string(::getpid());
}

// ---------------------------------------------------------------------------------------------------------------------

AtomicFile::AtomicFile(fs::path path) : target_(std::move(path)), tmp_(temporarySibling(target_)) {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) {
        throw FatalError("cannot create file " + quoted(target_) + " (writing " + quoted(tmp_) +
                         "): " + std::strerror(errno));
    }
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    fs::remove(tmp_, ec);  // best effort: never throw from a destructor
}

void AtomicFile::commit() {
    if (committed_) return;
    out_.flush();
    const bool good = static_cast<bool>(out_);
    out_.close();
    if (!good || out_.fail()) {
        std::error_code ec;
        fs::remove(tmp_, ec);
        committed_ = true;
        throw FatalError("writing file " + quoted(target_) + " failed (disk full?)");
    }
    if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
        const int err = errno;
        std::error_code ec;
        fs::remove(tmp_, ec);
        committed_ = true;
        throw FatalError("cannot move " + quoted(tmp_) + " to " + quoted(target_) + ": " + std::strerror(err));
    }
    committed_ = true;
}

void writeFileAtomically(const fs::path& path, std::string_view contents) {
    AtomicFile f(path);
    f.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
    f.commit();
}

void writeFileAtomically(const fs::path& path, std::span<const std::byte> bytes) {
    writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

// ---------------------------------------------------------------------------------------------------------------------

AtomicDirectory::AtomicDirectory(fs::path target) : target_(std::move(target)) {
    if (!target_.has_filename()) target_ = target_.parent_path();
    tmp_ = temporarySibling(target_);
    std::error_code ec;
    fs::remove_all(tmp_, ec);  // a leftover of an earlier crashed process with the same pid
    if (!fs::create_directory(tmp_, ec) || ec) {
        throw FatalError("cannot create folder " + quoted(tmp_) + " for " + quoted(target_) + ": " + ec.message());
    }
}

AtomicDirectory::AtomicDirectory(AtomicDirectory&& other) noexcept
    : target_(std::move(other.target_)), tmp_(std::move(other.tmp_)), committed_(other.committed_) {
    other.committed_ = true;  // the moved-from object owns nothing
}

AtomicDirectory::~AtomicDirectory() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(tmp_, ec);
}

void AtomicDirectory::commit() {
    if (committed_) return;
    std::error_code ec;
    const bool targetExists = fs::exists(fs::symlink_status(target_, ec));
    if (!targetExists) {
        if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
            throw FatalError("cannot move folder " + quoted(tmp_) + " to " + quoted(target_) + ": " +
                             std::strerror(errno));
        }
        committed_ = true;
        return;
    }
    if (!fs::is_directory(target_, ec)) {
        throw FatalError("cannot replace " + quoted(target_) + " by a folder: it is not a folder");
    }
    // Atomic swap: after it, tmp_ holds the old contents and the target the new, with no moment without a target.
    if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
        committed_ = true;
        fs::remove_all(tmp_, ec);
        return;
    }
    // File systems without RENAME_EXCHANGE: move the old folder aside, then the new one in.
    const fs::path old = target_.string() + ".old" + std::to_string(::getpid());
    fs::remove_all(old, ec);
    if (std::rename(target_.c_str(), old.c_str()) != 0) {
        throw FatalError("cannot move folder " + quoted(target_) + " aside to replace it: " + std::strerror(errno));
    }
    if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
        const int err = errno;
        std::rename(old.c_str(), target_.c_str());  // put the old folder back
        throw FatalError("cannot move folder " + quoted(tmp_) + " to " + quoted(target_) + ": " + std::strerror(err));
    }
    committed_ = true;
    fs::remove_all(old, ec);
}

}  // namespace op
