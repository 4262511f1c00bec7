#include "mpcg/common/files.hpp"

#include <fstream>
#include <stdexcept>

namespace mpcg {

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw std::runtime_error("cannot write " + partial.string());
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("error writing " + partial.string());
  }
  std::filesystem::rename(partial, file);
}

}  // namespace mpcg
