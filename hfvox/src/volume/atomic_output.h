// Files that appear only when complete: the writer fills a temporary file beside the target
// (same folder, so the rename cannot cross file systems), which is renamed onto the target
// only after the writer returned; on any failure the temporary file is removed and a previous
// target is left as it was.
#pragma once

#include <functional>
#include <string>

namespace hfvox::volume {

// "DIR/NAME.tmp-PID-N": does not end in the target's extension, so a glob of finished files
// ('steam*.bmp') never picks it up.
std::string temporary_name_for(const std::string& path);

// Calls write(temporary_path), then renames it onto `path`. Rethrows what write throws; throws
// std::runtime_error naming `path` when the rename fails.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

// Writes `text` to `path` atomically.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace hfvox::volume
