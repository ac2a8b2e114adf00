// Reading the files a `.world` refers to (included worlds, meshes, the equations file): bounded
// reads and the original's path rules, with errors located where the file is named.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "diag/diagnostic.h"

namespace cuik::world {

/// The whole file at path; throws InputError at `where` when it is missing, unreadable, not a
/// regular file or larger than max_bytes. `what` names the file's role in messages ("mesh", ...).
std::string ReadFileLimited(const std::string& path, uint64_t max_bytes, const std::string& what,
                            const SourceLocation& where);

/// Resolves a file named in a world: absolute names are kept; a relative name is looked up in the
/// folder of the file that names it (`naming_file`), then in `fallback_dir` (the folder of the
/// top-level world, which is where the original looked). Returns the first existing candidate, or
/// the first candidate when none exists (so that the error names the expected place).
std::string ResolveWorldPath(const std::string& name, const std::string& naming_file,
                             const std::string& fallback_dir);

/// Files served from memory instead of the disk, by the path the reader resolves them to: while
/// one is installed on a thread, ReadFileLimited and ResolveWorldPath on that thread see only
/// these files (a coordinator or worker rebuilding a client's world from the shipped files, with
/// no access to its own disk). Borrows files; nests (the innermost wins).
class ScopedFileOverlay {
 public:
  /// Installs files on this thread until destruction.
  explicit ScopedFileOverlay(const std::map<std::string, std::string>& files);
  ~ScopedFileOverlay();
  ScopedFileOverlay(const ScopedFileOverlay&) = delete;
  ScopedFileOverlay& operator=(const ScopedFileOverlay&) = delete;

 private:
  const std::map<std::string, std::string>* previous_;
};

/// Records every file ReadFileLimited returns on this thread (resolved path -> bytes) while it
/// lives: the files a client must ship with a world. Borrows files.
class ScopedFileRecorder {
 public:
  /// Records into *files until destruction.
  explicit ScopedFileRecorder(std::map<std::string, std::string>* files);
  ~ScopedFileRecorder();
  ScopedFileRecorder(const ScopedFileRecorder&) = delete;
  ScopedFileRecorder& operator=(const ScopedFileRecorder&) = delete;

 private:
  std::map<std::string, std::string>* previous_;
};

/// The folder part of a path ("" for a bare file name).
std::string ParentDir(const std::string& path);

}  // namespace cuik::world
