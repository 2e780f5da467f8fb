// Files that appear only when complete, through npr::AtomicFile (npr/atomic_file.h): the writer
// fills an unnamed temporary file in the target's folder (Linux O_TMPFILE, reached by the name
// /proc/self/fd/N), which is put in place as the target only after the writer returned; on any
// failure, or if the process is killed, nothing is left and a previous target stays intact.
#pragma once

#include <functional>
#include <string>

namespace hfvox::volume {

// Calls write(temporary_path), then puts the file in place as `path`. Rethrows what write
// throws; throws std::runtime_error naming `path` when the temporary cannot be made or placed.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

// Writes `text` to `path` atomically.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace hfvox::volume
