// Reading and writing whole text files with located, user-facing errors.
#pragma once

#include <cstdint>
#include <string>

namespace cuik {

/// The whole file; throws InputError when it is missing, unreadable or larger than max_bytes.
std::string ReadTextFile(const std::string& path, uint64_t max_bytes);
/// Writes text to path via a temporary file and a rename, so readers never see half a file.
/// Throws InputError when the file cannot be written.
void WriteTextFileAtomically(const std::string& path, const std::string& text);
/// path without its extension when it ends with ext (e.g. "a/b.cuik", ".cuik" -> "a/b").
std::string StripExtension(const std::string& path, const std::string& ext);

}  // namespace cuik
