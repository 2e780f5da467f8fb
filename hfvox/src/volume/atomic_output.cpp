#include "volume/atomic_output.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "npr/atomic_file.h"

namespace hfvox::volume {

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  npr::AtomicFile file(path);  // throws std::runtime_error naming path
  write(file.writePath());     // on a throw, the destructor discards the temporary
  file.commit();
}

void write_text_file(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot create the file: " + std::strerror(errno));
    out.write(text.data(), std::streamsize(text.size()));
    out.close();
    if (!out) throw std::runtime_error(path + ": write error");
  });
}

}  // namespace hfvox::volume
