// Reading the files a `.world` refers to (included worlds, meshes, the equations file): bounded
// reads and the original's path rules, with errors located where the file is named.
#pragma once

#include <cstdint>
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

/// The folder part of a path ("" for a bare file name).
std::string ParentDir(const std::string& path);

}  // namespace cuik::world
