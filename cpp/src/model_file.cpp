#include "model_file.hpp"

#include <sys/stat.h>

#include <fstream>

#include "neurocore/config_error.hpp"

namespace neurocore::check {

void model_file(const std::string& owner, const std::string& what, const std::string& path) {
  const auto nul = path.find('\0');
  if (nul != std::string::npos)
    throw ConfigError(owner + ": the " + what + " path contains a NUL byte after '" +
                      path.substr(0, nul) + "'");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw ConfigError(owner + ": cannot open the " + what + " '" + path + "'");
  if (!S_ISREG(st.st_mode))
    throw ConfigError(owner + ": the " + what + " '" + path +
                      "' is not a regular file (a device, FIFO or directory is not read)");
}

std::string read_model_file(const std::string& owner, const std::string& what,
                            const std::string& path, std::int64_t max_bytes, const char* cap_name) {
  model_file(owner, what, path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(owner + ": cannot open the " + what + " '" + path + "'");
  std::string text;
  char chunk[1 << 16];
  while (in && static_cast<std::int64_t>(text.size()) <= max_bytes) {
    in.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (static_cast<std::int64_t>(text.size()) > max_bytes)
    throw ConfigError(owner + ": the " + what + " '" + path + "' is larger than " +
                      std::to_string(max_bytes) + " bytes (" + cap_name + ")");
  return text;
}

}  // namespace neurocore::check
