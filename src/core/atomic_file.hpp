#pragma once
// Output files are written to a temporary name beside the target and renamed into place,
// so an interrupted run never leaves a half-written file.
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace roadfuse {

/// Writes `content` to `path` atomically (temporary file + fsync + rename).
/// Throws InputError naming the path when the directory is missing or not writable.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Streams into a temporary file through `writer`, then renames it to `path`.
/// If `writer` throws, the temporary file is removed and the target is left untouched.
void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& writer);

}  // namespace roadfuse
