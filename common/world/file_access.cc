#include "world/file_access.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

namespace cuik::world {

namespace fs = std::filesystem;

namespace {

thread_local const std::map<std::string, std::string>* overlay = nullptr;
thread_local std::map<std::string, std::string>* recorder = nullptr;

std::string ReadFromOverlay(const std::string& path, uint64_t max_bytes, const std::string& what,
                            const SourceLocation& where) {
  auto it = overlay->find(path);
  if (it == overlay->end())
    throw InputError(where, what + " file '" + path + "' not found (it was not shipped with the problem)");
  if (it->second.size() > max_bytes)
    throw InputError(where, what + " file '" + path + "' is too large (" + std::to_string(it->second.size()) +
                                " bytes; at most " + std::to_string(max_bytes) + ")");
  return it->second;
}

bool Exists(const fs::path& path) {
  if (overlay) return overlay->count(path.lexically_normal().string()) > 0;
  std::error_code ec;
  return fs::exists(path, ec);
}

std::string ReadFromDisk(const std::string& path, uint64_t max_bytes, const std::string& what,
                         const SourceLocation& where) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(where, what + " file '" + path + "' not found");
  if (!fs::is_regular_file(status))
    throw InputError(where, what + " file '" + path + "' is not a regular file");
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(where, "cannot read " + what + " file '" + path + "'");
  if (size > max_bytes)
    throw InputError(where, what + " file '" + path + "' is too large (" + std::to_string(size) +
                                " bytes; at most " + std::to_string(max_bytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open " + what + " file '" + path + "'");
  std::string text(static_cast<size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<uintmax_t>(in.gcount()) != size)
    throw InputError(where, "cannot read " + what + " file '" + path + "'");
  return text;
}

}  // namespace

ScopedFileOverlay::ScopedFileOverlay(const std::map<std::string, std::string>& files) : previous_(overlay) {
  overlay = &files;
}
ScopedFileOverlay::~ScopedFileOverlay() { overlay = previous_; }

ScopedFileRecorder::ScopedFileRecorder(std::map<std::string, std::string>* files) : previous_(recorder) {
  recorder = files;
}
ScopedFileRecorder::~ScopedFileRecorder() { recorder = previous_; }

std::string ReadFileLimited(const std::string& path, uint64_t max_bytes, const std::string& what,
                            const SourceLocation& where) {
  std::string text = overlay ? ReadFromOverlay(path, max_bytes, what, where) : ReadFromDisk(path, max_bytes, what, where);
  if (recorder) (*recorder)[path] = text;
  return text;
}

std::string ParentDir(const std::string& path) { return fs::path(path).parent_path().string(); }

std::string ResolveWorldPath(const std::string& name, const std::string& naming_file,
                             const std::string& fallback_dir) {
  const fs::path given(name);
  if (given.is_absolute()) return name;
  const fs::path first = fs::path(ParentDir(naming_file)) / given;
  if (Exists(first)) return first.lexically_normal().string();
  const fs::path second = fs::path(fallback_dir) / given;
  if (Exists(second)) return second.lexically_normal().string();
  return first.lexically_normal().string();
}

}  // namespace cuik::world
