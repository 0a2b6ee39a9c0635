#pragma once
// The one writer of everything facet writes (images, CSV, tables, reports, the cache). What an
// output path names is decided before any work (resolve_output):
//  - a regular file, or a name that does not exist yet, is replaced atomically: written to a
//    temporary beside it, then renamed over it (rename is atomic within a file system);
//  - a symbolic link is followed, and its target is replaced so (the link stays a link);
//  - a character device (/dev/null, a terminal), a FIFO or "-" (standard output) is written
//    through as a stream, from a finished temporary in the temporary folder, never replaced;
//  - a folder, a block device or a socket is refused by name.
// Temporaries are unique per call, created exclusively, and named
// .<stem>.facet-tmp-<host>-<pid>-<n><ext> so that a later run can tell the leftovers of a dead
// process from the work of a live one.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace facet {

// A write that failed because the output's file system is full: a batch stops starting frames.
struct NoSpaceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What an output path names (see the top of this file).
struct OutputTarget {
  std::filesystem::path path;  // as given
  std::filesystem::path file;  // what is written: path, or the end of its symbolic links
  bool stream = false;         // a character device, a FIFO or standard output ("-")
};

// Resolves `path` as above; throws naming it when it cannot be written (a folder, a block device,
// a socket, a loop of links, a folder that does not exist).
OutputTarget resolve_output(const std::filesystem::path& path);

// Calls write(tmp_path) and puts tmp_path in place of path's target if it returns without
// throwing; removes the temporary otherwise. The temporary keeps path's extension. Throws naming
// the folder when it does not exist or cannot be written, and NoSpaceError (naming the folder and
// its free bytes) when the write failed on a full device.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// write_atomically for text: throws naming path when the text could not all be written.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);
// Writes text straight to `file` (a temporary of these writers); throws naming `named`.
void write_text_to(const std::filesystem::path& file, const std::string& text, const std::filesystem::path& named);

// Several outputs that belong together (a table's EXR and CSV): each is written to a temporary,
// and only when every one is written are they put in place; a failure while putting them in
// place restores the files they replaced. Streams are refused here (one job, one stream).
void write_together(const std::vector<std::filesystem::path>& paths,
                    const std::function<void(const std::vector<std::filesystem::path>& tmps)>& write);

// An input of a job: its path and what it is to the job ("the G-buffer", "the environment map").
using JobInput = std::pair<std::filesystem::path, std::string>;

// Throws, before any work, when an output names one of the job's inputs (the same file, by
// device and inode, through any link): "OUTPUT: is the environment map of this job (INPUT)".
void refuse_inputs_as_outputs(const std::vector<std::filesystem::path>& outputs, const std::vector<JobInput>& inputs);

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
