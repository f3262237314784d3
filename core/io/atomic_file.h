// Crash-safe file replacement: write a temp file in the same directory, fsync it, rename it
// over the target, fsync the directory. A reader sees the old file or the new one, never a
// torn one; a failed write leaves the old file untouched and removes the temp file.
#pragma once
#include <functional>
#include <string>

namespace bedlab::io {

// The temp path used for `path` (same directory, so rename() is atomic).
std::string temp_path_for(const std::string& path);

// Flush a file's (or directory's) data to disk. Throws InputError naming the path on failure.
void fsync_path(const std::string& path, bool directory = false);

// Calls write(temp) to produce the new content at the temp path, then fsyncs and renames it
// over `path`. If write throws (or any step fails) the temp file is removed, `path` keeps its
// previous content and the exception propagates (InputError naming the path for I/O failures).
void replace_atomically(const std::string& path, const std::function<void(const std::string& temp)>& write);

// Text content, written atomically.
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace bedlab::io
