#include "cgrasp/common/InputFile.h"

#include <fstream>
#include <vector>

#include "cgrasp/common/InputError.h"

namespace cgrasp {

std::string readInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what);
  std::string bytes;
  std::vector<char> chunk(std::size_t{1} << 16);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    bytes.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > max_bytes) {
      throw InputError(path + ": " + what + " is larger than " + std::to_string(max_bytes >> 20) +
                       " MiB (an endless input?)");
    }
  }
  if (in.bad()) throw InputError(path + ": cannot read " + what);
  return bytes;
}

}  // namespace cgrasp
