#pragma once
// Outputs are written atomically: into a temporary file beside the target, then renamed over it, so a
// failure (or a crash) never leaves a half-written file and never damages a file already there.
#include <functional>
#include <string>

namespace ps {

// Calls write(temp_path) and renames temp_path to path when it returns. If write throws or the temporary
// file is missing/empty afterwards, the temporary is removed and ps::Error is thrown naming `path`.
// Creates missing parent directories.
void write_atomically(const std::string& path, const std::function<void(const std::string& temp_path)>& write);

// Writes a string to a file atomically.
void write_text_atomically(const std::string& path, const std::string& text);

// Lower-case file extension without the dot ("ply" for "a/b.PLY"), or "" if none.
std::string file_extension(const std::string& path);

}  // namespace ps
