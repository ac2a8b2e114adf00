#include "io/file_text.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "diag/diagnostic.h"

namespace cuik {

std::string ReadTextFile(const std::string& path, uint64_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError({path, 0, 0}, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError({path, 0, 0}, "is a directory, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError({path, 0, 0}, "cannot read: " + ec.message());
  if (size > max_bytes)
    throw InputError({path, 0, 0}, "file too large (" + std::to_string(size) + " bytes; limit " +
                                       std::to_string(max_bytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteTextFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError({path, 0, 0}, std::string("cannot write: ") + std::strerror(errno));
    out << text;
    out.flush();
    if (!out) throw InputError({path, 0, 0}, "write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError({path, 0, 0}, "cannot replace: " + ec.message());
}

std::string StripExtension(const std::string& path, const std::string& ext) {
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return path.substr(0, path.size() - ext.size());
  return path;
}

}  // namespace cuik
