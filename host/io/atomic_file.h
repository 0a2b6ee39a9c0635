#pragma once
// Output files appear whole or not at all: write to a temporary beside the target, then rename
// over it (rename is atomic within a file system). Temporaries are unique per call, created
// exclusively, and named .<stem>.facet-tmp-<host>-<pid>-<n><ext> so that a later run can tell
// the leftovers of a dead process from the work of a live one.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace facet {

// A write that failed because the output's file system is full: a batch stops starting frames.
struct NoSpaceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Calls write(tmp_path) and renames tmp_path to path if it returns without throwing; removes
// the temporary file otherwise. The temporary keeps path's extension (OpenImageIO picks the
// format from it). Throws naming the folder when it does not exist or cannot be written, and
// NoSpaceError (naming the folder and its free bytes) when the write failed on a full device.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// Creates `dir` if needed and proves that a file can be created in it (a temporary, removed at
// once); throws naming the folder and the reason otherwise. For checks before long work.
void check_writable_folder(const std::filesystem::path& dir);

// Removes the temporaries that this process is writing now (after an interrupt, from the main
// thread, once no writer runs). Returns how many.
size_t remove_live_temporaries();

// Removes, in `dir`, the temporaries of processes on this host that no longer run (including the
// older .<stem>.facet-tmp-<pid><ext> form). A temporary of a live process, or of another host, is
// left alone. Returns how many were removed.
size_t remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace facet
