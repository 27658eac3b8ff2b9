#include "allgrasp/io/RobotDescriptionFile.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "allgrasp/io/MjcfReader.hpp"
#include "allgrasp/io/UrdfReader.hpp"
#include "allgrasp/system/InputError.hpp"

namespace allgrasp {

std::string read_description_text(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read the file");
  return text.str();
}

RobotDescription read_robot_description(const std::string& path) {
  const std::string text = read_description_text(path);
  // The root element decides; when the XML does not parse, the extension picks the reader
  // whose message the user gets.
  tinyxml2::XMLDocument document;
  std::string root;
  if (document.Parse(text.data(), text.size()) == tinyxml2::XML_SUCCESS && document.RootElement())
    root = document.RootElement()->Name();
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (root == "robot") return parse_urdf(text, path);
  if (root == "mujoco") return parse_mjcf(text, path);
  if (root.empty()) return extension == ".urdf" ? parse_urdf(text, path) : parse_mjcf(text, path);
  throw InputError(path,
                   "neither a URDF file (root <robot>) nor a MuJoCo MJCF file (root "
                   "<mujoco>): the root element is <" +
                       root + ">");
}

}  // namespace allgrasp
