#include "models/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "models/input_error.h"

namespace robocert::models {

std::string ReadTextFile(const std::string& path, const std::string& what) {
  // An ifstream opens a directory on Linux and reads nothing from it, which the parsers would
  // report as an empty document.
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError(path, "", what, "no such file");
  if (std::filesystem::is_directory(path, error)) throw InputError(path, "", what, "a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", what, "a file that cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", what, "a read error");
  return text.str();
}

}  // namespace robocert::models
