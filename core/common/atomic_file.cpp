#include "core/common/atomic_file.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "core/common/error.h"

namespace ps {
namespace fs = std::filesystem;

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  require(!path.empty(), "empty output file name");
  fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    require(!ec, "cannot create directory '" + target.parent_path().string() + "': " + ec.message());
  }
  // Keep the real extension last: some writers (VTK, CGAL) choose the format from it.
  std::string temp = (target.parent_path() / ("." + target.stem().string() + ".tmp" +
                                               std::to_string(::getpid()) + target.extension().string()))
                         .string();
  try {
    write(temp);
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
  if (!fs::exists(temp, ec) || fs::file_size(temp, ec) == 0) {
    fs::remove(temp, ec);
    throw Error("cannot write '" + path + "'");
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw Error("cannot write '" + path + "': " + ec.message());
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary);
    require(bool(out), "cannot open '" + path + "' for writing");
    out << text;
    out.close();
    require(bool(out), "cannot write '" + path + "' (disk full?)");
  });
}

std::string file_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace ps
